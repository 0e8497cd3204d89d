//! §2: dimensional homogeneity of the printed Eqs. (1), (2), (4)-(7).
//!
//! Each equation is encoded as printed (for Eqs. (4), (5), (7) at N = 3,
//! I = 11; the dimensions do not depend on N) and every term's dimension is
//! computed from the symbols' definitions.

use super::s2_symbolic::{coefficients, freq, loads, psi};
use crate::algebra::{Freq, Poly, Trig};
use crate::claim::exact::{self, EncodedEquation, ExactOnly, ExactReport};
use crate::claim::*;

static META: Meta = Meta {
    id: "s2-dimensions",
    title: "dimensions of Eqs. (1)-(7)",
    source: Source {
        equation: "Eqs. (1)-(7)",
        section: "§2",
    },
    statement: r"\text{every term of Eqs. (1), (2), (4)-(7) has the dimension of its left side}",
    printed: r"\text{Eqs. (1a), (1b), (2a), (2b), (4), (5), (6), (7) as printed}",
    correction: None,
    reference: "the dimension of every term, from the symbols' definitions",
    candidate: "the printed equations",
    mutations: &[Mutation {
        id: "torque-without-radius",
        description: "Eq. (7) without its factor L",
    }],
};

fn sym(name: &str) -> Trig {
    Trig::constant(Poly::sym(name))
}

fn equations(form: Form) -> Vec<EncodedEquation> {
    let n = 3u64;
    let truncation = 11;
    let (r1, r2) = loads(truncation);
    let c = Trig::cos(Freq::of(psi(), 1));
    let s = Trig::sin(Freq::of(psi(), 1));
    let (rr1, rr2) = (sym("R_{1k}"), sym("R_{2k}"));
    let mut eq07 = super::s2_eq07_net_torque::symbolic(n, Form::Printed);
    if form == Form::Mutant("torque-without-radius") {
        eq07 = eq07.substitute_poly(crate::algebra::Sym::new("L"), &Poly::int(1));
    }
    let _ = (coefficients(0, truncation), freq(0, 0));
    vec![
        (
            "Eq. (1a)".into(),
            vec![sym("F_{x_k}"), &rr1 * &c, &rr2 * &s],
        ),
        (
            "Eq. (1b)".into(),
            vec![sym("F_{y_k}"), &rr1 * &s, &rr2 * &c],
        ),
        ("Eq. (2a)".into(), vec![rr1.clone(), r1]),
        ("Eq. (2b)".into(), vec![rr2.clone(), r2.clone()]),
        (
            "Eq. (4)".into(),
            vec![
                sym("F_x"),
                super::s2_eq04_net_force_x::symbolic(n, Form::Printed),
            ],
        ),
        (
            "Eq. (5)".into(),
            vec![
                sym("F_y"),
                super::s2_eq05_net_force_y::symbolic(n, Form::Printed),
            ],
        ),
        ("Eq. (6)".into(), vec![sym("T"), r2.scale(&Poly::sym("L"))]),
        ("Eq. (7)".into(), vec![sym("T"), eq07]),
    ]
}

fn check() -> ExactReport {
    exact::judge_dimensions(
        &META,
        "dimensions of every term of Eqs. (1), (2), (4)-(7)",
        equations,
        &[],
    )
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::new(&META, check);
