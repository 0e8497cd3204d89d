//! §4: "any large differences between the absorber tuning order and another
//! excitation order with non-trivial forcing excitation result in large
//! rotor vibration amplitude in the other excitation order. ... In
//! addressing one problem, the absorbers potentially create another
//! problem. ... tuning an absorber group to eliminate the vibration of
//! either one of these two excitation orders causes a large vibration
//! amplitude in the other order. Thus, two groups of absorbers that are
//! tuned to these two excitation orders are needed ... Once any specific
//! rotor vibration amplitude ... is eliminated by one group, however, it
//! will not be adversely affected by the other attached groups."
//!
//! Read on the model. A group of three or more tuned to an order `k_1`
//! holds the rotor still there. At another forced order `k_2` each of the
//! rotor's components (the forward whirl, the backward whirl, the
//! rotation) is `1 / (1 - t)` of the locked rotor's, `t` the law's sum of
//! coupling terms over the groups (s4-detuning-amplitude). The vibration at
//! `k_2` is not removed. The absorbers raise it above the locked level
//! (the problem they create) exactly where `0 < t < 2`, most near a coupled
//! resonance (`t = 1`), which lies at moderate differences of the orders;
//! elsewhere they lower it. Its size does not grow with the difference of
//! the squares: far above `k_2` (`n_g >> k_2`) a group acts as if locked
//! (`t -> 0`), far below (`n_g << k_2`) as if its absorbers were shed, half
//! their mass for a whirl (`t -> N_g m_g / (2 m_tot)` above the critical
//! speed) and all their inertia for the rotation (`t -> N_g m_g rho_g^2 /
//! J_tot`, the ratio `J_tot / J_r` with one group). A second group tuned to
//! `k_2` removes the vibration there, and the first group's zero at `k_1`
//! stays zero beside it and beside the other groups.
//!
//! The printed sentence, read in its weakest sense (large: above the
//! locked rotor's level), says the rotor is raised at every order well
//! away from the tuning; it fails where `t < 0` or `t > 2`, a limit of
//! validity with its failure set declared. The limits above are held by a
//! test (`tests/response.rs`), not by the claim.
//!
//! Two claims. `s4-spillover` (the rise): reference, the full model's
//! steady response ([`crate::response`]) to random forces and torques at
//! `k_2` with the group at `k_1`: the three components over the locked
//! rotor's (as complex ratios) and whether each is above the locked level;
//! candidate, the law and the band `0 < t < 2` (printed: raised, no
//! value). `s4-no-interference` (the remedy and the last sentence): the
//! rotor at `k_2` with the first group alone (the law, so that one group
//! serving both orders is rejected) and at `k_1` and `k_2` with a group at
//! `k_2` added (zero). The zeros are the solver's exact treatment at tuning
//! (the rank of a tuned group's rows, as in the tuning claims), checked
//! here with other groups beside. Cases: a group at an integer order `k_1`
//! from 2 to 12, `k_2` from 2 to 16 at least 3 away, up to two more groups
//! at random orders (kept a twentieth of the squared order from both), all
//! of three to six absorbers, random rotors at a tenth to five times the
//! bearing critical speed (the layout with the second group at the same
//! speed);
//! cases within `1e-3` of a coupled resonance or `1e-6` of the locked
//! level left out.

use super::common::{law, law_check_conditioning, terms};
use crate::claim::*;
use crate::response::{Harmonic, Plant};
use crate::system::strategy::{arb_magnitude, rotor_at_ratio};
use crate::system::{Group, System};
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        GrowsWithDifference = "grows-with-difference": "the rotor at k_2 proportional to the difference of the squared orders at any distance: the near-tuning law -1 / t",
        NeverRaised = "never-raised": "a group never raises the vibration at another order above the locked rotor's",
    }
}

