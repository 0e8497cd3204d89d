//! `cpva sweep`: the response over a range of orders.

#[allow(unused_imports)]
use super::*;

/// The options of `cpva sweep`.
pub(super) struct SweepArgs {
    pub(super) group: usize,
    pub(super) orders: (f64, f64),
    pub(super) points: usize,
    pub(super) json: bool,
    pub(super) plot: Option<PathBuf>,
    pub(super) progress: bool,
}

pub(super) fn sweep(file: &Path, args: &SweepArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    // refuse a plot file that is not ours before computing anything
    if let Some(plot) = &args.plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let mut progress = progress_bar(args.points, "tuning orders", args.progress);
    let result = match crate::response::table::sweep(
        &system,
        args.group,
        args.orders,
        args.points,
        &mut progress,
    ) {
        Ok(r) => r,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    if let Some(plot) = &args.plot {
        let figure = report::response::sweep_figure(&result, 12);
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{SWEEP_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    let text = if args.json {
        match report::response::sweep_json(&result) {
            Ok(t) => t,
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                return FAILED;
            }
        }
    } else {
        report::response::sweep_csv(&result)
    };
    put(out, err, &text, OK)
}
