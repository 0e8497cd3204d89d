//! §4: "In a system with two substructures attached to the rotor (N = 2),
//! the vibration order for j = 1 is eliminated when one of the two groups
//! of absorbers is tuned to order jN - 1 = 1."
//!
//! At `N = 2` order 1 carries two terms: the `jN - 1` term of `j = 1` (a
//! forward whirl, `A_1`) and the `jN + 1` term of `j = 0` that the printed
//! Eqs. (4)-(5) omit (a backward whirl: a force fixed in space). A group
//! tuned to order 1 removes the first (its rows constrain the forward whirl
//! and the rotation; the factor `(n - 1)^2` of the backward whirl vanishes,
//! so even a pair suffices), not the second, which is the bearing's static
//! deflection `Phi_b / k_r` whatever the absorbers (claim x-order-one). So
//! the rotor still vibrates at order 1: an error that follows from the
//! omission in Eqs. (4)-(5).
//!
//! Reference: the full model's steady response at order 1 to the
//! substructure loads ([`crate::response`]): the forward whirl and the
//! translation `sqrt(|x|^2 + |y|^2)`, relative to the locked rotor's
//! translation. Candidate: the sentence: both zero. Declared difference, in
//! a closed form of its own: the forward whirl 0, the translation
//! `sqrt(2) |Phi_b| / k_r` over the locked rotor's `sqrt(2 (|Phi_f / (k_r -
//! 4 m_tot Omega^2)|^2 + |Phi_b / k_r|^2))` (an isotropic rotor's whirls at
//! order 1 meet the stiffnesses `k_r - m_tot Omega^2 (1 +- 1)^2`). Cases:
//! `N = 2`, `j = 1`, a group at order 1 always
//! ([`crate::response::strategy::arb_unity_case`]).

use crate::claim::*;
use crate::response::strategy::{Role, TuningCase, arb_unity_case};
use crate::response::{Harmonic, translation};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        ForwardLeft = "forward-left": "the group at order 1 leaves the forward whirl as the locked rotor has it (and the translation with it)",
        RotatingStatic = "rotating-static": "what remains is the static deflection of the rotating frame, Phi_b / (k_r - m_tot Omega^2)",
    }
}

static META: Meta = Meta {
    id: "s4-unity-tuning",
    title: "N = 2: a group at order 1 leaves the order-1 vibration",
    source: Source {
        equation: "after Eq. (23)",
        section: "§4",
    },
    statement: r"N = 2\text{: a group tuned to order 1 removes } A_1 \text{ (the forward whirl at } \Omega\text{), not the backward whirl of the omitted } j = 0 \text{ term, which stays } \Phi_b / k_r",
    printed: r"\text{In a system with two substructures attached to the rotor } (N = 2)\text{, the vibration order for } j = 1 \text{ is eliminated when one of the two groups of absorbers is tuned to order } jN - 1 = 1\text{.}",
    correction: Some(Correction {
        latex: r"\text{the forward whirl } A_1 \text{ at order 1 is eliminated; the translation } \sqrt{2}\,|\Phi_b|/k_r \text{ of the } j = 0 \text{ term remains}",
        why: "Order 1 at N = 2 is also the jN + 1 order of j = 0, whose force the printed Eqs. (4)-(5) leave out. In the rotating frame that force is a backward whirl at Omega, a force fixed in space; every absorber row couples to it with the factor (n - 1)^2, zero at order 1, so no tuning reaches it, and the rotor keeps the bearing's static deflection Phi_b / k_r.",
        kind: ErratumKind::Error,
        difference: r"\text{translation at order 1, relative to the locked rotor: } \frac{\sqrt2\,|\Phi_b|/k_r}{\sqrt{2\left(|\Phi_f/(k_r - 4 m_{tot}\Omega^2)|^2 + |\Phi_b/k_r|^2\right)}}\text{; forward whirl: none}",
    }),
    reference: "the full model's steady response at order 1 to the substructure loads of §2 (exact at exact tuning): the forward whirl (x + i y)/2 and the translation sqrt(|x|^2 + |y|^2), relative to the locked rotor's translation",
    candidate: "the sentence: no vibration at order 1 (both zero)",
    mutations: Mutant::LIST,
};

