//! The claim framework itself can fail: toy claims with known defects get
//! the verdicts and control outcomes they deserve.

use cpva::claim::*;
use proptest::prelude::*;

#[derive(Clone, Copy)]
enum Printed {
    Right,
    Wrong,
    NotFinite,
    /// Right up to a relative error that grows with `x` and stays inside
    /// the tolerance: `x^2 (1 + 5e-18 x)`.
    Drifting,
}

/// Reference `x^2` (by repeated addition); candidate `x * x` or a wrong
/// variant; one mutation `2 x^2` or a do-nothing mutation.
struct Toy {
    meta: Meta,
    printed: Printed,
    corrected_right: bool,
    mutation_changes: bool,
    /// The mutant cannot be computed on cases `x` with `x % this == 0`
    /// (a wrong variant that blows up); 0: always computable.
    mutant_fails_every: u32,
    tolerance: Tolerance,
    /// What the correction declares (truth minus printed); `None`: nothing.
    declared: Option<fn(u32) -> Declared<f64>>,
}

/// The wrong printed form adds `x`: truth minus printed is `-x`.
fn minus_x(x: u32) -> Declared<f64> {
    Declared::Difference(vec![-f64::from(x)])
}

const MUTATIONS: &[Mutation] = &[Mutation {
    id: "double",
    description: "2 x^2",
}];

fn toy(printed: Printed) -> Toy {
    Toy {
        meta: Meta {
            id: "toy",
            title: "toy",
            source: Source {
                equation: "Eq. (0)",
                section: "§0",
            },
            statement: "x^2",
            printed: "x^2",
            correction: None,
            reference: "repeated addition",
            candidate: "x * x",
            mutations: MUTATIONS,
        },
        printed,
        corrected_right: true,
        mutation_changes: true,
        mutant_fails_every: 0,
        tolerance: Tolerance::roundoff(4),
        declared: Some(minus_x),
    }
}

impl Check for Toy {
    type Case = u32;
    type Mutant = &'static str;

    fn meta(&self) -> &Meta {
        &self.meta
    }

    fn cases(&self) -> BoxedStrategy<u32> {
        (1u32..1000).boxed()
    }

    fn reference(&self, x: &u32) -> Result<Reference, Undecided> {
        let v = (0..*x).map(|_| f64::from(*x)).sum::<f64>();
        let v = if matches!(self.printed, Printed::NotFinite) {
            f64::NAN
        } else {
            v
        };
        Ok(Reference {
            values: vec![v],
            scale: v.abs(),
        })
    }

    fn candidate(&self, x: &u32, form: Form<&'static str>) -> Result<Candidate, Undecided> {
        let x = f64::from(*x);
        let right = x * x;
        let v = match form {
            Form::Printed => match self.printed {
                Printed::Wrong => right + x,
                Printed::Drifting => right * (1.0 + 5e-18 * x),
                _ => right,
            },
            Form::Corrected => {
                if self.corrected_right {
                    right
                } else {
                    right - x
                }
            }
            Form::Mutant(_)
                if self.mutant_fails_every > 0
                    && (x as u32).is_multiple_of(self.mutant_fails_every) =>
            {
                return Err(Undecided("the mutant blew up".into()));
            }
            Form::Mutant("triple") => 3.0 * right,
            Form::Mutant(_) => {
                if self.mutation_changes {
                    2.0 * right
                } else {
                    right
                }
            }
        };
        Ok(Candidate::all(vec![v], v.abs()))
    }

    fn tolerance(&self, _: &u32) -> Tolerance {
        self.tolerance
    }

    fn declared(&self, x: &u32) -> Result<Declared<f64>, Undecided> {
        self.declared
            .map(|d| d(*x))
            .ok_or_else(|| Undecided("no declaration".into()))
    }
}

fn run(c: &Toy) -> ClaimReport {
    Claim::run(c, &RunConfig::new(1, 16))
}

#[test]
fn a_right_formula_holds_and_its_control_is_rejected() {
    let r = run(&toy(Printed::Right));
    assert_eq!(r.verdict, Verdict::HoldsNumerically);
    assert_eq!(r.controls[0].verdict, ControlVerdict::Rejected);
    assert_eq!(r.controls[0].affected, 16);
    assert!(r.ok());
    assert!(r.worst_residual.unwrap() <= r.tolerance.unwrap());
}

