//! §3.1, Eq. (18): harmonic balance of Eq. (17) gives the relation between
//! the rotor's and the absorbers' amplitudes at each order.
//!
//! Exact: the absorber equation with the responses substituted (claim
//! eq17) is split by frequency of `Omega t`, with `beta` a fixed number (the
//! balance is over time only). Eq. (18) claims that the part at frequency
//! `jN - 1` is exactly the relation (18a), and the part at `jN + 1` exactly
//! (18b). That needs the two families never to share a frequency: true for
//! `N >= 3`; for `N = 2` the orders `2(j+1) - 1` and `2j + 1` coincide, and for
//! `N = 1` every order from 2 up is shared. Where Eq. (18) still follows at
//! a shared order (for `sin 2 beta != 0`) is claim eq18-shared-orders.

use super::general::{BalanceCheck, Part, general_balance_check};
use crate::algebra::Poly;
use crate::algebra::Trig;
use crate::algebra::balance::{Balance, Wave, j_symbol};
use crate::algebra::derivation::Certificate;
use crate::algebra::derivation::Derivation;
use crate::algebra::series::{Regime, big_n};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{
    amp, int, n2, omega2, record_translational, sin_tb, substituted_with,
};
use crate::system::exact::loads::theta;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        M18aOrder = "18a-order": "(jN + 1)^2 in place of (jN - 1)^2 in (18a)",
        M18bSign = "18b-sign": "(18b) without its minus sign",
        M18aDenominator = "18a-denominator": "denominator (jN - 1)^2 in place of (jN)^2 in (18a)",
        FromJTwo = "from-j-two": "the relations stated from j = 2 (an off-by-one in the range of Eq. (18c))",
    }
}

static META: Meta = Meta {
    id: "eq18",
    title: "rotor translation against absorber amplitude",
    source: Source {
        equation: "Eq. (18)",
        section: "§3.1",
    },
    statement: r"(jN)^2 A_j = [n_g^2-(jN-1)^2]\,C_{g,j}^{(i)}, \quad (jN)^2 B_j = -[n_g^2-(jN+1)^2]\,D_{g,j}^{(i)} \text{ are the harmonic balance of Eq. (17)}",
    printed: r"A_j = \frac{n_g^2 - (jN-1)^2}{(jN)^2} C_{g,j}^{(i)}, \quad (18a) \qquad B_j = -\frac{n_g^2 - (jN+1)^2}{(jN)^2} D_{g,j}^{(i)}, \quad (18b) \qquad i = 1, 2, \dots, N_g, \quad g = 1, 2, \dots, p, \quad j = 1, 2, \dots, \infty. \quad (18c)",
    correction: Some(Correction {
        latex: r"\text{Eqs. (18a), (18b) for } N \ge 3\text{; for } N \le 2\text{, at an order both families share, for the absorbers with } \sin 2\beta_g^{(i)} \ne 0 \text{ only (claim eq18-shared-orders)}",
        why: "Multiplying by one sine and integrating over a period separates the two families only when their frequencies differ. For N = 2 the order 2(j+1) - 1 of the first family is the order 2j + 1 of the second (for N = 1 every order from 2 up is shared), so the part of the balance there holds both families. Its sine and cosine parts are still two real equations in the two braces, with determinant -(1/4) Omega^4 (jN)^2 (j'N)^2 sin 2 beta: (18a) and (18b) follow for every absorber with sin 2 beta != 0, and not for absorbers at beta = 0, 90, 180 or 270 degrees, where a single relation mixes A_{j+1}, C and B_j, D. (For N = 1 the order 0 is reached by the first family alone, but its balance reads Omega^2 sin(beta) {A_1-brace} = 0: there (18a) needs sin beta != 0; not checked.)",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the part at a frequency differs from the single relation of (18a) or (18b) exactly when } N \le 2\text{; for every } N \ge 3 \text{ it is that relation}",
    }),
    reference: "the part of Eq. (16) (with Eqs. (14)-(15) substituted) at each frequency of Omega t",
    candidate: "Eq. (18a) or (18b), cross-multiplied, at that frequency",
    mutations: Mutant::LIST,
};

const HARMONICS: i64 = 3;

/// The parts, in order: for each `j`, frequency `jN - 1` then `jN + 1`.
fn parts(n: i64) -> Vec<Trig> {
    let whole = substituted_with(n, HARMONICS);
    (1..=HARMONICS)
        .flat_map(|j| {
            [
                whole.slice(theta(), j * n - 1),
                whole.slice(theta(), j * n + 1),
            ]
        })
        .collect()
}

