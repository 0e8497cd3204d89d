//! The catalogue under proptest: every claim, at a pinned seed, with its
//! negative controls; the verdict's form again as a shrinking property; and
//! the stored counterexamples of the errata.
//!
//! `PROPTEST_CASES` overrides the number of cases (default 64).

use cpva::claim::{ControlVerdict, RunConfig, Verdict};
use cpva::proofs;

/// The tests' pinned seed (not the binary's default, so that both are run).
const SEED: u64 = 0x5eed_2013;

fn config() -> RunConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(64);
    RunConfig::new(SEED, cases)
}

fn check_claim(id: &str) {
    let claim = proofs::find(id).unwrap_or_else(|| panic!("{id} is not in the catalogue"));
    let report = claim.run(&config());
    assert!(
        report.verdict.acceptable(),
        "{id}: verdict {} ({:?}; counterexample {:?})",
        report.verdict,
        report.undecided,
        report.counterexample
    );
    assert!(
        report.all_controls().next().is_some(),
        "{id} has no negative control"
    );
    for (control, verdict) in report.control_verdicts() {
        assert_eq!(
            verdict,
            ControlVerdict::Rejected,
            "{id}: negative control {control} is {verdict} ({:?})",
            report
                .all_controls()
                .filter(|c| c.id == control)
                .collect::<Vec<_>>()
        );
    }
    // every declared mutation reached (rejected above, so it changed the
    // value somewhere) and told apart from every other one
    assert!(
        report.indistinct_controls.is_empty(),
        "{id}: mutations no case tells apart: {:?}",
        report.indistinct_controls
    );
    // The same claim as a proptest property, from another seed, with
    // shrinking of any failure.
    let other = RunConfig {
        seed: SEED + 1,
        ..config()
    };
    if let Err(e) = claim.property(&other) {
        panic!("{id}: {e}");
    }
}