#[test]
fn a_wrong_formula_fails_with_a_counterexample() {
    let r = run(&toy(Printed::Wrong));
    assert_eq!(r.verdict, Verdict::Fails);
    assert!(!r.ok());
    let c = r.counterexample.clone().expect("a counterexample");
    assert!(c.residual > c.tolerance);
    assert!(!cpva::report::all_ok(&[r]));
}

#[test]
fn a_wrong_printed_form_with_a_right_correction_is_an_erratum() {
    let mut t = toy(Printed::Wrong);
    t.meta.correction = Some(Correction {
        latex: "x^2",
        why: "the printed form adds x",
        kind: ErratumKind::Typo,
        difference: "-x",
    });
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::Erratum);
    assert!(r.ok());
    assert_eq!(r.erratum.unwrap().printed_failures, 16);

    t.corrected_right = false;
    let r = run(&t);
    assert_eq!(
        r.verdict,
        Verdict::Fails,
        "a wrong correction is no erratum"
    );
}

#[test]
fn a_correction_that_was_not_needed_leaves_the_claim_holding() {
    let mut t = toy(Printed::Right);
    t.meta.correction = Some(Correction {
        latex: "x^2",
        why: "none",
        kind: ErratumKind::Typo,
        difference: "0",
    });
    t.declared = Some(|_| Declared::Difference(vec![0.0]));
    assert_eq!(run(&t).verdict, Verdict::HoldsNumerically);
    t.declared = Some(minus_x);
    assert_eq!(
        run(&t).verdict,
        Verdict::Fails,
        "a declared difference that the printed form does not show fails"
    );
}

#[test]
fn an_erratum_holds_only_with_the_difference_it_declares() {
    let mut t = toy_with_correction();
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::Erratum);
    let e = r.erratum.expect("an erratum");
    assert_eq!((e.difference, e.difference_cases), ("-x", 16));

    // printed wrong by x, declared wrong by 2x: the slip is not the one declared
    t.declared = Some(|x| Declared::Difference(vec![-2.0 * f64::from(x)]));
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::Fails);
    let c = r.counterexample.expect("the case that contradicts it");
    assert!(
        c.component.contains("declared difference"),
        "{}",
        c.component
    );

    // declared by its failure set: fails everywhere (true), nowhere (false)
    t.declared = Some(|_| Declared::Fails(true));
    assert_eq!(run(&t).verdict, Verdict::Erratum);
    t.declared = Some(|_| Declared::Fails(false));
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::Fails);
    assert!(
        r.counterexample
            .expect("a case")
            .component
            .contains("outside the declared failure set")
    );
    t.declared = Some(|x| Declared::Fails(x % 2 == 0));
    assert_eq!(run(&t).verdict, Verdict::Fails, "a failure set too small");

    // a declaration of the wrong length, or none: undecided, not erratum
    t.declared = Some(|_| Declared::Difference(vec![0.0, 0.0]));
    assert_eq!(run(&t).verdict, Verdict::Undecided);
    t.declared = None;
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::Undecided);
    assert!(r.undecided.expect("why").contains("no declaration"));
}

#[test]
fn a_mutation_that_changes_nothing_is_inconclusive_and_not_ok() {
    let mut t = toy(Printed::Right);
    t.mutation_changes = false;
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::HoldsNumerically);
    assert_eq!(r.controls[0].verdict, ControlVerdict::Inconclusive);
    assert!(!r.ok());
}

#[test]
fn a_tolerance_that_admits_anything_leaves_the_controls_inconclusive() {
    let mut t = toy(Printed::Right);
    t.tolerance = Tolerance {
        abs: 0.0,
        rel: 10.0,
    };
    let r = run(&t);
    assert_eq!(r.controls[0].verdict, ControlVerdict::Inconclusive);
    assert!(!r.ok());
}

#[test]
fn a_non_finite_reference_is_undecided() {
    let r = run(&toy(Printed::NotFinite));
    assert_eq!(r.verdict, Verdict::Undecided);
    assert!(r.undecided.is_some());
    assert!(!r.ok());
}

