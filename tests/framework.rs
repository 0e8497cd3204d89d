//! The claim framework itself can fail: toy claims with known defects get
//! the verdicts and control outcomes they deserve.

use cpva::claim::*;
use proptest::prelude::*;

#[derive(Clone, Copy)]
enum Printed {
    Right,
    Wrong,
    NotFinite,
}

/// Reference `x^2` (by repeated addition); candidate `x * x` or a wrong
/// variant; one mutation `2 x^2` or a do-nothing mutation.
struct Toy {
    meta: Meta,
    printed: Printed,
    corrected_right: bool,
    mutation_changes: bool,
    tolerance: Tolerance,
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
        tolerance: Tolerance::roundoff(4),
    }
}

impl Check for Toy {
    type Case = u32;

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

    fn candidate(&self, x: &u32, form: Form) -> Result<Candidate, Undecided> {
        let x = f64::from(*x);
        let right = x * x;
        let v = match form {
            Form::Printed => match self.printed {
                Printed::Wrong => right + x,
                _ => right,
            },
            Form::Corrected => {
                if self.corrected_right {
                    right
                } else {
                    right - x
                }
            }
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
    });
    assert_eq!(run(&t).verdict, Verdict::HoldsNumerically);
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

/// A toy whose exact check reports given control outcomes for the same
/// mutation as the numeric check.
struct WithExact {
    inner: Toy,
    exact_control: ControlVerdict,
}

impl Check for WithExact {
    type Case = u32;

    fn meta(&self) -> &Meta {
        &self.inner.meta
    }
    fn cases(&self) -> BoxedStrategy<u32> {
        self.inner.cases()
    }
    fn reference(&self, x: &u32) -> Result<Reference, Undecided> {
        self.inner.reference(x)
    }
    fn candidate(&self, x: &u32, form: Form) -> Result<Candidate, Undecided> {
        self.inner.candidate(x, form)
    }
    fn tolerance(&self, x: &u32) -> Tolerance {
        self.inner.tolerance(x)
    }
    fn exact(&self) -> Option<exact::ExactReport> {
        let (affected, rejected) = match self.exact_control {
            ControlVerdict::Rejected => (3, 3),
            ControlVerdict::NotRejected => (3, 1),
            ControlVerdict::Inconclusive => (0, 0),
        };
        Some(exact::ExactReport {
            description: "toy".into(),
            instances: 3,
            printed_failures: 0,
            printed_counterexample: None,
            corrected_failures: 0,
            corrected_counterexample: None,
            controls: vec![ControlReport::from_counts(
                &MUTATIONS[0],
                affected,
                rejected,
            )],
            derivation: None,
            error: None,
        })
    }
}

#[test]
fn controls_are_judged_across_the_numeric_and_exact_checks() {
    let cfg = RunConfig::new(5, 8);
    // numeric inconclusive, exact rejected: the mutation is rejected
    let mut inner = toy(Printed::Right);
    inner.mutation_changes = false;
    let claim = WithExact {
        inner,
        exact_control: ControlVerdict::Rejected,
    };
    let r = Claim::run(&claim, &cfg);
    assert_eq!(r.verdict, Verdict::HoldsExactly);
    assert_eq!(
        r.control_verdicts(),
        vec![("double", ControlVerdict::Rejected)]
    );
    assert!(r.ok());
    // numeric rejected, exact lets it pass where it changes the value: not ok
    let claim = WithExact {
        inner: toy(Printed::Right),
        exact_control: ControlVerdict::NotRejected,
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
    let claim = WithExact {
        inner,
        exact_control: ControlVerdict::Inconclusive,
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
    struct Disagrees(Toy);
    impl Check for Disagrees {
        type Case = u32;
        fn meta(&self) -> &Meta {
            &self.0.meta
        }
        fn cases(&self) -> BoxedStrategy<u32> {
            self.0.cases()
        }
        fn reference(&self, x: &u32) -> Result<Reference, Undecided> {
            self.0.reference(x)
        }
        fn candidate(&self, x: &u32, form: Form) -> Result<Candidate, Undecided> {
            self.0.candidate(x, form)
        }
        fn tolerance(&self, x: &u32) -> Tolerance {
            self.0.tolerance(x)
        }
        fn exact(&self) -> Option<exact::ExactReport> {
            Some(exact::ExactReport {
                description: "toy".into(),
                instances: 2,
                printed_failures: 1,
                printed_counterexample: Some("N = 1: part 1: derived minus claimed = x".into()),
                corrected_failures: 0,
                corrected_counterexample: None,
                controls: vec![],
                derivation: None,
                error: None,
            })
        }
    }
    let r = Claim::run(&Disagrees(toy(Printed::Right)), &RunConfig::new(5, 8));
    assert_eq!(
        r.verdict,
        Verdict::Fails,
        "numeric holds, exact fails: {:?}",
        r.undecided
    );
}
