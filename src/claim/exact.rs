//! Exact checks: a symbolic derivation (the reference) against the printed
//! formula (the candidate), compared as canonical trigonometric polynomials,
//! over a list of instances (for example every `N` from 1 to 64). A check
//! passes on an instance when the difference is exactly zero; there is no
//! tolerance.

pub use super::evidence::{ExactReport, distinct_pairs};
use super::{ControlReport, Form, Meta, Mutations};
use crate::algebra::Trig;
use crate::algebra::derivation::Derivation;

/// What an exact check compares: a canonical expression (a trigonometric
/// polynomial, or a series with symbolic indices whose comparison may be
/// undecidable in a regime too wide, an error).
pub trait Expression: Clone {
    /// `self - other`.
    fn minus(&self, other: &Self) -> Result<Self, String>;
    /// `self + other`.
    fn plus(&self, other: &Self) -> Result<Self, String>;
    /// Whether identically zero.
    fn vanishes(&self) -> Result<bool, String>;
    /// LaTeX.
    fn to_latex(&self) -> String;
}

impl Expression for Trig {
    fn minus(&self, other: &Self) -> Result<Self, String> {
        Ok(self - other)
    }
    fn plus(&self, other: &Self) -> Result<Self, String> {
        Ok(self + other)
    }
    fn vanishes(&self) -> Result<bool, String> {
        Ok(self.is_zero())
    }
    fn to_latex(&self) -> String {
        self.latex()
    }
}

impl Expression for crate::algebra::series::Series {
    fn minus(&self, other: &Self) -> Result<Self, String> {
        crate::algebra::series::Series::minus(self, other)
    }
    fn plus(&self, other: &Self) -> Result<Self, String> {
        crate::algebra::series::Series::plus(self, other)
    }
    fn vanishes(&self) -> Result<bool, String> {
        self.is_zero()
    }
    fn to_latex(&self) -> String {
        self.latex().unwrap_or_else(|e| format!(r"\text{{{e}}}"))
    }
}

impl Expression for crate::algebra::balance::Balance {
    fn minus(&self, other: &Self) -> Result<Self, String> {
        crate::algebra::balance::Balance::minus(self, other)
    }
    fn plus(&self, other: &Self) -> Result<Self, String> {
        crate::algebra::balance::Balance::plus(self, other)
    }
    fn vanishes(&self) -> Result<bool, String> {
        self.is_zero()
    }
    fn to_latex(&self) -> String {
        self.latex().unwrap_or_else(|e| format!(r"\text{{{e}}}"))
    }
}

/// Whether two lists of parts are the same (a part absent in both, or
/// present in both with a zero difference).
fn same_parts<E: Expression>(a: &[Option<E>], b: &[Option<E>]) -> Result<bool, String> {
    if a.len() != b.len() {
        return Ok(false);
    }
    for (x, y) in a.iter().zip(b) {
        match (x, y) {
            (None, None) => {}
            (Some(x), Some(y)) => {
                if !x.minus(y)?.vanishes()? {
                    return Ok(false);
                }
            }
            _ => return Ok(false),
        }
    }
    Ok(true)
}

/// Whether a mutation changes the base form where the base says
/// something: a part about which the base form says nothing (a corrected
/// form silent outside its range) tells nothing about the mutation.
fn changes_where_stated<E: Expression>(
    mutant: &[Option<E>],
    base: &[Option<E>],
) -> Result<bool, String> {
    if mutant.len() != base.len() {
        return Ok(true);
    }
    for (m, b) in mutant.iter().zip(base) {
        match (m, b) {
            (_, None) => {}
            (None, Some(_)) => return Ok(true),
            (Some(m), Some(b)) => {
                if !m.minus(b)?.vanishes()? {
                    return Ok(true);
                }
            }
        }
    }
    Ok(false)
}

impl ExactReport {
    /// Close a check for every `N`: its cross-check against the concrete
    /// algebra (`crossed`: how many values of `N = 1..=up_to` agreed, or
    /// the first disagreement) becomes an error unless every one agreed,
    /// and the derivation shown is the one for every `N`.
    pub fn close_general(&mut self, crossed: Result<usize, String>, up_to: u64) {
        match crossed {
            Ok(n) if n as u64 == up_to => {}
            Ok(n) => {
                self.error
                    .get_or_insert(format!("the regimes cover {n} of N = 1..={up_to}"));
            }
            Err(e) => {
                self.error.get_or_insert(format!("cross-check: {e}"));
            }
        }
        self.derivation_instance = Some("every N".into());
    }
}

