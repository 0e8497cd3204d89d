//! The steady-state solver against a dense solve of the whole `Z`, at
//! exact tuning, in the damped limit, and at true resonances.

use cpva::response::{Harmonic, Plant, ResponseError};
use cpva::system::strategy::arb_balanced_system;
use cpva::system::{Linear, System, SystemBuilder};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64 as C64;
use proptest::prelude::*;

/// `Z(n Omega)` assembled entry by entry from the matrices of Eq. (8).
fn dense(system: &System, order: f64) -> DMatrix<C64> {
    let l = Linear::of(system);
    let omega = system.rotor.speed;
    let w = order * omega;
    let k = l.stiffness(omega) + &l.H * omega;
    let c = &l.G * omega + &l.D;
    DMatrix::from_fn(l.M.nrows(), l.M.ncols(), |i, j| {
        C64::new(k[(i, j)] - w * w * l.M[(i, j)], w * c[(i, j)])
    })
}

fn forcing(order: f64, fx: (f64, f64), fy: (f64, f64), t: (f64, f64)) -> Harmonic {
    Harmonic {
        order,
        fx: C64::new(fx.0, fx.1),
        fy: C64::new(fy.0, fy.1),
        torque: C64::new(t.0, t.1),
    }
}

/// The residual `|Z q - F|` of a response, relative to `|Z| |q| + |F|`.
fn residual(system: &System, h: &Harmonic, rotor: &[C64; 3], absorbers: &[C64]) -> f64 {
    let z = dense(system, h.order);
    let mut q = vec![rotor[0], rotor[1], rotor[2]];
    q.extend_from_slice(absorbers);
    let q = DVector::from_vec(q);
    let mut f = DVector::zeros(q.len());
    f[0] = h.fx;
    f[1] = h.fy;
    f[2] = h.torque;
    (&z * &q - &f).norm() / (z.norm() * q.norm() + f.norm())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Off tuning, the Schur complement agrees with an LU solve of the
    /// whole dynamic stiffness.
    #[test]
    fn agrees_with_the_dense_solve(
        system in arb_balanced_system(),
        order in 0.3f64..9.0,
        f in prop::array::uniform6(-1.0f64..1.0),
    ) {
        let h = forcing(order, (f[0], f[1]), (f[2], f[3]), (f[4], f[5]));
        let plant = Plant::of(&system).unwrap();
        let Ok(steady) = plant.steady(&h) else { return Ok(()) };
        let z = dense(&system, order);
        let mut rhs = DVector::zeros(z.nrows());
        rhs[0] = h.fx;
        rhs[1] = h.fy;
        rhs[2] = h.torque;
        let q = z.clone().lu().solve(&rhs).unwrap();
        // both are solutions; they agree to the conditioning of Z
        let cond = {
            let s = z.clone().singular_values();
            s.max() / s.min()
        };
        let difference: f64 = (0..3).map(|i| (q[i] - steady.rotor[i]).norm()).sum::<f64>()
            + (0..steady.absorbers.len()).map(|i| (q[3 + i] - steady.absorbers[i]).norm()).sum::<f64>();
        prop_assert!(difference <= 1e-13 * cond * q.norm(), "difference {difference}, cond {cond}");
        prop_assert!(residual(&system, &h, &steady.rotor, &steady.absorbers) < 1e-13);
    }
}

fn tuned_system(count: u32, order: f64, damping: f64) -> System {
    SystemBuilder::new(2.0, 0.7, 900.0, 11.0)
        .group(count, 0.04, 0.3, order, 15.0)
        .group(3, 0.02, 0.2, 2.3, 40.0)
        .damping(0.0, damping)
        .build()
        .unwrap()
}

#[test]
fn a_tuned_group_of_three_or_more_holds_the_rotor_exactly_still() {
    let h = forcing(3.0, (1.0, 0.2), (-0.3, 0.8), (0.5, -0.1));
    for count in [3, 4, 5, 8, 12] {
        let system = tuned_system(count, 3.0, 0.0);
        let steady = Plant::of(&system).unwrap().steady(&h).unwrap();
        assert_eq!(steady.rotor, [C64::new(0.0, 0.0); 3], "N_g = {count}");
        assert_eq!(steady.tuned, (0..count as usize).collect::<Vec<_>>());
        assert_eq!(
            steady.free,
            count as usize - 3,
            "absorber modes at the order"
        );
        assert!(residual(&system, &h, &steady.rotor, &steady.absorbers) < 1e-14);
    }
}

#[test]
fn a_tuned_pair_does_not() {
    let h = forcing(3.0, (1.0, 0.2), (-0.3, 0.8), (0.5, -0.1));
    let system = tuned_system(2, 3.0, 0.0);
    let steady = Plant::of(&system).unwrap().steady(&h).unwrap();
    assert_eq!(steady.tuned.len(), 2);
    assert_eq!(steady.free, 0);
    assert!(steady.translation() > 1e-6, "a pair leaves translation");
    assert!(steady.rotation() < 1e-16, "but a pair holds the rotation");
    assert!(residual(&system, &h, &steady.rotor, &steady.absorbers) < 1e-14);
}

#[test]
fn detuning_and_damping_approach_the_exact_solution() {
    let h = forcing(3.0, (1.0, 0.2), (-0.3, 0.8), (0.5, -0.1));
    let mut last = f64::INFINITY;
    for eps in [1e-2, 1e-4, 1e-6, 1e-8] {
        let system = tuned_system(4, 3.0 * (1.0 + eps), 0.0);
        let steady = Plant::of(&system).unwrap().steady(&h).unwrap();
        assert!(steady.tuned.is_empty());
        let size = steady.translation() + steady.rotation();
        assert!(
            size < last / 50.0,
            "rotor falls with the detuning: {size} after {last}"
        );
        last = size;
    }
    let exact = Plant::of(&tuned_system(3, 3.0, 0.0))
        .unwrap()
        .steady(&h)
        .unwrap();
    let mut last = f64::INFINITY;
    for c in [1e-2, 1e-4, 1e-6, 1e-8] {
        let steady = Plant::of(&tuned_system(3, 3.0, c))
            .unwrap()
            .steady(&h)
            .unwrap();
        let gap: f64 = steady
            .absorbers
            .iter()
            .zip(&exact.absorbers)
            .map(|(a, b)| (a - b).norm())
            .sum::<f64>()
            + steady.translation()
            + steady.rotation();
        assert!(
            gap < last / 50.0,
            "damped response tends to the undamped: {gap} after {last}"
        );
        last = gap;
    }
}

