//! The forced time domain (`cpva::simulate`): the loads summed blade by
//! blade against their Fourier route, the start that holds the mean speed,
//! the harmonic fit, the residual against the linear steady state shrinking
//! with the amplitude, and the errors.

use cpva::response::Plant;
use cpva::response::table::harmonics;
use cpva::simulate::strategy::{ForcedCase, four_bladed, weights};
use cpva::simulate::*;
use cpva::system::{Substructures, SystemBuilder};
use num_complex::Complex64 as C64;
use std::f64::consts::TAU;

fn loads() -> Substructures {
    Substructures {
        n: 5,
        radius: 0.4,
        p: vec![1.5, 0.7, -0.3, 0.2, 0.1, 0.4, -0.2],
        q: vec![0.0, 0.2, 0.5, -0.1, 0.3, 0.2, 0.1],
        s: vec![0.8, -0.4, 0.6, 0.3, -0.2, 0.5, 0.3],
        t: vec![0.0, 0.3, -0.2, 0.4, 0.1, -0.3, 0.2],
        deviations: Vec::new(),
    }
}

/// The blade-by-blade sum at any instant equals the series of the net
/// loads (projected by `Substructures::net_loads`) at that instant: two
/// routes to one force, one through Fourier coefficients, one not.
#[test]
fn blade_by_blade_loads_match_the_net_spectra() {
    // the ideal blades, and blades that are not all alike (one heavier,
    // one lagging, one off its place: the loads the simulation drives with
    // place each blade where the net loads do, which x-dissimilar-loads
    // holds against the closed form)
    let dissimilar = Substructures {
        deviations: vec![
            cpva::system::Deviation {
                k: 1,
                amplitude: 1.2,
                lag_deg: 0.0,
                offset_deg: 0.0,
            },
            cpva::system::Deviation {
                k: 3,
                amplitude: 1.0,
                lag_deg: 7.0,
                offset_deg: 0.0,
            },
            cpva::system::Deviation {
                k: 4,
                amplitude: 0.9,
                lag_deg: -3.0,
                offset_deg: 11.0,
            },
        ],
        ..loads()
    };
    for subs in [loads(), dissimilar] {
        let omega = 7.0;
        let net = subs.net_loads(0.0).expect("valid loads");
        for k in 0..13 {
            let t = 0.037 * k as f64;
            let direct = load_forces(&subs, omega, t, 0.0, 0.0);
            let series = |s: &cpva::numeric::Spectrum| {
                (0..=s.max_order())
                    .map(|n| {
                        let a = n as f64 * omega * t;
                        s.cos[n] * a.cos() + s.sin[n] * a.sin()
                    })
                    .sum::<f64>()
            };
            let expected = [series(&net.fx), series(&net.fy), series(&net.torque)];
            for (d, e) in direct.iter().zip(expected) {
                assert!(
                    (d - e).abs() <= 1e-12 * net.force_scale,
                    "{d} vs {e} at t = {t}"
                );
            }
        }
    }
    // turned by mu, the force turns with the body; the torque does not
    let (subs, omega) = (loads(), 7.0);
    let mu = 0.3;
    let [fx, fy, tq] = load_forces(&subs, omega, 0.11, 0.0, 0.0);
    let [gx, gy, gq] = load_forces(&subs, omega, 0.11, mu, 0.0);
    assert!((gx - (mu.cos() * fx - mu.sin() * fy)).abs() < 1e-13);
    assert!((gy - (mu.sin() * fx + mu.cos() * fy)).abs() < 1e-13);
    assert!((gq - tq).abs() < 1e-13);
}

/// The drive torque is the mean load torque turned, `N L S_0` (the
/// constant of Eq. (7) with its sign), and `P(0)` is the zero-mean
/// antiderivative at 0: its derivative is the torque's oscillating part.
#[test]
fn the_torque_parts_hold_the_mean_speed() {
    let subs = loads();
    let omega = 7.0;
    let (mean, p0) = torque_parts(&subs, omega);
    let expected = -f64::from(subs.n) * subs.radius * subs.s[0];
    assert!((mean - expected).abs() < 1e-12, "{mean} vs {expected}");
    // P(t) = P(0) + integral of (T - mean) from 0 to t, and P has zero mean
    // over a revolution: integrate numerically (Simpson, fine grid)
    let period = TAU / omega;
    let steps = 4000;
    let h = period / steps as f64;
    let torque = |t: f64| load_forces(&subs, omega, t, 0.0, 0.0)[2] - mean;
    let mut p = p0;
    let mut mean_p = 0.0;
    for k in 0..steps {
        let t = k as f64 * h;
        mean_p += p * h / period;
        p += h / 6.0 * (torque(t) + 4.0 * torque(t + h / 2.0) + torque(t + h));
    }
    assert!((p - p0).abs() < 1e-9, "P is periodic: {p} vs {p0}");
    assert!(
        mean_p.abs() < 1e-6 * (1.0 + p0.abs()),
        "zero mean: {mean_p}"
    );
    // a wrong sign of P(0) would give a mean of 2 P(0)
    assert!(p0.abs() > 1e-3, "the test needs a torque with a sine part");
}

