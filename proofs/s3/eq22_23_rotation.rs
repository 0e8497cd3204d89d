//! §3.2, Eqs. (22)-(23): the rotational response in the absorber equation,
//! and the relation between rotor rotation and absorber amplitude.
//!
//! Exact: `mu = sum_j E_j sin(jN Omega t)`, `s = sum_j H_j sin(jN Omega t)`
//! (the oscillating parts of Eqs. (21a)-(21b), `j = 1, 2`), `x = y = 0`,
//! substituted into Eq. (16) (corrected), for `N = 1..=6`.

use super::general::{BalanceCheck, Part, general_balance_check};
use crate::algebra::Poly;
use crate::algebra::Trig;
use crate::algebra::balance::{Balance, Wave, j_symbol};
use crate::algebra::derivation::{Certificate, Derivation};
use crate::algebra::series::{Regime, big_n};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{
    absorber_equation, amp, int, l_plus_r, n2, omega2, record_rotational, rotational_response,
    sin_tb, substitute,
};
use crate::system::exact::loads::theta;

const HARMONICS: i64 = 2;

fn substituted(n: i64) -> Trig {
    let (mu, s) = rotational_response(n, HARMONICS);
    substitute(&absorber_equation(), &[(r"\mu", mu), ("s", s)])
}

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant22 {
        HBraceOrder = "h-brace-order": "(jN - 1)^2 in place of (jN)^2 in the H bracket",
        NoArm = "no-arm": "(l_g + r_g) dropped from the E term",
    }
}

static META_22: Meta = Meta {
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
    mutations: Mutant22::LIST,
};

fn eq22(n: i64, form: Form<Mutant22>) -> Trig {
    let mut out = Trig::zero();
    for j in 1..=HARMONICS {
        let jn = j * n;
        let arm = if form == Form::Mutant(Mutant22::NoArm) {
            int(1)
        } else {
            l_plus_r()
        };
        let h_order = if form == Form::Mutant(Mutant22::HBraceOrder) {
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
        &META_22,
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

/// The arm `l_g + r_g` (or 1, the `no-arm` mutation) and `(jN)^2` for
/// every `N`.
fn arm_and_square(no_arm: bool) -> (Poly, Poly) {
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let arm = if no_arm { int(1) } else { l_plus_r() };
    (arm, &jn * &jn)
}

/// Eq. (22) times `-Omega^2` for every `N`, as [`eq22`] writes it for each.
fn general_22(r: Regime, form: Form<Mutant22>) -> Result<Vec<Option<Part>>, String> {
    let (arm, jn2) = arm_and_square(form == Form::Mutant(Mutant22::NoArm));
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let h_order = if form == Form::Mutant(Mutant22::HBraceOrder) {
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
        &META_22,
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
pub static CLAIM_22: ExactOnly = ExactOnly::with_general(&META_22, check_22_all);

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant23 {
        NoArm = "no-arm": "(l_g + r_g) missing from the denominator",
        ForceOrder = "force-order": "n_g^2 - (jN - 1)^2 in place of n_g^2 - (jN)^2",
        FromJTwo = "from-j-two": "the relation stated from j = 2 (an off-by-one in an index range)",
    }
}

static META_23: Meta = Meta {
    id: "eq23",
    title: "rotor rotation against absorber amplitude",
    source: Source {
        equation: "Eq. (23)",
        section: "§3.2",
    },
    statement: r"(l_g+r_g)(jN)^2 E_j = [n_g^2-(jN)^2]\,H_{g,j} \text{ is the harmonic balance of Eq. (22)}",
    printed: r"E_j = \frac{n_g^2 - (jN)^2}{(l_g + r_g) (jN)^2} H_{g,j}. \quad (23)",
    correction: None,
    reference: "the part of Eq. (16) (with the rotational response substituted) at each frequency jN Omega",
    candidate: "Eq. (23) cross-multiplied, at that frequency",
    mutations: Mutant23::LIST,
};

fn eq23(n: i64, form: Form<Mutant23>) -> Vec<Option<Trig>> {
    (1..=HARMONICS)
        .map(|j| {
            let jn = j * n;
            let arm = if form == Form::Mutant(Mutant23::NoArm) {
                int(1)
            } else {
                l_plus_r()
            };
            let order = if form == Form::Mutant(Mutant23::ForceOrder) {
                jn - 1
            } else {
                jn
            };
            if j == 1 && form == Form::Mutant(Mutant23::FromJTwo) {
                // no relation stated at j = 1: the part there must vanish
                return Some(Trig::zero());
            }
            // arm (jN)^2 E - (n^2 - order^2) H = 0
            let rel = &(&(&arm * &int(jn * jn)) * &amp("E", j))
                - &(&(&n2() - &int(order * order)) * &amp("H", j));
            Some(sin_tb(jn, 0).scale(&(&-&omega2() * &rel)))
        })
        .collect()
}

fn check_23() -> ExactReport {
    let instances: Vec<i64> = (1..=6).collect();
    exact::judge(
        &META_23,
        "Eq. (16) with the rotational response substituted (j = 1, 2), split by frequency of Omega t, against Eq. (23) cross-multiplied; N = 1..=6",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let mut derivation = Derivation::new("eq23");
            let whole = if record {
                record_rotational(&mut derivation, n, HARMONICS)
            } else {
                substituted(n)
            };
            let parts: Vec<Trig> = (1..=HARMONICS)
                .map(|j| whole.slice(theta(), j * n))
                .collect();
            if record {
                for (k, p) in parts.iter().enumerate() {
                    let order = (k as i64 + 1) * n;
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
        |&n, form| Ok(eq23(n, form)),
        exact::undeclared,
    )
}

/// Eq. (23) cross-multiplied, times `-Omega^2 sin(jN theta)`, for every
/// `N`, as [`eq23`] writes it for each `j`.
fn general_23(r: Regime, form: Form<Mutant23>) -> Result<Vec<Option<Part>>, String> {
    let (arm, jn2) = arm_and_square(form == Form::Mutant(Mutant23::NoArm));
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let order = if form == Form::Mutant(Mutant23::ForceOrder) {
        &jn - &int(1)
    } else {
        jn
    };
    let w2 = -&omega2();
    // arm (jN)^2 E - (n^2 - order^2) H
    let from = if form == Form::Mutant(Mutant23::FromJTwo) {
        2
    } else {
        1
    };
    let waves = [
        Wave::real("E", &(&(&w2 * &arm) * &jn2), 0, 0, true),
        Wave::real("H", &-&(&w2 * &(&n2() - &(&order * &order))), 0, 0, true),
    ]
    .concat()
    .into_iter()
    .map(|w| Wave { from, ..w })
    .collect();
    Ok(vec![Some(Part::Identity(Balance::new(r, waves)))])
}

fn check_23_all() -> ExactReport {
    let mut report = check_23();
    report.general = Some(Box::new(general_balance_check(
        &META_23,
        "Eq. (16) with the rotational response substituted, its part at the orders jN, against Eq. (23) cross-multiplied",
        &BalanceCheck {
            rotation: true,
            slices: Some(&[0]),
            as_equation: false,
            harmonics: HARMONICS,
            closed: general_23,
            concrete: |n, form| {
                let parts = eq23(n, form);
                vec![
                    parts
                        .into_iter()
                        .try_fold(Trig::zero(), |acc, p| p.map(|p| &acc + &p)),
                ]
            },
            declared: None,
        },
    )));
    report
}

/// Catalogue entry for Eq. (23).
pub static CLAIM_23: ExactOnly = ExactOnly::with_general(&META_23, check_23_all);
