//! Claims, cases, evidence and verdicts.
//!
//! A [`Claim`] is one step of the paper's argument. Its check compares a
//! **reference** (an independent computation, usually the physical
//! definition summed directly) with a **candidate** (the formula under test,
//! in one of its [`Form`]s: as printed, as corrected, or a declared
//! [`Mutation`]). The signature keeps them apart: the reference never sees
//! the form, so it cannot share the formula under test.
//!
//! The [`runner::run`] function draws cases from the claim's proptest strategy with
//! a seeded runner, appends the claim's stored counterexample, and turns the
//! comparisons into a [`ClaimReport`] with a [`Verdict`] and the outcome of
//! every negative control.

pub mod coverage;
pub mod exact;
pub mod figure;
/// The tolerance type lives with the numerics (the model uses it too); the
/// claims use it from here.
pub use crate::numeric::tolerance;

pub mod evidence;
pub mod runner;
pub mod verdict;

pub use evidence::{
    CaseRef, ClaimReport, ControlReport, ControlVerdict, Counterexample, ErratumReport, Verdict,
};
pub use runner::{
    DEFAULT_CASES, DEFAULT_SEED, RunConfig, draw_cases, indexed_cases, run_all, seeded_runner,
};
pub use tolerance::Tolerance;
pub use verdict::{combine, exact_verdict, numeric_verdict};

use serde::Serialize;
use std::fmt;

/// Which variant of the formula under test a candidate is computed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// The formula exactly as the paper prints it.
    Printed,
    /// The corrected form, for claims whose printed form fails.
    Corrected,
    /// The declared mutation with this id in [`Meta::mutations`]: named,
    /// so that a candidate matches a mutation by what it is, not by its
    /// place in the list.
    Mutant(&'static str),
}

/// What kind of slip an erratum is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ErratumKind {
    /// A typesetting or transcription slip; the intended formula is clear.
    Typo,
    /// A real mistake: the printed statement is false for the paper's setting.
    Error,
    /// True only on part of the stated range (for example not for N = 1).
    LimitOfValidity,
    /// True under the opposite reading of a sign or phase convention.
    Convention,
}

impl fmt::Display for ErratumKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ErratumKind::Typo => "typo",
            ErratumKind::Error => "error",
            ErratumKind::LimitOfValidity => "limit of validity",
            ErratumKind::Convention => "convention",
        })
    }
}

/// The corrected form of a printed statement that fails.
#[derive(Clone, Debug, Serialize)]
pub struct Correction {
    /// The corrected statement, LaTeX.
    pub latex: &'static str,
    /// Why the printed form fails and what the correction changes.
    pub why: &'static str,
    /// What kind of slip it is.
    pub kind: ErratumKind,
    /// What exactly the printed form gets wrong, in words or LaTeX: the
    /// closed form of the missing or extra terms (truth minus printed), or
    /// the exact set of cases on which it fails. The check computes it
    /// ([`Check::declared`], and in the exact check the claim's own
    /// declaration) and verifies it on every case: a printed form that
    /// fails in another way than declared fails the claim.
    pub difference: &'static str,
}

/// What a correction declares the printed form gets wrong on one case (or
/// one instance of an exact check), in a closed form of its own, so that a
/// slip in the encoding of the printed form cannot pass as the erratum.
#[derive(Clone, Debug, PartialEq)]
pub enum Declared<T> {
    /// The missing or extra terms: reference minus printed, one per
    /// component (components about which the printed form says nothing are
    /// not compared). Checked: printed plus this equals the reference.
    Difference(Vec<T>),
    /// Whether the printed form fails on this case: an erratum stated by
    /// its failure set (the exact `N`, `j`, `beta` where it fails). Checked:
    /// the printed form fails here exactly when this says so.
    Fails(bool),
}

/// A plausible wrong variant of the formula under test, which the check must
/// reject.
#[derive(Clone, Debug, Serialize)]
pub struct Mutation {
    /// Short stable name, e.g. `flip-T-minus`.
    pub id: &'static str,
    /// What the mutation changes, in words.
    pub description: &'static str,
}

