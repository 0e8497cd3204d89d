//! §3.2, Eq. (22): the rotational response in the absorber equation.
//!
//! Exact: `mu = sum_j E_j sin(jN Omega t)`, `s = sum_j H_j sin(jN Omega t)`
//! (the oscillating parts of Eqs. (21a)-(21b), `j = 1, 2`), `x = y = 0`,
//! substituted into Eq. (16) (corrected), for `N = 1..=6`, and for every
//! `N` and `j` through [`super::general`].

use super::general::{BalanceCheck, Part, general_balance_check};
use super::general::{
    ROTATIONAL_HARMONICS as HARMONICS, arm_and_square, rotational_substituted as substituted,
};
use crate::algebra::Poly;
use crate::algebra::Trig;
use crate::algebra::balance::{Balance, Wave, j_symbol};
use crate::algebra::derivation::Derivation;
use crate::algebra::series::{Regime, big_n};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{amp, int, l_plus_r, n2, omega2, record_rotational, sin_tb};

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        HBraceOrder = "h-brace-order": "(jN - 1)^2 in place of (jN)^2 in the H bracket",
        NoArm = "no-arm": "(l_g + r_g) dropped from the E term",
    }
}

static META: Meta = Meta {
    id: "eq22",
    title: "rotational responses in the absorber equation",
    source: Source {
        equation: "Eq. (22)",
        section: "§3.2",
    },
    statement: r"\text{Eq. (21) in Eq. (16)} = -\Omega^2 \sum_j \{(l_g+r_g)(jN)^2E_j + [(jN)^2-n_g^2]H_{g,j}\}\sin(jN\Omega t)",
    printed: r"\sum_{j=1}^{\infty} \left\{ (l_g + r_g) (jN)^2 E_j + [(jN)^2 - n_g^2] H_{g,j} \right\} \sin(jN\Omega t) = 0. \quad (22)",
    correction: None,
    reference: "the oscillating parts of Eqs. (21a)-(21b) substituted into Eq. (16) (corrected), exactly",
    candidate: "Eq. (22) times -Omega^2",
    mutations: Mutant::LIST,
};

fn eq22(n: i64, form: Form<Mutant>) -> Trig {
    let mut out = Trig::zero();
    for j in 1..=HARMONICS {
        let jn = j * n;
        let arm = if form == Form::Mutant(Mutant::NoArm) {
            int(1)
        } else {
            l_plus_r()
        };
        let h_order = if form == Form::Mutant(Mutant::HBraceOrder) {
            jn - 1
        } else {
            jn
        };
        let brace = &(&(&arm * &int(jn * jn)) * &amp("E", j))
            + &(&(&int(h_order * h_order) - &n2()) * &amp("H", j));
        out += &sin_tb(jn, 0).scale(&(&-&omega2() * &brace));
    }
    out
}

fn check_22() -> ExactReport {
    let instances: Vec<i64> = (1..=6).collect();
    exact::judge(
        &META,
        "mu = sum E_j sin(jN Omega t), s = sum H_j sin(jN Omega t), j = 1, 2, x = y = 0, in Eq. (16) exactly; N = 1..=6",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let mut derivation = Derivation::new("eq22");
            let result = if record {
                record_rotational(&mut derivation, n, HARMONICS)
            } else {
                substituted(n)
            };
            Ok(Derived {
                parts: vec![result],
                derivation,
            })
        },
        |&n, form| Ok(vec![Some(eq22(n, form))]),
        exact::undeclared,
    )
}

/// Eq. (22) times `-Omega^2` for every `N`, as [`eq22`] writes it for each.
fn general_22(r: Regime, form: Form<Mutant>) -> Result<Vec<Option<Part>>, String> {
    let (arm, jn2) = arm_and_square(form == Form::Mutant(Mutant::NoArm));
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let h_order = if form == Form::Mutant(Mutant::HBraceOrder) {
        &jn - &int(1)
    } else {
        jn
    };
    let w2 = -&omega2();
    let waves = [
        Wave::real("E", &(&(&w2 * &arm) * &jn2), 0, 0, true),
        Wave::real("H", &(&w2 * &(&(&h_order * &h_order) - &n2())), 0, 0, true),
    ]
    .concat();
    Ok(vec![Some(Part::Identity(Balance::new(r, waves)))])
}

fn check_22_all() -> ExactReport {
    let mut report = check_22();
    report.general = Some(Box::new(general_balance_check(
        &META,
        "mu, s of Eq. (21) in Eq. (16), against Eq. (22) times -Omega^2",
        &BalanceCheck {
            rotation: true,
            slices: None,
            as_equation: false,
            harmonics: HARMONICS,
            closed: general_22,
            concrete: |n, form| vec![Some(eq22(n, form))],
            declared: None,
        },
    )));
    report
}

/// Catalogue entry for Eq. (22).
pub static CLAIM: ExactOnly = ExactOnly::with_general(&META, check_22_all);
