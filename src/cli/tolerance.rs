//! `cpva tolerance`: the tolerance study of a tuned layout.

#[allow(unused_imports)]
use super::*;

#[allow(clippy::too_many_arguments)]
pub(super) fn tolerance(
    file: &Path,
    spread: crate::response::tolerance::Spread,
    samples: usize,
    seed: u64,
    json: bool,
    plot: Option<&Path>,
    progress: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    if let Some(plot) = plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let total = samples * spread.kinds().len();
    let mut bar = progress_bar(total, "draws", progress);
    let study = match crate::response::tolerance::study(&system, spread, samples, seed, &mut bar) {
        Ok(s) => s,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    if let Some(plot) = plot {
        let figure = report::tolerance::figure(&study);
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{TOLERANCE_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    if json {
        match report::tolerance::json(&study) {
            Ok(t) => put(out, err, &t, OK),
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                FAILED
            }
        }
    } else {
        put(out, err, &report::tolerance::text(&study), OK)
    }
}
