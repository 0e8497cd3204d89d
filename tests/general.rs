//! The proofs for every `N` and `j` (Eqs. (4), (5), (7)): series with
//! symbolic indices, nothing truncated, the cyclic-sum rule as a rewrite on
//! index sets. What the claims' checks rest on, shown to be able to fail.

use cpva::algebra::series::Regime;
use cpva::claim::exact::ExactReport;
use cpva::claim::{Check, ControlVerdict, Form, Verdict, exact_verdict};
use cpva::proofs::{s2::eq04, s2::eq05, s2::eq07};
use cpva::system::exact::general::{General, RangeRule, cross_check};
use cpva::system::exact::loads::Net;

fn general(exact: Option<ExactReport>) -> ExactReport {
    *exact
        .expect("exact check")
        .general
        .expect("a check for every N")
}

fn regimes(g: &ExactReport) -> Vec<&str> {
    g.outcomes.iter().map(|(l, _)| l.as_str()).collect()
}

/// The regimes where the printed form differs.
fn failing(g: &ExactReport) -> Vec<&str> {
    g.outcomes
        .iter()
        .filter(|(_, same)| !same)
        .map(|(l, _)| l.as_str())
        .collect()
}

#[test]
fn the_force_formulas_fail_in_every_regime_as_declared_and_the_torque_holds_for_every_n() {
    for (g, has_correction) in [
        (general(eq04::CLAIM.exact()), true),
        (general(eq05::CLAIM.exact()), true),
    ] {
        assert_eq!(g.error, None);
        // N = 2 is a regime of its own: there jN - 1 and (j - 1)N + 1 coincide
        assert_eq!(regimes(&g), ["N = 1", "N = 2", "N >= 3"]);
        assert_eq!(g.printed_failures, 3);
        assert_eq!(g.corrected_failures, 0);
        assert_eq!(g.declared_failures, 0);
        assert_eq!(exact_verdict(&g, has_correction), Verdict::Erratum);
        // the difference is the j = 0 term of the jN + 1 branch (order 1),
        // at N = 1 with half the steady term
        let (_, d) = &g.printed_differences[2];
        assert!(d.contains("P_{1}") && d.contains("N"), "{d}");
        let (_, d1) = &g.printed_differences[0];
        assert!(d1.contains("_{0}"), "{d1}");
    }
    let g = general(eq07::CLAIM.exact());
    assert_eq!(g.error, None);
    assert_eq!(regimes(&g), ["N >= 1"]);
    assert_eq!(g.printed_failures, 0);
    assert_eq!(exact_verdict(&g, false), Verdict::HoldsExactly);
}

#[test]
fn the_printed_range_is_the_rewrite_with_its_first_j_assumed_rather_than_derived() {
    // the paper's Eqs. (4)-(5) are what the rewrite gives when every kept
    // progression is taken to start at j = 1
    for (which, printed) in [
        (
            Net::Fx,
            (|r| eq04::general(r, Form::Printed)) as fn(Regime) -> Result<_, _>,
        ),
        (Net::Fy, |r| eq05::general(r, Form::Printed)),
    ] {
        let g = General::new(which);
        for r in [Regime::Exactly(2), Regime::AtLeast(3)] {
            let assumed = g.net(r, RangeRule::AssumedFromOne).unwrap();
            let derived = g.net(r, RangeRule::Ceiling).unwrap();
            let printed = printed(r).unwrap();
            assert!(assumed.minus(&printed).unwrap().is_zero().unwrap(), "{r:?}");
            assert!(!derived.minus(&printed).unwrap().is_zero().unwrap());
        }
        // at N = 1 the printed forms also drop the steady term, which the
        // rewrite keeps whatever its first j
        let r = Regime::Exactly(1);
        let assumed = g.net(r, RangeRule::AssumedFromOne).unwrap();
        assert!(
            !assumed
                .minus(&printed(r).unwrap())
                .unwrap()
                .is_zero()
                .unwrap()
        );
    }
}