/// The rotor response of [`tuned_system`] with its first group (`count`
/// absorbers) detuned to `3 (1 + eps delta_i)`, the arms kept (balanced).
fn detuned_rotor(count: u32, eps: f64, pattern: &[f64]) -> [C64; 3] {
    let h = forcing(3.0, (1.0, 0.2), (-0.3, 0.8), (0.5, -0.1));
    let mut system = tuned_system(count, 3.0, 0.0);
    for (i, delta) in pattern.iter().enumerate() {
        system.absorbers[i].retune_keeping_arm(3.0 * (1.0 + eps * delta));
    }
    let steady = Plant::of(&system).unwrap().steady(&h).unwrap();
    // the whole solution, absorbers too, solves Z q = F to round-off
    let r = residual(&system, &h, &steady.rotor, &steady.absorbers);
    assert!(r < 1e-13, "eps = {eps:e}: residual {r:e}");
    if eps * pattern.iter().fold(0.0f64, |m, d| m.max(d.abs())) < 1e-7 {
        assert!(!steady.near.is_empty(), "eps = {eps:e}: solved apart");
    }
    steady.rotor
}

#[test]
fn near_tuning_keeps_the_digits_of_what_the_near_tuned_absorbers_do_not_constrain() {
    // Where near-tuned absorbers leave a direction of the rotor free, the
    // response there is of order one while their updates to the rotor
    // block are of order 1 / eps: eliminating them would lose about
    // log10(1 / eps) digits of it (at eps = 1e-12, all but four). The
    // detuning itself is known to round-off of the orders, about 1e-16 /
    // eps of itself, which bounds how well any solver can do.
    let distance =
        |a: &[C64; 3], b: &[C64; 3]| (0..3).map(|k| (a[k] - b[k]).norm()).fold(0.0, f64::max);
    // a tuned pair constrains two directions: near tuning it tends to the
    // exact pair's response linearly (not to a spurious singularity)
    let exact = {
        let h = forcing(3.0, (1.0, 0.2), (-0.3, 0.8), (0.5, -0.1));
        Plant::of(&tuned_system(2, 3.0, 0.0))
            .unwrap()
            .steady(&h)
            .unwrap()
            .rotor
    };
    let size = distance(&exact, &[C64::new(0.0, 0.0); 3]);
    assert!(size > 0.0);
    // from 3e-6 (eliminated, to about ten digits there; the second order is
    // 4e-4 of the slope) down through the near-tuned path
    let mut slopes = Vec::new();
    for eps in [3e-6, 1e-7, 1e-9, 1e-11, 1e-12] {
        let r = detuned_rotor(2, eps, &[1.0, 0.7]);
        slopes.push(distance(&r, &exact) / eps);
    }
    for (s, eps) in slopes[1..].iter().zip([1e-7, 1e-9, 1e-11, 1e-12]) {
        assert!(
            (s / slopes[0] - 1.0).abs() < 1e-3 + 1e-14 / eps,
            "linear approach to the exact pair: {slopes:?}"
        );
    }
    // a group of three, one absorber exactly tuned, one near tuning, one a
    // tenth off: the near-tuned one tends to its exact-tuning limit (two
    // constraints) linearly, with the exactly tuned one kept as a
    // constraint throughout
    let exact = detuned_rotor(3, 1.0, &[0.0, 0.0, 0.1]);
    let mut slopes = Vec::new();
    for eps in [3e-6, 1e-7, 1e-9, 1e-11, 1e-12] {
        let r = detuned_rotor(3, 1.0, &[0.0, eps, 0.1]);
        slopes.push(distance(&r, &exact) / eps);
    }
    assert!(slopes[0] > 0.0);
    for (s, eps) in slopes[1..].iter().zip([1e-7, 1e-9, 1e-11, 1e-12]) {
        assert!(
            (s / slopes[0] - 1.0).abs() < 1e-3 + 1e-14 / eps,
            "linear approach with one absorber exact: {slopes:?}"
        );
    }
}

/// A rotor with no absorbers, `m = 1`, `k_r = 4`, `Omega = 1`: its
/// forward whirl has frequency `(n + 1) Omega = 2 Omega` at order 1, its
/// backward whirl at order 1 is the static deflection in the fixed frame.
fn bare_rotor() -> System {
    SystemBuilder::new(1.0, 1.0, 4.0, 1.0).build().unwrap()
}

#[test]
fn a_true_resonance_is_reported_as_one() {
    let plant = Plant::of(&bare_rotor()).unwrap();
    // forward whirl at order 1: x = cos, y = sin
    let forward = forcing(1.0, (1.0, 0.0), (0.0, -1.0), (0.0, 0.0));
    assert_eq!(
        plant.steady(&forward),
        Err(ResponseError::Resonance { order: 1.0 })
    );
    assert_eq!(
        plant.locked(&forward),
        Err(ResponseError::Resonance { order: 1.0 })
    );
    // the backward whirl at the same order is the static deflection F / k_r
    let backward = forcing(1.0, (1.0, 0.0), (0.0, 1.0), (0.0, 0.0));
    assert_eq!(
        plant.steady(&backward),
        Err(ResponseError::RotorUndetermined { order: 1.0 })
    );
    let message = ResponseError::Resonance { order: 1.0 }.to_string();
    assert!(message.contains("resonance") && message.contains("without bound"));
}

