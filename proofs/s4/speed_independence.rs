//! §4: "With zero damping in the system and perfect tuning of the
//! absorbers, the rotor vibrations in Eqs. (18a), (18b), (18c) and (23) at
//! the chosen order are zero at any speed. Thus, the optimal tuning orders
//! of the absorbers for rotor translational and rotational vibration
//! reductions are independent on the system rotor speed."
//!
//! A pendulum absorber's natural frequency is `n Omega` with `n^2 = l / r`
//! fixed by its geometry, so a group tuned to an order stays tuned at every
//! speed, and so does its cancellation. Reference: the full model's steady
//! response ([`crate::response`]) to the substructure loads of §2 on the
//! same layout at five speeds, `0.05`, `0.3`, `1`, `3` and `20` times the
//! case's, at each of `A_j` (the forward whirl at `jN - 1`), `E_j` (the
//! rotation at `jN`) and `B_j` (the backward whirl at `jN + 1`) that a tuned
//! group removes (for the whirls a group of three or more, or a pair at
//! `jN - 1 = 1`; for the rotation two or more): the tuned amplitude over
//! the locked rotor's at that speed. Candidate: zero at every speed. Cases:
//! those of the tuning claims
//! ([`crate::response::strategy::arb_tuning_case`]), whose speeds already
//! span a tenth to five times the bearing critical speed, so the five
//! speeds reach from 0.005 to 100 times it.

use super::common::{law, terms};
use crate::claim::*;
use crate::response::strategy::{Amplitude, TuningCase, arb_tuning_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        FixedFrequency = "fixed-frequency": "the absorbers tuned in rad/s at the case's speed (a spring-mass absorber): at speed f Omega a group's order is n / f, and the amplitude follows the law off tuning",
    }
}

static META: Meta = Meta {
    id: "s4-speed-independence",
    title: "a tuned group's cancellation holds at every speed",
    source: Source {
        equation: "after Eq. (23)",
        section: "§4",
    },
    statement: r"\text{a group tuned to an order of harmonic } j \text{ removes its amplitude at every speed } \Omega \text{ (the pendulum's frequency is } n \Omega\text{)}",
    printed: r"\text{According to Eqs. (18a), (18b), (18c) and (23), the rotor vibration amplitudes can be reduced at any rotor speed by tuning the absorber properly to the orders specified above. With zero damping in the system and perfect tuning of the absorbers, the rotor vibrations in Eqs. (18a), (18b), (18c) and (23) at the chosen order are zero at any speed. Thus, the optimal tuning orders of the absorbers for rotor translational and rotational vibration reductions are independent on the system rotor speed.}",
    correction: None,
    reference: "the full model's steady response to the substructure loads at five speeds (0.05 to 20 times the case's) on the same layout: at each tuned order of harmonic j, the tuned amplitude over the locked rotor's at that speed; the verdict rests on the tuned groups' own rows of Eq. (8), whose constraints at exact tuning hold at every speed, and does not test the rest of the model: its terms are claims eq08 and eq16",
    candidate: "zero at every speed",
    mutations: Mutant::LIST,
};

/// The speeds, as multiples of the case's.
const FACTORS: [f64; 5] = [0.05, 0.3, 1.0, 3.0, 20.0];

/// The amplitudes of harmonic `j` compared: those a tuned group removes
/// (for the whirls a group of three or more, or a pair at `jN - 1 = 1`;
/// for the rotation two or more: [`Amplitude::removed_by`]).
fn tuned(case: &TuningCase) -> Vec<Amplitude> {
    Amplitude::ALL
        .into_iter()
        .filter(|&which| case.removes(which))
        .collect()
}

/// The same case at `factor` times its speed.
fn at_speed(case: &TuningCase, factor: f64) -> TuningCase {
    let mut c = case.clone();
    c.system.rotor.speed *= factor;
    c
}

fn cases() -> BoxedStrategy<TuningCase> {
    arb_tuning_case()
        .prop_filter("a tuned group at an order of harmonic j", |c| {
            !tuned(c).is_empty()
        })
        .boxed()
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    let mut values = Vec::new();
    // the round-off of each amplitude is relative to the whole
    // response at its order (at N = 1 the rotation's order carries the
    // translation too)
    let arm = case.longest_arm();
    let mut scale = 1.0f64;
    for f in FACTORS {
        let c = at_speed(case, f);
        let loads = c.loads()?;
        for which in tuned(case) {
            let order = which.order(case.n(), case.j);
            let a = c.at(&loads, order as usize)?;
            let r = a.amplitude(which);
            if !r.is_finite() {
                return Err(Undecided(format!("no locked amplitude at order {order}")));
            }
            values.push(r);
            scale = scale.max(a.size_over(which, arm));
        }
    }
    Ok(Reference { values, scale })
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let mut values = Vec::new();
    for f in FACTORS {
        for which in tuned(case) {
            let order = which.order(case.n(), case.j);
            values.push(Some(match form {
                Form::Mutant(Mutant::FixedFrequency) if f != 1.0 => {
                    // every absorber's frequency fixed in rad/s: order n / f
                    let mut c = at_speed(case, f);
                    for a in &mut c.system.absorbers {
                        let n = a.order();
                        a.retune_keeping_arm(n / f);
                    }
                    let t = terms(&c.system, order);
                    let slot = match which {
                        Amplitude::A => 0,
                        Amplitude::B => 1,
                        Amplitude::E => 2,
                    };
                    law(&t[slot]).abs()
                }
                _ => 0.0,
            }));
        }
    }
    Ok(Candidate { values, scale: 1.0 })
}

fn tolerance(case: &TuningCase) -> Tolerance {
    Tolerance::roundoff(16 * case.system.dof())
}

fn component(case: &TuningCase, index: usize) -> String {
    let t = tuned(case);
    let which = t[index % t.len()];
    format!(
        "{} at the tuned order {}, at {} times the speed, over the locked rotor's",
        which.name(),
        which.order(case.n(), case.j),
        FACTORS[index / t.len()]
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<TuningCase, Mutant> = Numeric {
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
