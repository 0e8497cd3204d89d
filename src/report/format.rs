//! The formatting every output shares: residuals to [`RESIDUAL_DIGITS`]
//! significant digits (or to the decade, for snapshots), values as a reader
//! writes them, the negative controls' one-line summaries, colour.

use crate::claim::{ClaimReport, ControlVerdict};

/// Significant digits of residuals and tolerances in every output.
pub const RESIDUAL_DIGITS: usize = 2;

/// How residuals are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rounding {
    /// [`RESIDUAL_DIGITS`] significant digits.
    Digits,
    /// Only the decade above: `1e-14` for any residual in `(1e-15, 1e-14]`
    /// (for snapshots that must hold on any machine).
    Decade,
}

/// Where the declared difference of an erratum was confirmed: "on 65
/// cases", "exactly on 64 instances", or both.
pub fn declared_evidence(r: &ClaimReport) -> String {
    let cases = r.erratum.as_ref().map_or(0, |e| e.difference_cases);
    let exact = r
        .exact
        .as_ref()
        .map(|x| x.instances.saturating_sub(x.declared_failures));
    let count = |n: usize, unit: &str| format!("{n} {unit}{}", if n == 1 { "" } else { "s" });
    match (cases, exact) {
        (0, Some(x)) => format!("confirmed exactly on {}", count(x, "instance")),
        (_, Some(x)) => format!(
            "confirmed on {} and exactly on {}",
            count(cases, "case"),
            count(x, "instance")
        ),
        (_, None) => format!("confirmed on {}", count(cases, "case")),
    }
}

/// Round `x` to `digits` significant digits.
pub fn round_sig(x: f64, digits: usize) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.*e}", digits.saturating_sub(1))
        .parse()
        .unwrap_or(x)
}

pub(crate) fn round(x: f64, rounding: Rounding) -> f64 {
    match rounding {
        Rounding::Digits => round_sig(x, RESIDUAL_DIGITS),
        Rounding::Decade if x > 0.0 && x.is_finite() => 10f64.powi(x.log10().ceil() as i32),
        Rounding::Decade => x,
    }
}

/// A value for a reader: six significant digits, scientific notation when
/// very small or large.
pub fn value(x: f64) -> String {
    let x = round_sig(x, 6);
    if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e6) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

pub(crate) fn sci(x: f64) -> String {
    if x == 0.0 {
        "0".to_string()
    } else {
        format!("{x:.1e}")
    }
}

/// One control in a line of the table: `id verdict k/n`, with the cases
/// on which the mutant could not be computed.
pub(crate) fn control_text(c: &crate::claim::ControlReport) -> String {
    let undecided = if c.undecided > 0 {
        format!(
            " ({} case{} not computable)",
            c.undecided,
            if c.undecided == 1 { "" } else { "s" }
        )
    } else {
        String::new()
    };
    format!(
        "{} {} {}/{}{undecided}",
        c.id, c.verdict, c.rejected, c.affected
    )
}

/// `rejected`, `not-rejected` or `inconclusive`: the weakest of a claim's
/// controls.
pub(crate) fn control_summary(r: &ClaimReport) -> &'static str {
    let controls = r.control_verdicts();
    if controls.is_empty() {
        "missing"
    } else if controls
        .iter()
        .any(|(_, v)| *v == ControlVerdict::NotRejected)
    {
        "not-rejected"
    } else if controls
        .iter()
        .any(|(_, v)| *v == ControlVerdict::Inconclusive)
    {
        "inconclusive"
    } else {
        "rejected"
    }
}

/// Colours for a terminal, or none.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Plain text (not a terminal, or `NO_COLOR` set).
    Plain,
    /// ANSI colours on the verdicts.
    Ansi,
}

pub(crate) fn paint(text: &str, ok: bool, style: Style) -> String {
    match style {
        Style::Plain => text.to_string(),
        Style::Ansi if ok => format!("\x1b[32m{text}\x1b[0m"),
        Style::Ansi => format!("\x1b[1;31m{text}\x1b[0m"),
    }
}
