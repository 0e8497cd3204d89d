//! The layouts of the two §4 claims about two orders (s4-spillover,
//! s4-no-interference): a group tuned to `k_1`, forced at `k_2`, and the
//! same with a second group at `k_2`; the model's rotor ratios over the
//! locked rotor's and the tolerance of the law there.

use super::common::{law, law_check_conditioning, terms};
use crate::claim::*;
use crate::response::{Harmonic, Plant};
use crate::system::strategy::{arb_magnitude, rotor_at_ratio};
use crate::system::{Group, System};
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

/// A group at `k_1`, other groups, and the same with a group at `k_2`.
#[derive(Clone, Debug, Serialize)]
pub struct SpilloverCase {
    /// The group at `k_1` and the others.
    pub first: System,
    /// The same with a group at `k_2` added (last).
    pub both: System,
    /// `k_1`, `k_2`.
    pub orders: [f64; 2],
    /// `F_x, F_y, T` at `k_1` and at `k_2`, each as `(re, im)`.
    pub forces: [[(f64, f64); 3]; 2],
}

impl SpilloverCase {
    /// The forcing at `k_1` (slot 0) or `k_2` (slot 1).
    pub fn harmonic(&self, slot: usize) -> Harmonic {
        let c = |(re, im): (f64, f64)| C64::new(re, im);
        let [fx, fy, t] = self.forces[slot];
        Harmonic {
            order: self.orders[slot],
            fx: c(fx),
            fy: c(fy),
            torque: c(t),
        }
    }

    /// The law's sums `t` at `k_2` for the first layout: forward, backward,
    /// rotation.
    pub fn coupling(&self) -> [f64; 3] {
        terms(&self.first, self.orders[1]).map(|g| g.iter().sum())
    }
}

impl SpilloverCase {
    /// A fixed case: a rotor of mass 2 at half its bearing critical speed
    /// with a group of four at `k_1 = 6` and one at `k_2 = 2` for the
    /// second layout. At `k_2`, below the group's order, the rotation is
    /// lowered (its `t < 0`): the printed rise fails there.
    pub fn example() -> Option<SpilloverCase> {
        let group = |order: f64, offset_deg: f64| Group::tuned(4, 0.02, 0.3, order, offset_deg);
        let first = rotor_at_ratio(2.0, 0.7, 900.0, 0.5, vec![group(6.0, 0.0)], None)?;
        let mut both = rotor_at_ratio(
            2.0,
            0.7,
            900.0,
            0.5,
            vec![group(6.0, 0.0), group(2.0, 20.0)],
            None,
        )?;
        both.rotor.speed = first.rotor.speed;
        Some(SpilloverCase {
            first,
            both,
            orders: [6.0, 2.0],
            forces: [
                [(1.0, 0.2), (-0.3, 0.8), (0.5, -0.4)],
                [(0.6, -0.1), (0.2, 0.4), (0.9, 0.3)],
            ],
        })
    }
}

/// `(x + i y, x - i y, mu)`.
pub fn whirls(q: &[C64; 3]) -> [C64; 3] {
    let i = C64::i();
    [q[0] + i * q[1], q[0] - i * q[1], q[2]]
}

pub fn arb_case() -> impl Strategy<Value = SpilloverCase> {
    let group = |order: std::ops::Range<f64>| {
        (
            3u32..=6,
            arb_magnitude(-3.0, -1.0),
            0.1f64..1.0,
            order,
            0.0f64..360.0,
        )
    };
    let forces = prop::array::uniform2(prop::array::uniform3((-1.0f64..1.0, -1.0f64..1.0)));
    (
        (2u32..=12, 2u32..=16),
        (group(0.0..1.0), group(0.0..1.0)),
        prop::collection::vec(group(1.5..16.0), 0..=2),
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(-1.0, 0.7),
        ),
        forces,
    )
        .prop_filter_map(
            "orders apart, away from a coupled resonance and the locked level",
            |((k1, k2), (g1, g2), others, rotor, forces)| {
                let (k1, k2) = (f64::from(k1), f64::from(k2));
                if (k1 - k2).abs() < 3.0 {
                    return None;
                }
                let (mass, inertia, bearing_stiffness, ratio) = rotor;
                let make =
                    |(count, m, pivot_radius, order, offset_deg): (u32, f64, f64, f64, f64)| {
                        Group::tuned(count, m * mass, pivot_radius, order, offset_deg)
                    };
                let mut groups: Vec<Group> = Vec::new();
                for g in others {
                    if [k1, k2]
                        .iter()
                        .any(|k| (g.3 * g.3 - k * k).abs() < 0.05 * k * k)
                    {
                        return None;
                    }
                    groups.push(make(g));
                }
                groups.push(make((g1.0, g1.1, g1.2, k1, g1.4)));
                let first = rotor_at_ratio(
                    mass,
                    inertia,
                    bearing_stiffness,
                    ratio,
                    groups.clone(),
                    None,
                )?;
                groups.push(make((g2.0, g2.1, g2.2, k2, g2.4)));
                let mut both =
                    rotor_at_ratio(mass, inertia, bearing_stiffness, ratio, groups, None)?;
                // the same rotor at the same speed, with the group added
                both.rotor.speed = first.rotor.speed;
                let case = SpilloverCase {
                    first,
                    both,
                    orders: [k1, k2],
                    forces,
                };
                let clear = case
                    .coupling()
                    .iter()
                    .all(|&t| (1.0 - t).abs() > 1e-3 && (law(&[t]).abs() - 1.0).abs() > 1e-6);
                clear.then_some(case)
            },
        )
}

/// The rotor's three components over the locked rotor's at one forcing.
pub fn ratios(system: &System, h: &Harmonic) -> Result<[C64; 3], Undecided> {
    let plant = Plant::of(system)?;
    let free = plant.steady(h)?;
    let locked = plant.locked(h)?;
    let (f, l) = (whirls(&free.rotor), whirls(&locked));
    Ok([f[0] / l[0], f[1] / l[1], f[2] / l[2]])
}

/// The three rotor components, in the order compared.
pub const WHAT: [&str; 3] = ["forward whirl x + iy", "backward whirl x - iy", "rotation"];

/// Round-off of the solves and the law at `k_2`, amplified by each law's
/// denominator (terms over value), the locked whirl rows and the gaps
/// `n_g^2 - k_2^2`, as in s4-detuning-amplitude.
pub fn law_tolerance(case: &SpilloverCase) -> Tolerance {
    let factor = law_check_conditioning(&case.first, case.orders[1]);
    Tolerance::roundoff(64 * case.both.dof()).scaled(factor)
}
