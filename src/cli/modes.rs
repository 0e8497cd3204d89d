//! `cpva modes`: the modes of a system file and its Campbell diagram.

#[allow(unused_imports)]
use super::*;

/// The options of `cpva modes`.
pub(super) struct ModesArgs {
    pub(super) json: bool,
    pub(super) speeds: Option<(f64, f64)>,
    pub(super) points: usize,
    pub(super) plot: Option<PathBuf>,
    pub(super) progress: bool,
    pub(super) damped: bool,
}

pub(super) fn modes(file: &Path, args: &ModesArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    if args.speeds.is_some() && args.plot.is_none() && !args.json {
        let _ = writeln!(
            err,
            "error: --speeds draws a Campbell diagram: give --plot FILE.svg, --json, or both"
        );
        return USAGE;
    }
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    if let Some(plot) = &args.plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let mut stage = stage_line(args.progress);
    let listed = if args.damped {
        crate::modal::table::damped_reporting(&system, &mut stage)
    } else {
        crate::modal::table::table_reporting(&system, &mut stage)
    };
    if args.progress {
        // the stage line, cleared
        let _ = write!(std::io::stderr().lock(), "\r\x1b[2K");
    }
    let table = match listed {
        Ok(t) => t,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    let campbell = match args.speeds {
        None => None,
        Some(range) => {
            let total = args.points;
            let mut progress = progress_bar(total, "speeds", args.progress);
            match crate::modal::table::campbell(&system, range, total, &mut progress) {
                Ok(c) => Some(c),
                Err(e) => {
                    let _ = writeln!(err, "error: {}: {e}", file.display());
                    return FAILED;
                }
            }
        }
    };
    if let (Some(plot), Some(c)) = (&args.plot, &campbell) {
        let figure = report::modes::campbell_figure(c, "campbell");
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{MODES_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    if args.json {
        match report::modes::json(&system, &table, campbell.as_ref()) {
            Ok(text) => put(out, err, &text, OK),
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                FAILED
            }
        }
    } else {
        put(out, err, &report::modes::text(&system, &table), OK)
    }
}