#[test]
fn order_zero_and_unbalanced_layouts_are_refused() {
    let plant = Plant::of(&bare_rotor()).unwrap();
    for order in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let h = forcing(order, (1.0, 0.0), (0.0, 0.0), (0.0, 0.0));
        let error = plant.steady(&h).unwrap_err();
        assert!(matches!(error, ResponseError::Order(_)), "{error}");
        assert!(error.to_string().contains("positive orders"));
    }
    // an unbalanced layout with a damped bearing: no steady state without
    // a drive torque
    let damped = SystemBuilder::new(1.0, 1.0, 4.0, 1.0)
        .absorber(0.1, 0.3, 0.1, 0.0)
        .damping(0.2, 0.0)
        .build()
        .unwrap();
    let error = Plant::of(&damped).unwrap_err();
    assert_eq!(error, ResponseError::DampedImbalance(0.2));
    let message = error.to_string();
    assert!(message.contains("not balanced") && message.contains("rotor.bearing_damping"));
    // at the bearing's critical speed, k_r = Omega^2 m_tot (exact in
    // binary): nothing holds the imbalance's pull, no relative equilibrium
    let offset = SystemBuilder::new(1.0, 1.0, 1.5, 1.0)
        .absorber(0.5, 0.3, 0.1, 0.0)
        .build()
        .unwrap();
    let error = Plant::of(&offset).unwrap_err();
    assert!(matches!(error, ResponseError::NoEquilibrium(_)), "{error}");
    assert!(error.to_string().contains("relative equilibrium"));
}

/// The rotor's steady response at `order` about the relative equilibrium,
/// from the automatic linearization of the Lagrangian there solved densely
/// (the reference of the unbalanced-layout tests), all coordinates.
fn dense_about_equilibrium(system: &System, h: &Harmonic) -> DVector<C64> {
    use cpva::system::lagrangian::{linearize_at, relative_equilibrium};
    let (q0, _) = relative_equilibrium(system).unwrap();
    let (m, g, k) = linearize_at(system, &q0);
    let w = h.order * system.rotor.speed;
    let z = DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| {
        C64::new(k[(i, j)] - w * w * m[(i, j)], w * g[(i, j)])
    });
    let mut rhs = DVector::zeros(z.nrows());
    rhs[0] = h.fx;
    rhs[1] = h.fy;
    rhs[2] = h.torque;
    z.lu().solve(&rhs).unwrap()
}

#[test]
fn near_tuning_about_an_offset_equilibrium_agrees_with_the_automatic_linearization() {
    // one absorber's mass off by 1e-4 in a group tuned to N - 1: about the
    // offset the group is detuned by about 1e-7 of its order, solved apart;
    // the reference is the automatic linearization of the Lagrangian there
    // solved densely (its own error grows as the detuning shrinks)
    use cpva::response::strategy::{Role, TuningCase};
    for size in [3u32, 4] {
        let mut c = TuningCase::example(4, 1, &[(Role::Minus, size)]).unwrap();
        c.system.absorbers[1].mass *= 1.0 + 1e-4;
        let loads = c.loads().unwrap();
        let h = c.harmonic(&loads, 3);
        let steady = Plant::of(&c.system).unwrap().steady(&h).unwrap();
        assert!(!steady.near.is_empty(), "N_g = {size}: near tuning");
        let reference = dense_about_equilibrium(&c.system, &h);
        let size_r = (0..3).map(|i| reference[i].norm()).fold(0.0, f64::max);
        let gap = (0..3)
            .map(|i| (steady.rotor[i] - reference[i]).norm())
            .fold(0.0, f64::max);
        assert!(gap <= 1e-6 * size_r, "N_g = {size}: {gap:e} of {size_r:e}");
    }
}

#[test]
fn an_unbalanced_layout_responds_about_its_relative_equilibrium() {
    let system = System::from_toml(include_str!("../examples/four-bladed-uneven.toml")).unwrap();
    assert!(!system.is_balanced());
    let plant = Plant::of(&system).unwrap();
    let origin = Plant::about_origin(&system);
    for (order, f) in [
        (1.0, [1.0, 0.2, -0.3, 0.8, 0.1, 0.0]),
        (2.5, [0.0, 0.0, 0.0, 0.0, 1.0, 0.5]),
        (3.0, [1.0, 0.0, 0.0, -1.0, 0.3, 0.0]),
        (4.0, [0.4, -0.1, 0.2, 0.3, 0.0, 0.7]),
    ] {
        let h = forcing(order, (f[0], f[1]), (f[2], f[3]), (f[4], f[5]));
        // the reference: the automatic linearization of the Lagrangian
        // about the equilibrium, solved densely
        let reference = dense_about_equilibrium(&system, &h);
        let steady = plant.steady(&h).unwrap();
        let scale = reference.norm();
        for (i, r) in steady.rotor.iter().enumerate() {
            assert!(
                (r - reference[i]).norm() <= 1e-9 * scale,
                "order {order}, coordinate {i}: {r} vs {}",
                reference[i]
            );
        }
        for (i, a) in steady.absorbers.iter().enumerate() {
            assert!((a - reference[3 + i]).norm() <= 1e-9 * scale);
        }
        // about q = 0 the answer is another one: at order 3 the absorbers
        // count as exactly tuned there and hold the rotor still, about the
        // offset equilibrium they are detuned by the offset
        let wrong = origin.steady(&h).unwrap();
        let moved = (0..3)
            .map(|i| (wrong.rotor[i] - steady.rotor[i]).norm())
            .fold(0.0, f64::max);
        assert!(moved > 1e-6 * scale, "order {order}: {moved:e}");
        if order == 3.0 {
            assert_eq!(wrong.rotor, [C64::new(0.0, 0.0); 3]);
            assert!(steady.tuned.is_empty() && steady.translation() > 0.0);
        }
    }
}

#[test]
fn with_no_absorbers_the_locked_rotor_is_the_rotor() {
    let plant = Plant::of(&bare_rotor()).unwrap();
    let h = forcing(2.5, (1.0, 0.3), (0.2, -0.4), (0.7, 0.1));
    let steady = plant.steady(&h).unwrap();
    assert_eq!(plant.locked(&h).unwrap(), steady.rotor);
}