#[test]
fn the_property_form_shrinks_to_a_small_failing_case() {
    let err = Claim::property(&toy(Printed::Wrong), &RunConfig::new(3, 16))
        .expect_err("the wrong formula fails");
    assert!(err.contains("toy"), "{err}");
    // x = 1 is the smallest case, and it fails too (1 + 1 != 1)
    assert!(err.ends_with("minimal failing input: 1"), "{err}");
}

/// An exact report (for [`ExactToy`]) whose control of the toy's mutation
/// has the given outcome.
fn with_control(verdict: ControlVerdict) -> exact::ExactReport {
    let (affected, rejected) = match verdict {
        ControlVerdict::Rejected => (3, 3),
        ControlVerdict::NotRejected => (3, 1),
        ControlVerdict::Inconclusive => (0, 0),
    };
    let mut r = exact_report(0, 0);
    r.instances = 3;
    r.controls = vec![ControlReport::from_counts(
        &MUTATIONS[0],
        affected,
        rejected,
    )];
    r
}

#[test]
fn controls_are_judged_across_the_numeric_and_exact_checks() {
    let cfg = RunConfig::new(5, 8);
    // numeric inconclusive, exact rejected: the mutation is rejected
    let mut inner = toy(Printed::Right);
    inner.mutation_changes = false;
    let claim = ExactToy {
        inner,
        report: with_control(ControlVerdict::Rejected),
    };
    let r = Claim::run(&claim, &cfg);
    assert_eq!(r.verdict, Verdict::HoldsExactly);
    assert_eq!(
        r.control_verdicts(),
        vec![("double", ControlVerdict::Rejected)]
    );
    assert!(r.ok());
    // numeric rejected, exact lets it pass where it changes the value: not ok
    let claim = ExactToy {
        inner: toy(Printed::Right),
        report: with_control(ControlVerdict::NotRejected),
    };
    let r = Claim::run(&claim, &cfg);
    assert_eq!(
        r.control_verdicts(),
        vec![("double", ControlVerdict::NotRejected)]
    );
    assert!(!r.ok());
    // neither reaches it: inconclusive, not ok
    let mut inner = toy(Printed::Right);
    inner.mutation_changes = false;
    let claim = ExactToy {
        inner,
        report: with_control(ControlVerdict::Inconclusive),
    };
    let r = Claim::run(&claim, &cfg);
    assert_eq!(
        r.control_verdicts(),
        vec![("double", ControlVerdict::Inconclusive)]
    );
    assert!(!r.ok());
}

#[test]
fn an_exact_check_that_disagrees_with_the_numeric_one_fails_the_claim() {
    // the numeric check holds; the exact one says the printed form differs
    let mut report = exact_report(1, 0);
    report.instances = 2;
    report.controls = vec![];
    let claim = ExactToy {
        inner: toy(Printed::Right),
        report,
    };
    let r = Claim::run(&claim, &RunConfig::new(5, 8));
    assert_eq!(
        r.verdict,
        Verdict::Fails,
        "numeric holds, exact fails: {:?}",
        r.undecided
    );
}

/// A toy with a given exact report beside its numeric check.
struct ExactToy {
    inner: Toy,
    report: exact::ExactReport,
}

impl Check for ExactToy {
    type Case = u32;
    type Mutant = &'static str;
    fn meta(&self) -> &Meta {
        &self.inner.meta
    }
    fn cases(&self) -> BoxedStrategy<u32> {
        self.inner.cases()
    }
    fn reference(&self, x: &u32) -> Result<Reference, Undecided> {
        self.inner.reference(x)
    }
    fn candidate(&self, x: &u32, form: Form<&'static str>) -> Result<Candidate, Undecided> {
        self.inner.candidate(x, form)
    }
    fn tolerance(&self, x: &u32) -> Tolerance {
        self.inner.tolerance(x)
    }
    fn declared(&self, x: &u32) -> Result<Declared<f64>, Undecided> {
        self.inner.declared(x)
    }
    fn has_exact(&self) -> bool {
        true
    }
    fn exact(&self) -> Option<exact::ExactReport> {
        Some(self.report.clone())
    }
}

