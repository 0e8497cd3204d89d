//! The verdict logic in one place: each check's verdict from its counts,
//! and their combination into the claim's verdict. The runner and `cpva
//! derive` both use it; `tests/framework.rs` holds it case by case.

use super::Verdict;
use super::evidence::ExactReport;

/// The verdict of a numeric check from its tallies: undecided when some
/// case could not be decided or none was judged; `fails` when the form the
/// verdict rests on (the corrected one where there is a correction) fails
/// on some case, or when the printed form differs from the truth otherwise
/// than its correction declares on some case (`declared_failures`);
/// `erratum` when only the printed form fails, as declared.
pub fn numeric_verdict(
    some_undecided: bool,
    judged: usize,
    base_failures: usize,
    has_correction: bool,
    printed_failures: usize,
    declared_failures: usize,
) -> Verdict {
    if some_undecided || judged == 0 {
        Verdict::Undecided
    } else if base_failures > 0 || (has_correction && declared_failures > 0) {
        Verdict::Fails
    } else if has_correction && printed_failures > 0 {
        Verdict::Erratum
    } else {
        Verdict::HoldsNumerically
    }
}

/// The verdict of an exact check: undecided when it erred or covered no
/// instance; `fails` when the corrected form (or, without a correction, the
/// printed form) differs from the derivation, or the printed form differs
/// otherwise than its correction declares; `erratum` when only the printed
/// form does, as declared.
pub fn exact_verdict(e: &ExactReport, has_correction: bool) -> Verdict {
    let own = sampled_verdict(e, has_correction);
    match &e.general {
        None => own,
        Some(g) => match (own, sampled_verdict(g, has_correction)) {
            (a, b) if a == b => a,
            (Verdict::Fails, _) | (_, Verdict::Fails) => Verdict::Fails,
            (Verdict::Undecided, _) | (_, Verdict::Undecided) => Verdict::Undecided,
            // the instances and the proof for every N disagree
            _ => Verdict::Fails,
        },
    }
}

/// The verdict of one exact check, without its general part.
fn sampled_verdict(e: &ExactReport, has_correction: bool) -> Verdict {
    if e.error.is_some() || e.instances == 0 {
        Verdict::Undecided
    } else if has_correction && (e.corrected_failures > 0 || e.declared_failures > 0) {
        Verdict::Fails
    } else if e.printed_failures > 0 {
        if has_correction {
            Verdict::Erratum
        } else {
            Verdict::Fails
        }
    } else {
        Verdict::HoldsExactly
    }
}

/// A claim's verdict from those of its numeric and exact checks (either may
/// be absent): a failure of either fails the claim, an undecided check
/// leaves it undecided, and two checks that disagree (one says erratum, the
/// other that the printed form holds) fail it, with the disagreement as
/// the second value.
pub fn combine(numeric: Option<Verdict>, exact: Option<Verdict>) -> (Verdict, Option<String>) {
    match (numeric, exact) {
        (None, None) => (Verdict::Undecided, None),
        (Some(v), None) | (None, Some(v)) => (v, None),
        (Some(n), Some(e)) => match (n, e) {
            (Verdict::Fails, _) | (_, Verdict::Fails) => (Verdict::Fails, None),
            (Verdict::Undecided, _) | (_, Verdict::Undecided) => (Verdict::Undecided, None),
            (Verdict::HoldsNumerically, Verdict::HoldsExactly) => (Verdict::HoldsExactly, None),
            (Verdict::Erratum, Verdict::Erratum) => (Verdict::Erratum, None),
            _ => (
                Verdict::Fails,
                Some(format!(
                    "the numeric check says {n} and the exact check says {e}"
                )),
            ),
        },
    }
}