#[test]
fn a_declared_difference_that_leaves_out_the_steady_half_at_n_1_fails_the_claim() {
    use cpva::algebra::series::Series;
    fn without_steady(r: Regime) -> Result<Series, String> {
        let mut d = eq04::general_declared(r)?;
        d.families.retain(|f| f.alpha != 0);
        Ok(d)
    }
    let meta = Check::meta(&eq04::CLAIM);
    let g = cpva::proofs::s2::common::general_check(
        meta,
        Net::Fx,
        eq04::general,
        eq04::symbolic,
        Some(without_steady),
    );
    assert_eq!(g.error, None);
    assert_eq!(g.declared_failures, 1, "{:?}", g.declared_counterexample);
    assert!(
        g.declared_counterexample
            .as_deref()
            .unwrap_or("")
            .starts_with("N = 1")
    );
    assert_eq!(exact_verdict(&g, true), Verdict::Fails);
}

#[test]
fn every_off_by_one_in_an_index_range_is_rejected_in_every_regime_it_changes() {
    for (g, ids) in [
        (general(eq04::CLAIM.exact()), &["minus-from-two"][..]),
        (general(eq05::CLAIM.exact()), &["minus-from-two"][..]),
        (
            general(eq07::CLAIM.exact()),
            &["from-j-zero", "from-j-two"][..],
        ),
    ] {
        for id in ids {
            let c = g.controls.iter().find(|c| c.id == *id).expect("declared");
            assert_eq!(c.verdict, ControlVerdict::Rejected, "{id}");
        }
        assert!(
            g.controls
                .iter()
                .all(|c| c.verdict == ControlVerdict::Rejected),
            "{:?}",
            g.controls
        );
    }
}

#[test]
fn every_regime_taken_at_each_n_up_to_64_is_the_concrete_derivation() {
    for which in [Net::Fx, Net::Fy, Net::Torque] {
        let g = General::new(which);
        let checked: usize = Regime::split(g.threshold.max(3))
            .into_iter()
            .map(|r| cross_check(which, &g.net(r, RangeRule::Ceiling).unwrap(), 64).unwrap())
            .sum();
        assert_eq!(checked, 64, "{which:?}");
    }
}

#[test]
fn a_rewrite_with_an_off_by_one_in_its_first_j_fails_the_cross_check() {
    for rule in [RangeRule::PlantedFloor, RangeRule::AssumedFromOne] {
        for which in [Net::Fx, Net::Fy] {
            let g = General::new(which);
            let errors: Vec<String> = Regime::split(g.threshold.max(3))
                .into_iter()
                .filter_map(|r| cross_check(which, &g.net(r, rule).unwrap(), 64).err())
                .collect();
            assert!(!errors.is_empty(), "{rule:?} {which:?}");
            assert!(
                errors.iter().all(|e| e.contains("N = ")),
                "names the N: {errors:?}"
            );
        }
    }
}

#[test]
fn a_regime_too_wide_to_decide_is_an_error_not_a_verdict() {
    // N >= 2 cannot tell jN - 1 from jN + 1 (they coincide at N = 2)
    let g = General::new(Net::Fx);
    let s = g.net(Regime::AtLeast(2), RangeRule::Ceiling).unwrap();
    assert!(s.canonical().is_err());
    assert_eq!(s.threshold(), 3);
    // the rewrite itself cannot decide N | 1 for N >= 1
    assert!(g.net(Regime::AtLeast(1), RangeRule::Ceiling).is_err());
}

// ---- §3: the harmonic balance for every N and j ----

use cpva::algebra::balance::Balance;
use cpva::claim::Claim;
use cpva::proofs::{s3::eq17, s3::eq18, s3::eq22, s3::eq23};
use cpva::system::exact::general::absorber_substituted;

fn general_of(claim: &dyn Claim) -> ExactReport {
    general(claim.exact_report())
}

#[test]
fn eq18_holds_for_every_n_from_3_and_fails_at_1_and_2_as_declared() {
    let g = general_of(&eq18::CLAIM);
    assert_eq!(g.error, None);
    assert_eq!(regimes(&g), ["N = 1", "N = 2", "N >= 3"]);
    assert_eq!(failing(&g), ["N = 1", "N = 2"]);
    assert_eq!((g.corrected_failures, g.declared_failures), (0, 0));
    assert!(
        g.controls
            .iter()
            .all(|c| c.verdict == ControlVerdict::Rejected)
    );
    assert!(g.controls.iter().any(|c| c.id == "from-j-two"));
}

