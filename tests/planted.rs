//! An erratum cannot be faked: a slip planted only in the printed branch of
//! an erratum claim (a plausible mis-encoding of the printed equation, or a
//! printed form quietly repaired) must turn its verdict from `erratum` into
//! `fails`, because the printed form then differs from the truth otherwise
//! than the correction declares.
//!
//! Each test wraps a catalogue claim, replaces its printed candidate (and,
//! where the claim has one, its printed exact form) by the planted one, and
//! runs the claim's own reference, correction and declaration unchanged.

use cpva::algebra::Trig;
use cpva::claim::exact::ExactReport;
use cpva::claim::*;
use cpva::proofs;
use proptest::strategy::BoxedStrategy;

/// A catalogue claim whose printed candidate went through `slip`.
struct Planted<C: Check + 'static> {
    inner: &'static C,
    slip: fn(&C::Case, Candidate) -> Candidate,
    exact: Option<fn() -> ExactReport>,
}

impl<C: Check + 'static> Check for Planted<C> {
    type Case = C::Case;
    type Mutant = C::Mutant;
    fn meta(&self) -> &Meta {
        self.inner.meta()
    }
    fn cases(&self) -> BoxedStrategy<C::Case> {
        self.inner.cases()
    }
    fn counterexample(&self) -> Option<C::Case> {
        self.inner.counterexample()
    }
    fn reference(&self, case: &C::Case) -> Result<Reference, Undecided> {
        self.inner.reference(case)
    }
    fn candidate(&self, case: &C::Case, form: Form<C::Mutant>) -> Result<Candidate, Undecided> {
        let c = self.inner.candidate(case, form)?;
        Ok(if form == Form::Printed {
            (self.slip)(case, c)
        } else {
            c
        })
    }
    fn declared(&self, case: &C::Case) -> Result<Declared<f64>, Undecided> {
        self.inner.declared(case)
    }
    fn tolerance(&self, case: &C::Case) -> Tolerance {
        self.inner.tolerance(case)
    }
    fn has_exact(&self) -> bool {
        self.exact.is_some()
    }
    fn exact(&self) -> Option<ExactReport> {
        self.exact.map(|f| f())
    }
    fn component(&self, case: &C::Case, index: usize) -> String {
        self.inner.component(case, index)
    }
}

fn config() -> RunConfig {
    RunConfig::new(DEFAULT_SEED, 32)
}

/// Without a slip the wrapper changes nothing: the claim is an erratum.
fn unplanted<C: Check + 'static>(inner: &'static C) -> Planted<C> {
    Planted {
        inner,
        slip: |_, c| c,
        exact: None,
    }
}

fn assert_fails<C: Check + 'static>(planted: &Planted<C>, what: &str) {
    let r = Claim::run(planted, &config());
    assert_eq!(
        r.verdict,
        Verdict::Fails,
        "{} with {what}: {:?}",
        r.id,
        r.undecided
    );
    assert!(r.erratum.is_none());
}

#[test]
fn the_wrapper_alone_leaves_every_erratum_an_erratum() {
    let cfg = config();
    for r in [
        Claim::run(&unplanted(&proofs::s2::eq04::CLAIM), &cfg),
        Claim::run(&unplanted(&proofs::s2::cyclic_sums::CLAIM), &cfg),
        Claim::run(&unplanted(&proofs::s3::eq16::CLAIM), &cfg),
        Claim::run(&unplanted(&proofs::s2::force_phase::CLAIM), &cfg),
        Claim::run(&unplanted(&proofs::s2::eq03::CLAIM), &cfg),
        Claim::run(&unplanted(&proofs::s2::equal_amplitudes::CLAIM), &cfg),
    ] {
        assert_eq!(r.verdict, Verdict::Erratum, "{}", r.id);
        assert!(r.erratum.expect("erratum").difference_cases > 0);
    }
}

/// Eq. (4) with its `jN - 1` terms placed at order `jN` in the printed
/// branch only: the slip of the issue that found the gap.
fn eq04_printed_at_order_jn(case: &cpva::system::strategy::LoadCase, _: Candidate) -> Candidate {
    use proofs::s2::common::{ForceForm, closed_form_spectrum};
    let l = &case.loads;
    let settings = ForceForm {
        minus_shift: 0,
        ..ForceForm::printed(l.n)
    };
    let spectrum = closed_form_spectrum(
        l,
        settings,
        |(p, q, s, t)| (p - t, q + s),
        |(p, q, s, t)| (p + t, q - s),
    );
    Candidate::all(spectrum.interleaved(), l.force_scale())
}

