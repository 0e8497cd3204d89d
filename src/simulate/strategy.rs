//! Cases for the time-domain claims: the four-bladed example rotor of the
//! book (50 kg, 2 kg m^2, a 10^6 N/m bearing, 30 rad/s, four blades at
//! 0.5 m) with light damping and substructure loads scaled to a small
//! amplitude ([`arb_forced_case`]), or with loads that only turn it,
//! scaled to a large swing of a group tuned to the blade order
//! ([`arb_swing_case`]).

use crate::response::Plant;
use crate::response::table::harmonics;
use crate::system::{Group, Rotor, Substructures, System, SystemSpec};
use proptest::prelude::*;
use serde::Serialize;

/// A forced, damped system and the size of its motion.
#[derive(Clone, Debug, Serialize)]
pub struct ForcedCase {
    /// The rotor, its absorbers, damping and substructures.
    pub system: System,
    /// The largest dimensionless amplitude of the linear steady state over
    /// the orders the loads reach (see [`weights`]), which the loads were
    /// scaled to.
    pub amplitude: f64,
}

/// The weights that make the coordinates dimensionless: the rotor
/// translation over the largest absorber arm `l + r`, the rotation in
/// radians, each absorber's arc over its path radius (the angle on its
/// path, whose sine the equations carry).
pub fn weights(system: &System) -> Vec<f64> {
    let arm = system
        .absorbers
        .iter()
        .map(|a| a.arm())
        .fold(0.0f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut w = vec![1.0 / arm, 1.0 / arm, 1.0];
    w.extend(system.absorbers.iter().map(|a| 1.0 / a.path_radius));
    w
}

/// The absorber layouts drawn: one group of four at the blade order (the
/// book's `four-bladed-4` example), two at orders 3 and 5 (`four-bladed-3-5`),
/// one at 3, or one off every excited order (4.4).
fn layouts() -> Vec<Vec<(f64, f64, f64, f64)>> {
    // (mass, pivot radius, order, offset in degrees) per group of four
    vec![
        vec![(0.5, 0.3, 4.0, 0.0)],
        vec![(0.5, 0.3, 3.0, 0.0), (0.4, 0.25, 5.0, 45.0)],
        vec![(0.5, 0.3, 3.0, 0.0)],
        vec![(0.5, 0.3, 4.4, 0.0)],
    ]
}

/// The four-bladed rotor with the given layout, damping ratios (of each
/// absorber at its own order, of the bearing on the whole mass) and
/// substructure coefficients.
fn build(layout: &[(f64, f64, f64, f64)], zeta_a: f64, zeta_b: f64, subs: Substructures) -> System {
    let (mass, inertia, stiffness, speed) = (50.0, 2.0, 1.0e6, 30.0);
    let total = mass + layout.iter().map(|g| 4.0 * g.0).sum::<f64>();
    let spec = SystemSpec {
        rotor: Rotor {
            mass,
            inertia,
            bearing_stiffness: stiffness,
            speed,
            bearing_damping: 2.0 * zeta_b * (stiffness * total).sqrt(),
        },
        groups: layout
            .iter()
            .map(|&(m, l, order, offset)| Group {
                count: 4,
                mass: m,
                pivot_radius: l,
                path_radius: None,
                tuning_order: Some(order),
                offset_deg: offset,
                damping: 2.0 * zeta_a * m * order * speed,
            })
            .collect(),
        absorbers: Vec::new(),
        substructures: Some(subs),
    };
    System::from_spec(spec).expect("a valid four-bladed layout")
}

/// The largest dimensionless amplitude of the linear steady state, over
/// the orders `1..=I+1` the loads reach.
pub fn linear_amplitude(system: &System) -> Result<f64, String> {
    let plant = Plant::of(system).map_err(|e| e.to_string())?;
    let w = weights(system);
    let mut largest = 0.0f64;
    for h in harmonics(system)? {
        let s = plant.steady(&h).map_err(|e| e.to_string())?;
        for (v, wi) in s.rotor.iter().chain(&s.absorbers).zip(&w) {
            largest = largest.max(v.norm() * wi);
        }
    }
    Ok(largest)
}

/// Cases: one of the layouts above, damping ratios 0.02 to 0.08, loads of
/// truncation `I = 4..=5` with coefficients uniform in `[-1, 1]` (for four
/// blades the net force reaches orders 1, 3 and 5, the torque order 4),
/// scaled
/// so that the linear steady state's largest dimensionless amplitude is
/// `amplitude` (log-uniform in `range`).
pub fn arb_forced_case(range: std::ops::Range<f64>) -> impl Strategy<Value = ForcedCase> {
    let count = layouts().len();
    (
        0..count,
        0.02f64..0.08,
        0.02f64..0.08,
        4usize..=5,
        range.start.log10()..range.end.log10(),
    )
        .prop_flat_map(|(layout, zeta_a, zeta_b, order, log_amplitude)| {
            let coefficients = prop::collection::vec(-1.0f64..1.0, 4 * (order + 1));
            (
                Just((layout, zeta_a, zeta_b, order, log_amplitude)),
                coefficients,
            )
        })
        .prop_filter_map(
            "loads that move the rotor",
            |((layout, zeta_a, zeta_b, order, log_amplitude), c)| {
                let k = order + 1;
                let mut subs = Substructures {
                    n: 4,
                    radius: 0.5,
                    p: c[..k].to_vec(),
                    q: c[k..2 * k].to_vec(),
                    s: c[2 * k..3 * k].to_vec(),
                    t: c[3 * k..].to_vec(),
                    deviations: Vec::new(),
                };
                subs.q[0] = 0.0;
                subs.t[0] = 0.0;
                let layout = &layouts()[layout];
                let unit = linear_amplitude(&build(layout, zeta_a, zeta_b, subs.clone())).ok()?;
                if unit <= 0.0 || !unit.is_finite() {
                    return None;
                }
                let amplitude = 10f64.powf(log_amplitude);
                let factor = amplitude / unit;
                for list in [&mut subs.p, &mut subs.q, &mut subs.s, &mut subs.t] {
                    list.iter_mut().for_each(|v| *v *= factor);
                }
                let system = build(layout, zeta_a, zeta_b, subs);
                Some(ForcedCase { system, amplitude })
            },
        )
}

/// The book's four-bladed example with one group at the blade order,
/// fixed loads of truncation `I = 5` scaled to `amplitude`, damping ratios
/// 0.025 (absorbers) and 0.03 (bearing): a fixed case.
pub fn four_bladed(amplitude: f64) -> ForcedCase {
    four_bladed_with(amplitude, 0.025, 0.03)
}

/// [`four_bladed`] with the absorbers' and the bearing's damping ratios.
pub fn four_bladed_with(amplitude: f64, zeta_a: f64, zeta_b: f64) -> ForcedCase {
    let subs = Substructures {
        n: 4,
        radius: 0.5,
        p: vec![2.0, 1.0, 0.5, 0.3, 0.2, 0.1],
        q: vec![0.0, 0.4, -0.2, 0.1, 0.3, -0.1],
        s: vec![1.0, 0.3, 0.7, 0.2, 0.4, 0.2],
        t: vec![0.0, -0.5, 0.2, 0.4, -0.3, 0.1],
        deviations: Vec::new(),
    };
    let layout = &layouts()[0];
    let unit =
        linear_amplitude(&build(layout, zeta_a, zeta_b, subs.clone())).expect("the example solves");
    let factor = amplitude / unit;
    let scaled = Substructures {
        p: subs.p.iter().map(|v| v * factor).collect(),
        q: subs.q.iter().map(|v| v * factor).collect(),
        s: subs.s.iter().map(|v| v * factor).collect(),
        t: subs.t.iter().map(|v| v * factor).collect(),
        ..subs
    };
    ForcedCase {
        system: build(layout, zeta_a, zeta_b, scaled),
        amplitude,
    }
}

/// A group of four tuned to the blade order 4 on the four-bladed rotor,
/// driven by blade loads of the fourth harmonic only (`p_4, q_4, s_4,
/// t_4`, every other coefficient zero: for four blades the net force,
/// which comes from the harmonics `jN -+ 1`, vanishes, and the torque has
/// order 4 alone), scaled so that the group's swing in the linear steady
/// state is `swing` radians on its path.
#[derive(Clone, Debug, Serialize)]
pub struct SwingCase {
    /// The rotor, the group, its damping and the loads.
    pub system: System,
    /// The group's swing amplitude on its path in the linear steady state.
    pub swing: f64,
    /// The absorbers' damping ratio at their order.
    pub zeta: f64,
}

/// The bearing's damping ratio in [`SwingCase`] (the loads do not move the
/// bearing; its damping lets the translational modes settle).
pub const SWING_BEARING_DAMPING: f64 = 0.03;

/// The order the loads of [`SwingCase`] reach, and the group's tuning.
pub const SWING_ORDER: usize = 4;

/// The [`SwingCase`] with absorber damping ratio `zeta` and fourth-harmonic
/// blade coefficients `c = (p_4, q_4, s_4, t_4)` scaled to `swing`; `None`
/// if those loads do not turn the rotor.
pub fn swing_case(swing: f64, zeta: f64, c: [f64; 4]) -> Option<SwingCase> {
    let k = SWING_ORDER;
    let subs = |factor: f64| {
        let mut s = Substructures {
            n: 4,
            radius: 0.5,
            p: vec![0.0; k + 1],
            q: vec![0.0; k + 1],
            s: vec![0.0; k + 1],
            t: vec![0.0; k + 1],
            deviations: Vec::new(),
        };
        s.p[k] = c[0] * factor;
        s.q[k] = c[1] * factor;
        s.s[k] = c[2] * factor;
        s.t[k] = c[3] * factor;
        s
    };
    let layout = &layouts()[0];
    let unit = build(layout, zeta, SWING_BEARING_DAMPING, subs(1.0));
    let plant = Plant::of(&unit).ok()?;
    let h = harmonics(&unit).ok()?.into_iter().nth(k - 1)?;
    let steady = plant.steady(&h).ok()?;
    let linear = steady.absorbers.first()?.norm() / unit.absorbers[0].path_radius;
    if linear <= 0.0 || !linear.is_finite() {
        return None;
    }
    Some(SwingCase {
        system: build(layout, zeta, SWING_BEARING_DAMPING, subs(swing / linear)),
        swing,
        zeta,
    })
}

/// Cases: the group's damping ratio in `zeta`, its linear swing in
/// `swing` (radians), fourth-harmonic blade coefficients uniform in `[-1,
/// 1]`.
pub fn arb_swing_case(
    swing: std::ops::Range<f64>,
    zeta: std::ops::Range<f64>,
) -> impl Strategy<Value = SwingCase> {
    (swing, zeta, prop::array::uniform4(-1.0f64..1.0))
        .prop_filter_map("loads that turn the rotor", |(swing, zeta, c)| {
            swing_case(swing, zeta, c)
        })
}