#[test]
fn a_harmonic_splits_into_whirls_and_cleaning_removes_only_round_off() {
    let h = forcing(4.0, (0.3, -0.2), (1.1, 0.5), (0.7, 0.1));
    let (f, b) = h.whirls();
    // x + i y at theta = n Omega t, from the phasors and from the whirls
    for theta in [0.0f64, 0.4, 1.3, 2.9] {
        let e = C64::from_polar(1.0, theta);
        let x = (h.fx * e).re;
        let y = (h.fy * e).re;
        let z = f * e + b * e.conj();
        assert!((z - C64::new(x, y)).norm() < 1e-15);
    }
    assert_eq!(h.cleaned(0.0), h);
    let tiny = forcing(4.0, (1.0, 0.0), (0.0, -1.0 + 1e-18), (1e-19, 0.0));
    let clean = tiny.cleaned(1e-15);
    assert_eq!(
        clean.whirls().1,
        C64::new(0.0, 0.0),
        "round-off whirl removed"
    );
    assert_eq!(clean.torque, C64::new(0.0, 0.0));
    assert!(
        (clean.whirls().0 - tiny.whirls().0).norm() < 1e-16,
        "forcing kept"
    );
}

#[test]
fn a_force_that_is_not_finite_is_refused_by_name() {
    let plant = Plant::of(&bare_rotor()).unwrap();
    let h = forcing(2.0, (f64::NAN, 0.0), (0.0, 0.0), (0.0, 0.0));
    let error = plant.steady(&h).unwrap_err();
    assert!(error.to_string().contains("F_x"), "{error}");
    let h = forcing(2.0, (0.0, 0.0), (0.0, 0.0), (0.0, f64::INFINITY));
    assert!(plant.locked(&h).unwrap_err().to_string().contains("T"));
}

/// The book's damped-limit figure shows what the book says of it: at small
/// damping the damped solve lies on the first-order law (within a
/// hundredth of a decade), and at the largest damping it has left it; the
/// simulated residuals lie on the damped solve and grow with the damping.
#[test]
fn the_damped_limit_figure_meets_its_law_at_small_damping() {
    let figure = cpva::proofs::figures::named("damped-limit")
        .expect("the figure is drawn")
        .expect("the figure computes");
    let solved = &figure.layers[0].points;
    let law = &figure.layers[1].points;
    let at = |x: f64| {
        solved
            .iter()
            .find(|p| (p.0 - x).abs() < 1e-12)
            .expect("a solved point at each law point")
            .1
    };
    let (first, last) = (law[0], law[law.len() - 1]);
    assert!((at(first.0) - first.1).abs() < 0.01, "{first:?}");
    assert!((at(last.0) - last.1).abs() > 0.1, "{last:?}");
    // the simulated residuals lie on the damped solve (interpolated in
    // log zeta) and grow with the damping
    let simulated = &figure.layers[2].points;
    for &(x, y) in simulated {
        let curve = figure.layers[0].interpolate(x).expect("covered");
        assert!((y - curve).abs() < 0.01, "at {x}: {y} vs {curve}");
    }
    assert!(simulated.windows(2).all(|w| w[1].1 > w[0].1));
}

#[test]
fn the_rotation_is_the_same_with_the_translation_neglected() {
    // the literal reading of §3.2's "admitted or neglected": Z with the
    // rows and columns of x and y struck out, solved densely, turns the
    // rotor as the full solve does (balanced identical groups)
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut compared = 0;
    for _ in 0..64 {
        let system = arb_balanced_system()
            .new_tree(&mut runner)
            .unwrap()
            .current();
        let order = 2.37;
        let h = forcing(order, (0.4, -0.2), (0.1, 0.7), (0.9, 0.3));
        let Ok(full) = Plant::of(&system).unwrap().steady(&h) else {
            continue;
        };
        let z = dense(&system, order);
        let n = z.nrows();
        let reduced = DMatrix::from_fn(n - 2, n - 2, |i, j| z[(i + 2, j + 2)]);
        let mut f = DVector::zeros(n - 2);
        f[0] = h.torque;
        let q = reduced.lu().solve(&f).expect("regular off tuning");
        let scale = full.rotor[2].norm().max(1e-300);
        assert!(
            (q[0] - full.rotor[2]).norm() <= 1e-9 * scale,
            "{system:?}: {} against {}",
            q[0],
            full.rotor[2]
        );
        compared += 1;
    }
    assert!(compared >= 60, "only {compared} layouts compared");
}

#[test]
fn the_classical_modes_claim_decides_every_layout_it_draws() {
    // layouts with a rotational mode in a cluster are not drawn; every
    // drawn one is decided, with as many rotational modes as distinct
    // group orders (groups at one order share one: x-mode-counts)
    use cpva::claim::Check;
    use cpva::proofs::s3::classical_modes::CLAIM as MODES;
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut decided = 0;
    for _ in 0..64 {
        let system = MODES.cases().new_tree(&mut runner).unwrap().current();
        if let Ok(r) = MODES.reference(&system) {
            decided += 1;
            let orders = cpva::proofs::beyond::mode_counts::by_order(&system, false).len();
            assert_eq!(r.values[0], orders as f64);
        }
    }
    assert_eq!(decided, 64);
}

#[test]
fn the_compromise_coupling_terms_follow_their_large_order_law() {
    // s4-compromise-tuning states t_A ~ -eps jN / (4 (1 + delta)) and
    // t_B ~ +eps jN / (4 (1 - delta)) for large jN above the bearing
    // critical speed: the relative gap to the law is O(1 / jN) and halves
    // as jN doubles; and the solver's |B_j| crosses the locked level at
    // eps jN = 8 (1 - delta) as the law 1 / (1 - t) says
    for delta in [-0.8, -0.3, 0.0, 0.3, 0.8] {
        compromise_at(delta);
    }
}