/// Where in the paper a claim comes from.
#[derive(Clone, Debug, Serialize)]
pub struct Source {
    /// Equation numbers, e.g. `Eq. (4)`; for a sentence the equation it
    /// follows, `after Eq. (18)`; for a claim beyond the paper the one it
    /// extends, `extends Eq. (11)` ([`Source::equations`] reads them).
    pub equation: &'static str,
    /// Section, e.g. `§2`.
    pub section: &'static str,
}

impl Source {
    /// The numbers of the printed equations the field names: `Eq. (4)`,
    /// `Eqs. (18), (23)`, a range `Eqs. (14)-(23)`, a sub-equation `(12b)`
    /// as 12, and a sentence's place `after Eq. (15)` or a claim beyond
    /// the paper's `extends Eq. (11)` alike.
    pub fn equations(&self) -> Vec<u32> {
        let mut out: Vec<u32> = Vec::new();
        let text = self.equation;
        let mut last: Option<(u32, usize)> = None;
        let mut rest = text;
        let mut offset = 0;
        while let Some(open) = rest.find('(') {
            let after = &rest[open + 1..];
            let digits: String = after.chars().take_while(|c| c.is_ascii_digit()).collect();
            let close = after.find(')').map_or(after.len(), |c| c + 1);
            if let Ok(n) = digits.parse::<u32>() {
                // a range: "-" between the previous number's group and this one
                if let Some((m, end)) = last
                    && text[end..offset + open].trim() == "-"
                {
                    out.extend(m + 1..n);
                }
                out.push(n);
                last = Some((n, offset + open + 1 + close));
            }
            offset += open + 1 + close;
            rest = &text[offset.min(text.len())..];
        }
        out.sort_unstable();
        out.dedup();
        out
    }
}

/// Everything about a claim except its check.
#[derive(Clone, Debug, Serialize)]
pub struct Meta {
    /// Stable id following the paper: `eq04`, `s2-force-orders`.
    pub id: &'static str,
    /// Short title for tables.
    pub title: &'static str,
    /// Equation and section.
    pub source: Source,
    /// The claim in the project's own words, LaTeX allowed.
    pub statement: &'static str,
    /// The printed equation or sentence, verbatim (LaTeX as transcribed).
    pub printed: &'static str,
    /// The corrected form, where the printed one is expected to fail.
    pub correction: Option<Correction>,
    /// The independent computation the candidate is compared with.
    pub reference: &'static str,
    /// The computation under test.
    pub candidate: &'static str,
    /// Declared negative controls.
    pub mutations: &'static [Mutation],
}

/// Why a case could not be decided.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Undecided(pub String);

/// The reference quantities of one case: every component is compared.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    /// The values.
    pub values: Vec<f64>,
    /// Magnitude of the computation (sum of absolute values of its terms).
    pub scale: f64,
}

/// The candidate quantities of one case. `None` marks a component about
/// which this form of the statement says nothing (for example an order the
/// printed sentence does not mention).
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// The values, one per reference component.
    pub values: Vec<Option<f64>>,
    /// Magnitude of the computation.
    pub scale: f64,
}

impl Reference {
    /// Counts (or categories coded as integers), compared exactly under
    /// [`Tolerance::exact`]; the scale is their sum.
    pub fn counts(counts: &[usize]) -> Self {
        Reference {
            values: counts.iter().map(|&c| c as f64).collect(),
            scale: counts.iter().sum::<usize>() as f64,
        }
    }
}

impl Candidate {
    /// Counts a form states, `None` where it states none; compared exactly
    /// under [`Tolerance::exact`].
    pub fn counts(counts: &[Option<usize>]) -> Self {
        Candidate {
            values: counts.iter().map(|c| c.map(|c| c as f64)).collect(),
            scale: counts.iter().flatten().sum::<usize>() as f64,
        }
    }

    /// A candidate that makes a claim about every component.
    pub fn all(values: Vec<f64>, scale: f64) -> Self {
        Candidate {
            values: values.into_iter().map(Some).collect(),
            scale,
        }
    }
}

/// One step of the paper, with its check.
///
/// Implementors supply the metadata, a strategy for cases, optionally a
/// stored counterexample (a case on which the printed form fails), the
/// reference and the candidate. The framework does the comparing.
pub trait Check: Sync {
    /// The parameters a case is drawn with.
    type Case: Clone + fmt::Debug + Serialize;

