//! The parsers of the commands' values: ranges, counts, tolerances; each
//! error names the value and the rule.

#[allow(unused_imports)]
use super::*;

/// `A..B` as two numbers.
pub(super) fn parse_range(text: &str) -> Result<(f64, f64), String> {
    let (a, b) = text
        .split_once("..")
        .ok_or_else(|| format!("expected A..B (for example 2.5..5.5), got {text:?}"))?;
    let number = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|e| format!("{t:?} is not a number ({e})"))
    };
    Ok((number(a)?, number(b)?))
}

/// An increasing range.
pub(super) fn increasing(range: (f64, f64)) -> Result<(f64, f64), String> {
    if range.0 < range.1 {
        Ok(range)
    } else {
        Err(format!(
            "{}..{}: the first must be below the last",
            range.0, range.1
        ))
    }
}

/// A range of tuning orders within the accepted orders.
pub(super) fn parse_order_range(text: &str) -> Result<(f64, f64), String> {
    let (lo, hi) = crate::system::layout::ORDER_RANGE;
    let r = parse_range(text)?;
    for v in [r.0, r.1] {
        if !(v.is_finite() && (lo..=hi).contains(&v)) {
            return Err(format!("a tuning order must lie in [{lo}, {hi}], got {v}"));
        }
    }
    increasing(r)
}

/// A range of positive speeds.
pub(super) fn parse_speed_range(text: &str) -> Result<(f64, f64), String> {
    let r = parse_range(text)?;
    for v in [r.0, r.1] {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!(
                "a speed must be a positive number of rad/s (at rest the absorbers have no restoring force), got {v}"
            ));
        }
    }
    increasing(r)
}

/// The most revolutions `cpva simulate` integrates in one run.
pub const MAX_REVOLUTIONS: f64 = 100_000.0;

/// The most drawn cases per claim `cpva verify` takes (a run of 73 claims
/// at this many takes hours; the catalogue is checked at 64).
pub const MAX_CASES: u32 = 10_000;

/// A count of points between 2 and `max`.
pub(super) fn parse_points(text: &str, max: usize) -> Result<usize, String> {
    parse_count(text, 2, max)
}

/// A whole number from `min` to `max`.
pub(super) fn parse_count(text: &str, min: usize, max: usize) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(k) if (min..=max).contains(&k) => Ok(k),
        _ => Err(format!(
            "must be a whole number from {min} to {max}, got {text}"
        )),
    }
}

pub(super) fn parse_samples(text: &str) -> Result<usize, String> {
    parse_count(text, 1, crate::response::tolerance::MAX_SAMPLES)
}

pub(super) fn parse_sweep_points(text: &str) -> Result<usize, String> {
    parse_points(text, crate::response::table::MAX_POINTS)
}

pub(super) fn parse_speed_points(text: &str) -> Result<usize, String> {
    parse_points(text, crate::modal::table::MAX_SPEEDS)
}

pub(super) fn parse_revolutions(text: &str) -> Result<f64, String> {
    let r: f64 = text
        .trim()
        .parse()
        .map_err(|e| format!("{text:?} is not a number ({e})"))?;
    if r.is_finite() && r > 0.0 && r <= MAX_REVOLUTIONS {
        Ok(r)
    } else {
        Err(format!(
            "the number of revolutions must be positive and at most {MAX_REVOLUTIONS}, got {text}"
        ))
    }
}

pub(super) fn parse_rtol(text: &str) -> Result<f64, String> {
    let r: f64 = text
        .trim()
        .parse()
        .map_err(|e| format!("{text:?} is not a number ({e})"))?;
    if (1e-14..=1e-3).contains(&r) {
        Ok(r)
    } else {
        Err(format!(
            "the tolerance must lie between 1e-14 and 1e-3, got {text}"
        ))
    }
}