static META: Meta = Meta {
    id: "s4-spillover",
    title: "away from its order a group raises the rotor only where 0 < t < 2, not for large differences",
    source: Source {
        equation: "Eqs. (18), (23)",
        section: "§4",
    },
    statement: r"\text{at an order } k_2 \text{ away from the tuned } k_1\text{: each rotor component is } 1/(1 - t) \text{ of the locked rotor's, above it exactly where } 0 < t < 2 \text{, bounded at any difference of the orders}",
    printed: r"\text{Therefore, any large differences between the absorber tuning order and another excitation order with non-trivial forcing excitation result in large rotor vibration amplitude in the other excitation order. This behavior is comparable to ``spillover'' in modal control [18]. In addressing one problem, the absorbers potentially create another problem. This is an inherent risk for systems with excitation at multiple orders, especially if the excitation orders differ widely in frequency. For example, in a system where two excitation orders defined by } j_1 \text{ and } j_2 \text{ are important yet these excitation orders have a large difference, tuning an absorber group to eliminate the vibration of either one of these two excitation orders causes a large vibration amplitude in the other order. Thus, two groups of absorbers that are tuned to these two excitation orders are needed in such systems to eliminate the vibrations of both orders. This spillover effect is similar to the result shown by Vidmar et al. [19] that different harmonics can ``crosstalk''. Therefore, some absorber groups are tuned to eliminate the vibration of the most troublesome excitation order, while the other groups could be tuned to other orders to avoid the spillover effect. Once any specific rotor vibration amplitude in Eqs. (18a), (18b), (18c) or (23) is eliminated by one group, however, it will not be adversely affected by the other attached groups.}",
    correction: Some(Correction {
        latex: r"\text{at } k_2 \text{ the rotor is raised above the locked rotor's only where } 0 < t < 2 \text{ (around a coupled resonance), lowered elsewhere, and bounded at any difference of the orders: } t \to 0 \text{ for } n_g \gg k_2\text{, } t \to N_g m_g / (2 m_{tot}) \text{ (whirls) and } N_g m_g \rho_g^2 / J_{tot} \text{ (rotation) for } n_g \ll k_2",
        why: "Off its order a group leaves each rotor component at 1 / (1 - t) of the locked rotor's (s4-detuning-amplitude). The proportionality to n_g^2 - k^2 the paper reasons from is the first-order law near tuning; at large differences t tends to 0 (the group acts as if locked, for n_g >> k_2) or to the shed absorbers' share (for n_g << k_2), so the vibration is bounded and a large difference as such does not raise it. It is raised above the locked level exactly where 0 < t < 2, around the coupled resonance t = 1; where t < 0 (for example the rotation at any k_2 below the group's order) the group lowers it.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed rise fails exactly where a component's } t \text{ is below 0 or above 2}",
    }),
    reference: "the full model's steady response to random forces and torques at k_2 with a group tuned to k_1: the forward whirl, backward whirl and rotation over the locked rotor's (complex ratios), and whether each is above the locked level",
    candidate: "the law 1 / (1 - t) per component, above the locked level exactly where 0 < t < 2 (printed: above the locked level, no value)",
    mutations: Mutant::LIST,
};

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

fn spillover_cases() -> BoxedStrategy<SpilloverCase> {
    arb_case().boxed()
}

fn spillover_counterexample() -> Option<SpilloverCase> {
    SpilloverCase::example()
}

fn spillover_reference(case: &SpilloverCase) -> Result<Reference, Undecided> {
    let at_k2 = ratios(&case.first, &case.harmonic(1))?;
    let mut values: Vec<f64> = at_k2.iter().flat_map(|r| [r.re, r.im]).collect();
    values.extend(at_k2.iter().map(|r| f64::from(u8::from(r.norm() > 1.0))));
    let scale = values.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    Ok(Reference { values, scale })
}

fn spillover_candidate(case: &SpilloverCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let t = case.coupling();
    let value = |t: f64| match form {
        Form::Mutant(Mutant::GrowsWithDifference) => -1.0 / t,
        _ => law(&[t]),
    };
    let raised = |t: f64| match form {
        Form::Printed => true,
        Form::Mutant(Mutant::NeverRaised) => false,
        Form::Mutant(Mutant::GrowsWithDifference) => (1.0 / t).abs() > 1.0,
        _ => t > 0.0 && t < 2.0,
    };
    let mut values: Vec<Option<f64>> = if form == Form::Printed {
        vec![None; 6]
    } else {
        t.iter()
            .flat_map(|&t| [Some(value(t)), Some(0.0)])
            .collect()
    };
    values.extend(t.iter().map(|&t| Some(f64::from(u8::from(raised(t))))));
    let scale = values.iter().flatten().fold(1.0f64, |a, v| a.max(v.abs()));
    Ok(Candidate { values, scale })
}

fn spillover_declared(case: &SpilloverCase) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(
        case.coupling().iter().any(|&t| !(t > 0.0 && t < 2.0)),
    ))
}

fn spillover_tolerance(case: &SpilloverCase) -> Tolerance {
    law_tolerance(case)
}