    /// Metadata.
    fn meta(&self) -> &Meta;

    /// Where cases come from (a named `arb_*` strategy).
    fn cases(&self) -> proptest::strategy::BoxedStrategy<Self::Case>;

    /// A stored case on which the printed form fails, run on every
    /// invocation so that an erratum is shown whatever the seed.
    fn counterexample(&self) -> Option<Self::Case> {
        None
    }

    /// The independent computation.
    fn reference(&self, case: &Self::Case) -> Result<Reference, Undecided>;

    /// The formula under test in the given form.
    fn candidate(&self, case: &Self::Case, form: Form) -> Result<Candidate, Undecided>;

    /// For a claim with a correction: what the correction declares the
    /// printed form gets wrong on this case (see [`Correction::difference`]),
    /// computed from the case in a closed form of its own, not from the
    /// reference. A claim with a correction must supply it: without one its
    /// cases are undecided.
    fn declared(&self, case: &Self::Case) -> Result<Declared<f64>, Undecided> {
        let _ = case;
        Err(Undecided(
            "the correction declares no difference from the printed form".into(),
        ))
    }

    /// The tolerance for this case (it may grow with the case's size).
    fn tolerance(&self, case: &Self::Case) -> Tolerance;

    /// At most this many drawn cases, for a check that is expensive per
    /// case (a time integration); the report counts what was run.
    fn case_budget(&self) -> Option<u32> {
        None
    }

    /// The exact (symbolic) check, if the claim has one. It depends on
    /// neither seed nor case count, so implementations compute it once
    /// (see [`exact::once`]).
    fn exact(&self) -> Option<exact::ExactReport> {
        None
    }

    /// Whether [`Check::exact`] gives a report, known without computing it
    /// (`cpva derive` answers at once for a claim without one; a test holds
    /// the two together for every claim of the catalogue).
    fn has_exact(&self) -> bool {
        false
    }

    /// Whether the exact check carries a check for every `N` and `j`
    /// ([`exact::ExactReport::general`]), known without computing it.
    fn has_general(&self) -> bool {
        false
    }

    /// A name for component `index` of this case's quantities, for reports.
    fn component(&self, case: &Self::Case, index: usize) -> String {
        let _ = case;
        format!("component {index}")
    }
}

/// The result of comparing one candidate with its reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Largest residual over the compared components.
    pub residual: f64,
    /// The admissible residual at that component's scale.
    pub bound: f64,
    /// Index of the component with the largest residual/bound ratio.
    pub worst: usize,
    /// How many components were compared.
    pub compared: usize,
}

impl Comparison {
    /// Whether the candidate agrees with the reference.
    pub fn passes(&self) -> bool {
        self.residual <= self.bound
    }

    /// residual / bound (how much of the tolerance is used).
    pub fn ratio(&self) -> f64 {
        if self.bound > 0.0 {
            self.residual / self.bound
        } else if self.residual == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    }
}

/// Compare a candidate with a reference under a tolerance.
pub fn compare(
    reference: &Reference,
    candidate: &Candidate,
    tolerance: Tolerance,
) -> Result<Comparison, Undecided> {
    if reference.values.len() != candidate.values.len() {
        return Err(Undecided(format!(
            "reference has {} components, candidate {}",
            reference.values.len(),
            candidate.values.len()
        )));
    }
    let bound = tolerance.bound(reference.scale.max(candidate.scale));
    let mut out = Comparison {
        residual: 0.0,
        bound,
        worst: 0,
        compared: 0,
    };
    for (index, (r, c)) in reference.values.iter().zip(&candidate.values).enumerate() {
        let Some(c) = c else { continue };
        if !r.is_finite() || !c.is_finite() {
            return Err(Undecided(format!("component {index} is not finite")));
        }
        let residual = (r - c).abs();
        if out.compared == 0 || residual > out.residual {
            out.residual = residual;
            out.worst = index;
        }
        out.compared += 1;
    }
    Ok(out)
}