/// The reference of one instance: the derived expression and its steps.
pub struct Derived<E = Trig> {
    /// The result, as a list of expressions compared one by one (for
    /// example one per harmonic, or one per equation).
    pub parts: Vec<E>,
    /// How it was obtained.
    pub derivation: Derivation,
}

/// What an exact check's correction declares on one instance (see
/// [`crate::claim::Declared`]): the parts of derived minus printed, or
/// whether the printed form differs there at all.
pub type ExactDeclared<E = Trig> = crate::claim::Declared<E>;

/// The declaration of a claim without a correction (never called).
pub fn undeclared<I, E>(_: &I) -> Result<ExactDeclared<E>, String> {
    Err("the claim has no correction".into())
}

/// Run an exact check. `reference(instance, record)` derives the parts,
/// recording the steps of its derivation only when `record` (for one
/// representative instance, `N = 4` where the instances have it, else the
/// first; printing large expressions costs more than deriving them).
/// `candidate` returns `None` for a part about which the form says nothing
/// on that instance. `declared` is what the correction declares the printed
/// form gets wrong there (for a claim without a correction, [`undeclared`]).
pub fn judge<I, E: Expression, M: Mutations>(
    meta: &Meta,
    description: &str,
    instances: &[I],
    label: impl Fn(&I) -> String,
    reference: impl Fn(&I, bool) -> Result<Derived<E>, String>,
    candidate: impl Fn(&I, Form<M>) -> Result<Vec<Option<E>>, String>,
    declared: impl Fn(&I) -> Result<ExactDeclared<E>, String>,
) -> ExactReport {
    let has_correction = meta.correction.is_some();
    let base_form: Form<M> = if has_correction {
        Form::Corrected
    } else {
        Form::Printed
    };
    let mut report = ExactReport::empty(description);
    let mut seen_distinct: Vec<(&'static str, &'static str)> = Vec::new();
    let kinds = super::mutants::<M>(meta);
    let mut affected = vec![0usize; meta.mutations.len()];
    let mut rejected = vec![0usize; meta.mutations.len()];
    let differs = |derived: &Derived<E>, cand: &[Option<E>]| -> Result<Option<String>, String> {
        if cand.len() != derived.parts.len() {
            return Err(format!(
                "{} parts derived, {} claimed",
                derived.parts.len(),
                cand.len()
            ));
        }
        for (k, (d, c)) in derived.parts.iter().zip(cand).enumerate() {
            if let Some(c) = c {
                let diff = d.minus(c)?;
                if !diff.vanishes()? {
                    return Ok(Some(format!(
                        "part {}: derived minus claimed = {}",
                        k + 1,
                        diff.to_latex()
                    )));
                }
            }
        }
        Ok(None)
    };
    let representative = instances
        .iter()
        .position(|i| label(i) == "N = 4")
        .unwrap_or(0);
    for (index, inst) in instances.iter().enumerate() {
        let outcome = (|| {
            let derived = reference(inst, index == representative)?;
            let printed = candidate(inst, Form::Printed)?;
            let printed_diff = differs(&derived, &printed)?;
            let corrected = if has_correction {
                Some(candidate(inst, Form::Corrected)?)
            } else {
                None
            };
            let corrected_diff = match &corrected {
                Some(c) => differs(&derived, c)?,
                None => None,
            };
            let declared_diff = if has_correction {
                match declared(inst)? {
                    ExactDeclared::Difference(d) => {
                        if d.len() != printed.len() {
                            return Err(format!(
                                "{} parts declared, {} claimed",
                                d.len(),
                                printed.len()
                            ));
                        }
                        // as in the numeric check: a difference declared
                        // where the printed form says nothing is not shown
                        let mut unshown = None;
                        for (k, (p, d)) in printed.iter().zip(&d).enumerate() {
                            if p.is_none() && !d.vanishes()? {
                                unshown.get_or_insert(k);
                            }
                        }
                        let amended: Vec<Option<E>> = printed
                            .iter()
                            .zip(&d)
                            .map(|(p, d)| p.as_ref().map(|p| p.plus(d)).transpose())
                            .collect::<Result<_, _>>()?;
                        match unshown {
                            Some(k) => Some(format!(
                                "part {}: the printed form says nothing where the correction declares {}",
                                k + 1,
                                d[k].to_latex()
                            )),
                            None => differs(&derived, &amended)?.map(|left| {
                                format!("printed plus the declared difference leaves {left}")
                            }),
                        }
                    }
                    ExactDeclared::Fails(fails) => (fails != printed_diff.is_some()).then(|| {
                        if fails {
                            "the printed form holds here, inside the declared failure set".into()
                        } else {
                            "the printed form fails here, outside the declared failure set".into()
                        }
                    }),
                }
            } else {
                None
            };
            let base = corrected.clone().unwrap_or(printed.clone());
            let mut mutants = Vec::new();
            let mut candidates = Vec::new();
            for &kind in kinds.as_ref().map_err(Clone::clone)? {
                let cand = candidate(inst, Form::Mutant(kind))?;
                let changed = changes_where_stated(&cand, &base)?;
                let fails = differs(&derived, &cand)?.is_some();
                mutants.push((changed, fails));
                candidates.push(cand);
            }
            let mut told = Vec::new();
            for i in 0..candidates.len() {
                for j in i + 1..candidates.len() {
                    if !same_parts(&candidates[i], &candidates[j])? {
                        told.push((meta.mutations[i].id, meta.mutations[j].id));
                    }
                }
            }
            for (i, j) in told {
                if !seen_distinct.contains(&(i, j)) {
                    seen_distinct.push((i, j));
                }
            }
            Ok::<_, String>((
                derived,
                printed_diff,
                corrected_diff,
                declared_diff,
                mutants,
            ))
        })();
        match outcome {
            Err(e) => {
                report.error.get_or_insert(format!("{}: {e}", label(inst)));
            }
            Ok((derived, printed_diff, corrected_diff, declared_diff, mutants)) => {
                report.instances += 1;
                report.outcomes.push((label(inst), printed_diff.is_none()));
                if index == representative {
                    report.derivation = Some(derived.derivation);
                    report.derivation_instance = Some(label(inst));
                }
                if let Some(d) = printed_diff {
                    // the difference alone, without the message around it
                    let latex = d
                        .split_once("derived minus claimed = ")
                        .map_or(d.as_str(), |(_, l)| l);
                    report
                        .printed_differences
                        .push((label(inst), latex.to_string()));
                    report.printed_failures += 1;
                    report
                        .printed_counterexample
                        .get_or_insert(format!("{}: {d}", label(inst)));
                }
                if let Some(d) = declared_diff {
                    report.declared_failures += 1;
                    report
                        .declared_counterexample
                        .get_or_insert(format!("{}: {d}", label(inst)));
                }
                if let Some(d) = corrected_diff {
                    report.corrected_failures += 1;
                    report
                        .corrected_counterexample
                        .get_or_insert(format!("{}: {d}", label(inst)));
                }
                for (m, (changed, fails)) in mutants.into_iter().enumerate() {
                    if changed {
                        affected[m] += 1;
                        if fails {
                            rejected[m] += 1;
                        }
                    }
                }
            }
        }
    }
    let _ = base_form;
    report.distinct = seen_distinct;
    report.controls = meta
        .mutations
        .iter()
        .enumerate()
        .map(|(m, mutation)| ControlReport::from_counts(mutation, affected[m], rejected[m]))
        .collect();
    report
}

