//! Running one claim: draw cases, compare, judge, run the negative controls.

use super::evidence::{
    CaseRef, ClaimReport, ControlReport, Counterexample, ErratumReport, Verdict,
};
use super::verdict::{combine, exact_verdict, numeric_verdict};
use super::{Check, Form, Meta, changes_value, compare};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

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

#[derive(Clone)]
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

/// How a case bears on the correction's declared difference.
enum DeclaredOutcome {
    /// The printed form differs from the truth as declared.
    Confirmed,
    /// It does not: the case, with the component that shows it.
    Contradicted(Box<Counterexample>),
    /// The printed form says nothing on this case.
    Silent,
}

/// Check the declared difference on one case: the printed form plus the
/// declared terms must match the reference, or the printed form must fail
/// exactly where the declared failure set says.
fn check_declared<C: Check + ?Sized>(
    claim: &C,
    case: &C::Case,
    reference: &super::Reference,
    printed: &(Form<C::Mutant>, super::Candidate, super::Comparison),
    tolerance: super::Tolerance,
) -> Result<DeclaredOutcome, super::Undecided> {
    let (_, printed_candidate, printed_cmp) = printed;
    let contradicted = |cand: &super::Candidate, cmp: &super::Comparison, what: String| {
        let mut c = counterexample(claim, 0, case, reference, cand, cmp);
        c.component = format!("{}: {what}", c.component);
        DeclaredOutcome::Contradicted(Box::new(c))
    };
    match claim.declared(case)? {
        super::Declared::Difference(d) => {
            let cand = super::printed_plus(printed_candidate, &d).ok_or_else(|| {
                super::Undecided(format!(
                    "the declared difference has {} components, the candidate {}",
                    d.len(),
                    printed_candidate.values.len()
                ))
            })?;
            let cmp = compare(reference, &cand, tolerance)?;
            // a difference declared where the printed form says nothing is
            // not shown by it (a printed form repaired by leaving it out)
            let unshown = printed_candidate
                .values
                .iter()
                .zip(&d)
                .position(|(p, d)| p.is_none() && d.abs() > cmp.bound);
            Ok(if let Some(k) = unshown {
                let mut c = counterexample(claim, 0, case, reference, &cand, &cmp);
                c.component = format!(
                    "{}: the printed form says nothing where the correction declares a difference of {}",
                    claim.component(case, k),
                    d[k]
                );
                DeclaredOutcome::Contradicted(Box::new(c))
            } else if cmp.compared == 0 {
                DeclaredOutcome::Silent
            } else if cmp.passes() {
                DeclaredOutcome::Confirmed
            } else {
                contradicted(
                    &cand,
                    &cmp,
                    "the printed form plus the declared difference misses the reference".into(),
                )
            })
        }
        super::Declared::Fails(declared_fails) => {
            if printed_cmp.compared == 0 {
                return Ok(DeclaredOutcome::Silent);
            }
            let fails = !printed_cmp.passes();
            Ok(if fails == declared_fails {
                DeclaredOutcome::Confirmed
            } else {
                contradicted(
                    printed_candidate,
                    printed_cmp,
                    if fails {
                        "the printed form fails here, outside the declared failure set".into()
                    } else {
                        "the printed form holds here, inside the declared failure set".into()
                    },
                )
            })
        }
    }
}

/// What the numeric check of a claim found: the tallies of each form, the
/// first undecided case, and the negative controls.
struct NumericOutcome {
    verdict: Verdict,
    printed: FormTally,
    base: FormTally,
    declared: FormTally,
    undecided: Option<String>,
    undecided_case: Option<CaseRef>,
    controls: Vec<ControlReport>,
    distinct: Vec<(&'static str, &'static str)>,
}

/// Run a claim: the verdict and every negative control.
pub fn run<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> ClaimReport {
    finish(claim.meta(), Some(numeric(claim, config)), claim.exact())
}

/// The report of a claim checked only exactly.
pub fn run_exact(meta: &Meta, exact: super::evidence::ExactReport) -> ClaimReport {
    finish(meta, None, Some(exact))
}

