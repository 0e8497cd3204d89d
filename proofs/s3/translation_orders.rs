//! §3.1: "From Eq. (13) and the known frequency content of F_x and F_y in
//! Eqs. (4) and (5), the steady state oscillation frequencies of every
//! a_i(t) associated with a translational mode are (jN ± 1)Ω for j = 1, 2,
//! …, ∞. Thus, the rotor steady state translational vibrations x(t) and
//! y(t) have the same frequencies."
//!
//! The forcing of Eq. (13) is the net force of §2, whose orders the paper
//! takes from its Eqs. (4)-(5): `jN -+ 1` for `j >= 1`. Those equations
//! leave out the `j = 0` member of the `jN + 1` family (erratum of eq04,
//! eq05): the loads also reach the hub at order 1, and no absorber removes
//! that (x-order-one). So the rotor translates in steady state at the orders
//! `jN -+ 1` with `j >= 0`, order 1 included.
//!
//! Reference: the full model's steady response ([`crate::response`]) to the
//! substructure loads of §2 (summed directly over the substructures, each
//! order cleaned of round-off whirls), at every integer order from 1 to
//! `(j + 1) N + 1` (the loads' truncation): the translation
//! `sqrt(|x|^2 + |y|^2)` at each order over that order's response size
//! (translation, rotation times the longest arm, largest absorber arc: the
//! solve's round-off at the order is relative to it; the bound carries the
//! translational rows' conditioning at the whirls of the orders compared).
//! Candidate: zero at
//! every order outside the family, nothing at the family's orders. Printed:
//! the family `jN -+ 1`, `j >= 1`; corrected: `j >= 0`. The printed form
//! fails exactly where `N >= 3` and the loads have a backward whirl at
//! order 1 (at `N = 2` order 1 is `jN - 1` of `j = 1`, at `N = 1` every
//! order is in the printed family; the
//! declared failure set, from the loads alone; its other half, a load
//! without order 1 on which the printed family holds, is a test in
//! `tests/response.rs`, since drawn loads always reach order 1). Cases:
//! those of the tuning claims
//! ([`crate::response::strategy::arb_tuning_case`]). What the check can
//! catch: translation at orders the loads do not force (above the cleaning
//! floor), the torque's reaching the translation at `jN`, and the
//! translation at order 1.

use crate::claim::*;
use crate::proofs::s4::common::whirl_row;
use crate::response::Plant;
use crate::response::strategy::{Role, TuningCase, arb_tuning_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TorqueOrders = "torque-orders": "the translation at the torque's orders jN, not at jN -+ 1",
        OneFamily = "one-family": "the translation only at jN - 1 (the family of A_j)",
    }
}

static META: Meta = Meta {
    id: "s3-translation-orders",
    title: "in steady state the rotor translates only at orders jN -+ 1, order 1 included",
    source: Source {
        equation: "after Eq. (13)",
        section: "§3.1",
    },
    statement: r"\text{the steady translation } (x, y) \text{ vanishes at every order but } jN \pm 1,\ j \ge 0 \text{ (order 1 included)}",
    printed: r"\text{From Eq. (13) and the known frequency content of } F_x \text{ and } F_y \text{ in Eqs. (4) and (5), the steady state oscillation frequencies of every } a_i(t) \text{ associated with a translational mode are } (jN \pm 1)\Omega \text{ for } j = 1, 2, \dots, \infty\text{. Thus, the rotor steady state translational vibrations } x(t) \text{ and } y(t) \text{ have the same frequencies.}",
    correction: Some(Correction {
        latex: r"\text{the same with } j \ge 0 \text{: the rotor also translates at order 1, the } j = 0 \text{ member of the } jN + 1 \text{ family}",
        why: "The paper takes the force's orders from its Eqs. (4)-(5), which leave out the j = 0 term of the jN + 1 family (eq04, eq05). The first harmonic of the loads reaches the hub as a backward whirl at order 1, a force fixed in space, and the rotor keeps the bearing's static deflection there whatever the absorbers (x-order-one).",
        kind: ErratumKind::Error,
        difference: r"\text{the printed orders fail exactly where } N \ge 3 \text{ and the loads have a backward whirl at order 1 (at } N \le 2 \text{ order 1 is } jN - 1 \text{ of } j = 1 \text{, or every order is in the family)}",
    }),
    reference: "the full model's steady translation sqrt(|x|^2 + |y|^2) at every integer order from 1 to (j + 1) N + 1 under the substructure loads of §2, each over that order's response size (translation, rotation times the longest arm, largest absorber arc)",
    candidate: "zero at every order outside jN -+ 1 (printed: j >= 1; corrected: j >= 0), nothing at the family's orders",
    mutations: Mutant::LIST,
};

