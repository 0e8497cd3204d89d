//! `cpva simulate`: the nonlinear model in time.

#[allow(unused_imports)]
use super::*;

/// What holds the rotor's mean speed in `cpva simulate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DriveChoice {
    /// A governor besides the constant torque.
    Speed,
    /// The constant torque alone.
    Torque,
}

/// A start swing in radians on the path.
pub(super) fn parse_swing(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v.abs() <= 3.0 => Ok(v),
        _ => Err(format!(
            "must be a swing in radians on the path between -3 and 3 (a circular path ends at the half-turn, pi), got {text}"
        )),
    }
}

/// The options of `cpva simulate`.
pub(super) struct SimulateArgs {
    pub(super) settings: crate::simulate::Settings,
    pub(super) drive: DriveChoice,
    pub(super) start: Option<f64>,
    pub(super) json: bool,
    pub(super) plot: Option<PathBuf>,
    pub(super) progress: bool,
}

pub(super) fn simulate(
    file: &Path,
    args: &SimulateArgs,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let Some(system) = system_file(file, err) else {
        return FAILED;
    };
    if let Some(plot) = &args.plot
        && let Err(e) = check_plot_target(plot)
    {
        let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
        return FAILED;
    }
    let total = args.settings.revolutions.ceil() as usize;
    let mut bar = progress_bar(total, "revolutions", args.progress);
    let mut progress = |fraction: f64| bar((fraction * total as f64).round() as usize);
    let governor = match args.drive {
        DriveChoice::Speed => Some(crate::simulate::Governor::at(system.rotor.speed)),
        DriveChoice::Torque => None,
    };
    let run = crate::simulate::forced_start(&system, governor, args.start).and_then(|start| {
        crate::simulate::simulate_from(&system, &start, &args.settings, &mut progress)
    });
    let history = match run {
        Ok(h) => h,
        Err(e) => {
            let _ = writeln!(err, "error: {}: {e}", file.display());
            return FAILED;
        }
    };
    if let Some(plot) = &args.plot {
        let figure = report::simulate::history_figure(&history);
        let written = report::plots::render(&figure)
            .and_then(|svg| write_plot(plot, &format!("{SIMULATE_MARK}\n{svg}")));
        if let Err(e) = written {
            let _ = writeln!(err, "error: --plot {}: {e}", plot.display());
            return FAILED;
        }
    }
    let text = if args.json {
        match report::simulate::json(&system, &history, &args.settings) {
            Ok(t) => t,
            Err(e) => {
                let _ = writeln!(err, "error: {e}");
                return FAILED;
            }
        }
    } else {
        report::simulate::csv(&system, &history)
    };
    put(out, err, &text, OK)
}
