//! §3: dimensional homogeneity of the printed Eqs. (14), (15), (17), (18),
//! (20)-(23). (Eq. (16) is its own claim, eq16; the matrix equations (8)-(13)
//! are checked with the model.)
//!
//! Relations with a division are encoded cross-multiplied; `l_g / r_g` is
//! written `n_g^2`, as the paper defines it.

use crate::algebra::{Poly, Trig};
use crate::claim::exact::{self, EncodedEquation, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{amp, cos_tb, int, l_plus_r, n2, omega2, sin_tb};

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        M23WithoutArm = "23-without-arm": "Eq. (23) without (l_g + r_g)",
    }
}

static META: Meta = Meta {
    id: "s3-dimensions",
    title: "dimensions of Eqs. (14)-(23)",
    source: Source {
        equation: "Eqs. (14)-(23)",
        section: "§3",
    },
    statement: r"\text{every term of Eqs. (14), (15), (17), (18), (20)-(23) has one dimension}",
    printed: r"\text{Eqs. (14a), (14b), (15), (17), (18a), (18b), (20a), (20b), (21a), (21b), (21c), (22), (23) as printed}",
    correction: Some(Correction {
        latex: r"2(l_g + r_g)\,\mu = -\frac{l_g}{r_g}\Omega^2 G_1 t^2 + 2(l_g+r_g)(G_2 t + G_3) \text{ in place of (21a) (see eq21)}",
        why: "In Eq. (21a) the term (l_g/r_g)(l_g + r_g) G_1 t^2 has the dimension length^2 time^2, where mu and the other terms are angles; the corrected drift (claim eq21) is homogeneous.",
        kind: ErratumKind::Error,
        difference: r"\text{Eq. (21a) is the one printed equation that is not homogeneous; every other equation of Eqs. (14)-(23) is}",
    }),
    reference: "the dimension of every term, from the symbols' definitions",
    candidate: "the printed equations",
    mutations: Mutant::LIST,
};

fn c(v: Poly) -> Trig {
    Trig::constant(v)
}

fn p(name: &str) -> Poly {
    Poly::sym(name)
}

fn equations(form: Form<Mutant>) -> Vec<EncodedEquation> {
    let (n, j) = (4i64, 1i64);
    let jn = j * n;
    let (a, b, cc, d, e, h) = (
        amp("A", j),
        amp("B", j),
        amp("C", j),
        amp("D", j),
        amp("E", j),
        amp("H", j),
    );
    let nm = &p("N_g") * &p("m_g");
    let j_total = &p("J_r") + &(&nm * &(&l_plus_r() * &l_plus_r()));
    let t = p("t");
    let t2 = &t * &t;
    let eq21a = match form {
        Form::Printed | Form::Mutant(_) => vec![
            c(p(r"\mu")),
            c(&(&(&n2() * &l_plus_r()) * &p("G_{1}")) * &t2),
            c(&p("G_{2}") * &t),
            c(p("G_{3}")),
        ],
        Form::Corrected => {
            let w = &int(2) * &l_plus_r();
            vec![
                c(&w * &p(r"\mu")),
                c(&(&(&n2() * &omega2()) * &p("G_{1}")) * &t2),
                c(&(&w * &p("G_{2}")) * &t),
                c(&w * &p("G_{3}")),
            ]
        }
    };
    let arm = if matches!(form, Form::Mutant(_)) {
        int(1)
    } else {
        l_plus_r()
    };
    vec![
        (
            "Eq. (14a)".into(),
            vec![
                c(p("x")),
                cos_tb(jn - 1, 0).scale(&a),
                cos_tb(jn + 1, 0).scale(&b),
            ],
        ),
        (
            "Eq. (14b)".into(),
            vec![
                c(p("y")),
                sin_tb(jn - 1, 0).scale(&a),
                sin_tb(jn + 1, 0).scale(&b),
            ],
        ),
        (
            "Eq. (15)".into(),
            vec![
                c(p("s")),
                sin_tb(jn - 1, -1).scale(&cc),
                sin_tb(jn + 1, 1).scale(&d),
            ],
        ),
        (
            "Eq. (17)".into(),
            vec![
                c(&int(jn * jn) * &a),
                c(&(&int((jn - 1) * (jn - 1)) - &n2()) * &cc),
                c(&int(jn * jn) * &b),
                c(&(&int((jn + 1) * (jn + 1)) - &n2()) * &d),
            ],
        ),
        (
            "Eq. (18a)".into(),
            vec![
                c(&int(jn * jn) * &a),
                c(&(&n2() - &int((jn - 1) * (jn - 1))) * &cc),
            ],
        ),
        (
            "Eq. (18b)".into(),
            vec![
                c(&int(jn * jn) * &b),
                c(&(&n2() - &int((jn + 1) * (jn + 1))) * &d),
            ],
        ),
        (
            "Eq. (20a)".into(),
            vec![
                c(&j_total * &p(r"\ddot{\mu}")),
                c(&(&nm * &l_plus_r()) * &p(r"\ddot{\bar{s}}_g")),
                c(p("T")),
            ],
        ),
        (
            "Eq. (20b)".into(),
            vec![
                c(&(&nm * &l_plus_r()) * &p(r"\ddot{\mu}")),
                c(&nm * &p(r"\ddot{\bar{s}}_g")),
                c(&(&(&omega2() * &nm) * &n2()) * &p(r"\bar{s}_g")),
            ],
        ),
        ("Eq. (21a)".into(), eq21a),
        (
            "Eq. (21b)".into(),
            vec![c(p(r"\bar{s}_g")), c(p("G_{1}")), sin_tb(jn, 0).scale(&h)],
        ),
        (
            "Eq. (21c)".into(),
            vec![
                c(&(&(&p("G_{1}") * &j_total) * &p("l_g")) * &omega2()),
                c(&(&(&(&p("N") * &p("L")) * &p("S_{0}")) * &p("r_g")) * &l_plus_r()),
            ],
        ),
        (
            "Eq. (22)".into(),
            vec![
                c(&(&l_plus_r() * &int(jn * jn)) * &e),
                c(&(&int(jn * jn) - &n2()) * &h),
            ],
        ),
        (
            "Eq. (23)".into(),
            vec![
                c(&(&arm * &int(jn * jn)) * &e),
                c(&(&n2() - &int(jn * jn)) * &h),
            ],
        ),
    ]
}

fn check() -> ExactReport {
    exact::judge_dimensions(
        &META,
        "dimensions of every term of Eqs. (14)-(23) (N = 4, j = 1)",
        equations,
        &["Eq. (21a)"],
    )
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::new(&META, check);