fn spillover_component(case: &SpilloverCase, index: usize) -> String {
    let [k1, k2] = case.orders;
    match index {
        0..=5 => format!(
            "{} of the {} at k_2 = {k2} over the locked rotor's (group at k_1 = {k1})",
            ["Re", "Im"][index % 2],
            WHAT[index / 2]
        ),
        _ => format!(
            "{} at k_2 = {k2} above the locked rotor's (1) or not (0)",
            WHAT[index - 6]
        ),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<SpilloverCase, Mutant> = Numeric {
    meta: &META,
    cases: spillover_cases,
    counterexample: spillover_counterexample,
    reference: spillover_reference,
    candidate: spillover_candidate,
    declared: Some(spillover_declared),
    tolerance: spillover_tolerance,
    case_budget: None,
    exact: None,
    component: Some(spillover_component),
};

/// The three rotor components, in the order compared.
const WHAT: [&str; 3] = ["forward whirl x + iy", "backward whirl x - iy", "rotation"];

/// Round-off of the solves and the law at `k_2`, amplified by each law's
/// denominator (terms over value), the locked whirl rows and the gaps
/// `n_g^2 - k_2^2`, as in s4-detuning-amplitude.
fn law_tolerance(case: &SpilloverCase) -> Tolerance {
    let factor = law_check_conditioning(&case.first, case.orders[1]);
    Tolerance::roundoff(64 * case.both.dof()).scaled(factor)
}

crate::mutations! {
    /// The declared mutations.
    pub enum NoInterferenceMutant {
        SecondGroupSpoils = "second-group-spoils": "the rotor at k_1 with the second group as 1 / (1 - t_2) of the locked rotor's, the second group's own law there, instead of zero",
        OneGroupServesBoth = "one-group-serves-both": "the group at k_1 alone removes the vibration at k_2 too (one group for two orders)",
    }
}

static NO_INTERFERENCE_META: Meta = Meta {
    id: "s4-no-interference",
    title: "a second group at the other order removes it and leaves the first group's zero",
    source: Source {
        equation: "Eqs. (18), (23)",
        section: "§4",
    },
    statement: r"\text{with groups at } k_1 \text{ and } k_2 \text{ (and others beside), the rotor is still at both orders; with the first alone, it moves at } k_2 \text{ by } 1/(1 - t) \text{ of the locked rotor's}",
    printed: r"\text{Thus, two groups of absorbers that are tuned to these two excitation orders are needed in such systems to eliminate the vibrations of both orders. ... Therefore, some absorber groups are tuned to eliminate the vibration of the most troublesome excitation order, while the other groups could be tuned to other orders to avoid the spillover effect. Once any specific rotor vibration amplitude in Eqs. (18a), (18b), (18c) or (23) is eliminated by one group, however, it will not be adversely affected by the other attached groups.}",
    correction: None,
    reference: "the full model's steady response to random forces and torques: the rotor at k_2 with the group at k_1 alone, and at k_1 and k_2 with a group at k_2 added, each component over the locked rotor's",
    candidate: "|1 / (1 - t)| at k_2 with the first group alone (the law), zero at both orders with both groups",
    mutations: NoInterferenceMutant::LIST,
};

fn no_interference_cases() -> BoxedStrategy<SpilloverCase> {
    arb_case().boxed()
}

fn no_interference_reference(case: &SpilloverCase) -> Result<Reference, Undecided> {
    let first_k2 = ratios(&case.first, &case.harmonic(1))?;
    let both_k1 = ratios(&case.both, &case.harmonic(0))?;
    let both_k2 = ratios(&case.both, &case.harmonic(1))?;
    let values: Vec<f64> = first_k2
        .iter()
        .chain(&both_k1)
        .chain(&both_k2)
        .map(|r| r.norm())
        .collect();
    let scale = values.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    Ok(Reference { values, scale })
}

fn no_interference_candidate(
    case: &SpilloverCase,
    form: Form<NoInterferenceMutant>,
) -> Result<Candidate, Undecided> {
    let mut values: Vec<Option<f64>> = match form {
        Form::Mutant(NoInterferenceMutant::OneGroupServesBoth) => vec![Some(0.0); 3],
        _ => case
            .coupling()
            .iter()
            .map(|&t| Some(law(&[t]).abs()))
            .collect(),
    };
    let at_k1: Vec<Option<f64>> = match form {
        Form::Mutant(NoInterferenceMutant::SecondGroupSpoils) => {
            // the second group's own law at k_1, as if it acted there
            let g = terms(&case.both, case.orders[0]);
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

fn no_interference_tolerance(case: &SpilloverCase) -> Tolerance {
    law_tolerance(case)
}

fn no_interference_component(case: &SpilloverCase, index: usize) -> String {
    let [k1, k2] = case.orders;
    let what = WHAT[index % 3];
    match index / 3 {
        0 => format!(
            "|{what}| at k_2 = {k2} with the group at k_1 = {k1} alone, over the locked rotor's"
        ),
        1 => {
            format!("|{what}| at k_1 = {k1} with a group at k_2 added, over the locked rotor's")
        }
        _ => {
            format!("|{what}| at k_2 = {k2} with a group at k_2 added, over the locked rotor's")
        }
    }
}

/// The catalogue entry on other groups.
pub static NO_INTERFERENCE: Numeric<SpilloverCase, NoInterferenceMutant> = Numeric {
    meta: &NO_INTERFERENCE_META,
    cases: no_interference_cases,
    counterexample: || None,
    reference: no_interference_reference,
    candidate: no_interference_candidate,
    declared: None,
    tolerance: no_interference_tolerance,
    case_budget: None,
    exact: None,
    component: Some(no_interference_component),
};