/// The exact check of a claim, computed on first use and kept in the
/// claim's own cell (it depends on neither the seed nor the case count).
pub fn once(
    cell: &std::sync::OnceLock<ExactReport>,
    check: impl FnOnce() -> ExactReport,
) -> ExactReport {
    cell.get_or_init(check).clone()
}

/// A claim checked only exactly (no drawn cases): its metadata and the
/// function that runs its exact check.
pub struct ExactOnly {
    /// Metadata.
    pub meta: &'static Meta,
    /// The exact check.
    pub check: fn() -> ExactReport,
    /// Its result, once computed.
    pub cache: std::sync::OnceLock<ExactReport>,
    /// Whether the check carries one for every `N` and `j`.
    pub general: bool,
}

impl ExactOnly {
    /// A catalogue entry.
    pub const fn new(meta: &'static Meta, check: fn() -> ExactReport) -> Self {
        ExactOnly {
            meta,
            check,
            cache: std::sync::OnceLock::new(),
            general: false,
        }
    }

    /// A catalogue entry whose check carries one for every `N` and `j`
    /// ([`ExactReport::general`]).
    pub const fn with_general(meta: &'static Meta, check: fn() -> ExactReport) -> Self {
        ExactOnly {
            meta,
            check,
            cache: std::sync::OnceLock::new(),
            general: true,
        }
    }
}