/// The fit recovers a mean, a drift, a curvature and harmonics written into
/// a history by hand, to round-off, and rejects a window the history does
/// not hold.
#[test]
fn the_fit_recovers_what_was_written() {
    let omega = 3.0;
    let per = 32;
    let revolutions = 5;
    let amplitudes = [
        C64::new(0.3, -0.2),
        C64::new(0.0, 0.0),
        C64::new(-0.1, 0.05),
    ];
    let mut history = History {
        omega,
        t: Vec::new(),
        q: Vec::new(),
        qd: Vec::new(),
        per_revolution: per,
        drive: 0.0,
        governor: None,
        steps: 0,
    };
    for m in 0..=revolutions * per {
        let t = TAU * m as f64 / (omega * per as f64);
        let mut v = 0.7 + 0.01 * t + 0.002 * t * t;
        for (k, a) in amplitudes.iter().enumerate() {
            v += (a * C64::from_polar(1.0, (k + 1) as f64 * omega * t)).re;
        }
        history.t.push(t);
        history.q.push(vec![v]);
        history.qd.push(vec![0.0]);
    }
    let fitted = fit(&history, 4, 6).expect("a window of whole revolutions");
    for (k, a) in amplitudes.iter().enumerate() {
        assert!(
            (fitted.amplitudes[0][k] - a).norm() < 1e-12,
            "order {}",
            k + 1
        );
    }
    let start = history.t[history.t.len() - 4 * per];
    // at the window's start t_0: value, slope, half the second derivative
    assert!((fitted.mean[0] - (0.7 + 0.01 * start + 0.002 * start * start)).abs() < 1e-12);
    assert!((fitted.drift[0] - (0.01 + 0.004 * start)).abs() < 1e-12);
    assert!((fitted.curvature[0] - 0.002).abs() < 1e-12);
    assert!(fitted.residual[0] < 1e-12);
    assert!(fit(&history, 6, 6).is_err(), "more revolutions than held");
    assert!(fit(&history, 4, 16).is_err(), "an order the samples alias");
}

/// The largest difference between the simulated and the linear harmonics,
/// over the largest amplitude, in the claim's dimensionless coordinates.
fn departure(case: &ForcedCase) -> f64 {
    let system = &case.system;
    let run = steady_run(system, &mut |_| {}).expect("the example settles");
    let plant = Plant::of(system).expect("balanced");
    let w = weights(system);
    let (mut worst, mut size) = (0.0f64, 0.0f64);
    for (k, h) in harmonics(system).expect("loads").iter().enumerate() {
        let s = plant.steady(h).expect("damped");
        for (c, (lin, wi)) in s.rotor.iter().chain(&s.absorbers).zip(&w).enumerate() {
            let sim = run.fitted.amplitudes[c][k];
            worst = worst.max((sim - lin).norm() * wi);
            size = size.max(lin.norm() * wi);
        }
    }
    worst / size
}

/// On the four-bladed example the departure from the linear steady state
/// is first order in the amplitude, relative to the response (second order
/// in absolute terms): tenfold smaller loads, a tenfold smaller share (the
/// quadratic terms of the equations give an error of relative size `a`);
/// measured 2.1e-4 at `a = 1e-2` and 2.1e-5 at `1e-3`, about `0.02 a`. At
/// the bottom of the claim's amplitudes, `1e-5`, the share stays below
/// `0.05 a` (the integration's tolerance is not what limits it), far inside
/// the claim's bound `a / (2 zeta)`.
#[test]
fn the_departure_shrinks_with_the_amplitude() {
    let large = departure(&four_bladed(1e-2));
    let small = departure(&four_bladed(1e-3));
    let least = departure(&four_bladed(1e-5));
    println!("relative departure: {large:e} at 1e-2, {small:e} at 1e-3, {least:e} at 1e-5");
    assert!(large > 1e-5, "the nonlinear terms show at 1e-2: {large:e}");
    assert!(
        (8.0..12.5).contains(&(large / small)),
        "first order in the amplitude: {large:e} then {small:e}"
    );
    for (a, d) in [(1e-2, large), (1e-3, small), (1e-5, least)] {
        assert!(d < 0.05 * a, "about 0.02 a at a = {a:e}: {d:e}");
    }
    let zeta = least_damping_ratio(&four_bladed(1e-5).system).expect("damped");
    assert!(
        least < 0.01 * 1e-5 / (2.0 * zeta),
        "a hundredth of the bound"
    );
}

