//! §3.2, Eq. (21): the steady part of the rotational response.
//!
//! The steady torque `-N L S_0` of Eq. (7) accelerates the rotor; Eq. (21)
//! gives the quadratic drift of `mu` and the constant offset of the
//! absorbers. Exact check: the printed solution substituted into Eqs.
//! (20a)-(20b) (one group; `l_g = n_g^2 r_g`), with `G_1 = Num / Den` from
//! Eq. (21c) cleared of its denominator, must leave no residual.

use super::s3_symbolic::{l_plus_r, n2, omega2};
use crate::algebra::derivation::Derivation;
use crate::algebra::{Poly, Sym, Trig};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;

static META: Meta = Meta {
    id: "eq21",
    title: "the steady drift of the rotational response",
    source: Source {
        equation: "Eq. (21)",
        section: "§3.2",
    },
    statement: r"\mu = a t^2 + G_2 t + G_3,\ \bar{s}_g = c \text{ solve Eqs. (20a)-(20b) under the steady torque } -NLS_0",
    printed: r"\mu(t) = \frac{l_g}{r_g} (l_g + r_g) G_1 t^2 + G_2 t + G_3 + \sum_{j=1}^{\infty} E_j \sin(jN\Omega t), \quad (21a) \qquad \bar{s}_g(t) = -G_1 + \sum_{j=1}^{\infty} H_{g,j} \sin(jN\Omega t), \quad (21b) \qquad G_1 = \frac{NLS_0 r_g (l_g + r_g)}{\left[J_r + \sum_{g=1}^p N_g m_g (l_g + r_g)^2 \right] l_g \Omega^2} \quad (21c)",
    correction: Some(Correction {
        latex: r"\mu(t) = -\frac{l_g\,\Omega^2}{2 r_g (l_g + r_g)} G_1 t^2 + G_2 t + G_3 + \dots = -\frac{N L S_0}{2\left[J_r + \sum_g N_g m_g (l_g+r_g)^2\right]} t^2 + \dots, \qquad \bar{s}_g(t) = +G_1 + \dots, \qquad G_1 \text{ as in (21c)}",
        why: "Substituted into Eqs. (20a)-(20b), the printed drift leaves a residual: its t^2 coefficient (l_g/r_g)(l_g + r_g) G_1 has the dimension length^2 where mu is an angle (the factor should be l_g Omega^2 / (2 r_g (l_g + r_g))), and with G_1 as in (21c) the absorber offset is +G_1, not -G_1. Corrected, the rotor (with the absorbers' inertia) accelerates uniformly under the steady torque and each group sits at a constant offset.",
        kind: ErratumKind::Error,
        difference: r"\mu_{\text{printed}} - \mu = \left[\frac{l_g}{r_g}(l_g + r_g) + \frac{l_g\,\Omega^2}{2 r_g (l_g + r_g)}\right] G_1 t^2, \qquad \bar{s}_{g,\text{printed}} - \bar{s}_g = -2 G_1",
    }),
    reference: "Eqs. (20a)-(20b) with the steady torque, cleared of denominators",
    candidate: "the residual left by the steady part of Eq. (21)",
    mutations: &[
        Mutation {
            id: "without-half",
            description: "t^2 coefficient -(l_g Omega^2)/(r_g (l_g + r_g)) G_1, without the 1/2",
        },
        Mutation {
            id: "printed-offset-sign",
            description: "the corrected drift with the printed offset -G_1",
        },
    ],
};

fn p(name: &str) -> Poly {
    Poly::sym(name)
}

/// The residuals of (20a) and (20b), both multiplied by `W = 2 (l_g + r_g)`
/// and with `G_1 = Num / Den` cleared: `alpha Num + beta Den` for each
/// residual `alpha G_1 + beta`.
fn residuals(form: Form) -> Vec<Option<Trig>> {
    let g1p = Poly::var(Sym::new("G_{1}"));
    let w = &Poly::int(2) * &l_plus_r();
    // W * mu'' and the offset c, per form
    let (w_mu_dd, offset) = match form {
        // mu = n^2 (l + r) G1 t^2: mu'' = 2 n^2 (l + r) G1
        Form::Printed => (
            &w * &(&(&Poly::int(2) * &n2()) * &(&l_plus_r() * &g1p)),
            -&g1p,
        ),
        // mu = -n^2 Omega^2 G1 t^2 / (2 (l + r)): W mu'' = -2 n^2 Omega^2 G1
        Form::Corrected => (&Poly::int(-2) * &(&(&n2() * &omega2()) * &g1p), g1p.clone()),
        Form::Mutant("without-half") => {
            (&Poly::int(-4) * &(&(&n2() * &omega2()) * &g1p), g1p.clone())
        }
        Form::Mutant(_) => (&Poly::int(-2) * &(&(&n2() * &omega2()) * &g1p), -&g1p),
    };
    residuals_of(&w_mu_dd, &offset, true)
}