fn exact_report(printed_failures: usize, corrected_failures: usize) -> exact::ExactReport {
    exact::ExactReport {
        description: "toy".into(),
        instances: 4,
        printed_failures,
        printed_counterexample: (printed_failures > 0).then(|| "N = 1: x".to_string()),
        corrected_failures,
        corrected_counterexample: (corrected_failures > 0).then(|| "N = 2: x".to_string()),
        declared_failures: 0,
        declared_counterexample: None,
        controls: vec![ControlReport::from_counts(&MUTATIONS[0], 4, 4)],
        ..exact::ExactReport::empty("toy")
    }
}

static CORRECTION: Correction = Correction {
    latex: "x^2",
    why: "toy",
    kind: ErratumKind::Error,
    difference: "-x",
};

fn toy_with_correction() -> Toy {
    let mut t = toy(Printed::Wrong);
    t.meta.correction = Some(CORRECTION.clone());
    t
}

#[test]
fn one_undecided_case_among_judged_ones_leaves_the_claim_undecided() {
    // the reference cannot be computed for even x; odd cases are judged
    struct EvenUndecided(Toy);
    impl Check for EvenUndecided {
        type Case = u32;
        type Mutant = &'static str;
        fn meta(&self) -> &Meta {
            &self.0.meta
        }
        fn cases(&self) -> BoxedStrategy<u32> {
            self.0.cases()
        }
        fn reference(&self, x: &u32) -> Result<Reference, Undecided> {
            if x.is_multiple_of(2) {
                Err(Undecided(format!("no reference at {x}")))
            } else {
                self.0.reference(x)
            }
        }
        fn candidate(&self, x: &u32, form: Form<&'static str>) -> Result<Candidate, Undecided> {
            self.0.candidate(x, form)
        }
        fn tolerance(&self, x: &u32) -> Tolerance {
            self.0.tolerance(x)
        }
    }
    let r = Claim::run(&EvenUndecided(toy(Printed::Right)), &RunConfig::new(1, 32));
    assert!(r.cases > 0, "the odd cases were judged");
    assert_eq!(r.verdict, Verdict::Undecided);
    let case = r
        .undecided_case
        .as_ref()
        .expect("the undecided case is named");
    assert_eq!(case.case.as_u64().unwrap() % 2, 0);
    assert!(!r.ok());
    // replaying that case alone gives the same case and the same outcome
    let replay = Claim::run(
        &EvenUndecided(toy(Printed::Right)),
        &RunConfig::new(1, 32).with_case(case.index),
    );
    let again = replay.undecided_case.expect("still undecided");
    assert_eq!(again.index, case.index);
    assert_eq!(again.case, case.case);
    assert_eq!(replay.verdict, Verdict::Undecided);
}

#[test]
fn a_failing_case_can_be_replayed_alone() {
    let full = run(&toy(Printed::Wrong));
    let c = full.counterexample.expect("fails");
    let alone = Claim::run(
        &toy(Printed::Wrong),
        &RunConfig::new(1, 16).with_case(c.index),
    );
    assert_eq!(alone.cases, 1);
    assert_eq!(alone.verdict, Verdict::Fails);
    assert_eq!(alone.counterexample.unwrap().case, c.case);
    // the index means the same case in a longer run
    let wider = Claim::run(
        &toy(Printed::Wrong),
        &RunConfig::new(1, 64).with_case(c.index),
    );
    assert_eq!(wider.counterexample.unwrap().case, c.case);
    // and no case past the end of the run (the toy has no stored case:
    // a run of 16 has cases 0 to 15)
    let past = Claim::run(&toy(Printed::Wrong), &RunConfig::new(1, 16).with_case(16));
    assert_eq!(past.verdict, Verdict::Undecided);
    assert!(past.undecided.unwrap().contains("0 to 15"));
    let last = Claim::run(&toy(Printed::Wrong), &RunConfig::new(1, 16).with_case(15));
    assert_eq!(last.cases, 1);
}

#[test]
fn an_exact_check_that_errs_after_some_instances_is_undecided() {
    let mut report = exact_report(0, 0);
    report.error = Some("instance 5: the derivation ran out of budget".into());
    let claim = ExactToy {
        inner: toy(Printed::Right),
        report,
    };
    let r = Claim::run(&claim, &RunConfig::new(1, 8));
    assert_eq!(r.verdict, Verdict::Undecided);
    assert!(r.undecided.unwrap().contains("budget"));
    // and one that judged nothing
    let mut report = exact_report(0, 0);
    report.instances = 0;
    let claim = ExactToy {
        inner: toy(Printed::Right),
        report,
    };
    assert_eq!(
        Claim::run(&claim, &RunConfig::new(1, 8)).verdict,
        Verdict::Undecided
    );
}

