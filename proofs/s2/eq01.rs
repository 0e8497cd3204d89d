//! §2, Eqs. (1a)-(1b): one substructure's reaction in the rotor-fixed basis.
//!
//! The reference builds the force from geometry: the radial unit vector is
//! `e1` turned by `psi`, the forward tangential unit vector is that turned a
//! further quarter turn, and `R_2` acts against the rotation (the sign that
//! Eq. (6) implies, see `s2-r2-sign`). Eq. (1) holds for any angle, so cases
//! mix arbitrary angles with the cyclic ones.

use crate::claim::*;
use crate::system::Substructures;
use crate::system::strategy::{ReactionCase, arb_reaction_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        R2WithRotation = "r2-with-rotation": "R_2 positive in the direction of rotation (signs of both R_2 terms flipped)",
        CosSinSwapped1a = "cos-sin-swapped-1a": "Eq. (1a) with cos and sin exchanged",
    }
}

static META: Meta = Meta {
    id: "eq01",
    title: "reaction of one substructure in e1, e2",
    source: Source {
        equation: "Eq. (1)",
        section: "§2",
    },
    statement: r"F_{x_k} = R_{1k}\cos\psi_k + R_{2k}\sin\psi_k,\; F_{y_k} = R_{1k}\sin\psi_k - R_{2k}\cos\psi_k \text{ with } R_{2k} \text{ positive against the rotation}",
    printed: r"F_{x_k} = R_{1k} \cos\psi_k + R_{2k} \sin\psi_k, \quad (1a) \qquad F_{y_k} = R_{1k} \sin\psi_k - R_{2k} \cos\psi_k. \quad (1b)",
    correction: None,
    reference: "R_1 e_r - R_2 e_t with e_r, e_t from rotations of e1",
    candidate: "Eq. (1) as printed",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<ReactionCase> {
    arb_reaction_case().boxed()
}

fn reference(c: &ReactionCase) -> Result<Reference, Undecided> {
    let f = Substructures::reaction_vector(c.r1, c.r2, c.psi);
    Ok(Reference {
        values: vec![f.x, f.y],
        scale: c.r1.abs() + c.r2.abs(),
    })
}

fn candidate(c: &ReactionCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (s, co) = c.psi.sin_cos();
    let (r1, r2) = (c.r1, c.r2);
    let v = match form {
        Form::Printed | Form::Corrected => vec![r1 * co + r2 * s, r1 * s - r2 * co],
        Form::Mutant(Mutant::R2WithRotation) => vec![r1 * co - r2 * s, r1 * s + r2 * co],
        Form::Mutant(_) => vec![r1 * s + r2 * co, r1 * s - r2 * co],
    };
    Ok(Candidate::all(v, r1.abs() + r2.abs()))
}

fn tolerance(_: &ReactionCase) -> Tolerance {
    Tolerance::roundoff(8)
}

fn component(_: &ReactionCase, index: usize) -> String {
    ["F_xk", "F_yk"][index].to_string()
}

/// The catalogue entry.
pub static CLAIM: Numeric<ReactionCase, Mutant> = Numeric {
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
