//! Running one claim: draw cases, compare, judge, run the negative controls.

use super::{Check, Form, Meta, Source, changes_value, compare};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use serde::Serialize;
use std::fmt;

/// How many cases, from which seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunConfig {
    /// The seed; each claim derives its own stream from it and its id, so
    /// `--only ID` draws the same cases as the full run.
    pub seed: u64,
    /// Drawn cases per claim (the stored counterexample comes on top).
    pub cases: u32,
    /// Run only the case with this index (see [`Counterexample::index`]):
    /// the replay of one failing or undecided case. The cases before it are
    /// drawn as usual (whatever `cases` says), so the index means the same
    /// case as in the full run.
    pub case: Option<usize>,
}

impl RunConfig {
    /// `cases` drawn cases per claim from `seed`.
    pub fn new(seed: u64, cases: u32) -> Self {
        RunConfig {
            seed,
            cases,
            case: None,
        }
    }

    /// The same run, restricted to the case with index `index`.
    pub fn with_case(self, index: usize) -> Self {
        RunConfig {
            case: Some(index),
            ..self
        }
    }
}

impl Default for RunConfig {
    fn default() -> Self {
        RunConfig::new(DEFAULT_SEED, DEFAULT_CASES)
    }
}

/// The built-in default seed of `cpva verify`.
pub const DEFAULT_SEED: u64 = 2013;
/// The built-in default number of drawn cases per claim.
pub const DEFAULT_CASES: u32 = 64;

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
}

