//! §3.1, Eq. (16): the equation of motion of one absorber, as printed.
//!
//! Checked here for what can be checked without the model: that the
//! printed equation is dimensionally homogeneous and names only the
//! paper's coordinates. Its derivation from the Lagrangian of the full
//! model is a later check of the same claim.

use super::s3_symbolic::{Eq16, eq16, omega2};
use crate::algebra::{Freq, Poly, Trig};
use crate::claim::exact::{self, ExactOnly, ExactReport};
use crate::claim::*;

static META: Meta = Meta {
    id: "eq16",
    title: "the equation of one absorber",
    source: Source {
        equation: "Eq. (16)",
        section: "§3.1",
    },
    statement: r"-\ddot{x}\sin\beta + \ddot{y}\cos\beta + (l_g+r_g)\ddot{\mu} + \ddot{s} + 2\Omega\dot{x}\cos\beta + 2\Omega\dot{y}\sin\beta + \Omega^2 x\sin\beta - \Omega^2 y\cos\beta + \Omega^2 \frac{l_g}{r_g} s = 0 \text{ is dimensionally homogeneous}",
    printed: r"-\ddot{x} \sin\beta_g^{(i)} + \ddot{y} \cos\beta_g^{(i)} + (l_g + r_g)\ddot{u} + \dot{s}_g^{(i)} + 2\Omega\dot{x} \cos\beta_g^{(i)} + 2\Omega\dot{y} \sin\beta_g^{(i)} + \Omega^2 x \sin\beta_g^{(i)} - \Omega^2 y \cos\beta_g^{(i)} + \Omega^2 \frac{l_g}{r_g} s_g^{(i)} = 0. \quad (16)",
    correction: Some(Correction {
        latex: r"-\ddot{x} \sin\beta_g^{(i)} + \ddot{y} \cos\beta_g^{(i)} + (l_g + r_g)\ddot{\mu} + \ddot{s}_g^{(i)} + 2\Omega\dot{x} \cos\beta_g^{(i)} + 2\Omega\dot{y} \sin\beta_g^{(i)} + \Omega^2 x \sin\beta_g^{(i)} - \Omega^2 y \cos\beta_g^{(i)} + \Omega^2 \frac{l_g}{r_g} s_g^{(i)} = 0",
        why: "Two slips of the transcription or typesetting: the arc term carries one dot where the other terms are accelerations (its dimension is length/time where every other term is length/time^2), and the rotation appears as u, a symbol the paper never defines, where mu is meant. With s double-dotted and u read as mu the equation is homogeneous; it is the form that gives Eq. (17) (claim eq17).",
        kind: ErratumKind::Typo,
    }),
    reference: "the dimension of every term (mass, length, time), from the symbols' definitions",
    candidate: "Eq. (16)",
    mutations: &[Mutation {
        id: "stiffness-without-omega",
        description: "the term x sin(beta) without its Omega^2",
    }],
};

fn equations(form: Form) -> Vec<exact::EncodedEquation> {
    let e = match form {
        Form::Printed => eq16(Eq16::Printed),
        Form::Corrected => eq16(Eq16::Corrected),
        Form::Mutant(_) => {
            let sb = Trig::sin(Freq::of(super::s3_symbolic::beta(), 1));
            let x = Poly::sym("x");
            &(&eq16(Eq16::Corrected) - &sb.scale(&(&omega2() * &x))) + &sb.scale(&x)
        }
    };
    vec![("Eq. (16)".to_string(), vec![e])]
}

fn check() -> ExactReport {
    exact::judge_dimensions(&META, "dimensions of the terms of Eq. (16)", equations)
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly { meta: &META, check };