fn relations(n: i64, form: Form<Mutant>) -> Vec<Option<Trig>> {
    if form == Form::Corrected && n <= 2 {
        return vec![None; 2 * HARMONICS as usize];
    }
    let mut out = Vec::new();
    for j in 1..=HARMONICS {
        let jn = j * n;
        let denominator = if form == Form::Mutant(Mutant::M18aDenominator) {
            int((jn - 1) * (jn - 1))
        } else {
            int(jn * jn)
        };
        let order_a = if form == Form::Mutant(Mutant::M18aOrder) {
            jn + 1
        } else {
            jn - 1
        };
        // (18a): denominator A - (n^2 - order^2) C = 0
        let rel_a =
            &(&denominator * &amp("A", j)) - &(&(&n2() - &int(order_a * order_a)) * &amp("C", j));
        // (18b): (jN)^2 B + (n^2 - (jN+1)^2) D = 0
        let sign_b = if form == Form::Mutant(Mutant::M18bSign) {
            -1
        } else {
            1
        };
        let rel_b = &(&int(jn * jn) * &amp("B", j))
            + &(&int(sign_b) * &(&(&n2() - &int((jn + 1) * (jn + 1))) * &amp("D", j)));
        if j == 1 && form == Form::Mutant(Mutant::FromJTwo) {
            // no relation stated at j = 1: the part there must vanish
            out.push(Some(Trig::zero()));
            out.push(Some(Trig::zero()));
            continue;
        }
        out.push(Some(sin_tb(jn - 1, -1).scale(&(&-&omega2() * &rel_a))));
        out.push(Some(sin_tb(jn + 1, 1).scale(&(&omega2() * &rel_b))));
    }
    out
}

fn check() -> ExactReport {
    let instances: Vec<i64> = (1..=6).collect();
    exact::judge(
        &META,
        "Eq. (16) with Eqs. (14)-(15) substituted (j = 1, 2, 3), split by frequency of Omega t, against Eq. (18) cross-multiplied; N = 1..=6",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let parts = parts(n);
            let mut derivation = Derivation::new("eq18");
            if record {
                let whole = record_translational(&mut derivation, n, HARMONICS);
                for (k, p) in parts.iter().enumerate() {
                    let j = k as i64 / 2 + 1;
                    let order = if k % 2 == 0 { j * n - 1 } else { j * n + 1 };
                    derivation.certified(
                        format!("part at frequency {order} Omega, N = {n}"),
                        p.latex(),
                        vec![Certificate::Slice {
                            angle: theta(),
                            order,
                            took: whole.clone(),
                            gave: p.clone(),
                        }],
                    );
                }
            }
            Ok(Derived { parts, derivation })
        },
        |&n, form| Ok(relations(n, form)),
        |&n| Ok(Declared::Fails(n <= 2)),
    )
}

/// Eq. (18) cross-multiplied for every `N` of a regime, as the two parts
/// (at the orders `jN - 1` and `jN + 1`) that [`relations`] sums over `j`.
fn general_forms(r: Regime, form: Form<Mutant>) -> Result<Vec<Option<Part>>, String> {
    if form == Form::Corrected {
        match r {
            Regime::Exactly(n) if n <= 2 => return Ok(vec![None, None]),
            Regime::AtLeast(t) if t <= 2 => {
                return Err(format!("N >= {t} does not decide N >= 3"));
            }
            _ => {}
        }
    }
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let sq = |p: &Poly| p * p;
    let (minus, plus) = (&jn - &int(1), &jn + &int(1));
    let denominator = if form == Form::Mutant(Mutant::M18aDenominator) {
        sq(&minus)
    } else {
        sq(&jn)
    };
    let order_a = if form == Form::Mutant(Mutant::M18aOrder) {
        plus.clone()
    } else {
        minus.clone()
    };
    let sign_b = if form == Form::Mutant(Mutant::M18bSign) {
        -1
    } else {
        1
    };
    let w2 = omega2();
    // -Omega^2 [denominator A - (n^2 - order^2) C] sin((jN - 1) theta - beta)
    let part_a = [
        Wave::real("A", &-&(&w2 * &denominator), -1, -1, true),
        Wave::real("C", &(&w2 * &(&n2() - &sq(&order_a))), -1, -1, true),
    ]
    .concat();
    // Omega^2 [(jN)^2 B + sign (n^2 - (jN + 1)^2) D] sin((jN + 1) theta + beta)
    let part_b = [
        Wave::real("B", &(&w2 * &sq(&jn)), 1, 1, true),
        Wave::real(
            "D",
            &(&(&w2 * &int(sign_b)) * &(&n2() - &sq(&plus))),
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
    let starting = |waves: Vec<Wave>| {
        let waves = waves.into_iter().map(|w| Wave { from, ..w }).collect();
        Some(Part::Identity(Balance::new(r, waves)))
    };
    Ok(vec![starting(part_a), starting(part_b)])
}

/// [`relations`] gathered as the general parts: the `jN - 1` terms, then
/// the `jN + 1` terms, summed over `j`.
fn concrete_forms(n: i64, form: Form<Mutant>) -> Vec<Option<Trig>> {
    let rel = relations(n, form);
    (0..2)
        .map(|k| {
            rel.iter()
                .skip(k)
                .step_by(2)
                .try_fold(Trig::zero(), |acc, p| p.as_ref().map(|p| &acc + p))
        })
        .collect()
}

fn check_all() -> ExactReport {
    let mut report = check();
    report.general = Some(Box::new(general_balance_check(
        &META,
        "Eq. (16) with Eqs. (14)-(15) substituted, its parts at the orders jN - 1 and jN + 1, against Eq. (18) cross-multiplied",
        &BalanceCheck {
            rotation: false,
            slices: Some(&[-1, 1]),
            as_equation: false,
            harmonics: HARMONICS,
            closed: general_forms,
            concrete: concrete_forms,
            declared: Some(|r| Ok(Declared::Fails(matches!(r, Regime::Exactly(n) if n <= 2)))),
        },
    )));
    report
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::with_general(&META, check_all);
