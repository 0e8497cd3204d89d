//! The evidence a run produces: verdicts, control outcomes, counterexamples
//! and the claim report that the table, the JSON and the book render.

use super::{ErratumKind, Meta, Mutation, Source};
use crate::algebra::derivation::Derivation;
use serde::Serialize;
use std::fmt;

/// The outcome of a claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Verdict {
    /// Symbolic identity, no tolerance.
    HoldsExactly,
    /// Every case within tolerance.
    HoldsNumerically,
    /// The printed form fails on some case, the corrected form holds on all.
    Erratum,
    /// The form that should hold fails on some case.
    Fails,
    /// Some case could not be decided, or no case applied.
    Undecided,
}

impl Verdict {
    /// Whether `cpva verify` may exit 0 with this verdict.
    pub fn acceptable(self) -> bool {
        matches!(
            self,
            Verdict::HoldsExactly | Verdict::HoldsNumerically | Verdict::Erratum
        )
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Verdict::HoldsExactly => "holds-exactly",
            Verdict::HoldsNumerically => "holds-numerically",
            Verdict::Erratum => "erratum",
            Verdict::Fails => "fails",
            Verdict::Undecided => "undecided",
        })
    }
}

/// The outcome of one negative control.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControlVerdict {
    /// The check failed on every case in which the mutation changed the value.
    Rejected,
    /// The mutant passed on some case in which it changed the value.
    NotRejected,
    /// The mutation changed the value on no case: the cases do not exercise it.
    Inconclusive,
}

impl fmt::Display for ControlVerdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ControlVerdict::Rejected => "rejected",
            ControlVerdict::NotRejected => "NOT rejected",
            ControlVerdict::Inconclusive => "inconclusive",
        })
    }
}

