//! The order-1 force that the printed Eqs. (4)-(5) leave out (the `j = 0`
//! term of the `jN + 1` family, erratum of eq04 and eq05) cannot be
//! cancelled by any absorber tuning.
//!
//! In the rotating frame it is a backward whirl at `Omega`: a force fixed in
//! space. Its response is the static deflection of the bearing, `W_b =
//! Phi_b / k_r` with `x + i y = ... + W_b e^{-i Omega t}` and `F_x + i F_y =
//! ... + Phi_b e^{-i Omega t}`, whatever the absorbers: an absorber's row
//! couples to the backward whirl with the factor `(n - 1)^2`, which vanishes
//! at order `n = 1`, and its reaction on the rotor's backward row carries
//! the same factor. A group tuned to order 1 (unity tuning) removes the
//! forward whirl and the rotation at order 1, not this.
//!
//! Reference: the full model's steady response ([`crate::response`]) at
//! order 1 to the substructure loads of §2, its backward whirl divided by
//! the closed form `Phi_b / k_r`. Candidate: 1. Cases: those of the tuning
//! claims, groups at order 1 among them; at `N = 2` (and `N = 1`) order 1
//! also carries the forward whirl of `j = 1` (`A_1`), which no row lets
//! meet the backward one, so the claim holds there too, within the
//! round-off of the whole response at the order.

use crate::claim::*;
use crate::response::Plant;
use crate::response::strategy::{TuningCase, arb_tuning_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        UnityTuning = "unity-tuning": "a group tuned to order 1 cancels it",
        RotatingStatic = "rotating-static": "the static deflection in the rotating frame, Phi_b / (k_r - m_tot Omega^2)",
    }
}

static META: Meta = Meta {
    id: "x-order-one",
    title: "the order-1 force cannot be cancelled",
    source: Source {
        equation: "extends Eqs. (4)-(5)",
        section: "beyond",
    },
    statement: r"\text{at order 1 the rotor's backward whirl is } W_b = \Phi_b / k_r \text{ (the static deflection in the fixed frame) whatever the absorbers and their tuning}",
    printed: r"\text{(not in the paper: its Eqs. (4)-(5) omit the order-1 force)}",
    correction: None,
    reference: "the full model's steady response at order 1 to the substructure loads of §2: the backward whirl conj(x - i y) / 2, divided by the closed form Phi_b / k_r with Phi_b = conj(F_x - i F_y) / 2",
    candidate: "1: the static deflection of the bearing, the absorbers taking no part",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<TuningCase> {
    arb_tuning_case().boxed()
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    let loads = case.loads()?;
    let h = case.harmonic(&loads, 1);
    let plant = Plant::of(&case.system)?;
    let steady = plant.steady(&h)?;
    let phi_b = h.whirls().1;
    if phi_b.norm() == 0.0 {
        return Err(Undecided("no order-1 force".into()));
    }
    let k = case.system.rotor.bearing_stiffness;
    let ratio = steady.backward() * k / phi_b;
    // the solve's round-off is relative to the whole response at the
    // order: at N <= 2 the forward whirl A_1 shares it, and may be far
    // larger than the static deflection
    Ok(Reference {
        values: vec![ratio.re, ratio.im],
        scale: 1.0 + speed_ratio(case) + steady.translation() * k / phi_b.norm(),
    })
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let value = match form {
        Form::Mutant(Mutant::UnityTuning) if case.tuned_to(1.0) => 0.0,
        Form::Mutant(Mutant::RotatingStatic) => 1.0 / (1.0 - speed_ratio(case)),
        _ => 1.0,
    };
    Ok(Candidate::all(vec![value, 0.0], 1.0))
}

fn tolerance(case: &TuningCase) -> Tolerance {
    Tolerance::roundoff(16 * case.system.dof())
}

fn component(_case: &TuningCase, index: usize) -> String {
    ["Re", "Im"][index.min(1)].to_string() + " of W_b k_r / Phi_b at order 1"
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

/// `m_tot Omega^2 / k_r`.
fn speed_ratio(case: &TuningCase) -> f64 {
    let s = &case.system;
    s.total_mass() * s.rotor.speed * s.rotor.speed / s.rotor.bearing_stiffness
}