fn compromise_at(delta: f64) {
    use cpva::claim::Form;
    use cpva::proofs::s4::compromise_tuning::CompromiseCase;
    let gap = |jn: u32| {
        let case = CompromiseCase::example(jn, 1, delta, 0.02).unwrap();
        let eps = case.mass_fraction() * f64::from(jn);
        let [a, _, b] = case.coupling(Form::Printed);
        let law = [-eps / (4.0 * (1.0 + delta)), eps / (4.0 * (1.0 - delta))];
        ((a / law[0] - 1.0).abs(), (b / law[1] - 1.0).abs())
    };
    let (g1, g2, g4) = (gap(100), gap(200), gap(400));
    for (x, y, z) in [(g1.0, g2.0, g4.0), (g1.1, g2.1, g4.1)] {
        assert!(
            x < 0.05 && (y / x - 0.5).abs() < 0.05 && (z / y - 0.5).abs() < 0.05,
            "delta {delta}: {x} {y} {z}"
        );
    }
    // |B_j| on either side of the threshold
    let eps = CompromiseCase::example(100, 1, delta, 0.02)
        .unwrap()
        .mass_fraction();
    let threshold = 8.0 * (1.0 - delta) / eps;
    let below = (threshold * 0.9) as u32;
    let above = (threshold * 1.1) as u32 + 1;
    let b = |jn: u32| {
        CompromiseCase::example(jn, 1, delta, 0.02)
            .unwrap()
            .ratios()
            .unwrap()[2]
    };
    assert!(b(below) > 1.0, "{}", b(below));
    assert!(b(above) < 1.0, "{}", b(above));
}

#[test]
fn far_from_its_order_a_group_acts_locked_above_and_shed_below() {
    // s4-spillover's limits on the solver: a group far above the forced
    // order k acts as if locked (ratio -> 1), far below as if its absorbers
    // were shed: t -> N_g m / (2 m_tot) for a whirl above the critical
    // speed, t -> N_g m rho^2 / J_tot for the rotation (ratio J_tot / J_r);
    // a whirl approaches its limit as 1 / k (its factor (k +- 1)^2 / k^2),
    // the rest as (n / k)^2 or (k / n)^2
    let ratios = |n: f64, k: f64| -> [f64; 3] {
        let system = SystemBuilder::new(2.0, 0.7, 900.0, 30.0)
            .group(4, 0.05, 0.3, n, 0.0)
            .build()
            .unwrap();
        let h = forcing(k, (0.4, -0.2), (0.1, 0.7), (0.9, 0.3));
        let plant = Plant::of(&system).unwrap();
        let (free, locked) = (plant.steady(&h).unwrap(), plant.locked(&h).unwrap());
        let i = C64::i();
        let w = |q: &[C64; 3]| [q[0] + i * q[1], q[0] - i * q[1], q[2]];
        let (f, l) = (w(&free.rotor), w(&locked));
        [0, 1, 2].map(|c| (f[c] / l[c]).norm())
    };
    let system = SystemBuilder::new(2.0, 0.7, 900.0, 30.0)
        .group(4, 0.05, 0.3, 2.0, 0.0)
        .build()
        .unwrap();
    let eps = 4.0 * 0.05 / system.total_mass();
    let shed = [
        1.0 / (1.0 - eps / 2.0),
        1.0 / (1.0 - eps / 2.0),
        system.total_inertia() / 0.7,
    ];
    for (k, bound) in [(40.0, 5e-3), (80.0, 2.5e-3)] {
        for (c, (r, limit)) in ratios(2.0, k).iter().zip(shed).enumerate() {
            assert!(
                (r / limit - 1.0).abs() < bound,
                "{c} at {k}: {r} vs {limit}"
            );
        }
    }
    for (n, bound) in [(40.0, 4e-3), (80.0, 1e-3)] {
        for (c, r) in ratios(n, 2.0).iter().enumerate() {
            assert!((r - 1.0).abs() < bound, "{c} at n = {n}: {r}");
        }
    }
}

#[test]
fn a_single_group_sometimes_leaves_more_than_the_locked_rotor() {
    // s3-single-group's prose: where the loads drive mostly the other whirl
    // and the group raises it, R_1 > 1; such cases are among those drawn
    use cpva::claim::Check;
    use cpva::proofs::s3::single_group::CLAIM;
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut above = 0;
    for _ in 0..128 {
        let case = CLAIM.cases().new_tree(&mut runner).unwrap().current();
        if CLAIM.reference(&case).is_ok_and(|r| r.values[0] > 1.0) {
            above += 1;
        }
    }
    assert!(above >= 5, "R_1 > 1 on only {above} of 128 cases");
}

#[test]
fn without_an_order_one_load_the_printed_translation_orders_hold() {
    // the other half of s3-translation-orders' failure set: loads with no
    // order-1 coefficients leave the rotor still at order 1, and the
    // printed family (j >= 1) then holds and is declared to
    use cpva::claim::{Check, Declared, Form};
    use cpva::proofs::s3::translation_orders::CLAIM;
    use cpva::response::strategy::{Role, TuningCase};
    let mut case = TuningCase::example(4, 1, &[(Role::Minus, 4), (Role::Plus, 4)]).unwrap();
    let subs = case.system.substructures.as_mut().unwrap();
    for list in [&mut subs.p, &mut subs.q, &mut subs.s, &mut subs.t] {
        list[1] = 0.0;
    }
    assert_eq!(CLAIM.declared(&case).unwrap(), Declared::Fails(false));
    let reference = CLAIM.reference(&case).unwrap();
    let printed = CLAIM.candidate(&case, Form::Printed).unwrap();
    let bound = CLAIM.tolerance(&case).bound(1.0);
    for (r, p) in reference.values.iter().zip(&printed.values) {
        if let Some(p) = p {
            assert!((r - p).abs() <= bound, "{r} against {p}");
        }
    }
    // and with the order-1 load back, the printed family fails at order 1
    let full = TuningCase::example(4, 1, &[(Role::Minus, 4), (Role::Plus, 4)]).unwrap();
    assert_eq!(CLAIM.declared(&full).unwrap(), Declared::Fails(true));
    assert!(CLAIM.reference(&full).unwrap().values[0] > 0.1);
}

