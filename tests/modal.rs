//! The modal solver on a layout whose structure is known by hand: three
//! groups (of four, two and three absorbers) at three speeds, one of them
//! far above the bearing critical speed.

use cpva::modal::classify::Kind;
use cpva::modal::{self, C64, ModalError};
use cpva::system::{Linear, System, SystemBuilder};

fn layout(speed: f64) -> System {
    SystemBuilder::new(2.0, 0.5, 400.0, speed)
        .group(4, 0.05, 0.3, 4.0, 10.0)
        .group(2, 0.03, 0.25, 3.0, 0.0)
        .group(3, 0.02, 0.2, 2.0, 33.0)
        .build()
        .unwrap()
}

fn residual(lin: &Linear, omega: f64, lambda: C64, phi: &nalgebra::DVector<C64>) -> f64 {
    let k = lin.stiffness(omega);
    let q = lin.M.map(|v| C64::new(v, 0.0)) * lambda * lambda
        + lin.G.map(|v| C64::new(v * omega, 0.0)) * lambda
        + k.map(|v| C64::new(v, 0.0));
    let scale = (lambda.norm_sqr() * lin.M.abs().sum()
        + lambda.norm() * omega * lin.G.abs().sum()
        + k.abs().sum())
        * phi.iter().map(|v| v.norm()).sum::<f64>();
    (q * phi).norm() / scale
}

#[test]
fn every_mode_solves_eq11_and_the_spectrum_is_imaginary() {
    for speed in [0.5, 3.0, 30.0] {
        let system = layout(speed);
        let lin = Linear::of(&system);
        let m = modal::of(&system).unwrap();
        // 3 + 9 coordinates: 24 eigenvalues, 2 of them the rigid-body pair
        assert_eq!(m.modes.len(), 22);
        for mode in &m.modes {
            assert!(residual(&lin, speed, mode.lambda, &mode.shape) < 1e-13);
            assert!(
                mode.lambda.re.abs() < 1e-12 * mode.lambda.norm(),
                "{}",
                mode.lambda
            );
        }
    }
}