#[test]
fn an_exact_check_whose_corrected_form_fails_fails_the_claim() {
    let claim = ExactToy {
        inner: toy_with_correction(),
        report: exact_report(4, 1),
    };
    let r = Claim::run(&claim, &RunConfig::new(1, 8));
    assert_eq!(r.verdict, Verdict::Fails, "{:?}", r.undecided);
    // with the corrected form holding exactly too, it is an erratum
    let claim = ExactToy {
        inner: toy_with_correction(),
        report: exact_report(4, 0),
    };
    assert_eq!(
        Claim::run(&claim, &RunConfig::new(1, 8)).verdict,
        Verdict::Erratum
    );
}

#[test]
fn the_verdicts_of_two_checks_combine_as_stated() {
    use Verdict::*;
    let table = [
        (None, None, Undecided),
        (Some(HoldsNumerically), None, HoldsNumerically),
        (None, Some(HoldsExactly), HoldsExactly),
        (Some(HoldsNumerically), Some(HoldsExactly), HoldsExactly),
        (Some(Erratum), Some(Erratum), Erratum),
        (Some(HoldsNumerically), Some(Fails), Fails),
        (Some(Fails), Some(HoldsExactly), Fails),
        (Some(Fails), Some(Undecided), Fails),
        (Some(Undecided), Some(HoldsExactly), Undecided),
        (Some(HoldsNumerically), Some(Undecided), Undecided),
        (Some(Undecided), Some(Erratum), Undecided),
        (Some(Erratum), Some(HoldsExactly), Fails),
        (Some(HoldsNumerically), Some(Erratum), Fails),
    ];
    for (n, e, expected) in table {
        let (v, why) = combine(n, e);
        assert_eq!(v, expected, "{n:?} with {e:?}");
        assert_eq!(
            why.is_some(),
            matches!(
                (n, e),
                (Some(Erratum), Some(HoldsExactly)) | (Some(HoldsNumerically), Some(Erratum))
            ),
            "a disagreement is explained, and only a disagreement: {n:?} with {e:?}"
        );
    }
    // through a whole run, numeric holds and exact undecided: see
    // an_exact_check_that_errs_after_some_instances_is_undecided
}

#[test]
fn the_verdict_of_each_check_follows_its_counts() {
    use Verdict::*;
    assert_eq!(numeric_verdict(false, 5, 0, false, 0, 0), HoldsNumerically);
    assert_eq!(numeric_verdict(true, 5, 0, false, 0, 0), Undecided);
    assert_eq!(numeric_verdict(false, 0, 0, false, 0, 0), Undecided);
    assert_eq!(numeric_verdict(false, 5, 1, false, 1, 0), Fails);
    assert_eq!(numeric_verdict(false, 5, 1, true, 3, 0), Fails);
    assert_eq!(numeric_verdict(false, 5, 0, true, 3, 0), Erratum);
    assert_eq!(numeric_verdict(false, 5, 0, true, 0, 0), HoldsNumerically);
    assert_eq!(numeric_verdict(false, 5, 0, true, 3, 1), Fails);
    assert_eq!(numeric_verdict(false, 5, 0, false, 0, 1), HoldsNumerically);
    let mut undeclared = exact_report(1, 0);
    undeclared.declared_failures = 1;
    assert_eq!(exact_verdict(&undeclared, true), Fails);
    assert_eq!(exact_verdict(&exact_report(0, 0), false), HoldsExactly);
    assert_eq!(exact_verdict(&exact_report(1, 0), false), Fails);
    assert_eq!(exact_verdict(&exact_report(1, 0), true), Erratum);
    assert_eq!(exact_verdict(&exact_report(1, 1), true), Fails);
    assert_eq!(exact_verdict(&exact_report(0, 1), true), Fails);
    assert_eq!(exact_verdict(&exact_report(0, 0), true), HoldsExactly);
    let mut erred = exact_report(0, 0);
    erred.error = Some("x".into());
    assert_eq!(exact_verdict(&erred, false), Undecided);
    let mut empty = exact_report(0, 0);
    empty.instances = 0;
    assert_eq!(exact_verdict(&empty, false), Undecided);
    // a check for every N must agree with the instances
    let with_general =
        |sampled: exact::ExactReport, general: exact::ExactReport| exact::ExactReport {
            general: Some(Box::new(general)),
            ..sampled
        };
    let both = with_general(exact_report(1, 0), exact_report(1, 0));
    assert_eq!(exact_verdict(&both, true), Erratum);
    let disagree = with_general(exact_report(1, 0), exact_report(0, 0));
    assert_eq!(exact_verdict(&disagree, true), Fails);
    let general_fails = with_general(exact_report(0, 0), exact_report(1, 0));
    assert_eq!(exact_verdict(&general_fails, false), Fails);
    let mut erred = exact_report(0, 0);
    erred.error = Some("regime too wide".into());
    let general_erred = with_general(exact_report(0, 0), erred);
    assert_eq!(exact_verdict(&general_erred, false), Undecided);
}