#[test]
fn the_mistuning_figure_is_first_order_at_small_spreads_and_shows_the_two_sided_resonance() {
    let f = cpva::proofs::figures::named("mistuning")
        .expect("declared")
        .expect("computed");
    assert_eq!(f.layers.len(), 4);
    for layer in &f.layers[..3] {
        // slope 1 in log-log over the first decade (spreads 1e-6 to 1e-5)
        let (x0, y0) = layer.points[0];
        let (x1, y1) = layer.points[10];
        let slope = (y1 - y0) / (x1 - x0);
        assert!((slope - 1.0).abs() < 0.01, "{}: slope {slope}", layer.label);
    }
    // the two-sided spread passes a coupled mode: above the locked level
    let two_sided = &f.layers[3];
    assert!(
        two_sided.points.iter().any(|(_, y)| *y > 0.0),
        "{:?}",
        two_sided.points
    );
}

/// The mechanism of x-imbalance, from the model's couplings alone: a group
/// of `N_g` identical, evenly spaced absorbers tuned to the order has
/// `N_g - 3` absorber modes there that exert nothing on the rotor (the
/// null space of the tuned rows); the first-harmonic detuning an offset
/// causes, `cos(beta_i - phi)`, moves them at first order by the matrix
/// `V^H diag(cos(beta_i - phi)) V`, singular exactly for even `N_g`.
#[test]
fn an_offset_leaves_an_even_groups_absorber_mode_at_the_order_to_first_order() {
    use nalgebra::SVD;
    for count in 3..=10u32 {
        let system = SystemBuilder::new(2.0, 0.7, 900.0, 11.0)
            .group(count, 0.04, 0.3, 3.0, 15.0)
            .build()
            .unwrap();
        let z = dense(&system, 3.0);
        let na = count as usize;
        // the tuned rows: the absorbers' couplings to x, y, mu
        let c = DMatrix::from_fn(na.max(3), 3, |i, j| {
            if i < na {
                z[(3 + i, j)]
            } else {
                C64::new(0.0, 0.0)
            }
        });
        // free absorber patterns s with C^T s = 0: the eigenvectors of the
        // Hermitian C-bar C^T (N_g x N_g) of eigenvalue zero
        let ct = c.rows(0, na).transpose();
        let gram = ct.adjoint() * &ct;
        let eigen = nalgebra::SymmetricEigen::new(gram);
        let top = eigen.eigenvalues.amax();
        let free: Vec<_> = (0..na)
            .filter(|&k| eigen.eigenvalues[k].abs() <= 1e-12 * top)
            .map(|k| eigen.eigenvectors.column(k).into_owned())
            .collect();
        assert_eq!(free.len(), na - 3, "N_g = {count}");
        if free.is_empty() {
            continue;
        }
        // the offset in generic directions, and along and across the
        // second absorber's pivot (where a mass or an angle error puts it)
        let beta = system.absorbers[1].angle;
        for phi in [0.3f64, 1.1, 2.0, beta, beta + std::f64::consts::FRAC_PI_2] {
            let shift = DMatrix::from_fn(free.len(), free.len(), |a, b| {
                (0..na)
                    .map(|i| {
                        let beta = system.absorbers[i].angle;
                        free[a][i].conj() * free[b][i] * (beta - phi).cos()
                    })
                    .sum::<C64>()
            });
            let s = SVD::new(shift, false, false).singular_values;
            // the vectors are orthonormal and the pattern at most 1
            let smallest = s.min();
            if count % 2 == 0 {
                assert!(smallest < 1e-12, "N_g = {count}: {smallest:e}");
            } else {
                assert!(smallest > 1e-2, "N_g = {count}: {smallest:e}");
            }
        }
    }
}

#[test]
fn the_imbalance_figure_shows_the_limit_the_slopes_and_the_cost_of_an_order_spread() {
    let layers = cpva::proofs::figures::imbalance_curves().unwrap();
    assert_eq!(layers.len(), 5);
    let first = |k: usize| layers[k].points[0];
    let last = |k: usize| *layers[k].points.last().unwrap();
    let slope = |k: usize| {
        let (a, b) = (layers[k].points[0], layers[k].points[5]);
        (b.1 - a.1) / (b.0 - a.0)
    };
    for layer in &layers {
        assert_eq!(layer.points.len(), 46, "{}", layer.label);
    }
    // the group of four: the same residual (log10 within 0.005) at every
    // error over three and a half decades, about 40 % (the book's number)
    let (lo, hi) = layers[0]
        .points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    assert!(hi - lo < 5e-3, "{:?}", layers[0].points);
    assert!(
        (10f64.powf(first(0).1) - 0.4).abs() < 0.03,
        "{:?}",
        first(0)
    );
    assert!(last(0).0 > -1.01);
    // the group of three: first order; the rotation: second order
    assert!((slope(1) - 1.0).abs() < 0.01, "{}", slope(1));
    assert!((slope(2) - 2.0).abs() < 0.01, "{}", slope(2));
    // the spreads: first order up to about 1e-3 (point 19 is 10^-3)
    assert!((slope(3) - 1.0).abs() < 0.01 && (slope(4) - 1.0).abs() < 0.01);
    for k in [3, 4] {
        let (a, b) = (layers[k].points[0], layers[k].points[19]);
        assert!(((b.1 - a.1) / (b.0 - a.0) - 1.0).abs() < 0.05, "{k}");
    }
    // the coefficients the book gives: 0.3 eps, 5e-3 eps^2, 30 eps, 50 eps
    // (each within a fifth), so an odd group's order spread costs over a
    // hundred times its mass error of the same size
    let coefficient = |k: usize, power: f64| 10f64.powf(first(k).1 - power * first(k).0);
    for (k, power, book) in [
        (1, 1.0, 0.3),
        (2, 2.0, 5e-3),
        (3, 1.0, 30.0),
        (4, 1.0, 50.0),
    ] {
        let c = coefficient(k, power);
        assert!(
            (c / book - 1.0).abs() < 0.2,
            "layer {k}: {c:e} against {book:e}"
        );
    }
    assert!(coefficient(4, 1.0) / coefficient(1, 1.0) > 100.0);
}

