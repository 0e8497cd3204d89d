//! §4, the remedy and the last sentence of the spillover passage: "two
//! groups of absorbers that are tuned to these two excitation orders are
//! needed ... Once any specific rotor vibration amplitude ... is eliminated
//! by one group, however, it will not be adversely affected by the other
//! attached groups."
//!
//! s4-no-interference: the rotor at `k_2` with the first group alone (the
//! law of s4-detuning-amplitude, so that one group serving both orders is
//! rejected) and at `k_1` and `k_2` with a group at `k_2` added (zero). The
//! zeros are the solver's exact treatment at tuning (the rank of a tuned
//! group's rows, as in the tuning claims), checked here with other groups
//! beside. Cases: those of s4-spillover ([`super::two_orders`]), the layout
//! with the second group at the same speed.

use super::common::{law, terms};
use super::two_orders::{SpilloverCase, WHAT, arb_case, law_tolerance, ratios};
use crate::claim::*;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        SecondGroupSpoils = "second-group-spoils": "the rotor at k_1 with the second group as 1 / (1 - t_2) of the locked rotor's, the second group's own law there, instead of zero",
        OneGroupServesBoth = "one-group-serves-both": "the group at k_1 alone removes the vibration at k_2 too (one group for two orders)",
    }
}

static META: Meta = Meta {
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
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<SpilloverCase> {
    arb_case().boxed()
}

fn reference(case: &SpilloverCase) -> Result<Reference, Undecided> {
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

fn candidate(case: &SpilloverCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let mut values: Vec<Option<f64>> = match form {
        Form::Mutant(Mutant::OneGroupServesBoth) => vec![Some(0.0); 3],
        _ => case
            .coupling()
            .iter()
            .map(|&t| Some(law(&[t]).abs()))
            .collect(),
    };
    let at_k1: Vec<Option<f64>> = match form {
        Form::Mutant(Mutant::SecondGroupSpoils) => {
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

fn tolerance(case: &SpilloverCase) -> Tolerance {
    law_tolerance(case)
}

fn component(case: &SpilloverCase, index: usize) -> String {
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
pub static CLAIM: Numeric<SpilloverCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