fn eq04_exact_at_order_jn() -> ExactReport {
    use proofs::s2::eq04;
    fn planted(n: u64, form: Form<eq04::Mutant>) -> Trig {
        use proofs::s2::common::ForceForm;
        if form != Form::Printed {
            return eq04::symbolic(n, form);
        }
        let settings = ForceForm {
            minus_shift: 0,
            ..ForceForm::printed(n as u32)
        };
        proofs::s2::common::closed_form(
            n,
            eq04::truncation(n),
            settings,
            |(p, q, s, t)| (&p - &t, &q + &s),
            |(p, q, s, t)| (&p + &t, &q - &s),
        )
    }
    proofs::s2::common::exact_closed_form(
        Check::meta(&eq04::CLAIM),
        cpva::system::exact::loads::Net::Fx,
        planted,
        Some(eq04::declared),
    )
}

#[test]
fn eq04_with_the_printed_minus_branch_at_order_jn_fails_numerically_and_exactly() {
    assert_fails(
        &Planted {
            inner: &proofs::s2::eq04::CLAIM,
            slip: eq04_printed_at_order_jn,
            exact: None,
        },
        "the jN - 1 terms at order jN (numeric)",
    );
    let exact = eq04_exact_at_order_jn();
    assert!(exact.declared_failures > 0, "{exact:?}");
    assert_eq!(exact_verdict(&exact, true), Verdict::Fails);
    assert_fails(
        &Planted {
            inner: &proofs::s2::eq04::CLAIM,
            slip: |_, c| c,
            exact: Some(eq04_exact_at_order_jn),
        },
        "the jN - 1 terms at order jN (exact)",
    );
}

#[test]
fn the_cyclic_sum_sentence_with_a_sine_sum_of_n_fails() {
    // the third sentence read as giving N for both sums at i = jN
    assert_fails(
        &Planted {
            inner: &proofs::s2::cyclic_sums::CLAIM,
            slip: |case, mut c| {
                if case.i != 1 && case.i.rem_euclid(case.n as i64) == 0 {
                    c.values[1] = Some(case.n as f64);
                }
                c
            },
            exact: None,
        },
        "a sine sum of N at multiples of N",
    );
}

#[test]
fn eq16_with_the_printed_coriolis_terms_halved_fails() {
    assert_fails(
        &Planted {
            inner: &proofs::s3::eq16::CLAIM,
            slip: |_, mut c| {
                for k in [4, 5] {
                    c.values[k] = c.values[k].map(|v| v / 2.0);
                }
                c
            },
            exact: None,
        },
        "the Coriolis terms without their factor 2",
    );
}

#[test]
fn a_printed_form_repaired_in_place_fails() {
    // the phase sentence read under the workbench's convention: the printed
    // form then agrees with the truth, which is not what the paper prints
    assert_fails(
        &Planted {
            inner: &proofs::s2::force_phase::CLAIM,
            slip: |_, mut c| {
                for v in c.values.iter_mut().flatten() {
                    *v = -*v;
                }
                c
            },
            exact: None,
        },
        "the phase sentence repaired",
    );
    // Eq. (3) with the steady P_0 of N = 1 put back into the printed line
    assert_fails(
        &Planted {
            inner: &proofs::s2::eq03::CLAIM,
            slip: |case, mut c| {
                if case.loads.n == 1 {
                    let last = c.values.len() - 1;
                    for k in [0, last] {
                        c.values[k] = c.values[k].map(|v| v + case.loads.p[0]);
                    }
                }
                c
            },
            exact: None,
        },
        "the constant terms restored",
    );
    // equal amplitudes with the shared orders left out of the printed form
    assert_fails(
        &Planted {
            inner: &proofs::s2::equal_amplitudes::CLAIM,
            slip: |case, mut c| {
                use proofs::s2::common::{Branch, branch};
                for (k, v) in c.values.iter_mut().enumerate() {
                    if branch(k + 1, case.loads.n, 0) == Branch::Both {
                        *v = None;
                    }
                }
                c
            },
            exact: None,
        },
        "the shared orders left out",
    );
}

// Slips planted in the detectors themselves: a categorical claim must
// fail when what decides its category is broken, not only when its
// candidate is.

fn assert_detector_slip_fails(claim: &dyn Claim, what: &str) {
    let r = claim.run(&config());
    assert_eq!(
        r.verdict,
        Verdict::Fails,
        "{} with {what}: {:?}",
        r.id,
        r.undecided
    );
}

/// Without a slip the detector as data is the census as built.
#[test]
fn the_standard_detector_leaves_the_mode_types_holding() {
    use cpva::modal::classify::Detector;
    use proofs::s3::mode_types::ModeTypes;
    static STANDARD: ModeTypes = ModeTypes::with_detector(Detector::STANDARD);
    let r = STANDARD.run(&config());
    assert_eq!(r.verdict, Verdict::HoldsNumerically, "{:?}", r.undecided);
}

/// The joint rank of a cluster's rotor part replaced by the sum of the
/// separate ranks of translation and rotation: no mode can be counted
/// mixed, and the twin shows it.
#[test]
fn mode_types_with_the_joint_rank_replaced_by_the_sum_fail() {
    use cpva::modal::classify::Detector;
    use proofs::s3::mode_types::ModeTypes;
    static SLIPPED: ModeTypes = ModeTypes::with_detector(Detector {
        joint_rank: false,
        ..Detector::STANDARD
    });
    assert_detector_slip_fails(&SLIPPED, "the joint rank replaced by the sum");
}

