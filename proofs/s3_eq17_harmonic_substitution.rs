//! §3.1, Eq. (17): the translational responses (14a), (14b), (15)
//! substituted into the absorber equation (16).
//!
//! Exact: the responses with symbolic amplitudes `A_j, B_j, C_j, D_j` for
//! `j = 1, 2`, differentiated exactly and substituted into Eq. (16) with its
//! typos corrected (claim eq16), for `N = 1..=6`. The result is compared
//! with Eq. (17): it equals `-Omega^2` times the first family of Eq. (17)
//! plus `Omega^2` times the second. The two factors differ in sign, which
//! does not matter for Eq. (17) as an equation whose families must vanish
//! separately.

use super::s3_symbolic::{
    Eq16, amp, eq16, int, n2, omega2, sin_tb, substitute, translational_response,
};
use crate::algebra::Trig;
use crate::algebra::derivation::Derivation;
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;

static META: Meta = Meta {
    id: "eq17",
    title: "translational responses in the absorber equation",
    source: Source {
        equation: "Eq. (17)",
        section: "§3.1",
    },
    statement: r"\text{Eqs. (14)-(15) in Eq. (16)} = \sum_j -\Omega^2\{(jN)^2A_j + [(jN-1)^2-n_g^2]C_j\}\sin[(jN-1)\Omega t - \beta] + \Omega^2\{(jN)^2B_j - [(jN+1)^2-n_g^2]D_j\}\sin[(jN+1)\Omega t + \beta]",
    printed: r"\sum_{j=1}^{\infty} \left(\left\{ (jN)^2 A_j + [(jN-1)^2 - n_g^2] C_{g,j}^{(i)} \right\} \sin[(jN-1)\Omega t - \beta_g^{(i)}] + \left\{ (jN)^2 B_j - [(jN+1)^2 - n_g^2] D_{g,j}^{(i)} \right\} \sin[(jN+1)\Omega t + \beta_g^{(i)}] \right) = 0 \quad (17)",
    correction: None,
    reference: "Eqs. (14a), (14b), (15) differentiated and substituted into Eq. (16) (corrected), exactly",
    candidate: "Eq. (17), each family times its factor (-Omega^2, +Omega^2)",
    mutations: &[
        Mutation {
            id: "first-brace-order",
            description: "(jN + 1)^2 in place of (jN - 1)^2 in the first brace",
        },
        Mutation {
            id: "second-brace-sign",
            description: "+ [(jN + 1)^2 - n_g^2] D in place of - [...] D",
        },
        Mutation {
            id: "phase-sign",
            description: "sin[(jN - 1) Omega t + beta] in the first family",
        },
    ],
};

const HARMONICS: i64 = 2;

/// Eq. (17)'s left side, each family with its factor.
fn printed(n: i64, form: Form) -> Trig {
    let mut out = Trig::zero();
    for j in 1..=HARMONICS {
        let jn2 = int((j * n) * (j * n));
        let first_order = if form == Form::Mutant(0) {
            j * n + 1
        } else {
            j * n - 1
        };
        let a_brace =
            &(&jn2 * &amp("A", j)) + &(&(&int(first_order * first_order) - &n2()) * &amp("C", j));
        let d_sign = if form == Form::Mutant(1) { 1 } else { -1 };
        let b_brace = &(&jn2 * &amp("B", j))
            + &(&int(d_sign) * &(&(&int((j * n + 1) * (j * n + 1)) - &n2()) * &amp("D", j)));
        let beta_sign = if form == Form::Mutant(2) { 1 } else { -1 };
        out += &sin_tb(j * n - 1, beta_sign).scale(&(&-&omega2() * &a_brace));
        out += &sin_tb(j * n + 1, 1).scale(&(&omega2() * &b_brace));
    }
    out
}

/// Eq. (16) (corrected) after substituting the translational response
/// with harmonics `j = 1..=harmonics`.
pub fn substituted_with(n: i64, harmonics: i64) -> Trig {
    let (x, y, s) = translational_response(n, harmonics);
    substitute(&eq16(Eq16::Corrected), &[("x", x), ("y", y), ("s", s)])
}

fn substituted(n: i64) -> Trig {
    substituted_with(n, HARMONICS)
}

fn check() -> ExactReport {
    let instances: Vec<i64> = (1..=6).collect();
    exact::judge(
        &META,
        "Eqs. (14a), (14b), (15) with j = 1, 2, substituted into Eq. (16) exactly; N = 1..=6",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let result = substituted(n);
            let mut derivation = Derivation::new("eq17");
            if record {
                let (x, _, s) = translational_response(n, HARMONICS);
                derivation.step("Eq. (14a), j = 1, 2", x.latex());
                derivation.step("Eq. (15), j = 1, 2", s.latex());
                derivation.step("Eq. (16), corrected", eq16(Eq16::Corrected).latex());
                derivation.step(
                    format!("responses and their exact time derivatives substituted, N = {n}"),
                    result.latex(),
                );
            }
            Ok(Derived {
                parts: vec![result],
                derivation,
            })
        },
        |&n, form| Ok(vec![Some(printed(n, form))]),
        exact::undeclared,
    )
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::new(&META, check);