macro_rules! claim_tests {
    ($($name:ident => $id:literal),* $(,)?) => {
        $(#[test] fn $name() { check_claim($id); })*

        #[test]
        fn every_catalogue_claim_has_a_test_here() {
            let tested = [$($id),*];
            for id in proofs::ids() {
                assert!(tested.contains(&id), "claim {id} has no test in tests/catalogue.rs");
            }
            assert_eq!(tested.len(), proofs::ids().len());
        }
    };
}

claim_tests! {
    s2_cyclic_sums => "s2-cyclic-sums",
    eq01 => "eq01",
    s2_r2_sign => "s2-r2-sign",
    eq02 => "eq02",
    s2_spacing_sentence => "s2-spacing-sentence",
    eq03 => "eq03",
    eq04 => "eq04",
    eq05 => "eq05",
    s2_force_orders => "s2-force-orders",
    s2_equal_amplitudes => "s2-equal-amplitudes",
    s2_force_phase => "s2-force-phase",
    eq06 => "eq06",
    eq07 => "eq07",
    s2_torque_orders => "s2-torque-orders",
    s2_dimensions => "s2-dimensions",
    eq08 => "eq08",
    s3_matrix_structure => "s3-matrix-structure",
    eq10 => "eq10",
    eq11 => "eq11",
    eq12 => "eq12",
    eq12_eigenproblem => "eq12-eigenproblem",
    s3_orthogonality => "s3-orthogonality",
    eq13 => "eq13",
    s3_rigid_body_mode => "s3-rigid-body-mode",
    s3_mode_types => "s3-mode-types",
    s3_mode_shapes => "s3-mode-shapes",
    s3_whirl_excitation => "s3-whirl-excitation",
    s3_mode_excitation => "s3-mode-excitation",
    s3_translation_orders => "s3-translation-orders",
    eq16 => "eq16",
    eq17 => "eq17",
    s3_projection_phase => "s3-projection-phase",
    s3_absorber_phase => "s3-absorber-phase",
    eq18 => "eq18",
    eq18_shared_orders => "eq18-shared-orders",
    s3_amplitudes_on_model => "s3-amplitudes-on-model",
    s3_translation_tuning => "s3-translation-tuning",
    s3_single_group => "s3-single-group",
    s3_higher_harmonic => "s3-higher-harmonic",
    eq20 => "eq20",
    eq21 => "eq21",
    s3_secular_in_time => "s3-secular-in-time",
    eq22 => "eq22",
    eq23 => "eq23",
    s3_rotation_tuning => "s3-rotation-tuning",
    s3_near_tuning => "s3-near-tuning",
    s3_classical_agreement => "s3-classical-agreement",
    s3_classical_modes => "s3-classical-modes",
    s3_dimensions => "s3-dimensions",
    s4_torque_coefficients => "s4-torque-coefficients",
    s4_unity_tuning => "s4-unity-tuning",
    s4_general_forces => "s4-general-forces",
    s4_detuning_amplitude => "s4-detuning-amplitude",
    s4_three_groups => "s4-three-groups",
    s4_compromise_tuning => "s4-compromise-tuning",
    s4_spillover => "s4-spillover",
    s4_no_interference => "s4-no-interference",
    s4_speed_independence => "s4-speed-independence",
    x_conservation => "x-conservation",
    x_damping => "x-damping",
    x_mode_counts => "x-mode-counts",
    x_uneven_types => "x-uneven-types",
    x_dissimilar_loads => "x-dissimilar-loads",
    x_offset_modes => "x-offset-modes",
    x_mode_purity => "x-mode-purity",
    x_rotational_orders => "x-rotational-orders",
    x_order_one => "x-order-one",
    x_mistuning => "x-mistuning",
    x_imbalance => "x-imbalance",
    x_damped_limit => "x-damped-limit",
    x_damped_modes => "x-damped-modes",
    x_time_domain => "x-time-domain",
    x_drive_drift => "x-drive-drift",
    x_circular_detuning => "x-circular-detuning",
    x_large_amplitude => "x-large-amplitude",
}

#[test]
fn ids_are_unique_and_follow_the_paper() {
    let ids = proofs::ids();
    let mut sorted = ids.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), ids.len(), "duplicate claim ids");
    for id in ids {
        let ok = id.starts_with("x-")
            || (id.starts_with("eq") && id[2..4].chars().all(|c| c.is_ascii_digit()))
            || (id.starts_with('s')
                && id[1..].starts_with(|c: char| c.is_ascii_digit())
                && id.contains('-'));
        assert!(ok, "claim id {id} follows neither eqNN, sN-word nor x-word");
    }
}

/// An erratum must be shown whatever the seed: the stored counterexample
/// alone (or the exact check, which needs no cases) makes the printed form
/// fail and the corrected form hold.
#[test]
fn errata_are_shown_by_their_stored_counterexample_alone() {
    let alone = RunConfig::new(0, 0);
    let mut errata = 0;
    for claim in proofs::catalogue() {
        let meta = claim.meta();
        let report = claim.run(&alone);
        if meta.correction.is_some() {
            errata += 1;
            assert_eq!(
                report.verdict,
                Verdict::Erratum,
                "{}: {:?}",
                meta.id,
                report.undecided
            );
            let e = report.erratum.expect("an erratum report");
            let exact_failures = report.exact.as_ref().map_or(0, |x| x.printed_failures);
            assert!(
                e.printed_failures == 1 || exact_failures > 0,
                "{}: the erratum rests on neither a stored case nor an exact check",
                meta.id
            );
            assert!(e.counterexample.is_some() || e.exact_counterexample.is_some());
        } else {
            assert!(report.erratum.is_none());
        }
    }
    assert!(errata > 0);
}