impl ControlReport {
    /// The report of a mutation that changed the value on `affected`
    /// cases (or instances) and was rejected on `rejected` of them.
    pub fn from_counts(mutation: &super::Mutation, affected: usize, rejected: usize) -> Self {
        ControlReport {
            id: mutation.id,
            description: mutation.description,
            affected,
            rejected,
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
    pub kind: super::ErratumKind,
    /// As printed.
    pub printed: &'static str,
    /// As corrected.
    pub corrected: &'static str,
    /// Why.
    pub why: &'static str,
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
    /// The exact check, where the claim has one.
    pub exact: Option<super::exact::ExactReport>,
}

impl ClaimReport {
    /// Every negative control, numeric and exact.
    pub fn all_controls(&self) -> impl Iterator<Item = &ControlReport> {
        self.controls
            .iter()
            .chain(self.exact.iter().flat_map(|e| e.controls.iter()))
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

    /// The verdict is acceptable and every control is rejected.
    pub fn ok(&self) -> bool {
        let controls = self.control_verdicts();
        self.verdict.acceptable()
            && !controls.is_empty()
            && controls.iter().all(|(_, v)| *v == ControlVerdict::Rejected)
    }
}

/// A seeded proptest runner for one claim: ChaCha, so the stream is the same
/// on every machine.
pub fn seeded_runner(seed: u64, id: &str) -> TestRunner {
    // FNV-1a of the id, mixed with the seed by splitmix64 into 32 bytes.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in id.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    let mut state = seed ^ h;
    let mut bytes = [0u8; 32];
    for chunk in bytes.chunks_mut(8) {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        chunk.copy_from_slice(&z.to_le_bytes());
    }
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &bytes);
    TestRunner::new_with_rng(Config::default(), rng)
}

/// Draw `config.cases` cases of a claim from its strategy (at most its
/// [`Check::case_budget`]).
pub fn draw_cases<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> Vec<C::Case> {
    draw(claim, config.seed, draw_count(claim, config))
}

/// How many cases a run draws: `config.cases`, at most the budget.
fn draw_count<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> usize {
    claim
        .case_budget()
        .map_or(config.cases, |b| b.min(config.cases)) as usize
}

fn draw<C: Check + ?Sized>(claim: &C, seed: u64, count: usize) -> Vec<C::Case> {
    let mut runner = seeded_runner(seed, claim.meta().id);
    let strategy = claim.cases();
    (0..count)
        .filter_map(|_| strategy.new_tree(&mut runner).ok().map(|t| t.current()))
        .collect()
}

/// The cases of a run with their indices: the stored counterexample (index
/// 0, where the claim has one), then the drawn cases; only case
/// `config.case` when a replay asks for one (an index past the end gives
/// no case).
pub fn indexed_cases<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> Vec<(usize, C::Case)> {
    let stored: Vec<C::Case> = claim.counterexample().into_iter().collect();
    let drawn = match config.case {
        None => draw_cases(claim, config),
        // the drawn cases up to index k (none when k is the stored case)
        Some(k) => draw(claim, config.seed, (k + 1).saturating_sub(stored.len())),
    };
    // the run's cases are the stored ones and the drawn ones up to the
    // count (or budget): a replay reaches no case beyond them
    let run_length = stored.len() + draw_count(claim, config);
    let all = stored.into_iter().chain(drawn).enumerate();
    match config.case {
        None => all.collect(),
        Some(k) => all.filter(|(i, _)| *i == k && k < run_length).collect(),
    }
}

struct FormTally {
    judged: usize,
    failures: usize,
    worst: Option<(f64, f64, f64)>, // (ratio, residual, bound)
    first_failure: Option<Counterexample>,
}

impl FormTally {
    fn new() -> Self {
        FormTally {
            judged: 0,
            failures: 0,
            worst: None,
            first_failure: None,
        }
    }
}

fn counterexample<C: Check + ?Sized>(
    claim: &C,
    index: usize,
    case: &C::Case,
    reference: &super::Reference,
    candidate: &super::Candidate,
    cmp: &super::Comparison,
) -> Counterexample {
    Counterexample {
        index,
        case: serde_json::to_value(case).unwrap_or(serde_json::Value::Null),
        component: claim.component(case, cmp.worst),
        reference: reference.values[cmp.worst],
        candidate: candidate.values[cmp.worst].unwrap_or(f64::NAN),
        residual: cmp.residual,
        tolerance: cmp.bound,
    }
}

/// Run a claim: the verdict and every negative control.
pub fn run<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> ClaimReport {
    let meta: &Meta = claim.meta();
    let has_correction = meta.correction.is_some();
    let base_form = if has_correction {
        Form::Corrected
    } else {
        Form::Printed
    };
    let cases: Vec<(usize, C::Case)> = if claim.numeric() {
        indexed_cases(claim, config)
    } else {
        Vec::new()
    };

    let mut printed = FormTally::new();
    let mut corrected = FormTally::new();
    let mut undecided: Option<String> = None;
    let mut undecided_case: Option<CaseRef> = None;
    let mut affected = vec![0usize; meta.mutations.len()];
    let mut rejected = vec![0usize; meta.mutations.len()];

    'cases: for (index, case) in &cases {
        let outcome = (|| {
            let reference = claim.reference(case)?;
            let tolerance = claim.tolerance(case);
            let mut forms = vec![(Form::Printed, claim.candidate(case, Form::Printed)?)];
            if has_correction {
                forms.push((Form::Corrected, claim.candidate(case, Form::Corrected)?));
            }
            let mut judged = Vec::new();
            for (form, cand) in forms {
                let cmp = compare(&reference, &cand, tolerance)?;
                judged.push((form, cand, cmp));
            }
            let mut mutants = Vec::new();
            for m in 0..meta.mutations.len() {
                let cand = claim.candidate(case, Form::Mutant(m))?;
                let cmp = compare(&reference, &cand, tolerance)?;
                mutants.push((cand, cmp));
            }
            Ok::<_, super::Undecided>((reference, tolerance, judged, mutants))
        })();
        let (reference, tolerance, judged, mutants) = match outcome {
            Ok(x) => x,
            Err(e) => {
                if undecided.is_none() {
                    undecided = Some(e.0);
                    undecided_case = Some(CaseRef {
                        index: *index,
                        case: serde_json::to_value(case).unwrap_or(serde_json::Value::Null),
                    });
                }
                continue 'cases;
            }
        };
        let mut base_candidate = None;
        for (form, cand, cmp) in &judged {
            let tally = if *form == Form::Printed {
                &mut printed
            } else {
                &mut corrected
            };
            if *form == base_form {
                base_candidate = Some(cand.clone());
            }
            if cmp.compared == 0 {
                continue;
            }
            tally.judged += 1;
            let ratio = cmp.ratio();
            if tally.worst.is_none_or(|(r, _, _)| ratio > r) {
                tally.worst = Some((ratio, cmp.residual, cmp.bound));
            }
            if !cmp.passes() {
                tally.failures += 1;
                if tally.first_failure.is_none() {
                    tally.first_failure =
                        Some(counterexample(claim, *index, case, &reference, cand, cmp));
                }
            }
        }
        let Some(base) = base_candidate else { continue };
        for (m, (cand, cmp)) in mutants.iter().enumerate() {
            let bound = tolerance.bound(reference.scale.max(base.scale).max(cand.scale));
            if changes_value(&reference, &base, cand, bound) {
                affected[m] += 1;
                if !cmp.passes() {
                    rejected[m] += 1;
                }
            }
        }
    }

    let base = if has_correction { &corrected } else { &printed };
    let numeric = claim.numeric().then(|| {
        numeric_verdict(
            undecided.is_some(),
            base.judged,
            base.failures,
            has_correction,
            printed.failures,
        )
    });
    if claim.numeric() && base.judged == 0 && undecided.is_none() {
        undecided = Some(if config.case.is_some() {
            format!(
                "case {} is not one of this run's (0 to {}), or says nothing about the statement",
                config.case.unwrap_or(0),
                (claim.counterexample().map_or(0, |_| 1) + draw_count(claim, config))
                    .saturating_sub(1)
            )
        } else {
            "no case applied to the statement".to_string()
        });
    }
    let exact = claim.exact();
    let exact_of = exact.as_ref().map(|e| exact_verdict(e, has_correction));
    if let Some(e) = exact.as_ref().and_then(|e| e.error.clone()) {
        undecided.get_or_insert(e);
    }
    let (verdict, disagreement) = combine(numeric, exact_of);
    if let Some(d) = disagreement {
        undecided.get_or_insert(d);
    }

    let numeric_mutations: &[super::Mutation] = if claim.numeric() { meta.mutations } else { &[] };
    let controls = numeric_mutations
        .iter()
        .enumerate()
        .map(|(m, mutation)| ControlReport::from_counts(mutation, affected[m], rejected[m]))
        .collect();

    let erratum = meta.correction.as_ref().and_then(|c| {
        (verdict == Verdict::Erratum).then(|| ErratumReport {
            kind: c.kind,
            printed: meta.printed,
            corrected: c.latex,
            why: c.why,
            printed_failures: printed.failures,
            printed_cases: printed.judged,
            counterexample: printed.first_failure.clone(),
            exact_counterexample: exact
                .as_ref()
                .and_then(|e| e.printed_counterexample.clone()),
        })
    });

    ClaimReport {
        id: meta.id,
        title: meta.title,
        source: meta.source.clone(),
        statement: meta.statement,
        reference: meta.reference,
        candidate: meta.candidate,
        verdict,
        cases: if claim.numeric() {
            base.judged
        } else {
            exact.as_ref().map_or(0, |e| e.instances)
        },
        worst_residual: base.worst.map(|w| w.1),
        tolerance: base.worst.map(|w| w.2),
        erratum,
        counterexample: if verdict == Verdict::Fails {
            base.first_failure.clone()
        } else {
            None
        },
        undecided,
        undecided_case,
        controls,
        exact,
    }
}

/// The verdict of a numeric check from its tallies: undecided when some
/// case could not be decided or none was judged; `fails` when the form the
/// verdict rests on (the corrected one where there is a correction) fails
/// on some case; `erratum` when only the printed form fails.
pub fn numeric_verdict(
    some_undecided: bool,
    judged: usize,
    base_failures: usize,
    has_correction: bool,
    printed_failures: usize,
) -> Verdict {
    if some_undecided || judged == 0 {
        Verdict::Undecided
    } else if base_failures > 0 {
        Verdict::Fails
    } else if has_correction && printed_failures > 0 {
        Verdict::Erratum
    } else {
        Verdict::HoldsNumerically
    }
}

/// The verdict of an exact check: undecided when it erred or covered no
/// instance; `fails` when the corrected form (or, without a correction, the
/// printed form) differs from the derivation; `erratum` when only the
/// printed form does.
pub fn exact_verdict(e: &super::exact::ExactReport, has_correction: bool) -> Verdict {
    if e.error.is_some() || e.instances == 0 {
        Verdict::Undecided
    } else if has_correction && e.corrected_failures > 0 {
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

/// Run the form the verdict rests on (corrected where there is a
/// correction, else printed) as a proptest property with shrinking: `Ok`
/// if every case passes, else the message of the smallest failing case
/// proptest found. Undecidable cases fail too.
pub fn property<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> Result<(), String> {
    let meta = claim.meta();
    if !claim.numeric() {
        // nothing is drawn: the property is the exact check itself
        let report = run(claim, config);
        return if report.verdict.acceptable() {
            Ok(())
        } else {
            Err(format!(
                "{}: {} ({:?})",
                meta.id, report.verdict, report.undecided
            ))
        };
    }
    let form = if meta.correction.is_some() {
        Form::Corrected
    } else {
        Form::Printed
    };
    let mut runner = seeded_runner(config.seed, meta.id);
    let mut proptest_config = runner.config().clone();
    proptest_config.cases = claim
        .case_budget()
        .map_or(config.cases, |b| b.min(config.cases));
    proptest_config.failure_persistence = None;
    let rng = runner.new_rng();
    let mut runner = TestRunner::new_with_rng(proptest_config, rng);
    runner
        .run(&claim.cases(), |case| {
            let fail = |why: String| TestCaseError::fail(why);
            let reference = claim.reference(&case).map_err(|e| fail(e.0))?;
            let candidate = claim.candidate(&case, form).map_err(|e| fail(e.0))?;
            let cmp =
                compare(&reference, &candidate, claim.tolerance(&case)).map_err(|e| fail(e.0))?;
            if cmp.passes() {
                Ok(())
            } else {
                Err(fail(format!(
                    "{}: {} residual {:e} > {:e}",
                    meta.id,
                    claim.component(&case, cmp.worst),
                    cmp.residual,
                    cmp.bound
                )))
            }
        })
        .map_err(|e| e.to_string())
}

/// Run claims in parallel, one worker per core (they are independent), and
/// return their reports in the order given; `done(id)` is called as each
/// claim finishes (from the worker that ran it). The reports do not depend
/// on the number of workers.
pub fn run_all(
    claims: &[&'static dyn super::Claim],
    config: &RunConfig,
    done: &(dyn Fn(&str) + Sync),
) -> Vec<ClaimReport> {
    let workers = std::thread::available_parallelism()
        .map_or(1, std::num::NonZeroUsize::get)
        .min(claims.len())
        .max(1);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<ClaimReport>>> =
        claims.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(claim) = claims.get(i) else { break };
                    let report = claim.run(config);
                    done(claim.meta().id);
                    *slots[i].lock().expect("report slot") = Some(report);
                }
            });
        }
    });
    slots
        .into_iter()
        .map(|s| {
            s.into_inner()
                .expect("report slot")
                .expect("every claim was run")
        })
        .collect()
}