#[test]
fn claims_run_in_parallel_give_the_reports_of_claims_run_one_by_one() {
    let claims = cpva::proofs::catalogue();
    let picked: Vec<&'static dyn Claim> = claims
        .iter()
        .copied()
        .filter(|c| ["eq01", "eq07", "s2-cyclic-sums", "eq17"].contains(&c.meta().id))
        .collect();
    let cfg = RunConfig::new(3, 4);
    let together = run_all(&picked, &cfg, &|_| {});
    assert_eq!(together.len(), picked.len());
    for (claim, report) in picked.iter().zip(&together) {
        let alone = claim.run(&cfg);
        assert_eq!(
            serde_json::to_string(&alone).unwrap(),
            serde_json::to_string(report).unwrap(),
            "{}",
            claim.meta().id
        );
    }
}

#[test]
fn the_worst_residual_is_the_one_with_the_smallest_margin() {
    let claim = toy(Printed::Drifting);
    let cfg = RunConfig::new(4, 32);
    let r = Claim::run(&claim, &cfg);
    assert_eq!(r.verdict, Verdict::HoldsNumerically);
    // recompute every case's residual and margin independently
    let mut worst: Option<(f64, f64, f64)> = None;
    for (_, x) in indexed_cases(&claim, &cfg) {
        let reference = claim.reference(&x).unwrap();
        let candidate = claim.candidate(&x, Form::Printed).unwrap();
        let cmp = compare(&reference, &candidate, claim.tolerance(&x)).unwrap();
        if worst.is_none_or(|(ratio, _, _)| cmp.ratio() > ratio) {
            worst = Some((cmp.ratio(), cmp.residual, cmp.bound));
        }
    }
    let (ratio, residual, bound) = worst.unwrap();
    assert!(
        ratio > 0.0 && ratio < 1.0,
        "the drift stays inside the tolerance: {ratio}"
    );
    assert_eq!(r.worst_residual, Some(residual));
    assert_eq!(r.tolerance, Some(bound));
    // and it is not simply the first or the last case's
    let cases = indexed_cases(&claim, &cfg);
    let residual_of = |x: &u32| {
        let reference = claim.reference(x).unwrap();
        let candidate = claim.candidate(x, Form::Printed).unwrap();
        compare(&reference, &candidate, claim.tolerance(x))
            .unwrap()
            .residual
    };
    let first = residual_of(&cases[0].1);
    let last = residual_of(&cases[cases.len() - 1].1);
    assert!(
        first != residual || last != residual,
        "the cases do not tell the rule apart"
    );
}