/// The start holds the mean speed: after settling, the rotor's rotation
/// neither drifts at first order nor keeps the rate of a start from rest.
#[test]
fn the_rotation_does_not_drift() {
    let case = four_bladed(1e-3);
    let run = steady_run(&case.system, &mut |_| {}).expect("settles");
    let omega = case.system.rotor.speed;
    let drift = run.fitted.drift[2].abs() / omega;
    // from rest it would drift at P(0) / J_tot
    let subs = case.system.substructures.as_ref().expect("loads");
    let (_, p0) = torque_parts(subs, omega);
    let from_rest = p0.abs() / case.system.total_inertia() / omega;
    println!("drift {drift:e}, from rest {from_rest:e}");
    assert!(from_rest > 0.0);
    assert!(drift < 1e-3 * from_rest, "{drift:e} against {from_rest:e}");
}

/// A system without damping has no steady state to read (its transients
/// never die), and one without substructures nothing to simulate: both are
/// refused by name.
#[test]
fn undamped_or_unforced_systems_are_refused() {
    let bare = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(4, 0.5, 0.3, 4.0, 0.0)
        .substructures(loads())
        .build()
        .expect("valid");
    match steady_run(&bare, &mut |_| {}) {
        Err(e @ SimulateError::Undamped { .. }) => {
            let text = e.to_string();
            assert!(text.contains("bearing_damping"), "{text}");
        }
        other => panic!("expected Undamped, got {other:?}"),
    }
    let unforced = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(4, 0.5, 0.3, 4.0, 0.0)
        .damping(300.0, 2.0)
        .build()
        .expect("valid");
    assert!(matches!(
        simulate(&unforced, &Settings::default(), &mut |_| {}),
        Err(SimulateError::NoLoads)
    ));
}

/// The least damped mode of the example is an absorber mode at the blade
/// order, its rate `zeta n Omega` for the absorbers' damping ratio.
#[test]
fn the_settling_rate_is_the_least_damped_mode() {
    let case = four_bladed(1e-3);
    let (rate, frequency) = settling_rate(&case.system).expect("damped");
    let omega = case.system.rotor.speed;
    assert!(
        (frequency / omega - 4.0).abs() < 0.05,
        "{}",
        frequency / omega
    );
    let zeta = rate / frequency;
    assert!(zeta > 0.01 && zeta <= 0.03, "{zeta}");
}

/// The book's time-history figure shows what the book says of it: tuned to
/// the blade order (damping ratio 0.01) the rotor's rotation swings at
/// about a fifth of the locked rotor's (the linear ratio is 0.2 there:
/// with this small an absorber inertia the damping leaves a fair part),
/// and the linear steady state lies on the simulated curve.
#[test]
fn the_time_history_figure_shows_the_tuning() {
    let figure = cpva::proofs::figures::named("time-history")
        .expect("the figure is drawn")
        .expect("the figure computes");
    let swing = |k: usize| {
        figure.layers[k]
            .points
            .iter()
            .fold(0.0f64, |a, p| a.max(p.1.abs()))
    };
    let (locked, tuned) = (swing(0), swing(1));
    println!("rotation swing: locked {locked:e}, tuned {tuned:e}");
    assert!(tuned > 0.1 * locked && tuned < 0.3 * locked);
    // every cross sits on a sample of the simulated curve
    for &(x, y) in &figure.layers[2].points {
        let on = figure.layers[1]
            .points
            .iter()
            .find(|p| (p.0 - x).abs() < 1e-9)
            .expect("a cross at a sample time");
        assert!((on.1 - y).abs() < 0.01 * tuned, "{x}: {} vs {y}", on.1);
    }
}