#[test]
fn the_mode_types_are_counted_as_the_groups_say() {
    // groups of 4, 2, 3: rotational 3 pairs (one per group), absorber
    // modes 4 - 3 = 1 pair, translational 2 + 2 + 1 + 2 = 7 pairs
    for speed in [0.5, 3.0, 30.0] {
        let system = layout(speed);
        let m = modal::of(&system).unwrap();
        let kinds = m.kinds(&system);
        let count = |k: Kind| kinds.iter().filter(|&&x| x == k).count();
        assert_eq!(count(Kind::Rotational), 6, "speed {speed}");
        assert_eq!(count(Kind::Absorber), 2, "speed {speed}");
        assert_eq!(count(Kind::Translational), 14, "speed {speed}");
        assert_eq!(count(Kind::Mixed), 0, "speed {speed}");
        // the absorber mode of the group of four sits at its order, 4
        for (mode, k) in m.modes.iter().zip(&kinds) {
            if *k == Kind::Absorber {
                assert!((mode.lambda.im.abs() / speed - 4.0).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn an_unbalanced_layout_is_refused_with_a_reason() {
    let system = SystemBuilder::new(2.0, 0.5, 400.0, 3.0)
        .absorber(0.05, 0.3, 4.0, 10.0)
        .build()
        .unwrap();
    match modal::of(&system) {
        Err(ModalError::Unbalanced { stiffness, .. }) => assert!(stiffness > 1e-6),
        other => panic!("expected an unbalanced layout to be refused, got {other:?}"),
    }
}

#[test]
fn a_repeated_absorber_frequency_is_a_subspace() {
    // a group of six: three absorber mode pairs at exactly 2 Omega
    let system = SystemBuilder::new(1.0, 0.3, 100.0, 4.0)
        .group(6, 0.02, 0.3, 2.0, 0.0)
        .build()
        .unwrap();
    let m = modal::of(&system).unwrap();
    let kinds = m.kinds(&system);
    let absorber: Vec<usize> = (0..m.modes.len())
        .filter(|&i| kinds[i] == Kind::Absorber)
        .collect();
    assert_eq!(absorber.len(), 6);
    let sizes: Vec<usize> = absorber
        .iter()
        .map(|&i| m.clusters[m.modes[i].cluster].len())
        .collect();
    assert!(sizes.iter().all(|&s| s == 3), "{sizes:?}");
    // the three vectors of one cluster span three dimensions
    let cluster = &m.clusters[m.modes[absorber[0]].cluster];
    let basis = nalgebra::DMatrix::from_columns(
        &cluster
            .iter()
            .map(|&i| m.modes[i].shape.clone())
            .collect::<Vec<_>>(),
    );
    let sv = basis.svd(false, false).singular_values;
    assert!(sv.iter().all(|&s| s > 1e-3), "{sv}");
}

#[test]
fn the_state_space_pencil_is_singular_on_the_rotation() {
    // (0, e_mu) in z = (q', q): A and B both annihilate it, so
    // lambda A + B is singular for every lambda
    let system = layout(3.0);
    let lin = Linear::of(&system);
    let (a, b) = cpva::modal::state::state_space(&lin, 3.0);
    let n = system.dof();
    let mut u = nalgebra::DVector::zeros(2 * n);
    u[n + cpva::system::linear::MU] = 1.0;
    let scale = a.abs().max() + b.abs().max();
    assert!((&a * &u).norm() < 1e-13 * scale);
    assert!((&b * &u).norm() < 1e-13 * scale);
    // while the rotor's translation is not in their common kernel
    let mut v = nalgebra::DVector::zeros(2 * n);
    v[n] = 1.0;
    assert!((&a * &v).norm() > 1e-3 * scale);
}

/// The dense and the cyclic solver's eigenvalues, both sorted by
/// imaginary part: the largest distance relative to the largest modulus.
fn spectra_distance(system: &System) -> (f64, usize, usize) {
    let dense = modal::of(system).expect("balanced");
    let reduced = modal::cyclic::modes(system).expect("cyclic");
    let a: Vec<C64> = dense.modes.iter().map(|m| m.lambda).collect();
    let mut b = reduced.eigenvalues();
    let (na, nb) = (a.len(), b.len());
    let largest = a.iter().map(|l| l.norm()).fold(0.0, f64::max);
    // each dense eigenvalue against the nearest reduced one not yet taken
    // (a fluttering quartet +-a +-ib has two at one imaginary part)
    let mut d: f64 = 0.0;
    for x in &a {
        let Some(k) = (0..b.len()).min_by(|&i, &j| (x - b[i]).norm().total_cmp(&(x - b[j]).norm()))
        else {
            break;
        };
        d = d.max((x - b[k]).norm());
        b.swap_remove(k);
    }
    (d / largest, na, nb)
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    #[test]
    fn the_cyclic_solver_agrees_with_the_dense_one(
        system in cpva::system::strategy::arb_balanced_system()
    ) {
        proptest::prop_assume!(modal::of(&system).is_ok());
        let (d, dense, reduced) = spectra_distance(&system);
        proptest::prop_assert_eq!(dense, reduced);
        // both solvers are backward stable, so their eigenvalues differ by
        // round-off times each eigenvalue's condition: on the stored case
        // (a 769 kg rotor of inertia 0.16 kg m^2, |lambda| from 2 to 161)
        // the highest pair differs by 1.2e-12 of the largest, and the
        // stationary Rayleigh functional of the dense shape lies halfway
        // between the two (neither solver is the exact one)
        proptest::prop_assert!(d < 1e-11, "relative distance {:e}", d);
        // the reduced solver's shapes solve Eq. (11) on the full matrices
        let lin = Linear::of(&system);
        let omega = system.rotor.speed;
        let modes = modal::cyclic::modes(&system).unwrap();
        for (w, v) in &modes.rotational {
            let phi = v.map(|x| C64::new(x, 0.0));
            let r = residual(&lin, omega, C64::new(0.0, *w), &phi);
            proptest::prop_assert!(r < 1e-12, "rotational residual {:e}", r);
        }
        for m in &modes.translational.modes {
            let phi = modes.full_shape(&m.shape);
            let r = residual(&lin, omega, m.lambda, &phi);
            proptest::prop_assert!(r < 1e-12, "translational residual {:e}", r);
        }
    }
}

/// Whether `K_b - Omega^2 K_Omega` is positive definite off the rotation
/// (its row and column struck out: for a balanced layout `K e_mu = 0`).
fn definite(lin: &Linear, omega: f64) -> bool {
    let k = lin.stiffness(omega);
    let mu = cpva::system::linear::MU;
    let rest = k.remove_row(mu).remove_column(mu);
    rest.cholesky().is_some()
}

/// Just below the speed where the stiffness loses its definiteness a slow
/// mode has a small stiffness and a small frequency, and the Cholesky
/// factor a small pivot: the skew route is still taken (its own residual
/// check passes; recovering the states of the modes whose upper half `a =
/// L^T x` is the larger through `L^-T` instead of from the velocities
/// fails it at 1e-8 from that speed), and every mode solves Eq. (11) to
/// round-off, with no escape clause. (At 1e-10 from it the slow mode is
/// refused as a second zero eigenvalue; down to 2e-10 the route's own
/// check still passes, so its fallback to the general route is a safety
/// net this layout does not reach.)
#[test]
fn the_skew_route_is_accurate_just_below_the_loss_of_definiteness() {
    let lin = Linear::of(&layout(1.0));
    let (mut lo, mut hi) = (0.5, 30.0);
    assert!(definite(&lin, lo) && !definite(&lin, hi));
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if definite(&lin, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    for gap in [1e-4, 1e-6, 1e-8, 1e-9] {
        let speed = lo * (1.0 - gap);
        let m = modal::modes(&lin, speed).unwrap();
        assert!(
            m.modes.iter().all(|x| x.lambda.re == 0.0),
            "the skew route at {gap}"
        );
        let slowest = m
            .modes
            .iter()
            .map(|x| x.lambda.norm())
            .fold(f64::INFINITY, f64::min);
        let largest = m.modes.iter().map(|x| x.lambda.norm()).fold(0.0, f64::max);
        assert!(slowest < 1e-2 * largest, "a slow mode at {gap}: {slowest}");
        for mode in &m.modes {
            let r = residual(&lin, speed, mode.lambda, &mode.shape);
            assert!(r < 1e-13, "{gap}: {} leaves {r:e}", mode.lambda);
        }
    }
}

/// Where the stiffness is positive definite the undamped modes come from
/// the skew-symmetric route (their eigenvalues exactly imaginary), far
/// above the bearing critical speed from the general one (real parts of
/// round-off size): the hand layout exercises both.
#[test]
fn the_skew_route_is_taken_where_the_stiffness_is_definite() {
    for (speed, skew) in [(0.5, true), (3.0, true), (30.0, false)] {
        let system = layout(speed);
        let m = modal::modes(&Linear::of(&system), speed).unwrap();
        let exact = m.modes.iter().all(|x| x.lambda.re == 0.0);
        assert_eq!(exact, skew, "speed {speed}");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// The skew-symmetric route and the general one share no
    /// eigen-decomposition: their eigenvalues agree to round-off, every
    /// mode solves Eq. (11), and each group of repeated
    /// eigenvalues spans one subspace in both.
    #[test]
    fn the_skew_route_agrees_with_the_general_one(
        system in cpva::system::strategy::arb_balanced_system()
    ) {
        let lin = Linear::of(&system);
        let omega = system.rotor.speed;
        let Ok(general) = modal::general(&lin, omega) else {
            return Err(proptest::test_runner::TestCaseError::reject("the general solve refuses"));
        };
        let fastest = modal::modes(&lin, omega).expect("where the general solve succeeds");
        // the skew route is taken exactly where the stiffness is definite
        // off the rotation (its eigenvalues exactly imaginary)
        proptest::prop_assert_eq!(
            fastest.modes.iter().all(|m| m.lambda.re == 0.0),
            definite(&lin, omega)
        );
        proptest::prop_assert_eq!(fastest.modes.len(), general.modes.len());
        let largest = general.modes.iter().map(|m| m.lambda.norm()).fold(0.0, f64::max);
        for (a, b) in fastest.modes.iter().zip(&general.modes) {
            let d = (a.lambda - b.lambda).norm() / largest;
            proptest::prop_assert!(d < 1e-11, "{} against {}: {:e}", a.lambda, b.lambda, d);
            let (ra, rb) = (
                residual(&lin, omega, a.lambda, &a.shape),
                residual(&lin, omega, b.lambda, &b.shape),
            );
            // 1e-13, or no worse than the general solve's where that is
            // above it (near the speed where K loses its definiteness, on
            // the general route)
            proptest::prop_assert!(
                ra < 1e-13 || ra <= rb,
                "residuals {:e} and {:e} at {}",
                ra,
                rb,
                a.lambda
            );
        }
        for group in fastest.repeats() {
            let at = fastest.modes[group[0]].lambda;
            // the general solve's modes nearest the group's eigenvalue, as
            // many as it has
            let mut nearest: Vec<usize> = (0..general.modes.len()).collect();
            nearest.sort_by(|&i, &j| {
                (general.modes[i].lambda - at)
                    .norm()
                    .total_cmp(&(general.modes[j].lambda - at).norm())
            });
            let theirs: Vec<_> = nearest[..group.len()]
                .iter()
                .map(|&i| general.modes[i].shape.clone())
                .collect();
            let q = nalgebra::DMatrix::from_columns(&theirs).qr().q();
            let separation = fastest.separation(fastest.modes[group[0]].cluster);
            for &i in &group {
                let phi = &fastest.modes[i].shape;
                let outside = (phi - &q * (q.adjoint() * phi)).norm();
                proptest::prop_assert!(
                    outside < 1e-10 * separation,
                    "mode {} leaves the general solve's subspace by {:e}",
                    i,
                    outside
                );
            }
        }
    }
}

/// A frequency repeated a hundred times over (the absorber modes of two
/// groups of 100) on both routes: every mode solves Eq. (11), and each
/// group's absorber modes span as many dimensions as they are. On the
/// general route the back-substitution for such a value's vectors
/// overflows; the solve must take its eigenspace from the inverse
/// iteration and not refuse the layout.
#[test]
fn a_frequency_repeated_a_hundred_times_is_solved_on_both_routes() {
    let speed = 20.0;
    let system = SystemBuilder::new(10.0, 1.0, 1.0e4, speed)
        .group(100, 0.005, 0.3, 2.0, 0.0)
        .group(100, 0.004, 0.25, 4.0, 7.0)
        .build()
        .unwrap();
    let lin = Linear::of(&system);
    let skew = modal::modes(&lin, speed).expect("the skew route");
    let general = modal::general(&lin, speed).expect("the general route");
    assert!(skew.modes.iter().all(|m| m.lambda.re == 0.0));
    assert!(general.modes.iter().any(|m| m.lambda.re != 0.0));
    // on either route each mode's conjugate is a mode with the conjugate
    // shape, exactly (clusters and chains of close ones take their
    // mirrors' vectors)
    for m in [&skew, &general] {
        for mode in &m.modes {
            let mirror = mode.shape.map(|v| v.conj());
            assert!(
                m.modes
                    .iter()
                    .any(|o| o.lambda == mode.lambda.conj() && o.shape == mirror),
                "no conjugate of the mode at {}",
                mode.lambda
            );
        }
    }
    for m in [&skew, &general] {
        assert_eq!(m.modes.len(), 2 * (system.dof() - 1));
        for mode in &m.modes {
            assert!(residual(&lin, speed, mode.lambda, &mode.shape) < 1e-13);
        }
        // a group of 100: 97 absorber mode pairs at its order
        for order in [2.0, 4.0] {
            let at: Vec<_> = m
                .modes
                .iter()
                .filter(|x| (x.lambda.im - order * speed).abs() < 1e-9 * order * speed)
                .map(|x| x.shape.clone())
                .collect();
            assert_eq!(at.len(), 97, "order {order}");
            let sv = nalgebra::DMatrix::from_columns(&at)
                .svd(false, false)
                .singular_values;
            assert!(sv.iter().all(|&v| v > 1e-3), "order {order}: {}", sv.min());
        }
    }
}

#[test]
fn the_cyclic_solver_refuses_what_is_not_symmetric() {
    let single = SystemBuilder::new(2.0, 0.5, 400.0, 3.0)
        .group(4, 0.05, 0.3, 4.0, 10.0)
        .absorber(0.01, 0.2, 3.0, 30.0)
        .build()
        .unwrap();
    let e = modal::cyclic::modes(&single).unwrap_err();
    assert!(e.to_string().contains("belongs to no group"), "{e}");
    // a group of four balanced but unevenly spaced (0, 60, 180, 240 deg)
    let mut uneven = layout(3.0);
    let group: Vec<usize> = uneven.groups()[0].clone();
    for (k, deg) in group.iter().zip([0.0f64, 60.0, 180.0, 240.0]) {
        uneven.absorbers[*k].angle = deg.to_radians();
    }
    assert!(uneven.is_balanced());
    let e = modal::cyclic::modes(&uneven).unwrap_err();
    assert!(e.to_string().contains("not evenly spaced"), "{e}");
    // the dense solver still takes it
    assert!(modal::solve(&uneven).is_ok());
    // unequal absorbers in a group
    let mut unequal = layout(3.0);
    let first = unequal.groups()[0][0];
    unequal.absorbers[first].damping = 0.1;
    let e = modal::cyclic::modes(&unequal).unwrap_err();
    assert!(e.to_string().contains("not identical"), "{e}");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]

    #[test]
    fn the_cyclic_modes_classify_as_the_dense_ones(
        system in cpva::modal::strategy::arb_resolved_system()
    ) {
        use cpva::modal::classify::census;
        let dense = modal::of(&system).unwrap();
        let cyclic = modal::cyclic::modes(&system).unwrap().to_modes(&system);
        proptest::prop_assert_eq!(dense.modes.len(), cyclic.modes.len());
        proptest::prop_assert_eq!(census(&system, &dense), census(&system, &cyclic));
        // mode by mode where a mode is alone in its cluster (inside a
        // cluster the basis is arbitrary: the census above compares ranks)
        let isolated = |m: &modal::Modes| {
            let kinds = m.kinds(&system);
            let mut v: Vec<_> = m
                .modes
                .iter()
                .zip(kinds)
                .filter(|(x, _)| m.clusters[x.cluster].len() == 1)
                .map(|(_, k)| k)
                .collect();
            v.sort();
            v
        };
        proptest::prop_assert_eq!(isolated(&dense), isolated(&cyclic));
        // every shape solves Eq. (11) on the full matrices
        let lin = Linear::of(&system);
        for m in &cyclic.modes {
            let r = residual(&lin, system.rotor.speed, m.lambda, &m.shape);
            proptest::prop_assert!(r < 1e-12, "residual {:e}", r);
        }
    }
}

#[test]
fn damped_modes_solve_the_damped_equation_and_a_fixed_frame_damper_stabilizes() {
    use cpva::system::Linear;
    use nalgebra::DMatrix;
    use num_complex::Complex64 as C64;
    // each damped mode's shape solves (lambda^2 M + lambda (Omega G + D) + K
    // + Omega H) phi = 0 to round-off: the example at its own damping (a
    // few percent), and a layout above the bearing's critical speed with
    // only the bearing damper, which acting in the fixed frame must damp
    // every mode (a damper turning with the rotor would drive the forward
    // whirls there)
    let example = std::fs::read_to_string(format!(
        "{}/examples/four-bladed-damped.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let mut fast = cpva::system::SystemBuilder::new(10.0, 1.0, 1.0e4, 45.0)
        .group(4, 0.05, 0.3, 2.0, 0.0)
        .group(3, 0.04, 0.25, 4.0, 7.0)
        .build()
        .unwrap();
    fast.rotor.bearing_damping = 20.0;
    let critical = (fast.rotor.bearing_stiffness / fast.total_mass()).sqrt();
    assert!(fast.rotor.speed > critical);
    for system in [cpva::system::System::from_toml(&example).unwrap(), fast] {
        let lin = Linear::of(&system);
        let omega = system.rotor.speed;
        let k = lin.stiffness(omega) + &lin.H * omega;
        let g = &lin.G * omega + &lin.D;
        let c = |m: &DMatrix<f64>| m.map(|v| C64::new(v, 0.0));
        let (m, g, k) = (c(&lin.M), c(&g), c(&k));
        let modes = cpva::modal::damped(&system).unwrap();
        let largest = modes
            .modes
            .iter()
            .map(|m| m.lambda.norm())
            .fold(0.0, f64::max);
        let size = k.norm() + largest * g.norm() + largest * largest * m.norm();
        for mode in &modes.modes {
            let l = mode.lambda;
            let p = &m * (l * l) + &g * l + &k;
            let r = (&p * &mode.shape).norm();
            assert!(r <= 1e-10 * size, "lambda {l}: residual {r:e} of {size:e}");
            // nothing grows; a mode that moves the rotor centre decays (a
            // group's pure absorber modes stay undamped without dampers of
            // their own)
            assert!(l.re <= 1e-12 * largest, "lambda {l} grows");
            let translation = mode.shape[0].norm().hypot(mode.shape[1].norm());
            if translation > 1e-6 {
                assert!(l.re < -1e-9 * largest, "lambda {l} decays");
            }
        }
    }
}

/// An unbalanced layout's modes about its relative equilibrium: every mode
/// solves Eq. (11) with the matrices linearized there, the rigid rotation
/// (z x c0, 1, 0) is in the kernel of K with G applied to it not zero
/// (what the deflation about q = 0 cannot take), and the eigenvalues agree
/// with a dense Schur decomposition of the whole first-order form
/// (nalgebra's, without the deflation: its double zero keeps only about
/// half the digits, the rest agree to round-off). At the file's speed the
/// solve takes the skew-symmetric route (the raised stiffness of
/// [`modal::about_equilibrium`]), at 140 and 200 rad/s the general one;
/// neither shares a decomposition with the Schur form.
#[test]
fn an_unbalanced_layout_has_its_modes_about_its_equilibrium() {
    let text = include_str!("../examples/four-bladed-uneven.toml");
    let example = cpva::system::System::from_toml(text).unwrap();
    assert!(!example.is_balanced());
    // at the file's speed (the skew-symmetric route), near the bearing
    // critical speed (a fluttering pair) and above it (the general route:
    // the stiffness is no longer definite)
    for (speed, skew) in [(example.rotor.speed, true), (140.0, false), (200.0, false)] {
        let mut system = example.clone();
        system.rotor.speed = speed;
        unbalanced_modes_agree(&system, skew);
    }
}

fn unbalanced_modes_agree(system: &System, skew: bool) {
    let system = system.clone();
    let modes = modal::about_equilibrium(&system, false).expect("an equilibrium");
    let q0 = modes.equilibrium.clone().expect("about q0");
    let lin = Linear::at(&system, &q0);
    let omega = system.rotor.speed;
    let n = system.dof();
    assert_eq!(modes.modes.len(), 2 * n - 2);
    for m in &modes.modes {
        let r = residual(&lin, omega, m.lambda, &m.shape);
        assert!(r < 1e-13, "residual {r:e} at {}", m.lambda);
    }
    // below the speed where the stiffness loses its definiteness the raised
    // stiffness K~_rr + g g^T is definite: the skew-symmetric route, whose
    // eigenvalues are exactly imaginary; above it the general route's are
    // not all
    assert_eq!(
        modes.modes.iter().all(|m| m.lambda.re == 0.0),
        skew,
        "the skew-symmetric route at {} rad/s",
        omega
    );
    // the rigid rotation: K v = 0, G v != 0
    let v = &modes.rigid;
    let k = lin.stiffness(omega);
    let kv = (&k * v).norm() / (k.norm() * v.norm());
    let gv = (&lin.G * v).norm() / (lin.G.norm() * v.norm());
    assert!(kv < 1e-13, "K v = {kv:e}");
    assert!(
        gv > 1e-6,
        "G v = {gv:e}: the offset rotation is gyroscopically coupled"
    );
    // against the whole first-order form, undeflated
    let m_inv = lin.M.clone().try_inverse().unwrap();
    let mut a = nalgebra::DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    let mk = -(&m_inv * &k);
    let mg = -(&m_inv * &lin.G) * omega;
    for i in 0..n {
        for j in 0..n {
            a[(n + i, j)] = mk[(i, j)];
            a[(n + i, n + j)] = mg[(i, j)];
        }
    }
    let schur = nalgebra::linalg::Schur::new(a);
    let mut full: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
    full.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let largest = full.last().unwrap().norm();
    // the double zero, to about half the digits
    assert!(full[1].norm() < 1e-6 * largest, "{}", full[1]);
    let mut rest: Vec<C64> = full[2..].to_vec();
    for m in &modes.modes {
        let k = (0..rest.len())
            .min_by(|&i, &j| {
                (rest[i] - m.lambda)
                    .norm()
                    .total_cmp(&(rest[j] - m.lambda).norm())
            })
            .unwrap();
        let d = (rest.swap_remove(k) - m.lambda).norm() / largest;
        assert!(d < 1e-10, "eigenvalue {} off by {d:e}", m.lambda);
    }
    // the imbalance couples rotation and translation: some mode is mixed
    let kinds = modes.kinds(&system);
    assert!(kinds.contains(&modal::classify::Kind::Mixed), "{kinds:?}");
}

/// The special values that the modal claims' statements and formulas treat
/// apart, as features of a drawn layout.
fn boundary_features(system: &System) -> Vec<&'static str> {
    use cpva::system::layout::same_order;
    let mut out = Vec::new();
    let groups = system.groups();
    let orders: Vec<f64> = groups
        .iter()
        .map(|g| system.absorbers[g[0]].order())
        .collect();
    let sizes: Vec<usize> = groups.iter().map(Vec::len).collect();
    if orders
        .iter()
        .enumerate()
        .any(|(i, a)| orders[..i].iter().any(|b| same_order(*a, *b)))
    {
        out.push("two groups at one order");
    }
    if orders.iter().any(|&n| same_order(n, 1.0)) {
        out.push("a group at order 1");
    }
    if orders
        .iter()
        .any(|&n| same_order(n, n.round()) && !same_order(n, 1.0))
    {
        out.push("an integer order other than 1");
    }
    if orders
        .iter()
        .any(|&n| same_order(n, (n - 0.5).round() + 0.5))
    {
        out.push("a half-integer order");
    }
    if sizes.contains(&2) {
        out.push("a pair");
    }
    if sizes.contains(&3) {
        out.push("a group of three");
    }
    for (deg, name) in [
        (0.0, "an offset of 0 deg"),
        (45.0, "an offset of 45 deg"),
        (90.0, "an offset of 90 deg"),
    ] {
        let beta = f64::to_radians(deg);
        if groups
            .iter()
            .any(|g| (system.absorbers[g[0]].angle - beta).abs() < 1e-12)
        {
            out.push(name);
        }
    }
    let critical = (system.rotor.bearing_stiffness / system.total_mass()).sqrt();
    let ratio = system.rotor.speed / critical;
    let across = cpva::system::strategy::ACROSS_CRITICAL;
    if (ratio - (1.0 - across)).abs() < 1e-9 {
        out.push("just below the bearing critical speed");
    }
    if (ratio - (1.0 + across)).abs() < 1e-9 {
        out.push("just above the bearing critical speed");
    }
    let definiteness = Linear::of(system)
        .definiteness_speed(critical)
        .map(|d| system.rotor.speed / d);
    if definiteness.is_some_and(|r| (r - (1.0 - across)).abs() < 1e-6) {
        out.push("just below the loss of definiteness");
    }
    if definiteness.is_some_and(|r| (r - (1.0 + across)).abs() < 1e-6) {
        out.push("just above the loss of definiteness");
    }
    out
}

/// The speed where the stiffness loses definiteness, against the closed
/// form of s3-orthogonality for groups of three or more, `Omega^2 = k_r /
/// (m_tot + sum m r / (2 l))`: on eq13's counterexample layout 13.602 rad/s,
/// below the bearing critical speed 13.640; and the stiffness is definite
/// just below it and not just above.
#[test]
fn the_stiffness_loses_definiteness_where_the_closed_form_says() {
    for (count, order) in [(3, 2.5), (4, 1.2), (6, 4.0)] {
        let system = SystemBuilder::new(2.0, 0.5, 400.0, 30.0)
            .group(count, 0.05, 0.3, order, 0.0)
            .build()
            .unwrap();
        let critical = (400.0 / system.total_mass()).sqrt();
        let lin = Linear::of(&system);
        let found = lin.definiteness_speed(critical).expect("a crossing");
        let extra: f64 = system
            .absorbers
            .iter()
            .map(|a| a.mass * a.path_radius / (2.0 * a.pivot_radius))
            .sum();
        let closed = (400.0 / (system.total_mass() + extra)).sqrt();
        assert!(
            (found - closed).abs() <= 1e-10 * closed,
            "{found} against {closed}"
        );
        assert!(found < critical);
        let off_mu = |omega: f64| {
            let k = lin.stiffness(omega);
            let keep: Vec<usize> = (0..k.nrows()).filter(|&i| i != 2).collect();
            nalgebra::DMatrix::from_fn(keep.len(), keep.len(), |i, j| k[(keep[i], keep[j])])
                .symmetric_eigenvalues()
                .min()
        };
        assert!(off_mu(found * (1.0 - 1e-6)) > 0.0);
        assert!(off_mu(found * (1.0 + 1e-6)) < 0.0);
        if count == 3 {
            assert!((found - 13.602).abs() < 5e-4 && (critical - 13.640).abs() < 5e-4);
        }
    }
}

/// The cases the modal claims draw at the binary's default reach the
/// values their statements or formulas treat apart: groups sharing an
/// order and order 1 (x-mode-counts' rule changes there, and the classical
/// frequency equation's poles merge), pairs and groups of three (the
/// smallest sizes the count rule and s3-mode-types speak of), integer and
/// half-integer orders, the offsets 0, 45 and 90 degrees, and speeds just
/// across the bearing critical speed and the loss of definiteness (where
/// the modal energies change sign and the dense solve changes route). A
/// rule that held only because its
/// cases never went there would show here first.
#[test]
fn the_modal_claims_default_cases_reach_the_special_values() {
    use cpva::claim::{RunConfig, draw_cases};
    use cpva::proofs;
    let wanted = [
        "two groups at one order",
        "a group at order 1",
        "an integer order other than 1",
        "a half-integer order",
        "a pair",
        "a group of three",
        "an offset of 0 deg",
        "an offset of 45 deg",
        "an offset of 90 deg",
        "just below the bearing critical speed",
        "just above the bearing critical speed",
        "just below the loss of definiteness",
        "just above the loss of definiteness",
    ];
    let config = RunConfig::default();
    let claims: [(&str, Vec<System>); 3] = [
        (
            "x-mode-counts",
            draw_cases(&proofs::beyond::mode_counts::CLAIM, &config),
        ),
        (
            "s3-mode-types",
            draw_cases(&proofs::s3::mode_types::CLAIM, &config),
        ),
        (
            "s3-classical-modes",
            draw_cases(&proofs::s3::classical_modes::CLAIM, &config),
        ),
    ];
    for (id, cases) in &claims {
        let seen: std::collections::BTreeSet<&str> =
            cases.iter().flat_map(|s| boundary_features(s)).collect();
        for w in wanted {
            assert!(seen.contains(w), "{id}: no default case has {w}");
        }
    }
}

/// A dense solve tells its stages in order: about an unbalanced layout's
/// equilibrium the equilibrium first, then the first-order form of order
/// `2n - 2`, its decomposition (the skew-symmetric route there), the
/// shapes; on the general route each cluster of repeated eigenvalues that
/// needs an invariant subspace is told with how many are done, from 0 to
/// one less than their number. The stages are what `cpva modes` shows on a
/// terminal.
#[test]
fn a_dense_solve_tells_its_stages_in_order() {
    use cpva::modal::Stage;
    let text = include_str!("../examples/four-bladed-uneven.toml");
    let system = System::from_toml(text).unwrap();
    let r = 2 * (system.dof() - 1);
    let mut told = Vec::new();
    cpva::modal::solve_reporting(&system, &mut |s| told.push(s)).unwrap();
    assert_eq!(
        told,
        [
            Stage::Equilibrium,
            Stage::FirstOrder(r),
            Stage::Decomposition {
                order: r,
                skew: true
            },
            Stage::Shapes
        ]
    );
    // damped: the general route, and a group's repeated absorber modes
    // (eight absorbers at one order: the patterns 2, 3, 4 away from the
    // rotor, 3 and 5 repeated) need their subspaces
    let system = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(8, 0.1, 0.3, 3.0, 0.0)
        .damping(0.0, 0.5)
        .build()
        .unwrap();
    let r = 2 * (system.dof() - 1);
    let mut told = Vec::new();
    cpva::modal::damped_reporting(&system, &mut |s| told.push(s)).unwrap();
    assert_eq!(told[0], Stage::FirstOrder(r));
    assert_eq!(
        told[1],
        Stage::Decomposition {
            order: r,
            skew: false
        }
    );
    assert_eq!(told.last(), Some(&Stage::Shapes));
    let subspaces: Vec<(usize, usize)> = told
        .iter()
        .filter_map(|s| match s {
            Stage::Subspace { done, total } => Some((*done, *total)),
            _ => None,
        })
        .collect();
    assert!(!subspaces.is_empty(), "{told:?}");
    let total = subspaces[0].1;
    assert_eq!(
        subspaces,
        (0..total).map(|d| (d, total)).collect::<Vec<_>>(),
        "counted from 0 to one less than their number"
    );
    assert_eq!(
        Stage::Subspace { done: 1, total: 4 }.to_string(),
        "invariant subspaces of repeated eigenvalues, 1 of 4 done"
    );
}

/// The damped modes about an unbalanced layout's equilibrium (absorber
/// dampers only: a bearing damper is refused there): every mode solves
/// `(lambda^2 M + lambda (Omega G + D) + K) phi = 0` with the matrices
/// linearized at `q0`, and the eigenvalues agree with a dense Schur
/// decomposition of the whole damped first-order form, undeflated; every
/// mode decays.
#[test]
fn an_unbalanced_layout_has_its_damped_modes_about_its_equilibrium() {
    let text = include_str!("../examples/four-bladed-uneven.toml");
    let mut system = System::from_toml(text).unwrap();
    for a in &mut system.absorbers {
        a.damping = 0.5;
    }
    assert!(!system.is_balanced());
    let modes = modal::damped(&system).expect("damped modes about q0");
    let q0 = modes.equilibrium.clone().expect("about q0");
    let lin = Linear::at(&system, &q0);
    let omega = system.rotor.speed;
    let n = system.dof();
    assert_eq!(modes.modes.len(), 2 * n - 2);
    let k = lin.stiffness(omega) + &lin.H * omega;
    let c = &lin.G * omega + &lin.D;
    let complex = |m: &nalgebra::DMatrix<f64>| m.map(|v| C64::new(v, 0.0));
    let largest_lambda = modes
        .modes
        .iter()
        .map(|m| m.lambda.norm())
        .fold(0.0, f64::max);
    for m in &modes.modes {
        let l = m.lambda;
        let r = (complex(&lin.M) * (l * l) + complex(&c) * l + complex(&k)) * &m.shape;
        let scale = (l.norm_sqr() * lin.M.abs().sum() + l.norm() * c.abs().sum() + k.abs().sum())
            * m.shape.iter().map(|v| v.norm()).sum::<f64>();
        assert!(
            r.norm() / scale < 1e-13,
            "residual {:e} at {l}",
            r.norm() / scale
        );
        assert!(l.re < -1e-9 * largest_lambda, "lambda {l} decays");
    }
    let m_inv = lin.M.clone().try_inverse().unwrap();
    let mut a = nalgebra::DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
    }
    let (mk, mc) = (-(&m_inv * &k), -(&m_inv * &c));
    for i in 0..n {
        for j in 0..n {
            a[(n + i, j)] = mk[(i, j)];
            a[(n + i, n + j)] = mc[(i, j)];
        }
    }
    let mut full: Vec<C64> = nalgebra::linalg::Schur::new(a)
        .complex_eigenvalues()
        .iter()
        .copied()
        .collect();
    full.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let largest = full.last().unwrap().norm();
    assert!(
        full[1].norm() < 1e-6 * largest,
        "the double zero: {}",
        full[1]
    );
    let mut rest: Vec<C64> = full[2..].to_vec();
    for m in &modes.modes {
        let k = (0..rest.len())
            .min_by(|&i, &j| {
                (rest[i] - m.lambda)
                    .norm()
                    .total_cmp(&(rest[j] - m.lambda).norm())
            })
            .unwrap();
        let d = (rest.swap_remove(k) - m.lambda).norm() / largest;
        assert!(d < 1e-10, "eigenvalue {} off by {d:e}", m.lambda);
    }
}