/// A negative control's evidence.
#[derive(Clone, Debug, Serialize)]
pub struct ControlReport {
    /// The mutation's id.
    pub id: &'static str,
    /// What it changes.
    pub description: &'static str,
    /// Cases in which the mutation changed the candidate by more than twice
    /// the tolerance.
    pub affected: usize,
    /// Of those, cases in which the check failed.
    pub rejected: usize,
    /// Rejected when `rejected == affected > 0`.
    pub verdict: ControlVerdict,
    /// Cases on which the mutant could not be computed at all (a wrong
    /// variant may, for example, make an integration fail); they count
    /// neither way.
    #[serde(skip_serializing_if = "is_zero")]
    pub undecided: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

impl ControlReport {
    /// The report of a mutation that changed the value on `affected`
    /// cases (or instances) and was rejected on `rejected` of them.
    pub fn from_counts(mutation: &Mutation, affected: usize, rejected: usize) -> Self {
        ControlReport {
            id: mutation.id,
            description: mutation.description,
            affected,
            rejected,
            undecided: 0,
            verdict: if affected == 0 {
                ControlVerdict::Inconclusive
            } else if rejected == affected {
                ControlVerdict::Rejected
            } else {
                ControlVerdict::NotRejected
            },
        }
    }
}

impl ControlReport {
    /// The same report, with `undecided` cases on which the mutant could
    /// not be computed.
    pub fn with_undecided(self, undecided: usize) -> Self {
        ControlReport { undecided, ..self }
    }
}

/// A case on which a comparison failed, with the worst component.
#[derive(Clone, Debug, Serialize)]
pub struct Counterexample {
    /// The case's index in the run: 0 is the stored counterexample where
    /// the claim has one, then the drawn cases in order
    /// (`cpva verify --only ID --seed S --case K` reruns it alone).
    pub index: usize,
    /// The case's parameters.
    pub case: serde_json::Value,
    /// Which component disagrees most.
    pub component: String,
    /// The reference value there.
    pub reference: f64,
    /// The candidate value there.
    pub candidate: f64,
    /// |reference - candidate|.
    pub residual: f64,
    /// The admissible residual.
    pub tolerance: f64,
}

/// A case of a run, by its index and its parameters.
#[derive(Clone, Debug, Serialize)]
pub struct CaseRef {
    /// As [`Counterexample::index`].
    pub index: usize,
    /// The case's parameters.
    pub case: serde_json::Value,
}

/// The printed and corrected forms of an erratum, with a case that tells
/// them apart.
#[derive(Clone, Debug, Serialize)]
pub struct ErratumReport {
    /// Typo, error, limit of validity or convention.
    pub kind: ErratumKind,
    /// As printed.
    pub printed: &'static str,
    /// As corrected.
    pub corrected: &'static str,
    /// Why.
    pub why: &'static str,
    /// What exactly the printed form gets wrong (truth minus printed, or
    /// where it fails), as the correction declares it.
    pub difference: &'static str,
    /// Cases on which the declared difference was checked and confirmed
    /// (the exact check counts its own, in [`ExactReport`]).
    pub difference_cases: usize,
    /// Cases on which the printed form fails.
    pub printed_failures: usize,
    /// Cases on which the printed form was judged.
    pub printed_cases: usize,
    /// The first case on which the printed form fails.
    pub counterexample: Option<Counterexample>,
    /// The first instance on which the exact check shows the printed form
    /// wrong, with the exact difference.
    pub exact_counterexample: Option<String>,
}

/// Everything a claim's run produced.
#[derive(Clone, Debug, Serialize)]
pub struct ClaimReport {
    /// Stable id.
    pub id: &'static str,
    /// Short title.
    pub title: &'static str,
    /// Where in the paper.
    pub source: Source,
    /// The statement checked.
    pub statement: &'static str,
    /// The independent computation.
    pub reference: &'static str,
    /// The computation under test.
    pub candidate: &'static str,
    /// The verdict.
    pub verdict: Verdict,
    /// Cases judged (drawn and stored, leaving out those about which the
    /// statement says nothing).
    pub cases: usize,
    /// Largest residual of the form the verdict rests on (the corrected form
    /// for an erratum), at the case with the smallest margin.
    pub worst_residual: Option<f64>,
    /// The tolerance at that case.
    pub tolerance: Option<f64>,
    /// For an erratum: the printed and corrected forms.
    pub erratum: Option<ErratumReport>,
    /// For a failing claim: the first failing case.
    pub counterexample: Option<Counterexample>,
    /// Why a case could not be decided.
    pub undecided: Option<String>,
    /// The first case that could not be decided, where a drawn or stored
    /// case is to blame (not the exact check).
    pub undecided_case: Option<CaseRef>,
    /// The negative controls of the numeric check.
    pub controls: Vec<ControlReport>,
    /// Pairs of declared mutations that no case (and no exact instance)
    /// tells apart: one of each pair is no control of its own (a mutation
    /// matched to the wrong effect, or declared twice).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub indistinct_controls: Vec<(&'static str, &'static str)>,
    /// The exact check, where the claim has one.
    pub exact: Option<ExactReport>,
}

impl ClaimReport {
    /// Every negative control, numeric and exact.
    pub fn all_controls(&self) -> impl Iterator<Item = &ControlReport> {
        self.controls.iter().chain(self.exact.iter().flat_map(|e| {
            e.controls
                .iter()
                .chain(e.general.iter().flat_map(|g| g.controls.iter()))
        }))
    }

