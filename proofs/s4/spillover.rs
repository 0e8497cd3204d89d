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
//! s4-spillover (the rise): reference, the full model's steady response
//! ([`crate::response`]) to random forces and torques at `k_2` with the
//! group at `k_1`: the three components over the locked rotor's (as complex
//! ratios) and whether each is above the locked level; candidate, the law
//! and the band `0 < t < 2` (printed: raised, no value). Cases
//! ([`super::two_orders`]): a group at an integer order `k_1` from 2 to 12,
//! `k_2` from 2 to 16 at least 3 away, up to two more groups at random
//! orders (kept a twentieth of the squared order from both), all of three
//! to six absorbers, random rotors at a tenth to five times the bearing
//! critical speed; cases within `1e-3` of a coupled resonance or `1e-6` of
//! the locked level left out.

use super::common::law;
use super::two_orders::{SpilloverCase, WHAT, arb_case, law_tolerance, ratios};
use crate::claim::*;
use proptest::prelude::*;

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

fn cases() -> BoxedStrategy<SpilloverCase> {
    arb_case().boxed()
}

fn counterexample() -> Option<SpilloverCase> {
    SpilloverCase::example()
}

fn reference(case: &SpilloverCase) -> Result<Reference, Undecided> {
    let at_k2 = ratios(&case.first, &case.harmonic(1))?;
    let mut values: Vec<f64> = at_k2.iter().flat_map(|r| [r.re, r.im]).collect();
    values.extend(at_k2.iter().map(|r| f64::from(u8::from(r.norm() > 1.0))));
    let scale = values.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    Ok(Reference { values, scale })
}

fn candidate(case: &SpilloverCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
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

fn declared(case: &SpilloverCase) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(
        case.coupling().iter().any(|&t| !(t > 0.0 && t < 2.0)),
    ))
}

fn tolerance(case: &SpilloverCase) -> Tolerance {
    law_tolerance(case)
}

fn component(case: &SpilloverCase, index: usize) -> String {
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
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