/// The printed candidate with the declared difference added: what the
/// correction says the truth is, built from the printed form. `None` when the
/// declaration has another length than the candidate.
pub fn printed_plus(printed: &Candidate, difference: &[f64]) -> Option<Candidate> {
    if difference.len() != printed.values.len() {
        return None;
    }
    Some(Candidate {
        values: printed
            .values
            .iter()
            .zip(difference)
            .map(|(p, d)| p.map(|p| p + d))
            .collect(),
        scale: printed.scale + difference.iter().map(|d| d.abs()).sum::<f64>(),
    })
}

/// Whether a mutation changes the value of the statement on this case: on
/// some component the mutant claims a value more than twice the tolerance
/// away from what the base form claims there (so that, if the base form
/// passes, the mutant cannot pass too). Where the base form claims nothing
/// and the mutant claims a value, the truth (the reference) is what the
/// mutant's value is measured against; where the mutant claims nothing, it
/// changes nothing that could be rejected.
pub fn changes_value(
    reference: &Reference,
    base: &Candidate,
    mutant: &Candidate,
    bound: f64,
) -> bool {
    reference
        .values
        .iter()
        .zip(base.values.iter().zip(&mutant.values))
        .any(|(r, (b, m))| match (b, m) {
            (Some(b), Some(m)) => (b - m).abs() > 2.0 * bound,
            (None, Some(m)) => (r - m).abs() > 2.0 * bound,
            (_, None) => false,
        })
}

/// A claim with its check, type-erased so the catalogue can list claims of
/// different case types together.
pub trait Claim: Sync {
    /// Metadata.
    fn meta(&self) -> &Meta;
    /// Run the check on `config.cases` drawn cases plus the stored
    /// counterexample, with every negative control.
    fn run(&self, config: &RunConfig) -> ClaimReport;
    /// The verdict's form as a proptest property with shrinking (see
    /// [`runner::property`]).
    fn property(&self, config: &RunConfig) -> Result<(), String>;
    /// The exact check alone, if the claim has one.
    fn exact_report(&self) -> Option<exact::ExactReport>;
    /// Whether the claim has an exact check (without running it).
    fn has_exact(&self) -> bool;
    /// Whether its exact check carries one for every `N` and `j` (without
    /// running it).
    fn has_general(&self) -> bool {
        false
    }
    /// Whether its cases are expensive (it sets a case budget: a time
    /// integration per case), so that a parallel run starts it first.
    fn expensive(&self) -> bool;
}

impl<C: Check> Claim for C {
    fn meta(&self) -> &Meta {
        Check::meta(self)
    }
    fn run(&self, config: &RunConfig) -> ClaimReport {
        runner::run(self, config)
    }
    fn property(&self, config: &RunConfig) -> Result<(), String> {
        runner::property(self, config)
    }
    fn expensive(&self) -> bool {
        Check::case_budget(self).is_some()
    }
    fn exact_report(&self) -> Option<exact::ExactReport> {
        Check::exact(self)
    }
    fn has_exact(&self) -> bool {
        Check::has_exact(self)
    }
    fn has_general(&self) -> bool {
        Check::has_general(self)
    }
}

#[cfg(test)]
mod source_tests {
    use super::Source;

    fn numbers(equation: &'static str) -> Vec<u32> {
        Source {
            equation,
            section: "§3",
        }
        .equations()
    }

    #[test]
    fn an_equation_field_names_its_numbers() {
        assert_eq!(numbers("Eq. (4)"), [4]);
        assert_eq!(numbers("Eqs. (18), (23)"), [18, 23]);
        assert_eq!(numbers("Eqs. (14)-(23)"), (14..=23).collect::<Vec<_>>());
        assert_eq!(numbers("Eqs. (4)-(5)"), [4, 5]);
        assert_eq!(numbers("Eqs. (12b), (12c)"), [12]);
        assert_eq!(numbers("after Eq. (15)"), [15]);
        assert_eq!(numbers("extends Eq. (11)"), [11]);
        assert_eq!(numbers("Eq. (8), Eq. (10)"), [8, 10]);
        assert_eq!(numbers("(14), (15), (18), (23)"), [14, 15, 18, 23]);
        assert!(numbers("").is_empty());
        assert!(numbers("(a)").is_empty());
    }
}