#[test]
fn a_mutant_that_cannot_be_computed_leaves_the_verdict_alone() {
    // on some cases: the verdict stands, the control is judged on the rest
    let mut t = toy(Printed::Right);
    t.mutant_fails_every = 3;
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::HoldsNumerically, "{:?}", r.undecided);
    let c = &r.controls[0];
    assert!(c.undecided > 0 && c.affected > 0, "{c:?}");
    assert_eq!(c.affected + c.undecided, 16);
    assert_eq!(c.verdict, ControlVerdict::Rejected);
    assert!(r.ok());
    // on every case: the control is inconclusive, and that is not ok
    t.mutant_fails_every = 1;
    let r = run(&t);
    assert_eq!(r.verdict, Verdict::HoldsNumerically);
    assert_eq!(r.controls[0].verdict, ControlVerdict::Inconclusive);
    assert_eq!(r.controls[0].undecided, 16);
    assert!(!r.ok());
    // the printed form that cannot be computed is another matter: undecided,
    // and the message names the form
    let r = run(&toy(Printed::NotFinite));
    assert_eq!(r.verdict, Verdict::Undecided);
}

#[test]
fn two_mutations_that_no_case_tells_apart_are_no_controls_of_their_own() {
    static TWICE: &[Mutation] = &[
        Mutation {
            id: "double",
            description: "2 x^2",
        },
        Mutation {
            id: "double-again",
            description: "2 x^2, declared a second time",
        },
    ];
    static DISTINCT: &[Mutation] = &[
        Mutation {
            id: "double",
            description: "2 x^2",
        },
        Mutation {
            id: "triple",
            description: "3 x^2",
        },
    ];
    let mut t = toy(Printed::Right);
    t.meta.mutations = TWICE;
    let r = run(&t);
    assert!(
        r.control_verdicts()
            .iter()
            .all(|(_, v)| *v == ControlVerdict::Rejected)
    );
    assert_eq!(r.indistinct_controls, vec![("double", "double-again")]);
    assert!(!r.ok());
    t.meta.mutations = DISTINCT;
    let r = run(&t);
    assert!(r.indistinct_controls.is_empty());
    assert!(r.ok());
}

#[test]
fn the_exact_check_tells_mutations_apart_only_where_they_differ() {
    use cpva::algebra::{Poly, Trig};
    static TWO: &[Mutation] = &[
        Mutation {
            id: "plus-one",
            description: "1",
        },
        Mutation {
            id: "plus-one-again",
            description: "1, declared twice",
        },
    ];
    let mut meta = toy(Printed::Right).meta;
    meta.mutations = TWO;
    let judge = |second: i64| {
        exact::judge(
            &meta,
            "toy",
            &[1i64, 2],
            |n| format!("N = {n}"),
            |_, _| {
                Ok(exact::Derived {
                    parts: vec![Trig::zero()],
                    derivation: Default::default(),
                })
            },
            |_, form| {
                Ok(vec![Some(match form {
                    Form::Mutant("plus-one-again") => Trig::constant(Poly::int(second)),
                    Form::Mutant(_) => Trig::constant(Poly::int(1)),
                    _ => Trig::zero(),
                })])
            },
            exact::undeclared,
        )
    };
    assert!(judge(1).distinct.is_empty(), "the same mutant twice");
    assert_eq!(judge(2).distinct, vec![("plus-one", "plus-one-again")]);
}

#[test]
fn an_exact_erratum_repaired_by_saying_nothing_fails() {
    use cpva::algebra::{Poly, Trig};
    let mut meta = toy(Printed::Right).meta;
    meta.correction = Some(CORRECTION.clone());
    // derived 1; printed claims nothing, corrected 1; declared: derived
    // minus printed is 1, which the silent printed part does not show
    let judge = |printed_silent: bool| {
        exact::judge(
            &meta,
            "toy",
            &[1i64],
            |n| format!("N = {n}"),
            |_, _| {
                Ok(exact::Derived {
                    parts: vec![Trig::constant(Poly::int(1))],
                    derivation: Default::default(),
                })
            },
            |_, form: Form<&'static str>| {
                Ok(vec![match form {
                    Form::Printed if printed_silent => None,
                    Form::Printed => Some(Trig::zero()),
                    Form::Corrected => Some(Trig::constant(Poly::int(1))),
                    Form::Mutant(_) => Some(Trig::constant(Poly::int(2))),
                }])
            },
            |_| Ok(Declared::Difference(vec![Trig::constant(Poly::int(1))])),
        )
    };
    let shown = judge(false);
    assert_eq!(shown.declared_failures, 0);
    assert_eq!(exact_verdict(&shown, true), Verdict::Erratum);
    let silent = judge(true);
    assert_eq!(silent.declared_failures, 1, "{silent:?}");
    assert!(
        silent
            .declared_counterexample
            .as_deref()
            .is_some_and(|c| c.contains("says nothing"))
    );
    assert_eq!(exact_verdict(&silent, true), Verdict::Fails);
}