impl ExactOnly {
    /// The exact check's report, computed on first use.
    pub fn report(&self) -> ExactReport {
        once(&self.cache, self.check)
    }
}

/// An exact-only claim implements only the exact half: no cases, no
/// numeric reference or candidate.
impl super::Claim for ExactOnly {
    fn meta(&self) -> &Meta {
        self.meta
    }
    fn run(&self, _: &super::RunConfig) -> super::ClaimReport {
        super::runner::run_exact(self.meta, self.report())
    }
    fn property(&self, config: &super::RunConfig) -> Result<(), String> {
        // nothing is drawn: the property is the exact check itself
        let report = self.run(config);
        if report.verdict.acceptable() {
            Ok(())
        } else {
            Err(format!(
                "{}: {} ({:?})",
                self.meta.id, report.verdict, report.undecided
            ))
        }
    }
    fn exact_report(&self) -> Option<ExactReport> {
        Some(self.report())
    }
    fn has_exact(&self) -> bool {
        true
    }
    fn has_general(&self) -> bool {
        self.general
    }
    fn expensive(&self) -> bool {
        false
    }
}

/// An encoded equation for a dimension check: a label and its terms
/// (before anything cancels).
pub type EncodedEquation = (String, Vec<Trig>);

/// Run a dimension check: every equation of the form must be homogeneous.
/// Instances are the equations; a mutation counts as changing an instance
/// when its terms differ there. `declared_failing` lists the equations the
/// correction declares inhomogeneous as printed (empty without one); an
/// equation that fails or holds otherwise counts as a declared failure.
pub fn judge_dimensions<M: Mutations>(
    meta: &Meta,
    description: &str,
    equations: impl Fn(Form<M>) -> Vec<EncodedEquation>,
    declared_failing: &[&str],
) -> ExactReport {
    use crate::algebra::dimension::homogeneity;
    let printed = equations(Form::Printed);
    let corrected = meta.correction.as_ref().map(|_| equations(Form::Corrected));
    let base = corrected.clone().unwrap_or_else(|| printed.clone());
    let mut report = ExactReport {
        instances: printed.len(),
        ..ExactReport::empty(description)
    };
    let mut derivation = Derivation::new(meta.id);
    for (label, terms) in &printed {
        let h = homogeneity(terms);
        derivation.step(
            format!(
                "{label}: {}",
                if h.holds() {
                    "homogeneous"
                } else {
                    "NOT homogeneous"
                }
            ),
            h.describe().replace('_', "\\_"),
        );
        if meta.correction.is_some() && declared_failing.contains(&label.as_str()) == h.holds() {
            report.declared_failures += 1;
            report.declared_counterexample.get_or_insert(format!(
                "{label}: {}",
                if h.holds() {
                    "homogeneous as printed, where the correction declares it is not"
                } else {
                    "not homogeneous as printed, where the correction declares it is"
                }
            ));
        }
        if !h.holds() {
            report.printed_failures += 1;
            report
                .printed_counterexample
                .get_or_insert(format!("{label}: terms of {}", h.describe()));
        }
    }
    report.derivation = Some(derivation);
    if let Some(corrected) = &corrected {
        for (label, terms) in corrected {
            let h = homogeneity(terms);
            if !h.holds() {
                report.corrected_failures += 1;
                report
                    .corrected_counterexample
                    .get_or_insert(format!("{label}: terms of {}", h.describe()));
            }
        }
    }
    let kinds = match super::mutants::<M>(meta) {
        Ok(kinds) => kinds,
        Err(e) => {
            report.error = Some(e);
            return report;
        }
    };
    let mutants: Vec<Vec<EncodedEquation>> =
        kinds.iter().map(|&m| equations(Form::Mutant(m))).collect();
    report.distinct = distinct_pairs(meta, |i, j| mutants[i] != mutants[j]);
    report.controls = meta
        .mutations
        .iter()
        .zip(&mutants)
        .map(|(mutation, mutant)| {
            let (mut affected, mut rejected) = (0, 0);
            for ((_, b), (_, t)) in base.iter().zip(mutant) {
                if b != t {
                    affected += 1;
                    if !homogeneity(t).holds() {
                        rejected += 1;
                    }
                }
            }
            ControlReport::from_counts(mutation, affected, rejected)
        })
        .collect();
    report
}
