//! §2: dimensional homogeneity of the printed Eqs. (1), (2), (4)-(7).
//!
//! Each equation is encoded as printed (for Eqs. (4), (5), (7) at N = 3,
//! I = 11; the dimensions do not depend on N) and every term's dimension is
//! computed from the symbols' definitions.

use super::common::ForceForm;
use super::common::closed_form;
use crate::algebra::{Freq, Poly, Trig};
use crate::claim::exact::{self, EncodedEquation, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::loads::{coefficient, harmonic, loads, psi};

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TorqueWithoutRadius = "torque-without-radius": "Eq. (7) without its factor L",
    }
}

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
    mutations: Mutant::LIST,
};

fn sym(name: &str) -> Trig {
    Trig::constant(Poly::sym(name))
}

fn equations(form: Form<Mutant>) -> Vec<EncodedEquation> {
    let n = 3u64;
    let truncation = 11;
    let (r1, r2) = loads(truncation);
    let c = Trig::cos(Freq::of(psi(), 1));
    let s = Trig::sin(Freq::of(psi(), 1));
    let (rr1, rr2) = (sym("R_{1k}"), sym("R_{2k}"));
    // Eqs. (4), (5), (7) as printed, term by term (this claim's own
    // encoding: only the dimensions of the terms matter here)
    let printed = ForceForm::printed(n as u32);
    let eq04 = closed_form(
        n,
        truncation,
        printed,
        |(p, q, s, t)| (&p - &t, &q + &s),
        |(p, q, s, t)| (&p + &t, &q - &s),
    );
    let eq05 = closed_form(
        n,
        truncation,
        printed,
        |(p, q, s, t)| (-&(&q + &s), &p - &t),
        |(p, q, s, t)| (&q - &s, -&(&p + &t)),
    );
    // Eq. (7): -N L (S_0 + sum_j S_jN cos jN theta + T_jN sin jN theta)
    let radius = if form == Form::Mutant(Mutant::TorqueWithoutRadius) {
        Poly::int(1)
    } else {
        Poly::sym("L")
    };
    let nl = &Poly::int(-(n as i64)) * &radius;
    let mut eq07 = Trig::constant(coefficient("S", 0, truncation));
    let mut order = n as i64;
    while order <= truncation {
        eq07 += &harmonic(
            order,
            &coefficient("S", order, truncation),
            &coefficient("T", order, truncation),
        );
        order += n as i64;
    }
    let eq07 = eq07.scale(&nl);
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
        ("Eq. (4)".into(), vec![sym("F_x"), eq04]),
        ("Eq. (5)".into(), vec![sym("F_y"), eq05]),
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