/// The orders compared: 1 to `(j + 1) N + 1`.
fn orders(case: &TuningCase) -> Vec<usize> {
    (1..=((case.j + 1) * case.n() + 1) as usize).collect()
}

/// Whether `order` is in the family `jN -+ 1` with `j >= j_min` under a
/// form.
fn in_family(order: usize, n: usize, form: Form<Mutant>) -> bool {
    let j_min = if form == Form::Printed { 1 } else { 0 };
    let minus = (order + 1).is_multiple_of(n) && (order + 1) / n >= j_min.max(1);
    let plus = order >= 1 && (order - 1).is_multiple_of(n) && (order - 1) / n >= j_min;
    match form {
        Form::Mutant(Mutant::TorqueOrders) => order.is_multiple_of(n),
        Form::Mutant(Mutant::OneFamily) => minus,
        _ => minus || plus,
    }
}

fn cases() -> BoxedStrategy<TuningCase> {
    arb_tuning_case().boxed()
}

fn counterexample() -> Option<TuningCase> {
    // every coefficient nonzero: the loads whirl backward at order 1
    TuningCase::example(4, 1, &[(Role::Minus, 4), (Role::Plus, 4)])
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    let loads = case.loads()?;
    let plant = Plant::of(&case.system)?;
    // each order's translation over that order's response size, in
    // lengths: the translation, the rotation times the longest arm and
    // the largest absorber arc (the solve's round-off at an order is
    // relative to it: a torque order's rotation leaks its round-off
    // into the translation)
    let arm = case.longest_arm();
    let mut values = Vec::new();
    for order in orders(case) {
        let s = plant.steady(&case.harmonic(&loads, order))?;
        let arcs = s.absorbers.iter().map(|z| z.norm()).fold(0.0f64, f64::max);
        let size = s.translation() + arm * s.rotation() + arcs;
        values.push(if size > 0.0 {
            s.translation() / size
        } else {
            0.0
        });
    }
    Ok(Reference { values, scale: 1.0 })
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let n = case.n() as usize;
    Ok(Candidate {
        values: orders(case)
            .into_iter()
            .map(|o| (!in_family(o, n, form)).then_some(0.0))
            .collect(),
        scale: 1.0,
    })
}

fn declared(case: &TuningCase) -> Result<Declared<f64>, Undecided> {
    let loads = case.loads()?;
    let (_, backward) = case.harmonic(&loads, 1).whirls();
    // at N <= 2 order 1 is in the printed family (jN - 1 at N = 2, j =
    // 1; every order at N = 1)
    Ok(Declared::Fails(case.n() >= 3 && backward.norm() > 0.0))
}

fn tolerance(case: &TuningCase) -> Tolerance {
    // round-off relative to each order's response, amplified by the
    // translational rows' conditioning at the whirls (o -+ 1) Omega of
    // the orders compared (terms over value of k_r - m_tot w^2 Omega^2)
    let n = case.n() as usize;
    let rows = orders(case)
        .into_iter()
        .filter(|&o| !in_family(o, n, Form::Corrected))
        .flat_map(|o| [o as f64 - 1.0, o as f64 + 1.0])
        .map(|w| whirl_row(&case.system, w))
        .fold(1.0f64, f64::max);
    Tolerance::roundoff(16 * case.system.dof()).scaled(rows)
}

fn component(_case: &TuningCase, index: usize) -> String {
    format!(
        "translation at order {} over the response's size there",
        index + 1
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<TuningCase, Mutant> = Numeric {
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