    /// Each negative control's outcome over all the claim's checks: a
    /// mutation is rejected when some check rejects it on every case where
    /// it changes the value and no check lets it pass where it changes the
    /// value; a check that the mutation does not reach (inconclusive there)
    /// neither helps nor hurts.
    pub fn control_verdicts(&self) -> Vec<(&'static str, ControlVerdict)> {
        let mut out: Vec<(&'static str, ControlVerdict)> = Vec::new();
        for c in self.all_controls() {
            match out.iter_mut().find(|(id, _)| *id == c.id) {
                None => out.push((c.id, c.verdict)),
                Some((_, v)) => {
                    *v = match (*v, c.verdict) {
                        (ControlVerdict::NotRejected, _) | (_, ControlVerdict::NotRejected) => {
                            ControlVerdict::NotRejected
                        }
                        (ControlVerdict::Rejected, _) | (_, ControlVerdict::Rejected) => {
                            ControlVerdict::Rejected
                        }
                        _ => ControlVerdict::Inconclusive,
                    }
                }
            }
        }
        out
    }

    /// The verdict is acceptable, every control is rejected, and every two
    /// controls are told apart.
    pub fn ok(&self) -> bool {
        let controls = self.control_verdicts();
        self.verdict.acceptable()
            && self.indistinct_controls.is_empty()
            && !controls.is_empty()
            && controls.iter().all(|(_, v)| *v == ControlVerdict::Rejected)
    }
}

/// The evidence of an exact check.
#[derive(Clone, Debug, Serialize)]
pub struct ExactReport {
    /// What was derived and compared.
    pub description: String,
    /// Instances judged.
    pub instances: usize,
    /// Instances on which the printed form differs from the derivation.
    pub printed_failures: usize,
    /// The first such instance, and the difference (LaTeX).
    pub printed_counterexample: Option<String>,
    /// Every instance on which the printed form differs, with the
    /// difference (LaTeX), in order.
    #[serde(skip)]
    pub printed_differences: Vec<(String, String)>,
    /// Instances on which the corrected form differs (zero when it holds).
    pub corrected_failures: usize,
    /// The first such instance.
    pub corrected_counterexample: Option<String>,
    /// Instances on which the printed form differs from the derivation
    /// otherwise than the correction declares (zero when the declaration is
    /// exact).
    pub declared_failures: usize,
    /// The first such instance, with what is left over.
    pub declared_counterexample: Option<String>,
    /// Mutations of the formula, each run on every instance.
    pub controls: Vec<ControlReport>,
    /// A sample derivation, step by step: of the instance `N = 4` where
    /// there is one (small instances such as `N = 1` are degenerate), else
    /// of the first.
    pub derivation: Option<Derivation>,
    /// The instance the derivation is of.
    #[serde(skip)]
    pub derivation_instance: Option<String>,
    /// Every instance judged, with whether the printed form is identical
    /// to the derivation there.
    #[serde(skip)]
    pub outcomes: Vec<(String, bool)>,
    /// Why an instance could not be derived.
    pub error: Option<String>,
    /// The same check for every `N` (and every `j`): its instances are the
    /// regimes of `N` (`N = 1`, ..., `N >= t`), its parts series with
    /// symbolic indices, nothing truncated. Where present the claim's exact
    /// verdict needs both to agree.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub general: Option<Box<ExactReport>>,
    /// The pairs of declared mutations that differ on some instance (a
    /// mutation that no check tells from another is no control of its own;
    /// see [`crate::claim::ClaimReport::indistinct_controls`]).
    #[serde(skip)]
    pub distinct: Vec<(&'static str, &'static str)>,
}

/// The pairs `(i, j)`, `i < j`, of a claim's mutations for which `differs`
/// holds, by id.
pub fn distinct_pairs(
    meta: &Meta,
    differs: impl Fn(usize, usize) -> bool,
) -> Vec<(&'static str, &'static str)> {
    let m = meta.mutations;
    let mut out = Vec::new();
    for i in 0..m.len() {
        for j in i + 1..m.len() {
            if differs(i, j) {
                out.push((m[i].id, m[j].id));
            }
        }
    }
    out
}

impl ExactReport {
    /// A report with nothing judged yet.
    pub fn empty(description: &str) -> Self {
        ExactReport {
            description: description.to_string(),
            instances: 0,
            printed_failures: 0,
            printed_counterexample: None,
            printed_differences: Vec::new(),
            corrected_failures: 0,
            corrected_counterexample: None,
            declared_failures: 0,
            declared_counterexample: None,
            controls: Vec::new(),
            derivation: None,
            derivation_instance: None,
            outcomes: Vec::new(),
            error: None,
            general: None,
            distinct: Vec::new(),
        }
    }
}