/// The absent threshold raised a millionfold: the twin's mixed parts
/// (about the mistuning, a part in ten thousand) are taken for round-off.
#[test]
fn mode_types_with_the_absent_threshold_raised_a_millionfold_fail() {
    use cpva::modal::classify::Detector;
    use proofs::s3::mode_types::ModeTypes;
    static SLIPPED: ModeTypes = ModeTypes::with_detector(Detector {
        absent_factor: 1e6,
        ..Detector::STANDARD
    });
    assert_detector_slip_fails(&SLIPPED, "the absent threshold raised a millionfold");
}

/// s4-compromise-tuning's law with its coupling term `t` scaled by a
/// factor in every form but the printed one (which states no law).
struct ScaledCoupling(f64);

impl Check for ScaledCoupling {
    type Case = proofs::s4::compromise_tuning::CompromiseCase;
    type Mutant = proofs::s4::compromise_tuning::Mutant;
    fn meta(&self) -> &Meta {
        Check::meta(&proofs::s4::compromise_tuning::CLAIM)
    }
    fn cases(&self) -> BoxedStrategy<Self::Case> {
        proofs::s4::compromise_tuning::CLAIM.cases()
    }
    fn counterexample(&self) -> Option<Self::Case> {
        proofs::s4::compromise_tuning::CLAIM.counterexample()
    }
    fn reference(&self, case: &Self::Case) -> Result<Reference, Undecided> {
        proofs::s4::compromise_tuning::CLAIM.reference(case)
    }
    fn candidate(
        &self,
        case: &Self::Case,
        form: Form<Self::Mutant>,
    ) -> Result<Candidate, Undecided> {
        if form == Form::Printed {
            return proofs::s4::compromise_tuning::CLAIM.candidate(case, form);
        }
        let t = case.coupling(form).map(|t| self.0 * t);
        Ok(proofs::s4::compromise_tuning::law_candidate(t, form))
    }
    fn declared(&self, case: &Self::Case) -> Result<Declared<f64>, Undecided> {
        proofs::s4::compromise_tuning::CLAIM.declared(case)
    }
    fn tolerance(&self, case: &Self::Case) -> Tolerance {
        proofs::s4::compromise_tuning::CLAIM.tolerance(case)
    }
}

/// Scaling the law's coupling term by 0.4 or 1.8 changed no category on
/// the drawn cases; the law's value is compared, so the slip fails. By a
/// factor of 1 the wrapper leaves the claim an erratum.
#[test]
fn the_compromise_law_with_its_coupling_scaled_fails() {
    let r = ScaledCoupling(1.0).run(&config());
    assert_eq!(r.verdict, Verdict::Erratum, "{:?}", r.undecided);
    for factor in [0.4, 0.9, 1.1, 1.8] {
        let r = ScaledCoupling(factor).run(&config());
        assert_eq!(
            r.verdict,
            Verdict::Fails,
            "t scaled by {factor}: {:?}",
            r.undecided
        );
    }
}

// A computation that reaches nothing: the claim's reference with every
// value zero. A claim whose candidate stated only zeros held on it (the
// mode-excitation sentences did before they stated the excitation itself
// as a value); a claim that says what is excited must fail.

struct ReachesNothing<C: Check + 'static>(&'static C);

impl<C: Check + 'static> Check for ReachesNothing<C> {
    type Case = C::Case;
    type Mutant = C::Mutant;
    fn meta(&self) -> &Meta {
        self.0.meta()
    }
    fn cases(&self) -> BoxedStrategy<C::Case> {
        self.0.cases()
    }
    fn counterexample(&self) -> Option<C::Case> {
        self.0.counterexample()
    }
    fn reference(&self, case: &C::Case) -> Result<Reference, Undecided> {
        let r = self.0.reference(case)?;
        Ok(Reference {
            values: vec![0.0; r.values.len()],
            scale: r.scale,
        })
    }
    fn candidate(&self, case: &C::Case, form: Form<C::Mutant>) -> Result<Candidate, Undecided> {
        self.0.candidate(case, form)
    }
    fn declared(&self, case: &C::Case) -> Result<Declared<f64>, Undecided> {
        self.0.declared(case)
    }
    fn tolerance(&self, case: &C::Case) -> Tolerance {
        self.0.tolerance(case)
    }
    fn component(&self, case: &C::Case, index: usize) -> String {
        self.0.component(case, index)
    }
}

#[test]
fn the_excitation_claims_fail_on_a_forcing_that_reaches_nothing() {
    let claims: [Box<dyn Claim>; 2] = [
        Box::new(ReachesNothing(&proofs::s3::mode_excitation::CLAIM)),
        Box::new(ReachesNothing(&proofs::s3::whirl_excitation::CLAIM)),
    ];
    for claim in &claims {
        assert_detector_slip_fails(claim.as_ref(), "a reference of zeros");
    }
}
