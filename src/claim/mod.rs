//! Claims, cases, evidence and verdicts.
//!
//! A [`Claim`] is one step of the paper's argument. Its check compares a
//! **reference** (an independent computation, usually the physical
//! definition summed directly) with a **candidate** (the formula under test,
//! in one of its [`Form`]s: as printed, as corrected, or a declared
//! [`Mutation`]). The signature keeps them apart: the reference never sees
//! the form, so it cannot share the formula under test.
//!
//! A numerical claim is a value, [`Numeric`]: its metadata and the
//! functions of its check as fields, its declared mutations an enum written
//! with [`mutations!`](crate::mutations) (so that its candidate names each
//! by variant); a claim checked only exactly is an [`exact::ExactOnly`].
//! The [`Check`] trait behind both is there for a claim that carries a
//! parameter (s3-mode-types' detector, which the planted-slip tests vary)
//! and for the framework's own tests.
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
/// `M` is the claim's own type of declared mutations (see [`Mutations`]
/// and [`mutations!`](crate::mutations)), so that a candidate names a
/// mutation by its variant: a misspelt or withdrawn mutation is a compile
/// error, not a case that silently falls through to the base form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form<M> {
    /// The formula exactly as the paper prints it.
    Printed,
    /// The corrected form, for claims whose printed form fails.
    Corrected,
    /// One of the claim's declared mutations ([`Meta::mutations`]).
    Mutant(M),
}

impl<M> Form<M> {
    /// The same form with its mutation mapped: for a law shared by claims
    /// whose mutations are each their own type (each claim says which of
    /// the law's slips its mutation is, exhaustively).
    pub fn map<N>(self, f: impl FnOnce(M) -> N) -> Form<N> {
        match self {
            Form::Printed => Form::Printed,
            Form::Corrected => Form::Corrected,
            Form::Mutant(m) => Form::Mutant(f(m)),
        }
    }
}

/// A claim's declared mutations as a type: usually an enum written with
/// [`mutations!`](crate::mutations), which also writes the list
/// [`Meta::mutations`] from the same lines, so that the two cannot differ.
pub trait Mutations: Copy + PartialEq + fmt::Debug + Send + Sync + 'static {
    /// The mutation's stable id, as in [`Mutation::id`].
    fn id(self) -> &'static str;
    /// The mutation with this id, if the type has one.
    fn from_id(id: &'static str) -> Option<Self>;
}

/// Mutations named by their ids alone: for a test's toy claim whose list is
/// changed at run time. A catalogue claim uses an enum.
impl Mutations for &'static str {
    fn id(self) -> &'static str {
        self
    }
    fn from_id(id: &'static str) -> Option<Self> {
        Some(id)
    }
}

/// Every declared mutation of the claim's list ([`Meta::mutations`]) as
/// the claim's own type, in order, or why one is none of the type's (the
/// macro that writes both makes them agree; a hand-written list may not).
pub fn mutants<M: Mutations>(meta: &Meta) -> Result<Vec<M>, String> {
    meta.mutations
        .iter()
        .map(|m| {
            M::from_id(m.id).ok_or_else(|| {
                format!(
                    "the declared mutation `{}` is none of the claim's mutation type {}",
                    m.id,
                    std::any::type_name::<M>()
                )
            })
        })
        .collect()
}

/// The forms a check judges: printed, corrected where the claim has a
/// correction, then each declared mutation ([`mutants`]).
pub fn forms<M: Mutations>(meta: &Meta) -> Result<Vec<Form<M>>, String> {
    let mut forms = vec![Form::Printed];
    if meta.correction.is_some() {
        forms.push(Form::Corrected);
    }
    forms.extend(mutants::<M>(meta)?.into_iter().map(Form::Mutant));
    Ok(forms)
}

