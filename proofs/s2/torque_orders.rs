//! §2, after Eq. (7): the substructure torque has only the orders `jN`
//! (and a constant).
//!
//! Reference: the amplitude of every order of the directly summed torque.
//! Candidate: zero at every order that is not a multiple of `N`; the
//! statement says nothing about the multiples.

use super::common::{load_tolerance, net_loads};
use crate::claim::*;
use crate::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        ForceOrders = "force-orders": "the torque at the force orders jN +- 1 only (zero elsewhere)",
    }
}

static META: Meta = Meta {
    id: "s2-torque-orders",
    title: "the torque has only the orders jN",
    source: Source {
        equation: "Eq. (7)",
        section: "§2",
    },
    statement: r"\text{the harmonic of order } n \text{ of } T \text{ vanishes unless } N \mid n",
    printed: r"The frequencies of the periodic excitation torque are $jN\Omega$.",
    correction: None,
    reference: "amplitude of each order of the directly summed torque",
    candidate: "zero at every order not a multiple of N",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<LoadCase> {
    arb_load_case().boxed()
}

fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    let max = net.torque.max_order();
    Ok(Reference {
        values: (0..=max).map(|n| net.torque.amplitude(n)).collect(),
        scale: case.loads.radius * net.force_scale,
    })
}

fn candidate(case: &LoadCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let l = &case.loads;
    let big_n = l.n as usize;
    let values = (0..=l.truncation() + 1)
        .map(|n| {
            let allowed = match form {
                Form::Mutant(_) => {
                    n == 0 || (n + 1) % big_n == 0 || (n >= 1 && (n - 1) % big_n == 0)
                }
                _ => n % big_n == 0,
            };
            if allowed { None } else { Some(0.0) }
        })
        .collect();
    Ok(Candidate {
        values,
        scale: l.radius * l.force_scale(),
    })
}

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(_: &LoadCase, index: usize) -> String {
    format!("amplitude of T at order {index}")
}

/// The catalogue entry.
pub static CLAIM: Numeric<LoadCase, Mutant> = Numeric {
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
