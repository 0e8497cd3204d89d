//! §4: "any large differences between the absorber tuning order and another
//! excitation order with non-trivial forcing excitation result in large
//! rotor vibration amplitude in the other excitation order. This behavior
//! is comparable to 'spillover' in modal control \[18\]. In addressing one
//! problem, the absorbers potentially create another problem. ... Thus,
//! two groups of absorbers that are tuned to these two excitation orders
//! are needed in such systems to eliminate the vibrations of both orders.
//! ... Once any specific rotor vibration amplitude in Eqs. (18a), (18b),
//! (18c) or (23) is eliminated by one group, however, it will not be
//! adversely affected by the other attached groups."
//!
//! Read on the model. A group of three or more tuned to an order `k_1`
//! holds the rotor still there. At another forced order `k_2` each of the
//! rotor's components (the forward whirl, the backward whirl, the
//! rotation) is `1 / (1 - t)` of the locked rotor's, `t` the law's sum of
//! coupling terms over the groups (s4-detuning-amplitude), each term
//! `O(1 / |n_g^2 - k_2^2|)`. So the vibration at `k_2` is not removed and
//! tends to the locked rotor's as the orders part (`|ratio - 1| <= |t| /
//! (1 - |t|)`); the absorbers raise it above the locked level, the problem
//! they create, exactly where `0 < t < 2`, which is largest near a coupled
//! resonance (`t = 1`), at moderate differences of the orders rather than
//! large ones. The rotor amplitude does not grow with the difference of the
//! squares, as a literal reading of "proportional to the differences"
//! would have it: that proportionality is the first-order law near tuning
//! (s4-detuning-amplitude). A second group tuned to `k_2` removes the
//! vibration there, and the first group's zero at `k_1` stays exactly zero
//! with it and with any other groups.
//!
//! Reference: the full model's steady response ([`crate::response`]) to
//! random forces and torques at `k_1` and `k_2`: the three components at
//! `k_2` over the locked rotor's (as complex ratios), whether each is above
//! the locked level, and, with a group at `k_2` added, the rotor at `k_1`
//! and at `k_2` over the locked rotor's. Candidate: the law, the band
//! `0 < t < 2`, and zeros. Cases: a group at an integer order `k_1` from 2
//! to 12, `k_2` from 2 to 16 at least 3 away, up to two more groups at
//! random orders (kept a twentieth of the squared order from both), all of
//! three to six absorbers, random rotors at a tenth to five times the
//! bearing critical speed; cases within `1e-3` of a coupled resonance or
//! `1e-6` of the locked level left out.

use super::s4_common::{law, terms};
use crate::claim::*;
use crate::response::{Harmonic, Plant};
use crate::system::strategy::{arb_magnitude, rotor_at_ratio};
use crate::system::{Group, System};
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

static META: Meta = Meta {
    id: "s4-spillover",
    title: "away from its order a group leaves the locked rotor's vibration, raised where 0 < t < 2",
    source: Source {
        equation: "Eqs. (18), (23)",
        section: "§4",
    },
    statement: r"\text{at an order } k_2 \text{ away from the tuned } k_1\text{: each rotor component is } 1/(1 - t) \text{ of the locked rotor's, above it exactly where } 0 < t < 2\text{, and tends to it as the orders part; a second group at } k_2 \text{ removes it and leaves the zero at } k_1",
    printed: r"\text{Therefore, any large differences between the absorber tuning order and another excitation order with non-trivial forcing excitation result in large rotor vibration amplitude in the other excitation order. This behavior is comparable to ``spillover'' in modal control [18]. In addressing one problem, the absorbers potentially create another problem. ... Thus, two groups of absorbers that are tuned to these two excitation orders are needed in such systems to eliminate the vibrations of both orders. ... Once any specific rotor vibration amplitude in Eqs. (18a), (18b), (18c) or (23) is eliminated by one group, however, it will not be adversely affected by the other attached groups.}",
    correction: None,
    reference: "the full model's steady response to random forces and torques at k_1 and k_2: the forward whirl, backward whirl and rotation at k_2 over the locked rotor's (complex ratios), whether each is above the locked level, and, with a group at k_2 added, the rotor at k_1 and k_2 over the locked rotor's",
    candidate: "the law 1 / (1 - t) per component, above the locked level exactly where 0 < t < 2, and zero at both orders with the second group",
    mutations: &[
        Mutation {
            id: "grows-with-difference",
            description: "the rotor at k_2 proportional to the difference of the squared orders at any distance: the near-tuning law -1 / t",
        },
        Mutation {
            id: "never-raised",
            description: "a group never raises the vibration at another order above the locked rotor's",
        },
        Mutation {
            id: "second-group-spoils",
            description: "the second group's coupling term at k_1 adds to the rotor there (1 / (1 - t) of its own, not zero)",
        },
    ],
};

/// The claim.
pub struct Spillover;

/// The catalogue entry.
pub static CLAIM: Spillover = Spillover;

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
    fn harmonic(&self, slot: usize) -> Harmonic {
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
    fn coupling(&self) -> [f64; 3] {
        terms(&self.first, self.orders[1], Form::Printed).map(|g| g.iter().sum())
    }
}

/// `(x + i y, x - i y, mu)`.
fn whirls(q: &[C64; 3]) -> [C64; 3] {
    let i = C64::i();
    [q[0] + i * q[1], q[0] - i * q[1], q[2]]
}

