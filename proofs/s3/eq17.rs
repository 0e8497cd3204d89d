//! §3.1, Eq. (17): the translational responses (14a), (14b), (15)
//! substituted into the absorber equation (16).
//!
//! Exact: the responses with symbolic amplitudes `A_j, B_j, C_j, D_j` for
//! `j = 1, 2`, differentiated exactly and substituted into Eq. (16) with its
//! typos corrected (claim eq16), for `N = 1..=6`. Eq. (17) is an equation
//! (`= 0`), so it is compared as one: at every order of `Omega t` the
//! balance of the substituted Eq. (16) and that of Eq. (17) as printed must
//! be the same equation, that is each amplitude's coefficient over the first
//! one's must agree (each side may carry its own non-zero factor). The
//! substitution gives the first family times `-Omega^2` and the second
//! times `+Omega^2`; the printed sum gives both the factor 1. For `N >= 3`
//! the families never share an order and the factors do not matter; for
//! `N <= 2` they share orders, and there the printed relative sign gives
//! another equation. The corrected form, the identity with both factors,
//! is checked in full.

use super::general::{BalanceCheck, Part, general_balance_check};
use crate::algebra::Poly;
use crate::algebra::Trig;
use crate::algebra::balance::{Balance, Wave, j_symbol};
use crate::algebra::derivation::Derivation;
use crate::algebra::series::{Regime, big_n};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{
    amp, equation_ratios, int, n2, omega2, record_translational, sin_tb, substituted_with,
};

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        FirstBraceOrder = "first-brace-order": "(jN + 1)^2 in place of (jN - 1)^2 in the first brace",
        SecondBraceSign = "second-brace-sign": "+ [(jN + 1)^2 - n_g^2] D in place of - [...] D",
        PhaseSign = "phase-sign": "sin[(jN - 1) Omega t + beta] in the first family",
        FromJTwo = "from-j-two": "the sum over j from j = 2 (an off-by-one in an index range)",
        PrintedCOrder = "printed-C-order": "the printed form (both families with the factor 1) with (jN)^2 in place of (jN - 1)^2 in the C term: judged as an equation only",
    }
}

static META: Meta = Meta {
    id: "eq17",
    title: "translational responses in the absorber equation",
    source: Source {
        equation: "Eq. (17)",
        section: "§3.1",
    },
    statement: r"\text{Eqs. (14)-(15) in Eq. (16) give, at every order of } \Omega t\text{, the equation of Eq. (17) at that order}",
    printed: r"\sum_{j=1}^{\infty} \left(\left\{ (jN)^2 A_j + [(jN-1)^2 - n_g^2] C_{g,j}^{(i)} \right\} \sin[(jN-1)\Omega t - \beta_g^{(i)}] + \left\{ (jN)^2 B_j - [(jN+1)^2 - n_g^2] D_{g,j}^{(i)} \right\} \sin[(jN+1)\Omega t + \beta_g^{(i)}] \right) = 0 \quad (17)",
    correction: Some(Correction {
        latex: r"\sum_{j=1}^{\infty} \left( -\Omega^2 \left\{ (jN)^2 A_j + [(jN-1)^2 - n_g^2] C_{g,j}^{(i)} \right\} \sin[(jN-1)\Omega t - \beta_g^{(i)}] + \Omega^2 \left\{ (jN)^2 B_j - [(jN+1)^2 - n_g^2] D_{g,j}^{(i)} \right\} \sin[(jN+1)\Omega t + \beta_g^{(i)}] \right) = 0",
        why: "Substitution gives the two families with opposite factors, -Omega^2 and +Omega^2, where the printed sum gives both the factor 1. For N >= 3 the families have different orders and each must vanish on its own, so the printed equation is the right one. For N <= 2 they share orders (for N = 2, 2(j+1) - 1 = 2j + 1), and at a shared order the printed relative sign gives another equation: at beta = 0 the printed form asks {A-brace} + {B-brace} = 0 where the substitution asks {B-brace} - {A-brace} = 0. Both force each brace to vanish where sin 2 beta != 0 (claim eq18-shared-orders), and differ where sin 2 beta = 0.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed equation differs from the substituted one exactly for } N \le 2 \text{ (the failure set checked), at the orders both families reach; there the ratio of the coefficients of } B_j \text{ and } A_{j'} \text{ is } -\frac{(jN)^2}{(j'N)^2} e^{2i\beta} \text{ after substitution and } +\frac{(jN)^2}{(j'N)^2} e^{2i\beta} \text{ as printed (what the exact counterexample shows); for } N \ge 3 \text{ no order differs}",
    }),
    reference: "Eqs. (14a), (14b), (15) differentiated and substituted into Eq. (16) (corrected), exactly: the whole, and at each order the ratio of every amplitude's coefficient to the first's",
    candidate: "Eq. (17) as printed (each family with the factor 1), the same ratios; corrected: the identity with the factors -Omega^2, +Omega^2",
    mutations: Mutant::LIST,
};

const HARMONICS: i64 = 3;

/// Whether a form is the printed equation or a mutation of it: it says
/// nothing about the whole expression, only about the equation.
fn printed_style(form: Form<Mutant>) -> bool {
    matches!(form, Form::Printed | Form::Mutant(Mutant::PrintedCOrder))
}