/// The numeric check: draw the cases, compare every form, run the controls.
fn numeric<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> NumericOutcome {
    let meta: &Meta = claim.meta();
    let has_correction = meta.correction.is_some();
    let base_form = if has_correction {
        Form::Corrected
    } else {
        Form::Printed
    };
    let cases: Vec<(usize, C::Case)> = indexed_cases(claim, config);
    let kinds = super::mutants::<C::Mutant>(meta);

    let mut printed = FormTally::new();
    let mut corrected = FormTally::new();
    let mut declared = FormTally::new();
    let mut undecided: Option<String> = None;
    let mut undecided_case: Option<CaseRef> = None;
    let mut affected = vec![0usize; meta.mutations.len()];
    let mut rejected = vec![0usize; meta.mutations.len()];
    let mut undecided_controls = vec![0usize; meta.mutations.len()];
    let mut distinct: Vec<(&'static str, &'static str)> = Vec::new();

    'cases: for (index, case) in &cases {
        let outcome = (|| {
            let kinds = kinds.clone().map_err(super::Undecided)?;
            let reference = claim.reference(case)?;
            let tolerance = claim.tolerance(case);
            let named = |form: Form<C::Mutant>, what: &str| {
                claim
                    .candidate(case, form)
                    .map_err(|e| super::Undecided(format!("{what}: {}", e.0)))
            };
            let mut forms = vec![(Form::Printed, named(Form::Printed, "the printed form")?)];
            if has_correction {
                forms.push((
                    Form::Corrected,
                    named(Form::Corrected, "the corrected form")?,
                ));
            }
            let mut judged = Vec::new();
            for (form, cand) in forms {
                let cmp = compare(&reference, &cand, tolerance)?;
                judged.push((form, cand, cmp));
            }
            let declared = if has_correction {
                Some(check_declared(
                    claim, case, &reference, &judged[0], tolerance,
                )?)
            } else {
                None
            };
            // a mutant that cannot be computed on this case (a wrong
            // variant may blow up) leaves the case to the verdict and
            // counts against its own control only
            let mutants: Vec<Option<_>> = kinds
                .iter()
                .map(|&kind| {
                    let cand = claim.candidate(case, Form::Mutant(kind)).ok()?;
                    let cmp = compare(&reference, &cand, tolerance).ok()?;
                    Some((cand, cmp))
                })
                .collect();
            Ok::<_, super::Undecided>((reference, tolerance, judged, declared, mutants))
        })();
        let (reference, tolerance, judged, declared_outcome, mutants) = match outcome {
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
        match declared_outcome {
            Some(DeclaredOutcome::Confirmed) => declared.judged += 1,
            Some(DeclaredOutcome::Contradicted(c)) => {
                declared.judged += 1;
                declared.failures += 1;
                declared.first_failure.get_or_insert(Counterexample {
                    index: *index,
                    ..*c
                });
            }
            Some(DeclaredOutcome::Silent) | None => {}
        }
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
        for (i, j) in
            super::evidence::distinct_pairs(meta, |i, j| match (&mutants[i], &mutants[j]) {
                (Some((a, _)), Some((b, _))) => {
                    let bound = tolerance.bound(reference.scale.max(a.scale).max(b.scale));
                    changes_value(&reference, a, b, bound) || changes_value(&reference, b, a, bound)
                }
                _ => false,
            })
        {
            if !distinct.contains(&(i, j)) {
                distinct.push((i, j));
            }
        }
        for (m, outcome) in mutants.iter().enumerate() {
            let Some((cand, cmp)) = outcome else {
                undecided_controls[m] += 1;
                continue;
            };
            let bound = tolerance.bound(reference.scale.max(base.scale).max(cand.scale));
            if changes_value(&reference, &base, cand, bound) {
                affected[m] += 1;
                if !cmp.passes() {
                    rejected[m] += 1;
                }
            }
        }
    }

    let (base, printed) = if has_correction {
        (corrected, printed)
    } else {
        (printed.clone(), printed)
    };
    let verdict = numeric_verdict(
        undecided.is_some(),
        base.judged,
        base.failures,
        has_correction,
        printed.failures,
        declared.failures,
    );
    if base.judged == 0 && undecided.is_none() {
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
    let controls = meta
        .mutations
        .iter()
        .enumerate()
        .map(|(m, mutation)| {
            ControlReport::from_counts(mutation, affected[m], rejected[m])
                .with_undecided(undecided_controls[m])
        })
        .collect();
    NumericOutcome {
        verdict,
        printed,
        base,
        declared,
        undecided,
        undecided_case,
        controls,
        distinct,
    }
}

/// A claim's report from its numeric outcome and its exact check (either
/// may be absent): the verdicts combined, the erratum, the controls, and
/// the pairs of mutations neither check tells apart.
fn finish(
    meta: &Meta,
    numeric: Option<NumericOutcome>,
    exact: Option<super::evidence::ExactReport>,
) -> ClaimReport {
    let has_correction = meta.correction.is_some();
    let mut undecided = numeric.as_ref().and_then(|n| n.undecided.clone());
    let exact_of = exact.as_ref().map(|e| exact_verdict(e, has_correction));
    if let Some(e) = exact.as_ref().and_then(|e| e.error.clone()) {
        undecided.get_or_insert(e);
    }
    if let Some(e) = exact
        .as_ref()
        .and_then(|e| e.general.as_ref())
        .and_then(|g| g.error.clone())
    {
        undecided.get_or_insert(format!("for every N: {e}"));
    }
    let (verdict, disagreement) = combine(numeric.as_ref().map(|n| n.verdict), exact_of);
    if let Some(d) = disagreement {
        undecided.get_or_insert(d);
    }
    let empty = FormTally::new();
    let (printed, base, declared) = match &numeric {
        Some(n) => (&n.printed, &n.base, &n.declared),
        None => (&empty, &empty, &empty),
    };

    // a pair of mutations that neither check tells apart
    let mut distinct: Vec<(&'static str, &'static str)> = numeric
        .as_ref()
        .map(|n| n.distinct.clone())
        .unwrap_or_default();
    if let Some(e) = &exact {
        for pair in e
            .distinct
            .iter()
            .chain(e.general.iter().flat_map(|g| g.distinct.iter()))
        {
            if !distinct.contains(pair) {
                distinct.push(*pair);
            }
        }
    }
    let indistinct_controls: Vec<(&'static str, &'static str)> =
        super::evidence::distinct_pairs(meta, |_, _| true)
            .into_iter()
            .filter(|pair| !distinct.contains(pair))
            .collect();

    let erratum = meta.correction.as_ref().and_then(|c| {
        (verdict == Verdict::Erratum).then(|| ErratumReport {
            kind: c.kind,
            printed: meta.printed,
            corrected: c.latex,
            why: c.why,
            difference: c.difference,
            difference_cases: declared.judged,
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
        cases: if numeric.is_some() {
            base.judged
        } else {
            exact.as_ref().map_or(0, |e| e.instances)
        },
        worst_residual: base.worst.map(|w| w.1),
        tolerance: base.worst.map(|w| w.2),
        erratum,
        counterexample: if verdict == Verdict::Fails {
            base.first_failure
                .clone()
                .or_else(|| declared.first_failure.clone())
        } else {
            None
        },
        undecided,
        undecided_case: numeric.as_ref().and_then(|n| n.undecided_case.clone()),
        controls: numeric.map(|n| n.controls).unwrap_or_default(),
        indistinct_controls,
        exact,
    }
}

/// Run the form the verdict rests on (corrected where there is a
/// correction, else printed) as a proptest property with shrinking: `Ok`
/// if every case passes, else the message of the smallest failing case
/// proptest found. Undecidable cases fail too.
pub fn property<C: Check + ?Sized>(claim: &C, config: &RunConfig) -> Result<(), String> {
    let meta = claim.meta();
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
/// claim finishes (from the worker that ran it). The expensive claims (those
/// that integrate in time) are started first, so that no worker is left
/// with a long one at the end while the others idle. The reports do not
/// depend on the number of workers nor on the order they are run in.
pub fn run_all(
    claims: &[&'static dyn super::Claim],
    config: &RunConfig,
    done: &(dyn Fn(&str) + Sync),
) -> Vec<ClaimReport> {
    let mut order: Vec<usize> = (0..claims.len()).collect();
    order.sort_by_key(|&i| !claims[i].expensive());
    parallel_map(claims, &order, |claim| {
        let report = claim.run(config);
        done(claim.meta().id);
        report
    })
}

/// `f` of every item, computed in parallel (one worker per core, each
/// taking the next item in `order`, so that items put first start first)
/// and returned in the items' own order; `order` is a permutation of the
/// items' indices. The claims of `cpva verify` run through it, and the
/// book's figures.
pub fn parallel_map<T: Sync, R: Send>(
    items: &[T],
    order: &[usize],
    f: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    let workers = std::thread::available_parallelism()
        .map_or(1, std::num::NonZeroUsize::get)
        .min(items.len())
        .max(1);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<R>>> =
        items.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(&i) = order.get(k) else { break };
                    let out = f(&items[i]);
                    *slots[i].lock().expect("result slot") = Some(out);
                }
            });
        }
    });
    slots
        .into_iter()
        .map(|s| {
            s.into_inner()
                .expect("result slot")
                .expect("every item in the order was computed")
        })
        .collect()
}