/// The order-1 forcing of a case, cleaned of round-off.
fn order_one(case: &TuningCase) -> Result<Harmonic, Undecided> {
    let loads = case.loads()?;
    Ok(case.harmonic(&loads, 1))
}

/// The closed forms: the locked rotor's whirls at order 1 and the
/// remainder with the group at order 1.
struct Closed {
    locked_forward: f64,
    locked_translation: f64,
    remainder: f64,
}

fn closed(case: &TuningCase, h: &Harmonic, bearing: f64) -> Closed {
    let s = &case.system;
    let (phi_f, phi_b) = h.whirls();
    let k = s.rotor.bearing_stiffness;
    let m_omega2 = s.total_mass() * s.rotor.speed * s.rotor.speed;
    let forward = phi_f.norm() / (k - 4.0 * m_omega2).abs();
    let backward = phi_b.norm() / k;
    Closed {
        locked_forward: forward,
        locked_translation: (2.0 * (forward * forward + backward * backward)).sqrt(),
        remainder: 2f64.sqrt() * phi_b.norm() / bearing,
    }
}

fn cases() -> BoxedStrategy<TuningCase> {
    arb_unity_case().boxed()
}

fn counterexample() -> Option<TuningCase> {
    TuningCase::example(2, 1, &[(Role::Unity, 4), (Role::Plus, 3)])
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    let loads = case.loads()?;
    let a = case.at(&loads, 1)?;
    let (steady, base) = (a.steady, translation(&a.locked));
    if base == 0.0 {
        return Err(Undecided("no order-1 forcing".into()));
    }
    Ok(Reference {
        values: vec![steady.forward().norm() / base, steady.translation() / base],
        scale: 1.0,
    })
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let h = order_one(case)?;
    let c = closed(case, &h, case.system.rotor.bearing_stiffness);
    let values = match form {
        Form::Corrected => vec![0.0, c.remainder / c.locked_translation],
        Form::Mutant(Mutant::ForwardLeft) => {
            let t = (c.remainder * c.remainder + 2.0 * c.locked_forward * c.locked_forward).sqrt();
            vec![
                c.locked_forward / c.locked_translation,
                t / c.locked_translation,
            ]
        }
        Form::Mutant(Mutant::RotatingStatic) => {
            let s = &case.system;
            let soft = s.rotor.bearing_stiffness - s.total_mass() * s.rotor.speed * s.rotor.speed;
            let r = closed(case, &h, soft.abs());
            vec![0.0, r.remainder / c.locked_translation]
        }
        _ => vec![0.0, 0.0],
    };
    Ok(Candidate::all(values, 1.0))
}

fn declared(case: &TuningCase) -> Result<Declared<f64>, Undecided> {
    let h = order_one(case)?;
    let c = closed(case, &h, case.system.rotor.bearing_stiffness);
    Ok(Declared::Difference(vec![
        0.0,
        c.remainder / c.locked_translation,
    ]))
}

fn tolerance(case: &TuningCase) -> Tolerance {
    let s = &case.system;
    // the locked rotor's forward whirl meets k_r - 4 m_tot Omega^2,
    // which cancels near the forward critical speed
    let k = s.rotor.bearing_stiffness;
    let soft = (k - 4.0 * s.total_mass() * s.rotor.speed * s.rotor.speed).abs();
    Tolerance::roundoff(16 * s.dof()).scaled(1.0 + k / soft)
}

fn component(_case: &TuningCase, index: usize) -> String {
    [
        "forward whirl at order 1 (A_1), relative to the locked rotor's translation",
        "translation at order 1, relative to the locked rotor's",
    ][index.min(1)]
    .to_string()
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