#[test]
fn the_sampled_imperfections_figure_shows_parity_and_cost() {
    let layers = cpva::proofs::figures::imperfection_medians().unwrap();
    assert_eq!(layers.len(), 6);
    let slope = |k: usize| {
        let (a, b) = (layers[k].points[0], layers[k].points[4]);
        (b.1 - a.1) / (b.0 - a.0)
    };
    for layer in &layers {
        assert_eq!(layer.points.len(), 17, "{}", layer.label);
    }
    // group of three: orders, masses, angles all first order, the orders
    // about two hundred times dearer
    for (k, layer) in layers.iter().enumerate().take(3) {
        assert!(
            (slope(k) - 1.0).abs() < 0.05,
            "{}: {}",
            layer.label,
            slope(k)
        );
    }
    let dearer = 10f64.powf(layers[0].points[0].1 - layers[1].points[0].1);
    assert!((100.0..400.0).contains(&dearer), "{dearer}");
    // group of four: orders first order; masses and angles a limit, about
    // 40 % and 20 % of the locked rotor's translation at every spread
    assert!((slope(3) - 1.0).abs() < 0.05, "{}", slope(3));
    for (k, level) in [(4, 0.4), (5, 0.2)] {
        for p in &layers[k].points {
            let r = 10f64.powf(p.1);
            assert!((r / level - 1.0).abs() < 0.1, "{}: {r}", layers[k].label);
        }
    }
}

/// At `N = 2` a tuned pair at `jN - 1 = 1` removes `A_1` (the forward
/// whirl; the backward whirl's factor `(n - 1)^2` vanishes at order 1, so
/// the pair's two rows are `mu = 0` and `W_f = 0`), though the rotor still
/// translates there (the `j = 0` term's static deflection); a pair at `jN +
/// 1 = 3` leaves `B_1`. s3-translation-tuning measured the whole
/// translation at the order before it measured the whirls: on this case
/// its corrected form (groups of three or more) would have failed.
#[test]
fn a_tuned_pair_at_order_one_removes_the_forward_whirl_only() {
    use cpva::response::strategy::{Amplitude, Role, TuningCase};
    let case = TuningCase::example(2, 1, &[(Role::Minus, 2), (Role::Plus, 2)]).unwrap();
    let loads = case.loads().unwrap();
    let one = case.at(&loads, 1).unwrap();
    assert!(
        one.amplitude(Amplitude::A) < 1e-12,
        "{}",
        one.amplitude(Amplitude::A)
    );
    // no torque at order 1 when N = 2: the rotation is round-off
    assert!(one.steady.rotation() < 1e-15, "{}", one.steady.rotation());
    assert!(one.translation() > 1e-3, "{}", one.translation());
    let three = case.at(&loads, 3).unwrap();
    assert!(three.amplitude(Amplitude::B) > 1e-3);
    assert!(case.removes(Amplitude::A) && !case.removes(Amplitude::B));
}

/// What a tuning case has that a statement of the tuning claims treats
/// specially.
fn tuning_features(case: &cpva::response::strategy::TuningCase) -> Vec<&'static str> {
    use cpva::response::strategy::Amplitude;
    let mut out = Vec::new();
    let n = case.n();
    out.push(match n {
        1 => "N = 1",
        2 => "N = 2",
        _ => "N >= 3",
    });
    if case.j == 1 {
        out.push("j = 1");
    } else {
        out.push("j >= 2");
    }
    for which in Amplitude::ALL {
        let order = which.order(n, case.j);
        let sizes = case.sizes_at(order);
        if !sizes.is_empty() {
            out.push(match which {
                Amplitude::A => "a group tuned exactly to jN - 1",
                Amplitude::B => "a group tuned exactly to jN + 1",
                Amplitude::E => "a group tuned exactly to jN",
            });
        }
        if sizes.contains(&2) && which != Amplitude::E {
            out.push(if order == 1.0 {
                "a pair at jN - 1 = 1"
            } else {
                "a pair at jN -+ 1 other than 1"
            });
        }
        if order == 1.0 && sizes.iter().any(|&k| k >= 3) {
            out.push("a group of three or more at jN - 1 = 1");
        }
    }
    let s = &case.system;
    let critical = (s.rotor.bearing_stiffness / s.total_mass()).sqrt();
    out.push(if s.rotor.speed < critical {
        "below the bearing critical speed"
    } else {
        "above the bearing critical speed"
    });
    out
}

/// The default cases of the tuning claims reach what their statements and
/// corrected forms name: `N = 1` and `2` (where the orders of two harmonics
/// meet, and order 1 is `jN - 1`), a pair and a group of three or more at
/// `jN - 1 = 1` (where a pair removes `A_j`), pairs at the other orders
/// (where they do not), exact tuning at each of the three orders, and
/// speeds on both sides of the bearing critical speed.
#[test]
fn the_tuning_claims_default_cases_reach_the_special_values() {
    use cpva::claim::{RunConfig, draw_cases};
    use cpva::proofs;
    let wanted = [
        "N = 1",
        "N = 2",
        "N >= 3",
        "j = 1",
        "j >= 2",
        "a group tuned exactly to jN - 1",
        "a group tuned exactly to jN + 1",
        "a group tuned exactly to jN",
        "a pair at jN - 1 = 1",
        "a pair at jN -+ 1 other than 1",
        "a group of three or more at jN - 1 = 1",
        "below the bearing critical speed",
        "above the bearing critical speed",
    ];
    let config = RunConfig::default();
    let claims = [
        (
            "s3-translation-tuning",
            draw_cases(&proofs::s3::translation_tuning::CLAIM, &config),
        ),
        (
            "s3-rotation-tuning",
            draw_cases(&proofs::s3::rotation_tuning::CLAIM, &config),
        ),
        (
            "s4-three-groups",
            draw_cases(&proofs::s4::three_groups::CLAIM, &config),
        ),
    ];
    for (id, cases) in &claims {
        let seen: std::collections::BTreeSet<&str> =
            cases.iter().flat_map(tuning_features).collect();
        for w in wanted {
            assert!(seen.contains(w), "{id}: no default case has {w}: {seen:?}");
        }
    }
}