/// Eq. (17)'s left side: as printed each family with the factor 1, as
/// corrected the first times `-Omega^2` and the second times `+Omega^2`.
fn family_sum(n: i64, form: Form<Mutant>) -> Trig {
    let (first, second) = match form {
        Form::Printed | Form::Mutant(Mutant::PrintedCOrder) => (int(1), int(1)),
        _ => (-&omega2(), omega2()),
    };
    let mut out = Trig::zero();
    let first_j = if form == Form::Mutant(Mutant::FromJTwo) {
        2
    } else {
        1
    };
    for j in first_j..=HARMONICS {
        let jn2 = int((j * n) * (j * n));
        let first_order = match form {
            Form::Mutant(Mutant::FirstBraceOrder) => j * n + 1,
            Form::Mutant(Mutant::PrintedCOrder) => j * n,
            _ => j * n - 1,
        };
        let a_brace =
            &(&jn2 * &amp("A", j)) + &(&(&int(first_order * first_order) - &n2()) * &amp("C", j));
        let d_sign = if form == Form::Mutant(Mutant::SecondBraceSign) {
            1
        } else {
            -1
        };
        let b_brace = &(&jn2 * &amp("B", j))
            + &(&int(d_sign) * &(&(&int((j * n + 1) * (j * n + 1)) - &n2()) * &amp("D", j)));
        let beta_sign = if form == Form::Mutant(Mutant::PhaseSign) {
            1
        } else {
            -1
        };
        out += &sin_tb(j * n - 1, beta_sign).scale(&(&first * &a_brace));
        out += &sin_tb(j * n + 1, 1).scale(&(&second * &b_brace));
    }
    out
}

/// The parts compared: the whole expression (about which the printed
/// equation, `= 0`, says nothing), then the balance ratios order by order.
fn parts(expr: Trig, n: i64, whole: bool) -> Result<Vec<Option<Trig>>, String> {
    let ratios = equation_ratios(&expr, n, HARMONICS)?;
    Ok(std::iter::once(whole.then_some(expr))
        .chain(ratios.into_iter().map(Some))
        .collect())
}

fn substituted(n: i64) -> Trig {
    substituted_with(n, HARMONICS)
}

fn check() -> ExactReport {
    let instances: Vec<i64> = (1..=6).collect();
    exact::judge(
        &META,
        "Eqs. (14a), (14b), (15) with j = 1, 2, 3, substituted into Eq. (16) exactly, against Eq. (17) order by order as an equation (the coefficient ratios of the balance at each order) and, corrected, as an identity; N = 1..=6",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let mut derivation = Derivation::new("eq17");
            let result = if record {
                record_translational(&mut derivation, n, HARMONICS)
            } else {
                substituted(n)
            };
            let parts = parts(result, n, true)?.into_iter().flatten().collect();
            Ok(Derived { parts, derivation })
        },
        |&n, form| parts(family_sum(n, form), n, !printed_style(form)),
        |&n| Ok(Declared::Fails(n <= 2)),
    )
}

/// Eq. (17)'s left side for every `N`, as [`family_sum`] writes it for
/// each: the whole (about which the printed equation says nothing) and the
/// same compared as an equation at each order.
fn general_forms(r: Regime, form: Form<Mutant>) -> Result<Vec<Option<Part>>, String> {
    let (first, second) = match form {
        Form::Printed | Form::Mutant(Mutant::PrintedCOrder) => (int(1), int(1)),
        _ => (-&omega2(), omega2()),
    };
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let sq = |p: &Poly| p * p;
    let first_order = match form {
        Form::Mutant(Mutant::FirstBraceOrder) => &jn + &int(1),
        Form::Mutant(Mutant::PrintedCOrder) => jn.clone(),
        _ => &jn - &int(1),
    };
    let d_sign = if form == Form::Mutant(Mutant::SecondBraceSign) {
        1
    } else {
        -1
    };
    let beta_sign = if form == Form::Mutant(Mutant::PhaseSign) {
        1
    } else {
        -1
    };
    let waves = [
        // first {(jN)^2 A + [order^2 - n^2] C} sin((jN - 1) theta -+ beta)
        Wave::real("A", &(&first * &sq(&jn)), -1, beta_sign, true),
        Wave::real(
            "C",
            &(&first * &(&sq(&first_order) - &n2())),
            -1,
            beta_sign,
            true,
        ),
        // second {(jN)^2 B -+ [(jN + 1)^2 - n^2] D} sin((jN + 1) theta + beta)
        Wave::real("B", &(&second * &sq(&jn)), 1, 1, true),
        Wave::real(
            "D",
            &(&(&second * &int(d_sign)) * &(&sq(&(&jn + &int(1))) - &n2())),
            1,
            1,
            true,
        ),
    ]
    .concat();
    let from = if form == Form::Mutant(Mutant::FromJTwo) {
        2
    } else {
        1
    };
    let waves = waves.into_iter().map(|w| Wave { from, ..w }).collect();
    let whole = Balance::new(r, waves);
    Ok(vec![
        (!printed_style(form)).then(|| Part::Identity(whole.clone())),
        Some(Part::Equation(whole)),
    ])
}

fn check_all() -> ExactReport {
    let mut report = check();
    report.general = Some(Box::new(general_balance_check(
        &META,
        "Eqs. (14a), (14b), (15) substituted into Eq. (16), against Eq. (17) as an equation at each order and, corrected, as an identity",
        &BalanceCheck {
            rotation: false,
            slices: None,
            as_equation: true,
            harmonics: HARMONICS,
            closed: general_forms,
            concrete: |n, form| {
                let whole = family_sum(n, form);
                vec![(!printed_style(form)).then(|| whole.clone()), Some(whole)]
            },
            declared: Some(|r| Ok(Declared::Fails(matches!(r, Regime::Exactly(n) if n <= 2)))),
        },
    )));
    report
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::with_general(&META, check_all);
