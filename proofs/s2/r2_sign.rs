//! §2, the sign of `R_2k`: Eqs. (1) and (6) agree only if `R_2k` is
//! positive against the rotation.
//!
//! Virtual work: when the rotor turns by `delta mu`, the attachment point of
//! substructure `k` at `L e_r` moves by `L e_t delta mu` (`e_t` obtained by
//! turning `e_r` a quarter turn forward). The work of the force of Eq. (1)
//! per unit rotation is its torque; Eq. (6) says this is `-L R_2k`. The
//! reference is Eq. (6)'s summand, the candidate the virtual work of the
//! printed Eq. (1) force, so a sign slip in either shows.

use crate::claim::*;
use crate::system::strategy::{ReactionCase, arb_reaction_case};
use nalgebra::{Rotation2, Vector2};
use proptest::prelude::*;

/// The radius used: the relation is linear in `L`.
const L: f64 = 1.7;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        R2WithRotation = "r2-with-rotation": "Eq. (1) with R_2 positive in the direction of rotation",
    }
}

static META: Meta = Meta {
    id: "s2-r2-sign",
    title: "sign of R_2k: Eq. (1) against Eq. (6)",
    source: Source {
        equation: "Eqs. (1), (6)",
        section: "§2",
    },
    statement: r"\text{the virtual work of } (F_{x_k}, F_{y_k}) \text{ of Eq. (1) in a rotation } \delta\mu \text{ is } -L R_{2k}\,\delta\mu \text{, the summand of Eq. (6)}",
    printed: r"T = -L \sum_{k=1}^N R_{2k} \quad (6, \text{first line}); \quad F_{x_k} = R_{1k} \cos\psi_k + R_{2k} \sin\psi_k,\; F_{y_k} = R_{1k} \sin\psi_k - R_{2k} \cos\psi_k \quad (1)",
    correction: None,
    reference: "-L R_2k, the summand of Eq. (6)",
    candidate: "virtual work per unit rotation of the Eq. (1) force",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<ReactionCase> {
    arb_reaction_case().boxed()
}

fn reference(c: &ReactionCase) -> Result<Reference, Undecided> {
    Ok(Reference {
        values: vec![-L * c.r2],
        scale: L * c.r2.abs(),
    })
}

fn candidate(c: &ReactionCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (s, co) = c.psi.sin_cos();
    let sign = if matches!(form, Form::Mutant(_)) {
        -1.0
    } else {
        1.0
    };
    let force = Vector2::new(c.r1 * co + sign * c.r2 * s, c.r1 * s - sign * c.r2 * co);
    let position = Rotation2::new(c.psi) * Vector2::new(L, 0.0);
    let displacement_per_radian = Rotation2::new(std::f64::consts::FRAC_PI_2) * position;
    Ok(Candidate::all(
        vec![force.dot(&displacement_per_radian)],
        L * (c.r1.abs() + c.r2.abs()),
    ))
}

fn tolerance(_: &ReactionCase) -> Tolerance {
    Tolerance::roundoff(16)
}

fn component(_: &ReactionCase, _: usize) -> String {
    "torque of substructure k".to_string()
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