/// The detuned steady state: with no detuning it is the linear steady
/// state (a dense solve against the block solver); with the circular law
/// at a small swing its departure is the closed form the claim
/// x-large-amplitude states (`leading_departure`), sign, phase and the
/// damping's factor included, at held speed and at constant drive torque
/// (where the speed's rise takes `8 N_g m l r / J_tot` of it back); a
/// hardening law turns it round; near the jump it refuses rather than
/// report a number.
#[test]
fn the_detuned_steady_state_departs_as_the_closed_form_says() {
    use cpva::simulate::detuning::{
        Drive, circular_order_ratio, detuned_steady, leading_departure,
    };
    use cpva::simulate::strategy::swing_case;
    let case = swing_case(0.01, 0.025, [0.3, -0.2, 0.7, 0.4]).expect("a case");
    let s = &case.system;
    let h = harmonics(s).unwrap()[3];
    let plant = Plant::of(s).unwrap();
    let linear = plant.steady(&h).unwrap();
    let same = detuned_steady(s, &h, &|_| 1.0, Drive::Speed).unwrap();
    assert!((same.q[2] - linear.rotor[2]).norm() < 1e-10 * linear.rotor[2].norm());
    assert!((same.swings[0] - 0.01).abs() < 1e-12);
    let a = &s.absorbers[0];
    for drive in [Drive::Speed, Drive::Torque] {
        let d = detuned_steady(s, &h, &circular_order_ratio, drive).unwrap();
        let phi = d.q[3] / a.path_radius;
        let ratio = (d.q[2] - linear.rotor[2]) / leading_departure(s, phi, drive);
        assert!((ratio - 1.0).norm() < 0.01, "{drive:?}: {ratio}");
        if drive == Drive::Torque {
            let rise =
                4.0 * a.mass * a.pivot_radius * a.path_radius * 1e-4 / (2.0 * s.total_inertia());
            assert!((d.speed_rise / rise - 1.0).abs() < 0.01, "{}", d.speed_rise);
        }
    }
    let held = leading_departure(s, C64::new(0.01, 0.0), Drive::Speed);
    let torque = leading_departure(s, C64::new(0.01, 0.0), Drive::Torque);
    let share = 8.0 * 4.0 * a.mass * a.pivot_radius * a.path_radius / s.total_inertia();
    assert!(((held - torque) / held - share).norm() < 1e-12);
    // a hardening law turns the departure round
    let d = detuned_steady(s, &h, &circular_order_ratio, Drive::Speed).unwrap();
    let hard = detuned_steady(s, &h, &|t| 1.0 + t * t / 16.0, Drive::Speed).unwrap();
    let turned = (hard.q[2] - linear.rotor[2]) / (d.q[2] - linear.rotor[2]);
    assert!((turned + 1.0).norm() < 0.01, "{turned}");
    // past the jump of the softening path there is no steady state near
    // the linear one
    let far = swing_case(0.6, 0.01, [0.3, -0.2, 0.7, 0.4]).unwrap();
    let h = harmonics(&far.system).unwrap()[3];
    let err = detuned_steady(&far.system, &h, &circular_order_ratio, Drive::Torque).unwrap_err();
    assert!(err.contains("jump"), "{err}");
}

/// The book's large-amplitude figure shows what the book says of it: the
/// simulated departure grows as the swing squared at small swings, lies on
/// the first-order detuning within the claim's bound (a fifth at this
/// damping) over the claim's swings, and crosses 5 % of the locked rotor's
/// vibration near the swing the caption names.
#[test]
fn the_large_amplitude_figure_grows_as_the_swing_squared() {
    let figure = cpva::proofs::figures::named("large-amplitude")
        .expect("the figure is drawn")
        .expect("the figure computes");
    let simulated = &figure.layers[0].points;
    // slope in log-log between the two smallest swings
    let slope = (simulated[1].1 - simulated[0].1) / (simulated[1].0 - simulated[0].0);
    assert!((slope - 2.0).abs() < 0.1, "slope {slope}");
    // each simulated point in the claim's range of swings against the
    // detuned curve, interpolated
    let claimed = 0.05f64.log10()..=0.2f64.log10();
    for &(x, y) in simulated.iter().filter(|p| claimed.contains(&p.0)) {
        let curve = figure.layers[1].interpolate(x).expect("covered");
        let share = 10f64.powf(y - curve);
        assert!((share - 1.0).abs() < 0.2, "at {x}: {share}");
    }
    // the 5 % crossing of the simulated points against the caption
    let named: f64 = figure
        .caption
        .rsplit("swing of ")
        .next()
        .and_then(|t| t.split(' ').next())
        .and_then(|t| t.parse().ok())
        .expect("the caption names a swing");
    let five = 0.05f64.log10();
    let above = simulated.iter().position(|p| p.1 > five).expect("crosses");
    let (lo, hi) = (
        10f64.powf(simulated[above - 1].0),
        10f64.powf(simulated[above].0),
    );
    assert!(lo < named && named < hi * 1.1, "{lo} {named} {hi}");
}