/// A claim's declared mutations: an enum with one variant per mutation,
/// its [`Mutations`] impl, and the list `LIST` for [`Meta::mutations`],
/// all from one list of `Variant = "id": "description"`.
///
/// ```
/// cpva::mutations! {
///     /// The slips this claim's check must reject.
///     pub enum Mutant {
///         FlipSign = "flip-sign": "the sign of the cross term reversed",
///         Doubled = "doubled": "the factor 2 written twice",
///     }
/// }
/// assert_eq!(Mutant::LIST[1].id, "doubled");
/// assert_eq!(<Mutant as cpva::claim::Mutations>::from_id("flip-sign"), Some(Mutant::FlipSign));
/// ```
#[macro_export]
macro_rules! mutations {
    ($(#[$attr:meta])* $vis:vis enum $name:ident {
        $( $(#[$vattr:meta])* $variant:ident = $id:literal : $description:literal ),* $(,)?
    }) => {
        $(#[$attr])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        $vis enum $name {
            $( $(#[$vattr])* #[doc = $description] $variant ),*
        }
        impl $name {
            /// The declared mutations, in order, for [`Meta::mutations`]($crate::claim::Meta::mutations).
            pub const LIST: &'static [$crate::claim::Mutation] = &[
                $( $crate::claim::Mutation { id: $id, description: $description } ),*
            ];
        }
        impl $crate::claim::Mutations for $name {
            fn id(self) -> &'static str {
                match self {
                    $( $name::$variant => $id ),*
                }
            }
            fn from_id(id: &'static str) -> Option<Self> {
                match id {
                    $( $id => Some($name::$variant), )*
                    _ => None,
                }
            }
        }
    };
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

impl Meta {
    /// The metadata of a claim beyond the paper (a user's own rotor): no
    /// printed form, no correction; `extends` names the equation it builds
    /// on, `Eq. (4)`.
    pub const fn beyond(
        id: &'static str,
        title: &'static str,
        extends: &'static str,
        statement: &'static str,
        reference: &'static str,
        candidate: &'static str,
        mutations: &'static [Mutation],
    ) -> Meta {
        Meta {
            id,
            title,
            source: Source {
                equation: extends,
                section: "beyond the paper",
            },
            statement,
            printed: r"\text{(not in the paper)}",
            correction: None,
            reference,
            candidate,
            mutations,
        }
    }
}

/// Why a case could not be decided.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Undecided(pub String);

/// Any error with a message leaves the case undecided with that message, so
/// that a claim's computation propagates its errors with `?`. (`Undecided`
/// itself has no `Display`, which keeps this apart from `From<T> for T`.)
impl<E: fmt::Display> From<E> for Undecided {
    fn from(e: E) -> Self {
        Undecided(e.to_string())
    }
}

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

    /// The claim's declared mutations (see [`mutations!`](crate::mutations)).
    type Mutant: Mutations;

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
    fn candidate(
        &self,
        case: &Self::Case,
        form: Form<Self::Mutant>,
    ) -> Result<Candidate, Undecided>;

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
    /// neither seed nor case count, so it is computed once ([`Numeric`]
    /// keeps it through [`Exact::report`]; a hand-written implementation
    /// through [`exact::once`]).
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

/// A numerical claim as a value: its metadata and the functions of its
/// check, as [`exact::ExactOnly`] is for a claim checked only exactly.
/// The framework does the rest: it draws the cases, compares, runs the
/// controls, caches the exact check (it depends on neither seed nor case
/// count) and knows from [`Numeric::exact`] whether there is one.
///
/// `C` is the case type, `M` the claim's mutations
/// ([`mutations!`](crate::mutations)). Errors of any type with a message
/// turn into [`Undecided`] by `?`.
pub struct Numeric<C: 'static, M: 'static> {
    /// Metadata.
    pub meta: &'static Meta,
    /// Where cases come from (a named `arb_*` strategy).
    pub cases: fn() -> proptest::strategy::BoxedStrategy<C>,
    /// A stored case on which the printed form fails (see
    /// [`Check::counterexample`]); `|| None` for none.
    pub counterexample: fn() -> Option<C>,
    /// The independent computation.
    pub reference: fn(&C) -> Result<Reference, Undecided>,
    /// The formula under test in the given form.
    pub candidate: fn(&C, Form<M>) -> Result<Candidate, Undecided>,
    /// What the correction declares the printed form gets wrong (see
    /// [`Check::declared`]); required with a correction.
    pub declared: Option<DeclaredFn<C>>,
    /// The tolerance for a case.
    pub tolerance: fn(&C) -> Tolerance,
    /// At most this many drawn cases (see [`Check::case_budget`]).
    pub case_budget: Option<u32>,
    /// The exact check, if the claim has one.
    pub exact: Option<Exact>,
    /// A name for a component of a case's quantities, for reports.
    pub component: Option<fn(&C, usize) -> String>,
}

impl<C, M> Numeric<C, M> {
    /// A claim with no stored counterexample, no correction's declaration,
    /// no case budget, no exact check and components named by index: the
    /// rest by struct update, `Numeric { case_budget: Some(4), ..Numeric::new(...) }`.
    pub const fn new(
        meta: &'static Meta,
        cases: fn() -> proptest::strategy::BoxedStrategy<C>,
        reference: fn(&C) -> Result<Reference, Undecided>,
        candidate: fn(&C, Form<M>) -> Result<Candidate, Undecided>,
        tolerance: fn(&C) -> Tolerance,
    ) -> Self {
        Numeric {
            meta,
            cases,
            counterexample: none::<C>,
            reference,
            candidate,
            declared: None,
            tolerance,
            case_budget: None,
            exact: None,
            component: None,
        }
    }
}

/// No stored counterexample.
fn none<C>() -> Option<C> {
    None
}

/// What a correction declares on a case ([`Numeric::declared`]).
pub type DeclaredFn<C> = fn(&C) -> Result<Declared<f64>, Undecided>;

/// A numerical claim's exact check: the function, and whether its report
/// carries the check for every `N` and `j` ([`exact::ExactReport::general`]).
#[derive(Clone, Copy)]
pub struct Exact {
    /// Runs the check (once: the framework keeps the report).
    pub check: fn() -> exact::ExactReport,
    /// Whether the report carries a general check.
    pub general: bool,
}

impl Exact {
    /// The check's report, computed on the first call and kept. Reports are
    /// kept by the check function, so that two claims built on one check
    /// share its report and a claim built on another never sees it.
    pub fn report(&self) -> exact::ExactReport {
        use std::collections::HashMap;
        use std::sync::{Arc, Mutex, OnceLock};
        type Cells = Mutex<HashMap<usize, Arc<OnceLock<exact::ExactReport>>>>;
        static CELLS: OnceLock<Cells> = OnceLock::new();
        let cell = {
            let mut cells = CELLS
                .get_or_init(Default::default)
                .lock()
                .unwrap_or_else(|poisoned| poisoned.into_inner());
            cells.entry(self.check as usize).or_default().clone()
        };
        cell.get_or_init(self.check).clone()
    }
}

impl<C, M> Check for Numeric<C, M>
where
    C: Clone + fmt::Debug + Serialize + Send + Sync + 'static,
    M: Mutations,
{
    type Case = C;
    type Mutant = M;

    fn meta(&self) -> &Meta {
        self.meta
    }
    fn cases(&self) -> proptest::strategy::BoxedStrategy<C> {
        (self.cases)()
    }
    fn counterexample(&self) -> Option<C> {
        (self.counterexample)()
    }
    fn reference(&self, case: &C) -> Result<Reference, Undecided> {
        (self.reference)(case)
    }
    fn candidate(&self, case: &C, form: Form<M>) -> Result<Candidate, Undecided> {
        (self.candidate)(case, form)
    }
    fn declared(&self, case: &C) -> Result<Declared<f64>, Undecided> {
        match self.declared {
            Some(f) => f(case),
            None => Err(Undecided(
                "the correction declares no difference from the printed form".into(),
            )),
        }
    }
    fn tolerance(&self, case: &C) -> Tolerance {
        (self.tolerance)(case)
    }
    fn case_budget(&self) -> Option<u32> {
        self.case_budget
    }
    fn exact(&self) -> Option<exact::ExactReport> {
        self.exact.map(|e| e.report())
    }
    fn has_exact(&self) -> bool {
        self.exact.is_some()
    }
    fn has_general(&self) -> bool {
        self.exact.is_some_and(|e| e.general)
    }
    fn component(&self, case: &C, index: usize) -> String {
        match self.component {
            Some(f) => f(case, index),
            None => format!("component {index}"),
        }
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