fn arb_case() -> impl Strategy<Value = SpilloverCase> {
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
                        Group {
                            count,
                            mass: m * mass,
                            pivot_radius,
                            path_radius: None,
                            tuning_order: Some(order),
                            offset_deg,
                            damping: 0.0,
                        }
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
                let both = rotor_at_ratio(mass, inertia, bearing_stiffness, ratio, groups, None)?;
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
fn ratios(system: &System, h: &Harmonic) -> Result<[C64; 3], Undecided> {
    let plant = Plant::of(system).map_err(|e| Undecided(e.to_string()))?;
    let free = plant.steady(h).map_err(|e| Undecided(e.to_string()))?;
    let locked = plant.locked(h).map_err(|e| Undecided(e.to_string()))?;
    let (f, l) = (whirls(&free.rotor), whirls(&locked));
    Ok([f[0] / l[0], f[1] / l[1], f[2] / l[2]])
}

impl Check for Spillover {
    type Case = SpilloverCase;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<SpilloverCase> {
        arb_case().boxed()
    }

    fn reference(&self, case: &SpilloverCase) -> Result<Reference, Undecided> {
        let at_k2 = ratios(&case.first, &case.harmonic(1))?;
        let both_k1 = ratios(&case.both, &case.harmonic(0))?;
        let both_k2 = ratios(&case.both, &case.harmonic(1))?;
        let mut values: Vec<f64> = at_k2.iter().flat_map(|r| [r.re, r.im]).collect();
        values.extend(at_k2.iter().map(|r| f64::from(u8::from(r.norm() > 1.0))));
        values.extend(both_k1.iter().chain(&both_k2).map(|r| r.norm()));
        let scale = values.iter().fold(1.0f64, |a, v| a.max(v.abs()));
        Ok(Reference { values, scale })
    }

    fn candidate(&self, case: &SpilloverCase, form: Form) -> Result<Candidate, Undecided> {
        let t = case.coupling();
        let value = |t: f64| match form {
            Form::Mutant("grows-with-difference") => -1.0 / t,
            _ => law(&[t]),
        };
        let raised = |t: f64| match form {
            Form::Mutant("never-raised") => false,
            Form::Mutant("grows-with-difference") => (1.0 / t).abs() > 1.0,
            _ => t > 0.0 && t < 2.0,
        };
        let mut values: Vec<Option<f64>> = t
            .iter()
            .flat_map(|&t| [Some(value(t)), Some(0.0)])
            .collect();
        values.extend(t.iter().map(|&t| Some(f64::from(u8::from(raised(t))))));
        let at_k1: Vec<Option<f64>> = match form {
            Form::Mutant("second-group-spoils") => {
                // the second group's own term at k_1, as if it added there
                let g = terms(&case.both, case.orders[0], Form::Printed);
                g.iter()
                    .map(|v| Some(law(&[*v.last().unwrap_or(&0.0)]).abs()))
                    .collect()
            }
            _ => vec![Some(0.0); 3],
        };
        values.extend(at_k1);
        values.extend([Some(0.0); 3]);
        let scale = values.iter().flatten().fold(1.0f64, |a, v| a.max(v.abs()));
        Ok(Candidate { values, scale })
    }

    fn tolerance(&self, case: &SpilloverCase) -> Tolerance {
        // round-off of the solves and the law, amplified by each law's
        // denominator (terms over value), the locked whirl rows and the
        // gaps n_g^2 - k_2^2, as in s4-detuning-amplitude
        let k = case.orders[1];
        let t = terms(&case.first, k, Form::Printed);
        let laws = t
            .iter()
            .map(|g| {
                (1.0 + g.iter().map(|v| v.abs()).sum::<f64>()) / (1.0 - g.iter().sum::<f64>()).abs()
            })
            .fold(1.0f64, f64::max);
        let r = &case.first.rotor;
        let m_tot = case.both.total_mass();
        let rows = [k + 1.0, k - 1.0]
            .iter()
            .map(|w| {
                let inertial = m_tot * w * w * r.speed * r.speed;
                (r.bearing_stiffness + inertial) / (r.bearing_stiffness - inertial).abs()
            })
            .fold(1.0f64, f64::max);
        let gaps = super::s4_common::groups(&case.first)
            .iter()
            .filter(|g| g.3 != k)
            .map(|g| (g.3 * g.3 + k * k) / (g.3 * g.3 - k * k).abs())
            .fold(1.0f64, f64::max);
        Tolerance::roundoff(64 * case.both.dof()).scaled(laws * rows * gaps)
    }

    fn component(&self, case: &SpilloverCase, index: usize) -> String {
        let [k1, k2] = case.orders;
        let what = ["forward whirl x + iy", "backward whirl x - iy", "rotation"];
        match index {
            0..=5 => format!(
                "{} of the {} at k_2 = {k2} over the locked rotor's (group at k_1 = {k1})",
                ["Re", "Im"][index % 2],
                what[index / 2]
            ),
            6..=8 => format!(
                "{} at k_2 = {k2} above the locked rotor's (1) or not (0)",
                what[index - 6]
            ),
            9..=11 => format!(
                "|{}| at k_1 = {k1} with a group at k_2 added, over the locked rotor's",
                what[index - 9]
            ),
            _ => format!(
                "|{}| at k_2 = {k2} with a group at k_2 added, over the locked rotor's",
                what[index - 12]
            ),
        }
    }
}
