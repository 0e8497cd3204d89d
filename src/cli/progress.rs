//! Progress on a terminal's standard error: the bar of a long sweep and
//! the stage of a dense modal solve.

#[allow(unused_imports)]
use super::*;

/// A progress line on standard error for `total` steps of `what` (a
/// hundred updates at most), or nothing when `enabled` is false.
pub(super) fn progress_bar(total: usize, what: &'static str, enabled: bool) -> impl FnMut(usize) {
    let step = (total / 100).max(1);
    move |k: usize| {
        if enabled && (k.is_multiple_of(step) || k == total) {
            let mut stderr = std::io::stderr().lock();
            let _ = write!(stderr, "\r\x1b[2K[{k}/{total}] {what}");
            if k == total {
                let _ = writeln!(stderr);
            }
        }
    }
}

/// The stage a dense modal solve is in, on one line of standard error
/// (with the seconds since the solve began).
pub(super) fn stage_line(enabled: bool) -> impl FnMut(crate::modal::Stage) {
    let start = std::time::Instant::now();
    move |stage| {
        if enabled {
            let _ = write!(
                std::io::stderr().lock(),
                "\r\x1b[2K[{:.1} s] modes: {stage}",
                start.elapsed().as_secs_f64()
            );
        }
    }
}
