//! Derivations are certificates: every step of a certified derivation
//! records its rule with what it took and gave, and a replay applies each
//! rule again and gets the same result, from inputs given earlier in the
//! same derivation.
//!
//! The replay is a reproducibility check of the derivation as recorded, not
//! an independent check of the claim: that is the claim's own comparison
//! with the printed form. What it adds is that the steps shown in `cpva
//! derive` and the book are the computation, chained, and not a narration
//! beside it.

use cpva::algebra::derivation::{Certificate, Derivation};
use cpva::algebra::{Freq, Sym, Trig};
use cpva::proofs;

/// The claims whose derivation is certified in every step.
const CERTIFIED: &[&str] = &[
    "eq03",
    "eq04",
    "eq05",
    "eq06",
    "eq07",
    "eq17",
    "eq18",
    "eq18-shared-orders",
    "eq22",
    "eq23",
    "s3-projection-phase",
    "s4-torque-coefficients",
];

/// Derivations recorded as text only: the dimension checks (a homogeneity
/// verdict per equation, in the dimension algebra, Eq. (16)'s among them)
/// and Eq. (21) (two polynomial residuals shown for both forms).
const TEXT_ONLY: &[&str] = &["s2-dimensions", "s3-dimensions", "eq16", "eq21"];

fn derivation(id: &str) -> Derivation {
    let claim = proofs::find(id).unwrap_or_else(|| panic!("{id} is in the catalogue"));
    let report = claim
        .exact_report()
        .unwrap_or_else(|| panic!("{id} has an exact check"));
    report
        .derivation
        .unwrap_or_else(|| panic!("{id} records a derivation"))
}

#[test]
fn every_certified_derivation_replays() {
    for id in CERTIFIED {
        let d = derivation(id);
        assert!(d.is_certified(), "{id}: a step without certificate");
        let last = d
            .replay()
            .unwrap_or_else(|e| panic!("{id}: replay failed at {e}"));
        assert!(last.is_some(), "{id}: the replay gave no result");
    }
}

/// A claim whose exact check records steps is in one of the two lists, so
/// that a new derivation is certified or said not to be.
#[test]
fn every_exact_claim_is_listed_as_certified_or_text_only() {
    for claim in proofs::catalogue() {
        let id = claim.meta().id;
        let Some(report) = claim.exact_report() else {
            continue;
        };
        if report.derivation.is_some_and(|d| !d.steps.is_empty()) {
            assert!(
                CERTIFIED.contains(&id) || TEXT_ONLY.contains(&id),
                "{id} records a derivation but is in neither list"
            );
        }
    }
}

#[test]
fn a_derivation_shows_the_representative_instance() {
    // the net force x at N = 4: the cyclic sum over 4 substructures
    let d = derivation("eq04");
    let sums: Vec<u64> = d
        .steps
        .iter()
        .flat_map(|s| &s.certificates)
        .filter_map(|c| match c {
            Certificate::CyclicSum { n, .. } => Some(*n),
            _ => None,
        })
        .collect();
    assert_eq!(sums, vec![4]);
}

/// The first certificate that `is` picks: its step and its place there.
fn first(d: &Derivation, is: impl Fn(&Certificate) -> bool) -> Option<(usize, usize)> {
    d.steps
        .iter()
        .enumerate()
        .find_map(|(i, s)| s.certificates.iter().position(&is).map(|k| (i, k)))
}

/// A tampered derivation must not replay: a result changed, a rule's
/// parameter changed, or an input that no earlier step gave.
#[test]
fn a_tampered_derivation_is_rejected() {
    let d = derivation("eq04");
    let (step, k) = first(&d, |c| matches!(c, Certificate::CyclicSum { .. }))
        .expect("eq04 applies the cyclic-sum rule");

    // the sum over 3 substructures recorded as the sum over 4
    let mut wrong_n = d.clone();
    if let Certificate::CyclicSum { n, .. } = &mut wrong_n.steps[step].certificates[k] {
        *n = 3;
    }
    let e = wrong_n.replay().expect_err("a changed N must fail");
    assert_eq!(e.step, step + 1);

    // one term more in the result
    let mut wrong_result = d.clone();
    if let Certificate::CyclicSum { gave, .. } = &mut wrong_result.steps[step].certificates[k] {
        *gave += &Trig::cos(Freq::of(Sym::new(r"\theta"), 7));
    }
    assert!(wrong_result.replay().is_err(), "a changed result must fail");

    // the rule applied to an expression nobody gave
    let mut wrong_input = d.clone();
    if let Certificate::CyclicSum { took, gave, .. } = &mut wrong_input.steps[step].certificates[k]
    {
        *took = Trig::cos(Freq::of(Sym::new(r"\psi"), 4));
        *gave = took.cyclic_sum(Sym::new(r"\psi"), 4).0;
    }
    let e = wrong_input
        .replay()
        .expect_err("an unsourced input must fail");
    assert!(e.reason.contains("no earlier step"), "{e}");

    // the substitution of a §3 derivation with a derivative changed
    let d = derivation("eq17");
    let mut wrong_derivative = d.clone();
    let (i, k) = first(&d, |c| matches!(c, Certificate::Apply { .. }))
        .expect("eq17 differentiates the responses");
    if let Certificate::Apply { gave, .. } = &mut wrong_derivative.steps[i].certificates[k] {
        *gave = -&*gave;
    }
    assert!(
        wrong_derivative.replay().is_err(),
        "a derivative with the wrong sign must fail"
    );
}
