//! §3.2, after Eq. (23): the rotational modes are those of the purely
//! rotational model, whether rotor translation is admitted or neglected
//! (the sentence quoted in s3-classical-agreement).
//!
//! s3-classical-modes: the number and orders of the full model's
//! rotational modes ([`crate::modal`], classified from the modes of Eq.
//! (11)) against the classical frequency equation's roots (bisection
//! between the poles, [`super::classical`]), on the layouts of
//! s3-classical-agreement but those with a rotational mode in a cluster
//! with another mode (its order is not its own there), which are not drawn.

use super::classical::{Mutant, classical_orders};
use crate::claim::*;
use crate::modal::classify::Kind;
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use proptest::prelude::*;

static META: Meta = Meta {
    id: "s3-classical-modes",
    title: "the rotational modes are the purely rotational model's",
    source: Source {
        equation: "after Eq. (23)",
        section: "§3.2",
    },
    statement: r"\text{the full model's rotational modes, with the rotor free to translate, are the } d \text{ roots of } J_r + \textstyle\sum_g N_g I_g(\nu) = 0,\ I_g(\nu) = m_g (l_g + r_g)^2 \frac{n_g^2}{n_g^2 - \nu^2} \text{ over the groups at } d \text{ distinct orders}",
    printed: r"\text{Taylor [8], Den Hartog [9], and Thomson [10] derived Eq. (23) and Newland [15] derived a nonlinear version of it. All of these works used a purely rotational degree of freedom model. The current derivation shows that Eq. (23) still holds for the more general model with rotor translation. The reason is the separation of modes into the three categories of translational, rotational, and absorber modes. Only rotational modes affect rotor rotation, and those modes are unchanged whether rotor translation is admitted or neglected.}",
    correction: None,
    reference: "the full model with the rotor free to translate: the number of its rotational modes (Im lambda > 0) and their orders |lambda| / Omega, from the modes of Eq. (11), classified",
    candidate: "the purely rotational model with Den Hartog's effective inertias: one mode per distinct group order (groups at one order share a pole), at the roots of J_r + sum_g N_g I_g(nu) = 0",
    mutations: Mutant::LIST,
};

/// The full model's rotational mode orders (`Im lambda > 0`, sorted) and
/// the largest separation among their clusters, or `None` when one shares
/// a cluster with another mode (its order is then not its own).
fn model_orders(system: &System) -> Result<Option<(Vec<f64>, f64)>, Undecided> {
    let modes = modal::of(system)?;
    let kinds = modes.kinds(system);
    let mut out: Vec<f64> = Vec::new();
    let mut separation: f64 = 1.0;
    for (m, kind) in modes.modes.iter().zip(kinds) {
        if kind == Kind::Rotational && m.lambda.im > 0.0 {
            if modes.clusters[m.cluster].len() != 1 {
                return Ok(None);
            }
            separation = separation.max(modes.separation(m.cluster));
            out.push(m.lambda.im / system.rotor.speed);
        }
    }
    out.sort_by(f64::total_cmp);
    Ok(Some((out, separation)))
}

fn cases() -> BoxedStrategy<System> {
    arb_resolved_system()
        .prop_filter("a rotational mode shares a cluster", |s| {
            model_orders(s).is_ok_and(|o| o.is_some())
        })
        .boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let (orders, separation) = model_orders(system)?
        .ok_or_else(|| Undecided("a rotational mode shares a cluster with another mode".into()))?;
    let largest = orders.iter().copied().fold(1.0, f64::max);
    let mut values = vec![orders.len() as f64];
    values.extend(orders);
    Ok(Reference {
        values,
        scale: separation * largest,
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (orders, _) = model_orders(system)?
        .ok_or_else(|| Undecided("a rotational mode shares a cluster with another mode".into()))?;
    let roots = classical_orders(system, form);
    let mut values = vec![Some(roots.len() as f64)];
    // one value per measured mode: a missing or extra mode fails the
    // count above
    values.extend((0..orders.len()).map(|i| roots.get(i).copied()));
    Ok(Candidate { values, scale: 1.0 })
}

fn tolerance(system: &System) -> Tolerance {
    // an eigenvalue's round-off relative to the largest, amplified by
    // the rotational clusters' separation (in the reference's scale)
    Tolerance::roundoff(16 * system.dof() * system.dof())
}

fn component(_system: &System, index: usize) -> String {
    match index {
        0 => "number of rotational modes (Im lambda > 0)".into(),
        i => format!("rotational mode {i}: order |lambda| / Omega"),
    }
}

/// The catalogue entry on the modes.
pub static CLAIM: Numeric<System, Mutant> = Numeric {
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