/// What the correction declares (derived minus printed): the printed drift
/// and offset minus the corrected ones, in closed form, substituted into
/// the torque-free left-hand sides of (20a)-(20b) (which are linear), with
/// the sign turned.
fn declared() -> Vec<Trig> {
    let g1p = Poly::var(Sym::new("G_{1}"));
    // W times the second derivative of [n^2 (l + r) + n^2 Omega^2 / (2 (l + r))] G1 t^2
    let w_mu_dd = &(&(&Poly::int(4) * &n2()) * &(&l_plus_r() * &l_plus_r()))
        + &(&Poly::int(2) * &(&n2() * &omega2()));
    let w_mu_dd = &w_mu_dd * &g1p;
    let offset = &Poly::int(-2) * &g1p;
    residuals_of(&w_mu_dd, &offset, false)
        .into_iter()
        .map(|r| -&r.unwrap_or_else(Trig::zero))
        .collect()
}

/// The residuals of (20a)-(20b) for a steady solution with `W mu''` and
/// offset `c` (polynomials in `G_1`), with or without the steady torque.
fn residuals_of(w_mu_dd: &Poly, offset: &Poly, torque: bool) -> Vec<Option<Trig>> {
    let g1 = Sym::new("G_{1}");
    let w = &Poly::int(2) * &l_plus_r();
    let nm = &p("N_g") * &p("m_g");
    let j_total = &p("J_r") + &(&nm * &(&l_plus_r() * &l_plus_r()));
    let steady_torque = if torque {
        &-&Poly::int(1) * &(&(&p("N") * &p("L")) * &p("S_{0}"))
    } else {
        Poly::zero()
    };
    let num = &(&(&p("N") * &p("L")) * &p("S_{0}")) * &l_plus_r();
    let den = &(&j_total * &n2()) * &omega2();
    // (20a) * W: J mu'' W + N m (l + r) W s'' - W T, with s'' = 0
    let r_a = &(&j_total * w_mu_dd) - &(&w * &steady_torque);
    // (20b) * W: N m (l + r) W mu'' + N m W s'' + Omega^2 N m n^2 W s
    let r_b = &(&nm * &(&l_plus_r() * w_mu_dd)) + &(&(&omega2() * &(&nm * &n2())) * &(&w * offset));
    // l_g = n_g^2 r_g (the definition of n_g), then G_1 = Num / Den cleared
    let l_g = Sym::new("l_g");
    let l_value = &n2() * &p("r_g");
    let clear = |r: &Poly| {
        let alpha = r.derivative(g1);
        let beta = r.substitute(g1, &Poly::zero());
        (&(&alpha * &num) + &(&beta * &den)).substitute(l_g, &l_value)
    };
    vec![
        Some(Trig::constant(clear(&r_a))),
        Some(Trig::constant(clear(&r_b))),
    ]
}

fn check() -> ExactReport {
    exact::judge(
        &META,
        "steady part of Eq. (21) in Eqs. (20a)-(20b), one group, denominators cleared",
        &[()],
        |_| "one group".to_string(),
        |_, record| {
            let mut derivation = Derivation::new("eq21");
            if record {
                let show = |form: Form| {
                    let r = residuals(form);
                    let latex = |k: usize| r[k].as_ref().map(Trig::latex).unwrap_or_default();
                    format!(
                        r"\text{{(20a): }} {} \qquad \text{{(20b): }} {}",
                        latex(0),
                        latex(1)
                    )
                };
                derivation.step(
                    "residuals of the corrected drift (both zero)",
                    show(Form::Corrected),
                );
                derivation.step("residuals of the printed drift", show(Form::Printed));
            }
            Ok(Derived {
                parts: vec![Trig::zero(), Trig::zero()],
                derivation,
            })
        },
        |_, form| Ok(residuals(form)),
        |_| Ok(Declared::Difference(declared())),
    )
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::new(&META, check);