/// `cpva simulate`'s default drive holds the mean speed: with the governor
/// the rotation's slow part is a thousandth of its vibration (with the
/// constant torque alone it drifts, and curves at claim x-drive-drift's
/// rate), and the governed
/// vibration is the steady state of the damped linear model with the
/// governor's spring and damper on the rotation added (a dense solve of
/// `Z + K_g + i w D_g`), order by order, to the integration's accuracy;
/// the governor itself moves the rotation at order 4 by 0.7 % in size, as
/// its doc says (a drive's stiffness against the part the absorbers left).
#[test]
fn the_governor_holds_the_speed_and_leaves_the_vibration() {
    let system =
        cpva::system::System::from_toml(include_str!("../examples/four-bladed-damped.toml"))
            .unwrap();
    let omega = system.rotor.speed;
    let governor = Governor::at(omega);
    let (settings, _, _) = settling_settings(&system, FIT_REVOLUTIONS).unwrap();
    let run = |g: Option<Governor>| {
        let start = forced_start(&system, g, None).unwrap();
        let h = simulate_from(&system, &start, &settings, &mut |_| {}).unwrap();
        fit(&h, FIT_REVOLUTIONS, 8).unwrap()
    };
    let (free, held) = (run(None), run(Some(governor)));
    let j = system.total_inertia();
    // the constant torque's curvature is T_2 / (2 J), the governor's none
    let (load, damper) = cpva::proofs::beyond::drive_drift::mean_torques(&system, true).unwrap();
    let t2 = load + damper;
    assert!(
        (2.0 * j * free.curvature[2] / t2 - 1.0).abs() < 1e-2,
        "{}",
        free.curvature[2]
    );
    // the slow part of the rotation over the fitted window: under the
    // constant torque a start's drift and the curvature (about 1e-5 rad
    // here), under the governor an offset of 1e-8 (T_2 over the
    // governor's stiffness, and what is left of its own transient)
    let window = FIT_REVOLUTIONS as f64 * TAU / omega;
    let slow = |f: &Fitted| {
        f.mean[2].abs() + f.drift[2].abs() * window + f.curvature[2].abs() * window * window
    };
    let vibration = held.amplitudes[2]
        .iter()
        .fold(0.0f64, |a, v| a.max(v.norm()));
    assert!(
        slow(&held) < 1e-2 * slow(&free),
        "{} against {}",
        slow(&held),
        slow(&free)
    );
    assert!(
        slow(&held) < 1e-3 * vibration,
        "{} against {vibration}",
        slow(&held)
    );
    // the governed linear model, order by order
    let linear = cpva::system::Linear::of(&system);
    let (kg, dg) = governor.gains(j);
    let n = system.dof();
    let mut size = 0.0f64;
    let mut worst = 0.0f64;
    // the rotation's misfit against the governed and the plain model
    let (mut governed_mu, mut plain_mu) = (0.0f64, 0.0f64);
    for h in harmonics(&system).unwrap() {
        let w = h.order * omega;
        let mut z = linear.dynamic_stiffness(omega, w);
        z[(2, 2)] += C64::new(kg, w * dg);
        let mut f = nalgebra::DVector::from_element(n, C64::new(0.0, 0.0));
        f[0] = h.fx;
        f[1] = h.fy;
        f[2] = h.torque;
        let q = z.lu().solve(&f).unwrap();
        let k = h.order as usize - 1;
        for c in 0..n {
            let simulated = held.amplitudes[c][k];
            size = size.max(q[c].norm());
            worst = worst.max((simulated - q[c]).norm());
        }
        let plain = Plant::of(&system).unwrap().steady(&h).unwrap().rotor[2];
        governed_mu = governed_mu.max((held.amplitudes[2][k] - q[2]).norm());
        plain_mu = plain_mu.max((held.amplitudes[2][k] - plain).norm());
        if h.order == 4.0 {
            let change = (q[2].norm() / plain.norm() - 1.0).abs();
            // the governor's doc: 0.7 % here, where the absorbers have
            // taken most of the rotation
            assert!(change > 1e-3 && change < 1e-2, "{change}");
        }
    }
    // to the terms the linear model leaves out (a swing of 5e-3 rad,
    // amplified by the least damped mode), and ten times closer in the
    // rotation than the model without the governor
    assert!(worst < 1e-3 * size, "{worst:e} of {size:e}");
    assert!(
        governed_mu < 0.1 * plain_mu,
        "{governed_mu:e} against {plain_mu:e}"
    );
}
