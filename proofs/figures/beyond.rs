//! The figures of the chapter beyond the paper: mode purity under spread
//! orders, time histories on the nonlinear model, the damped limit, large
//! swings, mistuning, imbalance and sampled imperfections.

use super::four_bladed_3_5;
use crate::claim::figure::{Figure, Frame, Layer, Mark, Scale};
use std::f64::consts::TAU;

/// The rotor of `examples/four-bladed-3-5.toml` with its first group's
/// orders spread by `eps` in a fixed pattern: the largest impurity of the
/// well-separated modes (claim x-mode-purity's measure) against `eps`, on
/// logarithmic axes, with the first-order line through the smallest
/// spread.
pub(super) fn mode_purity() -> Result<Figure, String> {
    use crate::proofs::beyond::mode_purity::{PurityCase, impurity_at};
    let system = four_bladed_3_5()?;
    let case = PurityCase {
        system,
        group: 0,
        pattern: vec![1.0, -0.5, 0.25, -0.75],
    };
    let mut points = Vec::new();
    for k in 0..=24 {
        let eps = 10f64.powf(-7.0 + 0.25 * k as f64);
        let (impurity, _, _) = impurity_at(&case, eps).map_err(|e| e.0)?;
        if impurity > 0.0 {
            points.push((eps.log10(), impurity.log10()));
        }
    }
    let &(x0, y0) = points.first().ok_or("no impurity measured")?;
    let last = points.last().map_or(x0, |p| p.0);
    Ok(Figure {
        name: "mode-purity",
        caption: "N = 4 rotor, groups of four at orders 3 and 5, the first group's orders spread by eps (pattern 1, -1/2, 1/4, -3/4): how far the modes depart from the three types".into(),
        x_desc: "eps (relative spread of the orders)".into(),
        y_desc: "largest impurity".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers: vec![
            Layer {
                label: "largest impurity of the well-separated modes".into(),
                mark: Mark::Line,
                points,
            },
            Layer {
                label: "first order (slope 1)".into(),
                mark: Mark::Line,
                points: vec![(x0, y0), (last, y0 + last - x0)],
            },
        ],
            x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}

/// The rotor's rotation in time on the four-bladed example (loads with a
/// torque at order 4), settled, over two revolutions: its group of four
/// tuned to the blade order with absorber damping ratio 0.01, against the
/// same rotor with the absorbers locked (a rigid rotor of the same mass and
/// inertia), each simulated on the nonlinear model, and the linear steady
/// state of the tuned one at every other sample. The mean and the slow
/// drift of each simulated rotation over the window are taken off (the
/// rotation has no stiffness: its mean is where the start left it).
pub(super) fn time_history() -> Result<Figure, String> {
    use crate::simulate::{SAMPLES, settled};
    let tuned = crate::simulate::strategy::four_bladed_with(1e-3, 0.01, 0.03).system;
    let r = &tuned.rotor;
    let mut locked = crate::system::SystemBuilder::new(
        tuned.total_mass(),
        tuned.total_inertia(),
        r.bearing_stiffness,
        r.speed,
    )
    .damping(r.bearing_damping, 0.0);
    if let Some(subs) = &tuned.substructures {
        locked = locked.substructures(subs.clone());
    }
    let locked = locked.build().map_err(|e| e.to_string())?;
    let omega = r.speed;
    let window = 2 * SAMPLES + 1;
    // the points of the window, its sample times, and the rotation's
    // spectrum over it (the amplitude |mu_n| of each order)
    type Curve = (Vec<(f64, f64)>, Vec<f64>, Vec<(f64, f64)>);
    let curve = |system: &crate::system::System| -> Result<Curve, String> {
        let (history, _, _) = settled(system, 2, &mut |_| {}).map_err(|e| e.to_string())?;
        let start = history.t.len() - window;
        let t0 = history.t[start];
        // the rotation's mean and its slow drift (a mean torque of second
        // order in the amplitude) over the window, by the harmonic fit
        let fitted =
            crate::simulate::fit(&history, 2, SAMPLES / 2 - 1).map_err(|e| e.to_string())?;
        let (mean, drift, curvature) = (fitted.mean[2], fitted.drift[2], fitted.curvature[2]);
        let points = history.t[start..]
            .iter()
            .zip(&history.q[start..])
            .map(|(t, q)| {
                let dt = t - t0;
                let slow = mean + drift * dt + curvature * dt * dt;
                ((t - t0) * omega / TAU, q[2] - slow)
            })
            .collect();
        let spectrum = fitted.amplitudes[2]
            .iter()
            .take(12)
            .enumerate()
            .map(|(k, a)| ((k + 1) as f64, a.norm()))
            .collect();
        Ok((points, history.t[start..].to_vec(), spectrum))
    };
    let (simulated_locked, _, spectrum_locked) = curve(&locked)?;
    let (simulated_tuned, times, spectrum_tuned) = curve(&tuned)?;
    let t0 = times[0];
    // the linear steady state of the tuned layout, order by order
    let plant = crate::response::Plant::of(&tuned).map_err(|e| e.to_string())?;
    let mut rotation = Vec::new();
    for h in crate::response::table::harmonics(&tuned)? {
        let s = plant.steady(&h).map_err(|e| e.to_string())?;
        rotation.push((h.order, s.rotor[2]));
    }
    let linear: Vec<(f64, f64)> = times
        .iter()
        .step_by(2)
        .map(|&t| {
            let mu: f64 = rotation
                .iter()
                .map(|(n, a)| (a * num_complex::Complex64::from_polar(1.0, n * omega * t)).re)
                .sum();
            ((t - t0) * omega / TAU, mu)
        })
        .collect();
    Ok(Figure {
        name: "time-history",
        caption: "four blades, a torque at order 4: the rotor's rotation in time, settled, on the nonlinear model, and its spectrum over the window".into(),
        x_desc: "revolutions (after settling)".into(),
        y_desc: "rotation μ about its mean (rad)".into(),
        size: (760, 640),
        frame: Frame::Lines,
        layers: vec![
            Layer {
                label: "absorbers locked (simulated)".into(),
                mark: Mark::Line,
                points: simulated_locked,
            },
            Layer {
                label: "group tuned to 4 = N, damping ratio 0.01 (simulated)".into(),
                mark: Mark::Line,
                points: simulated_tuned,
            },
            Layer {
                label: "group tuned to 4 (linear steady state)".into(),
                mark: Mark::Markers,
                points: linear,
            },
        ],
            panels: vec![Figure {
            x_desc: "order n of the rotation (multiples of the rotor speed)".into(),
            y_desc: "amplitude |μ_n| over the window (rad)".into(),
            frame: Frame::Spectrum,
            layers: vec![
                Layer {
                    label: "absorbers locked (simulated)".into(),
                    mark: Mark::Bars,
                    points: spectrum_locked,
                },
                Layer {
                    label: "group tuned to 4 = N, damping ratio 0.01 (simulated)".into(),
                    mark: Mark::Markers,
                    points: spectrum_tuned,
                },
            ],
            ..Figure::default()
        }],
        ..Figure::default()
    })
}

/// The damped limit of exact tuning on the four-bladed example rotor: one
/// group of four tuned to order 4, a unit torque at order 4, the rotation
/// over the locked rotor's against the group's damping ratio (log-log),
/// from the damped steady solve and from the first-order law of claim
/// x-damped-limit, `2 zeta J_tot / (N_g m rho^2)`, and simulated on the
/// nonlinear model at four damping ratios (loads of the fourth blade
/// harmonic only, scaled to a swing of `10^-3`, the bearing damped so that
/// the translational modes settle: the torque does not move it).
pub(super) fn damped_limit() -> Result<Figure, String> {
    let build = |zeta: f64| {
        let (m, order, speed) = (0.5, 4.0, 30.0);
        crate::system::SystemBuilder::new(50.0, 2.0, 1.0e6, speed)
            .group(4, m, 0.3, order, 0.0)
            .damping(0.0, 2.0 * zeta * m * order * speed)
            .build()
            .map_err(|e| e.to_string())
    };
    let h = crate::response::Harmonic {
        order: 4.0,
        fx: num_complex::Complex64::new(0.0, 0.0),
        fy: num_complex::Complex64::new(0.0, 0.0),
        torque: num_complex::Complex64::new(1.0, 0.0),
    };
    let mut solved = Vec::new();
    let mut law = Vec::new();
    for k in 0..=40 {
        let log_zeta = -4.0 + 3.5 * f64::from(k) / 40.0;
        let zeta = 10f64.powf(log_zeta);
        let system = build(zeta)?;
        let plant = crate::response::Plant::of(&system).map_err(|e| e.to_string())?;
        let locked = plant.locked(&h).map_err(|e| e.to_string())?[2].norm();
        let steady = plant.steady(&h).map_err(|e| e.to_string())?;
        solved.push((log_zeta, (steady.rotor[2].norm() / locked).log10()));
        if k % 4 == 0 {
            let a = &system.absorbers[0];
            let slope = 2.0 * system.total_inertia()
                / (system.absorbers.len() as f64 * a.mass * a.arm() * a.arm());
            law.push((log_zeta, (slope * zeta).log10()));
        }
    }
    let mut simulated = Vec::new();
    for log_zeta in [-2.0, -1.7, -1.4, -1.1] {
        let zeta = 10f64.powf(log_zeta);
        let case = crate::simulate::strategy::swing_case(1e-3, zeta, [0.3, -0.2, 0.7, 0.4])
            .ok_or("the example's loads turn the rotor")?;
        let order = crate::simulate::strategy::SWING_ORDER;
        let h = crate::response::table::harmonics(&case.system)?
            .into_iter()
            .nth(order - 1)
            .ok_or("no harmonic at the order")?;
        let plant = crate::response::Plant::of(&case.system).map_err(|e| e.to_string())?;
        let locked = plant.locked(&h).map_err(|e| e.to_string())?[2].norm();
        let run =
            crate::simulate::steady_run(&case.system, &mut |_| {}).map_err(|e| e.to_string())?;
        let e = run.fitted.amplitudes[2][order - 1].norm();
        simulated.push((log_zeta, (e / locked).log10()));
    }
    Ok(Figure {
        name: "damped-limit",
        caption: "four blades, one group tuned to 4: the rotation left at order 4 against the absorbers' damping ratio".into(),
        x_desc: "damping ratio of the absorbers".into(),
        y_desc: "rotation / absorbers locked".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers: vec![
            Layer {
                label: "damped steady solve".into(),
                mark: Mark::Line,
                points: solved,
            },
            Layer {
                label: "first-order law 2 zeta J_tot / (N_g m rho^2)".into(),
                mark: Mark::Markers,
                points: law,
            },
            Layer {
                label: "nonlinear model, simulated (swing 1e-3, blade loads)".into(),
                mark: Mark::Markers,
                points: simulated,
            },
        ],
            x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}

/// The departure at large swings (claim x-large-amplitude): one group of
/// four tuned to the blade order of the four-bladed rotor, damping ratio
/// 0.025, loads of the fourth blade harmonic only scaled to each linear
/// swing; the share of the locked rotor's vibration by which the rotation
/// departs from the linear steady state, simulated on the nonlinear model
/// (at a constant drive torque), against the first-order detuning at the
/// swing and mean speed it gives (a fixed point) and its leading order
/// ([`crate::simulate::detuning::leading_departure`]), with the swing at
/// which that reaches 5 % in the caption.
pub(super) fn large_amplitude() -> Result<Figure, String> {
    use crate::simulate::detuning::{
        Drive, circular_order_ratio, detuned_steady, leading_departure,
    };
    use crate::simulate::strategy::{SWING_ORDER, swing_case};
    const ZETA: f64 = 0.025;
    const SHARE: f64 = 0.05;
    let loads = [0.3, -0.2, 0.7, 0.4];
    let case =
        |swing: f64| swing_case(swing, ZETA, loads).ok_or("the example's loads turn the rotor");
    // what the linear model gives at a swing: the harmonic, the locked and
    // the free rotation
    let linear = |swing: f64| -> Result<_, String> {
        let c = case(swing)?;
        let h = crate::response::table::harmonics(&c.system)?
            .into_iter()
            .nth(SWING_ORDER - 1)
            .ok_or("no harmonic at the order")?;
        let plant = crate::response::Plant::of(&c.system).map_err(|e| e.to_string())?;
        let locked = plant.locked(&h).map_err(|e| e.to_string())?[2];
        let free = plant.steady(&h).map_err(|e| e.to_string())?.rotor[2];
        Ok((c, h, locked, free))
    };
    // the leading order's share at a unit swing; it grows as the swing
    // squared (|E_locked / Phi| does not depend on the swing)
    let (c, _, locked, _) = linear(1.0)?;
    let unit = leading_departure(
        &c.system,
        num_complex::Complex64::new(1.0, 0.0),
        Drive::Torque,
    )
    .norm()
        / locked.norm();
    let at_share = (SHARE / unit).sqrt();
    let (mut law, mut detuned, mut simulated) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..=40 {
        let log_swing = -1.5 + f64::from(k) / 40.0;
        let swing = 10f64.powf(log_swing);
        law.push((log_swing, (unit * swing * swing).log10()));
        let (c, h, locked, free) = linear(swing)?;
        if let Ok(d) = detuned_steady(&c.system, &h, &circular_order_ratio, Drive::Torque) {
            detuned.push((log_swing, ((d.q[2] - free).norm() / locked.norm()).log10()));
        }
    }
    for swing in [0.03, 0.05, 0.08, 0.12, 0.18, 0.25, 0.3] {
        let (c, _, locked, free) = linear(swing)?;
        let run = crate::simulate::steady_run(&c.system, &mut |_| {}).map_err(|e| e.to_string())?;
        let e = run.fitted.amplitudes[2][SWING_ORDER - 1];
        simulated.push((swing.log10(), ((e - free).norm() / locked.norm()).log10()));
    }
    Ok(Figure {
        name: "large-amplitude",
        caption: format!(
            "four blades, one group of four tuned to 4 on circular paths (damping ratio {ZETA}, constant drive torque): how far the rotation at order 4 departs from the linear steady state as the swing grows (the claim covers swings up to 0.2 rad); the leading order reaches {:.0} % of the rotation with absorbers locked at a swing of {at_share:.3} rad",
            SHARE * 100.0
        ),
        x_desc: "swing of the group in the linear steady state (rad)".into(),
        y_desc: "departure / rotation with absorbers locked".into(),
        size: (720, 420),
        frame: Frame::Lines,
        layers: vec![
            Layer {
                label: "nonlinear model (simulated)".into(),
                mark: Mark::Markers,
                points: simulated,
            },
            Layer {
                label: "first-order detuning at the swing and speed it gives".into(),
                mark: Mark::Line,
                points: detuned,
            },
            Layer {
                label: "leading order".into(),
                mark: Mark::Line,
                points: law,
            },
            Layer {
                label: format!(
                    "{:.0} % of the rotation with absorbers locked",
                    SHARE * 100.0
                ),
                mark: Mark::Line,
                points: vec![(-1.5, SHARE.log10()), (-0.5, SHARE.log10())],
            },
        ],
        x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}

/// The mistuning sensitivity (x-mistuning): the four-bladed example of the
/// tuning claims (`TuningCase::example`: groups of four at `N - 1`,
/// `N + 1` and `N`), one group's orders spread to `n (1 + s delta_i)`, the
/// rotor's residual at that group's order over the locked rotor's against
/// the spread `s`: one-sided patterns for each group (first order: slope
/// 1), and a two-sided one for the `N - 1` group.
pub(super) fn mistuning() -> Result<Figure, String> {
    use crate::proofs::beyond::mistuning::{MistuningCase, residual_at_spread};
    use crate::response::strategy::{Role, TuningCase};
    let case = TuningCase::example(
        4,
        1,
        &[(Role::Minus, 4), (Role::Plus, 4), (Role::Rotation, 4)],
    )
    .ok_or("no example layout")?;
    let one_sided = vec![0.2, 0.5, 0.8, 1.0];
    let mut layers = Vec::new();
    for (label, group, pattern) in [
        (
            "translation, group at N - 1 spread to one side",
            0,
            one_sided.clone(),
        ),
        (
            "translation, group at N + 1 spread to one side",
            1,
            one_sided.clone(),
        ),
        (
            "rotation, group at N spread to one side",
            2,
            one_sided.clone(),
        ),
        (
            "translation, group at N - 1 spread to both sides",
            0,
            vec![1.0, -0.6, 0.3, -0.9],
        ),
    ] {
        let m = MistuningCase {
            case: case.clone(),
            group,
            pattern,
        };
        let mut points = Vec::new();
        for i in 0..=50 {
            let spread = 10f64.powf(-6.0 + 5.0 * f64::from(i) / 50.0);
            if let Ok(r) = residual_at_spread(&m, spread)
                && r > 0.0
            {
                points.push((spread.log10(), r.log10()));
            }
        }
        layers.push(Layer {
            label: label.into(),
            mark: Mark::Line,
            points,
        });
    }
    Ok(Figure {
        name: "mistuning",
        caption: "N = 4, j = 1, groups of four at N - 1, N + 1, N: one group's orders spread to n (1 + s delta_i), the residual at its order against s".into(),
        x_desc: "spread s".into(),
        y_desc: "residual / absorbers locked".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers,
            x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}

/// What an imbalance costs (x-imbalance) beside a spread of orders
/// (x-mistuning): the four-bladed example of the tuning claims
/// (`TuningCase::example`, `N = 4`, `j = 1`), the residual at a group's order
/// over the locked rotor's against the size `eps` of the error, for one
/// absorber's mass times `1 + eps` in a group of four at `N - 1` (an even
/// group: a limit), of three at `N - 1` (odd: slope 1), of four at `N`
/// (the rotation: slope 2), and the groups of four and of three at `N - 1`
/// with their orders spread to one side by `eps` (slope 1), the layout
/// balanced.
pub fn imbalance_curves() -> Result<Vec<Layer>, String> {
    use crate::proofs::beyond::imbalance::{Error, ImbalanceCase, residual_with_error};
    use crate::proofs::beyond::mistuning::{MistuningCase, residual_at_spread};
    use crate::response::strategy::{Role, TuningCase};
    let layout = |size| {
        TuningCase::example(
            4,
            1,
            &[
                (Role::Minus, size),
                (Role::Plus, size),
                (Role::Rotation, size),
            ],
        )
        .ok_or("no example layout")
    };
    let (four, three) = (layout(4)?, layout(3)?);
    let errors: Vec<f64> = (0..=45)
        .map(|i| 10f64.powf(-4.5 + 3.5 * f64::from(i) / 45.0))
        .collect();
    let mut layers = Vec::new();
    for (label, case, group) in [
        (
            "one mass off, group of four at N - 1 (translation)",
            &four,
            0,
        ),
        (
            "one mass off, group of three at N - 1 (translation)",
            &three,
            0,
        ),
        ("one mass off, group of four at N (rotation)", &four, 2),
    ] {
        let m = ImbalanceCase {
            case: case.clone(),
            group,
            member: 1,
            error: Error::Mass,
            eps: 0.0,
        };
        layers.push(log_curve(label, &errors, |eps| {
            residual_with_error(&m, eps).ok()
        }));
    }
    for (label, case, pattern) in [
        (
            "orders spread to one side by eps, group of four at N - 1 (balanced)",
            four,
            vec![0.2, 0.5, 0.8, 1.0],
        ),
        (
            "orders spread to one side by eps, group of three at N - 1 (balanced)",
            three,
            vec![0.2, 0.6, 1.0],
        ),
    ] {
        let spread = MistuningCase {
            case,
            group: 0,
            pattern,
        };
        layers.push(log_curve(label, &errors, |eps| {
            residual_at_spread(&spread, eps).ok()
        }));
    }
    Ok(layers)
}

/// A line of `log10 value(x)` against `log10 x`, leaving out the points
/// with no value or a value that is not positive.
fn log_curve(label: &str, xs: &[f64], value: impl Fn(f64) -> Option<f64>) -> Layer {
    Layer {
        label: label.into(),
        mark: Mark::Line,
        points: xs
            .iter()
            .filter_map(|&x| {
                let v = value(x)?;
                (v > 0.0).then(|| (x.log10(), v.log10()))
            })
            .collect(),
    }
}

pub(super) fn imbalance() -> Result<Figure, String> {
    Ok(Figure {
        name: "imbalance",
        caption: "N = 4, j = 1: one absorber's mass times (1 + eps), the residual at the group's order (about the offset equilibrium) against eps, beside a spread of orders".into(),
        x_desc: "error eps".into(),
        y_desc: "residual / absorbers locked".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers: imbalance_curves()?,
            x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}

/// The spreads of the sampled imperfections figure.
const SAMPLED_SPREADS: usize = 17;

/// Draws per spread in the sampled imperfections figure.
const SAMPLES: usize = 48;

/// Sampled imperfections (x-mistuning and x-imbalance by sampling): on the
/// four-bladed example, every absorber of the group at `N - 1` given a
/// random error of size up to `s` (uniform in `[-s, s]`, the same draws at
/// every `s` from a fixed seed): its
/// order (arm kept, balanced), its mass (relative), or its angle (radians),
/// one kind at a time; the median residual at that order over the locked
/// rotor's, against `s`, for groups of three and of four. Layers in the
/// order (orders, masses, angles) for three, then for four.
pub fn imperfection_medians() -> Result<Vec<Layer>, String> {
    use crate::proofs::beyond::imbalance::residual_at_order;
    use crate::response::strategy::{Role, TuningCase};
    use proptest::prelude::Rng;
    use proptest::test_runner::{RngAlgorithm, TestRng};
    let mut layers = Vec::new();
    for (size, name) in [(3u32, "three"), (4, "four")] {
        let case = TuningCase::example(
            4,
            1,
            &[
                (Role::Minus, size),
                (Role::Plus, size),
                (Role::Rotation, size),
            ],
        )
        .ok_or("no example layout")?;
        let members = case.system.groups()[0].clone();
        for kind in ["orders", "masses", "angles"] {
            let mut points = Vec::new();
            for i in 0..SAMPLED_SPREADS {
                // the same draws at every spread, scaled: the curve's shape
                // is the law's, not the sampling's noise
                let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7u8; 32]);
                let mut uniform = move || {
                    // in [-1, 1), from the top 53 bits
                    2.0 * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 1.0
                };
                let spread = 10f64.powf(-4.0 + 2.0 * i as f64 / (SAMPLED_SPREADS - 1) as f64);
                let mut values = Vec::with_capacity(SAMPLES);
                for _ in 0..SAMPLES {
                    let mut c = case.clone();
                    for &k in &members {
                        let a = &mut c.system.absorbers[k];
                        let e = spread * uniform();
                        match kind {
                            "orders" => a.retune_keeping_arm(a.order() * (1.0 + e)),
                            "masses" => a.mass *= 1.0 + e,
                            _ => a.angle += e,
                        }
                    }
                    if let Ok(r) = residual_at_order(&c, 0) {
                        values.push(r);
                    }
                }
                if values.len() * 2 > SAMPLES {
                    values.sort_by(f64::total_cmp);
                    let median = values[values.len() / 2];
                    if median > 0.0 {
                        points.push((spread.log10(), median.log10()));
                    }
                }
            }
            layers.push(Layer {
                label: format!("{kind} scattered, group of {name} at N - 1"),
                mark: Mark::Line,
                points,
            });
        }
    }
    Ok(layers)
}

pub(super) fn imperfections() -> Result<Figure, String> {
    Ok(Figure {
        name: "imperfections",
        caption: format!(
            "N = 4, j = 1: every absorber of the group at N - 1 with a random error up to s in its order, its mass or its angle; the median residual at that order over {SAMPLES} draws, against s"
        ),
        x_desc: "largest error s".into(),
        y_desc: "median residual / absorbers locked".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers: imperfection_medians()?,
        x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}