#[test]
fn eq22_and_eq23_hold_for_every_n_and_j() {
    for claim in [&eq22::CLAIM as &dyn Claim, &eq23::CLAIM] {
        let g = general_of(claim);
        assert_eq!(g.error, None);
        assert_eq!(regimes(&g), ["N >= 1"]);
        assert_eq!(g.printed_failures, 0);
        assert_eq!(exact_verdict(&g, false), Verdict::HoldsExactly);
        assert!(
            g.controls
                .iter()
                .all(|c| c.verdict == ControlVerdict::Rejected)
        );
    }
}

#[test]
fn the_part_at_jn_minus_1_holds_the_other_family_exactly_where_orders_coincide() {
    let letters = |b: &Balance| -> Vec<&str> {
        let mut v: Vec<&str> = b.waves.iter().map(|w| w.letter).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    for (r, with_b) in [
        (Regime::Exactly(1), true),
        (Regime::Exactly(2), true),
        (Regime::Exactly(3), false),
        (Regime::AtLeast(3), false),
    ] {
        let part = absorber_substituted(r, false).unwrap().slice(-1).unwrap();
        let l = letters(&part);
        assert_eq!(l.contains(&"B") || l.contains(&"D"), with_b, "{r:?}: {l:?}");
        assert!(l.contains(&"A") && l.contains(&"C"), "{r:?}: {l:?}");
    }
    // N >= 2 cannot decide it
    assert!(
        absorber_substituted(Regime::AtLeast(2), false)
            .unwrap()
            .canonical()
            .is_err()
    );
}

#[test]
fn eq17_is_the_same_equation_at_every_order_for_n_from_3_and_not_at_1_and_2() {
    let g = general_of(&eq17::CLAIM);
    assert_eq!(g.error, None);
    assert_eq!(regimes(&g), ["N = 1", "N = 2", "N >= 3"]);
    assert_eq!(failing(&g), ["N = 1", "N = 2"]);
    // the corrected identity holds everywhere, and the controls are
    // rejected where the base form says something
    assert_eq!((g.corrected_failures, g.declared_failures), (0, 0));
    assert!(
        g.controls
            .iter()
            .all(|c| c.verdict == ControlVerdict::Rejected)
    );
    let (_, d) = &g.printed_differences[1];
    assert!(
        d.contains("not proportional") && d.contains("2j + 1"),
        "{d}"
    );
}

#[test]
fn the_section_3_cross_check_rejects_a_form_that_differs_from_its_concrete_twin() {
    use cpva::algebra::Poly;
    use cpva::algebra::balance::{Wave, j_symbol};
    use cpva::algebra::series::big_n;
    use cpva::proofs::s3::general::{BalanceCheck, Part, general_balance_check};
    use cpva::system::exact::absorber::{amp, int, l_plus_r, n2, omega2, sin_tb};
    // Eq. (23) cross-multiplied, with its order off by one in the general
    // form only (jN + 1 in place of jN)
    fn shifted(r: Regime, _: Form<eq23::Mutant>) -> Result<Vec<Option<Part>>, String> {
        let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
        let w2 = -&omega2();
        let waves = [
            Wave::real("E", &(&(&w2 * &l_plus_r()) * &(&jn * &jn)), 1, 0, true),
            Wave::real("H", &-&(&w2 * &(&n2() - &(&jn * &jn))), 1, 0, true),
        ]
        .concat();
        Ok(vec![Some(Part::Identity(Balance::new(r, waves)))])
    }
    fn concrete(n: i64, _: Form<eq23::Mutant>) -> Vec<Option<cpva::algebra::Trig>> {
        let mut out = cpva::algebra::Trig::zero();
        for j in 1..=2 {
            let jn = j * n;
            let rel = &(&(&l_plus_r() * &int(jn * jn)) * &amp("E", j))
                - &(&(&n2() - &int(jn * jn)) * &amp("H", j));
            out += &sin_tb(jn, 0).scale(&(&-&omega2() * &rel));
        }
        vec![Some(out)]
    }
    let meta = eq23::CLAIM.meta;
    let g = general_balance_check(
        meta,
        "planted",
        &BalanceCheck {
            rotation: true,
            slices: Some(&[0]),
            as_equation: false,
            harmonics: 2,
            closed: shifted,
            concrete,
            declared: None,
        },
    );
    let e = g.error.clone().expect("the cross-check fails");
    assert!(e.contains("differs from the concrete one"), "{e}");
    assert_eq!(exact_verdict(&g, false), Verdict::Undecided);
}