// A claim as a value: `Numeric` with its mutations as an enum.

cpva::mutations! {
    enum Square {
        Doubled = "doubled": "2 x^2",
        PlusOne = "plus-one": "x^2 + 1",
    }
}

static SQUARE_META: Meta = Meta {
    id: "toy-square",
    title: "toy",
    source: Source {
        equation: "Eq. (0)",
        section: "§0",
    },
    statement: "x^2",
    printed: "x^2",
    correction: None,
    reference: "repeated addition",
    candidate: "x * x",
    mutations: Square::LIST,
};

fn square_reference(x: &u32) -> Result<Reference, Undecided> {
    let v = (0..*x).map(|_| f64::from(*x)).sum::<f64>();
    Ok(Reference {
        values: vec![v],
        scale: v,
    })
}

fn square_candidate(x: &u32, form: Form<Square>) -> Result<Candidate, Undecided> {
    let x = f64::from(*x);
    let v = match form {
        Form::Printed | Form::Corrected => x * x,
        Form::Mutant(Square::Doubled) => 2.0 * x * x,
        Form::Mutant(Square::PlusOne) => x * x + 1.0,
    };
    Ok(Candidate::all(vec![v], v))
}

static EXACT_RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

fn square_exact() -> exact::ExactReport {
    EXACT_RUNS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    exact::ExactReport {
        instances: 1,
        ..exact::ExactReport::empty("toy")
    }
}

static SQUARE: Numeric<u32, Square> = Numeric {
    meta: &SQUARE_META,
    cases: || (1u32..1000).boxed(),
    counterexample: || None,
    reference: square_reference,
    candidate: square_candidate,
    declared: None,
    tolerance: |_| Tolerance::roundoff(4),
    case_budget: None,
    exact: Some(Exact {
        check: square_exact,
        general: false,
    }),
    component: None,
};

#[test]
fn a_claim_as_a_value_runs_its_enum_mutations_and_computes_its_exact_check_once() {
    let config = RunConfig::new(DEFAULT_SEED, 16);
    let report = SQUARE.run(&config);
    assert!(report.ok(), "{report:?}");
    let ids: Vec<&str> = report.controls.iter().map(|c| c.id).collect();
    assert_eq!(ids, ["doubled", "plus-one"]);
    assert!(report.controls.iter().all(|c| c.rejected > 0), "{report:?}");
    assert!(Claim::has_exact(&SQUARE) && !Claim::has_general(&SQUARE));
    let _ = SQUARE.run(&config);
    let _ = Claim::exact_report(&SQUARE);
    assert_eq!(EXACT_RUNS.load(std::sync::atomic::Ordering::SeqCst), 1);
}

#[test]
fn a_declared_mutation_outside_the_claims_type_leaves_it_undecided() {
    static LISTED: [Mutation; 1] = [Mutation {
        id: "tripled",
        description: "3 x^2, which the claim's type does not have",
    }];
    let meta: &'static Meta = Box::leak(Box::new(Meta {
        mutations: &LISTED,
        ..SQUARE_META.clone()
    }));
    let claim = Numeric {
        meta,
        exact: None,
        ..SQUARE
    };
    let report = claim.run(&RunConfig::new(DEFAULT_SEED, 4));
    assert_eq!(report.verdict, Verdict::Undecided, "{report:?}");
    let why = report.undecided.clone().unwrap_or_default();
    assert!(why.contains("tripled"), "{why}");
}

#[test]
fn the_parallel_map_returns_every_result_in_the_items_order_whatever_the_order_run() {
    let items: Vec<u64> = (0..37).collect();
    let backwards: Vec<usize> = (0..items.len()).rev().collect();
    let squares = cpva::claim::runner::parallel_map(&items, &backwards, |x| x * x);
    assert_eq!(squares, items.iter().map(|x| x * x).collect::<Vec<_>>());
    let none: Vec<u64> = cpva::claim::runner::parallel_map(&[] as &[u64], &[], |x| *x);
    assert!(none.is_empty());
}
