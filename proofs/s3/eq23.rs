//! §3.2, Eq. (23): the relation between rotor rotation and absorber
//! amplitude that Eq. (22) gives at each harmonic.
//!
//! Exact: the same substitution as eq22 (the oscillating parts of Eqs.
//! (21a)-(21b), `j = 1, 2`, into Eq. (16) corrected), for `N = 1..=6`, its
//! part at each harmonic against Eq. (23) cross-multiplied, and for every
//! `N` and `j` through [`super::general`].

use super::general::{BalanceCheck, Part, general_balance_check};
use super::general::{
    ROTATIONAL_HARMONICS as HARMONICS, arm_and_square, rotational_substituted as substituted,
};
use crate::algebra::Poly;
use crate::algebra::Trig;
use crate::algebra::balance::{Balance, Wave, j_symbol};
use crate::algebra::derivation::{Certificate, Derivation};
use crate::algebra::series::{Regime, big_n};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{amp, int, l_plus_r, n2, omega2, record_rotational, sin_tb};
use crate::system::exact::loads::theta;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        NoArm = "no-arm": "(l_g + r_g) missing from the denominator",
        ForceOrder = "force-order": "n_g^2 - (jN - 1)^2 in place of n_g^2 - (jN)^2",
        FromJTwo = "from-j-two": "the relation stated from j = 2 (an off-by-one in an index range)",
    }
}

static META: Meta = Meta {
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
    mutations: Mutant::LIST,
};

fn eq23(n: i64, form: Form<Mutant>) -> Vec<Option<Trig>> {
    (1..=HARMONICS)
        .map(|j| {
            let jn = j * n;
            let arm = if form == Form::Mutant(Mutant::NoArm) {
                int(1)
            } else {
                l_plus_r()
            };
            let order = if form == Form::Mutant(Mutant::ForceOrder) {
                jn - 1
            } else {
                jn
            };
            if j == 1 && form == Form::Mutant(Mutant::FromJTwo) {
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
        &META,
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
fn general_23(r: Regime, form: Form<Mutant>) -> Result<Vec<Option<Part>>, String> {
    let (arm, jn2) = arm_and_square(form == Form::Mutant(Mutant::NoArm));
    let jn = &Poly::var(j_symbol()) * &Poly::var(big_n());
    let order = if form == Form::Mutant(Mutant::ForceOrder) {
        &jn - &int(1)
    } else {
        jn
    };
    let w2 = -&omega2();
    // arm (jN)^2 E - (n^2 - order^2) H
    let from = if form == Form::Mutant(Mutant::FromJTwo) {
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
        &META,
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
pub static CLAIM: ExactOnly = ExactOnly::with_general(&META, check_23_all);