#[test]
fn the_same_seed_gives_the_same_report() {
    let claim = proofs::find("eq04").unwrap();
    let cfg = RunConfig::new(7, 8);
    let a = serde_json::to_string(&claim.run(&cfg)).unwrap();
    let b = serde_json::to_string(&claim.run(&cfg)).unwrap();
    assert_eq!(a, b);
    let c = serde_json::to_string(&claim.run(&RunConfig::new(8, 8))).unwrap();
    assert_ne!(a, c, "a different seed should draw different cases");
}

/// The cyclic-sum erratum states exactly where the printed sentences fail:
/// at N = 1, i = 1 and nowhere else. The printed form is run over many
/// cases, and over every small (N, i), against the direct sums; a slip in
/// the printed branch (a failure anywhere else, or none at N = 1) fails
/// this test.
#[test]
fn the_cyclic_sum_erratum_fails_exactly_at_n_1_i_1() {
    use cpva::claim::{Check, Form, compare};
    use cpva::proofs::s2::cyclic_sums::{CLAIM, CyclicCase};
    let fails = |c: &CyclicCase| {
        let reference = CLAIM.reference(c).unwrap();
        let printed = CLAIM.candidate(c, Form::Printed).unwrap();
        !compare(&reference, &printed, CLAIM.tolerance(c))
            .unwrap()
            .passes()
    };
    for n in 1u64..=12 {
        for i in -40i64..=40 {
            let c = CyclicCase { n, i };
            assert_eq!(fails(&c), n == 1 && i == 1, "N = {n}, i = {i}");
        }
    }
    for (_, c) in cpva::claim::indexed_cases(&CLAIM, &RunConfig::new(SEED, 512)) {
        assert_eq!(fails(&c), c.n == 1 && c.i == 1, "{c:?}");
    }
}

#[test]
fn eq18_at_a_shared_order_holds_exactly_where_sin_2_beta_is_not_zero() {
    use cpva::algebra::Sym;
    use std::collections::HashMap;
    use std::f64::consts::PI;
    for n in [1, 2] {
        let dets = proofs::s3::eq18_shared_orders::determinants(n);
        assert!(!dets.is_empty(), "N = {n} has shared orders");
        for d in &dets {
            let at = |beta: f64| {
                let values =
                    HashMap::from([(Sym::new(r"\beta"), beta), (Sym::new(r"\Omega"), 3.0)]);
                let (re, im) = d.eval(&values).expect("only beta and Omega");
                assert!(im.abs() < 1e-9, "the determinant is real");
                re
            };
            // sin 2 beta = 0: one relation between the two brackets
            for beta in [0.0, PI / 2.0, PI, 1.5 * PI] {
                assert!(
                    at(beta).abs() < 1e-6,
                    "N = {n}, beta = {beta}: {}",
                    at(beta)
                );
            }
            // elsewhere two independent relations: (18a) and (18b) follow
            for beta in [PI / 4.0, 1.0, 2.0, -0.3] {
                assert!(at(beta).abs() > 1.0, "N = {n}, beta = {beta}: {}", at(beta));
            }
        }
    }
}

#[test]
fn the_free_integration_is_decided_on_the_seeds_that_once_left_it_undecided() {
    // seeds 3, 16 and 19 once drew layouts on which the negative control
    // (the equations without velocity terms) could not be integrated, which
    // left the claim undecided; now the claim is decided on the real
    // equations, and the control is judged on the cases it can be computed on
    let claim = proofs::find("x-conservation").expect("in the catalogue");
    let mut not_computable = 0;
    for seed in [3, 16, 19] {
        let r = claim.run(&RunConfig::new(seed, cpva::claim::DEFAULT_CASES));
        assert_eq!(
            r.verdict,
            Verdict::HoldsNumerically,
            "seed {seed}: {:?}",
            r.undecided
        );
        assert!(r.ok(), "seed {seed}");
        not_computable += r.controls[0].undecided;
    }
    assert!(
        not_computable > 0,
        "the mutant blows up on some of these cases"
    );
}