/// Order 0 is Eq. (21) on the model: under the loads' mean torque `T_0`,
/// undriven, the rotor turns at `mu'' = T_0 / J_tot` and each absorber sits
/// at `-r (l + r) T_0 / (l Omega^2 J_tot)`, which is `+G_1` of Eq. (21c)
/// with `T_0 = -N L S_0` (erratum eq21: the paper prints `-G_1`), from the
/// layout's numbers and not from the model's matrices;
/// a bare rotor under one blade's mean force deflects by `F / (k_r - m
/// Omega^2)`.
#[test]
fn the_mean_response_is_eq_21_and_the_static_deflection() {
    use cpva::response::table::mean;
    for file in [
        include_str!("../examples/four-bladed-3-5.toml"),
        include_str!("../examples/four-bladed-damped.toml"),
    ] {
        let system = System::from_toml(file).unwrap();
        let m = mean(&system).unwrap();
        let t0 = m.force[2];
        assert!(t0 != 0.0);
        let j: f64 = system.rotor.inertia
            + system
                .absorbers
                .iter()
                .map(|a| a.mass * a.arm() * a.arm())
                .sum::<f64>();
        assert!(
            (m.acceleration / (t0 / j) - 1.0).abs() < 1e-12,
            "{}",
            m.acceleration
        );
        let w2 = system.rotor.speed.powi(2);
        for (a, s) in system.absorbers.iter().zip(&m.offsets) {
            let offset = -a.path_radius * a.arm() * t0 / (a.pivot_radius * w2 * j);
            assert!((s / offset - 1.0).abs() < 1e-12, "{s} against {offset}");
        }
        // identical evenly spaced blades: no mean force, no deflection
        assert_eq!(m.deflection, [0.0, 0.0]);
    }
    // one blade: a mean force in the rotating frame, held by the bearing
    // softened by the spin
    let mut one = System::from_toml(include_str!("../examples/four-bladed-3-5.toml")).unwrap();
    one.absorbers.clear();
    one.substructures.as_mut().unwrap().n = 1;
    let m = mean(&one).unwrap();
    let k = one.rotor.bearing_stiffness - one.rotor.mass * one.rotor.speed.powi(2);
    assert!(m.force[0].abs() + m.force[1].abs() > 0.0);
    for i in 0..2 {
        assert!((m.deflection[i] - m.force[i] / k).abs() <= 1e-12 * m.force[i].abs() / k);
    }
}

/// The departure `cpva response` warns by is the circular paths' softening
/// on the steady state: at a small swing it is the closed form of claim
/// x-large-amplitude (`leading_departure`, the rotation's change over the
/// locked rotation), from the linear swings as from zero; past the 5 %
/// swing the book's figure names (0.223 rad) it is above 5 %.
#[test]
fn the_response_departure_is_the_large_amplitude_law() {
    use cpva::simulate::detuning::{Drive, departure, leading_departure};
    use cpva::simulate::strategy::swing_case;
    for (swing, above) in [(0.01, false), (0.3, true)] {
        let case = swing_case(swing, 0.025, [0.3, -0.2, 0.7, 0.4]).expect("a case");
        let s = &case.system;
        let h = cpva::response::table::harmonics(s).unwrap()[3];
        let plant = Plant::of(s).unwrap();
        let linear = plant.steady(&h).unwrap();
        let locked = plant.locked(&h).unwrap()[2].norm();
        let arm = s.substructures.as_ref().unwrap().radius;
        let d = departure(s, &h, &linear, arm * locked, arm).unwrap();
        if swing < 0.1 {
            let phi = linear.absorbers[0] / s.absorbers[0].path_radius;
            let law = leading_departure(s, phi, Drive::Speed).norm() / locked;
            assert!((d / law - 1.0).abs() < 0.02, "{d} against {law}");
        }
        assert_eq!(d > 0.05, above, "{swing}: {d}");
    }
}

/// With one group exactly tuned and another near tuning at the same order
/// (the near-tuned path with exact constraints beside it), the absorber
/// motions the forcing leaves free are the null space of the whole
/// dynamic stiffness at that frequency: counted by a dense SVD of `Z(n
/// Omega)`, independent of the block solve (mutation testing found the
/// count unchecked on this path: `t + rank` passed every test).
#[test]
fn the_free_absorber_modes_are_the_null_space_on_the_near_tuned_path() {
    let mut system = System::from_toml(include_str!("../examples/four-bladed-3-5.toml")).unwrap();
    for a in &mut system.absorbers[4..] {
        a.retune_keeping_arm(3.0 * (1.0 + 1e-9));
    }
    let h = forcing(3.0, (1.0, 0.2), (-0.3, 0.8), (0.5, -0.1));
    let steady = Plant::of(&system).unwrap().steady(&h).unwrap();
    assert_eq!(steady.tuned, vec![0, 1, 2, 3]);
    assert_eq!(steady.near, vec![4, 5, 6, 7]);
    let z = Linear::of(&system).dynamic_stiffness(system.rotor.speed, 3.0 * system.rotor.speed);
    let sv = z.svd(false, false).singular_values;
    let top = sv.max();
    let nullity = sv.iter().filter(|s| **s <= 1e-12 * top).count();
    assert_eq!(steady.free, nullity);
    assert_eq!(nullity, 1);
}
