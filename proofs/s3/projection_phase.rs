//! §3.1, the sentence after Eq. (17): multiplying by
//! `sin[(mN - 1) Omega t + beta]` (then `sin[(mN + 1) Omega t - beta]`) and
//! integrating over a period makes every coefficient of Eq. (17) vanish.
//!
//! The terms of Eq. (17) carry `-beta` at order `mN - 1` and `+beta` at
//! `mN + 1`, so the printed multipliers have the opposite phase. Exact: the
//! absorber equation with the responses substituted (the left side of Eq.
//! (17) with its factors `-Omega^2`, `+Omega^2`, claim eq17) is multiplied
//! by each printed multiplier and averaged over a period (the part of the
//! product at frequency zero of `Omega t`), for `N = 3..=6`, where the two
//! families never share an order. The paper reads off each brace; the
//! average is the brace times `cos(2 beta) / 2` (times its family's
//! factor): the coefficients are isolated only where `cos 2 beta != 0`,
//! and the printed projection is blind for absorbers at 45 degrees (and
//! 135, 225, 315); the conclusion, that every coefficient vanishes, still
//! holds (it follows from the other projections). The paper does not say
//! what the average is; the printed form encodes the usual reading (the
//! brace times 1/2), and the braces carry the factors of the substituted
//! equation (`-Omega^2`, `+Omega^2`), not printed Eq. (17)'s 1. Not
//! computed: the multipliers with the terms' own phases (1/2 for every
//! `beta`), and `N <= 2`, where a printed multiplier also picks up the other
//! family.

use crate::algebra::derivation::{Certificate, Derivation};
use crate::algebra::{Freq, Poly, Trig, q};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{
    amp, beta, int, n2, omega2, record_translational, sin_tb, substituted_with,
};
use crate::system::exact::loads::theta;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        Sin2beta = "sin-2beta": "sin 2 beta in place of cos 2 beta",
        CosBeta = "cos-beta": "cos beta in place of cos 2 beta",
        WithoutHalf = "without-half": "the average without its 1/2",
    }
}

static META: Meta = Meta {
    id: "s3-projection-phase",
    title: "the projection that separates the coefficients of Eq. (17)",
    source: Source {
        equation: "Eq. (17)",
        section: "§3.1",
    },
    statement: r"\frac{\Omega}{2\pi}\int_0^{2\pi/\Omega} (\text{Eq. (17)}) \sin[(mN \mp 1)\Omega t \pm \beta]\, dt = \tfrac12 \cos 2\beta \times (\text{the brace of order } mN \mp 1 \text{, with its factor})",
    printed: r"\text{Multiplication of Eq. (17) by } \sin[(mN-1)\Omega t + \beta_g^{(i)}] \text{ for integer } m \text{ (and subsequently } \sin[(mN+1)\Omega t - \beta_g^{(i)}]\text{) and integration over the interval } [0, 2\pi/\Omega] \text{ yields that all coefficients in Eq. (17) vanish.}",
    correction: Some(Correction {
        latex: r"N \ge 3\text{: the printed multipliers yield each coefficient times } \tfrac12\cos 2\beta_g^{(i)}\text{, so they show every coefficient vanishing only for absorbers with } \cos 2\beta_g^{(i)} \ne 0 \text{ (the multipliers } \sin[(mN-1)\Omega t - \beta_g^{(i)}] \text{ and } \sin[(mN+1)\Omega t + \beta_g^{(i)}] \text{, with the terms' own phases, would give } \tfrac12 \text{; not computed here)}",
        why: "The terms of Eq. (17) carry sin[(mN - 1) Omega t - beta] and sin[(mN + 1) Omega t + beta]; the printed multipliers have the opposite sign of beta, and the average of sin(u - beta) sin(u + beta) over a period is cos(2 beta) / 2, not 1/2. The conclusion (every coefficient vanishes) still follows where cos 2 beta != 0, and for every absorber with the multipliers' phases turned; at beta = 45 degrees the printed projection gives 0 = 0.",
        kind: ErratumKind::Typo,
        difference: r"\tfrac12(\cos 2\beta_g^{(i)} - 1) \times (\text{the brace, with its factor}) \text{ on every projection: the workbench reads the sentence as the usual orthogonality, each projection the brace times } \tfrac12\text{; it is the brace times } \tfrac12\cos 2\beta_g^{(i)}",
    }),
    reference: "the absorber equation with Eqs. (14)-(15) substituted, times the printed multiplier, averaged over a period (its part at frequency zero of Omega t)",
    candidate: "the brace of Eq. (17) at that order times its factor (-Omega^2 or +Omega^2) and 1/2, as the sentence reads it; corrected: times cos(2 beta) / 2",
    mutations: Mutant::LIST,
};

const HARMONICS: i64 = 2;

/// The two projections of each `m`: onto `sin[(mN - 1) Omega t + beta]`,
/// then onto `sin[(mN + 1) Omega t - beta]`, as printed.
fn projections(n: i64) -> Vec<Trig> {
    let whole = substituted_with(n, HARMONICS);
    (1..=HARMONICS)
        .flat_map(|m| [(m * n - 1, 1), (m * n + 1, -1)])
        .map(|(order, phase)| (&whole * &sin_tb(order, phase)).slice(theta(), 0))
        .collect()
}

/// The braces of Eq. (17) at `m`, each with its family's factor.
fn braces(n: i64, m: i64) -> [Poly; 2] {
    let mn = m * n;
    let a =
        &(&int(mn * mn) * &amp("A", m)) + &(&(&int((mn - 1) * (mn - 1)) - &n2()) * &amp("C", m));
    let b =
        &(&int(mn * mn) * &amp("B", m)) - &(&(&int((mn + 1) * (mn + 1)) - &n2()) * &amp("D", m));
    [&-&omega2() * &a, &omega2() * &b]
}

/// What a form says each projection gives.
fn stated(n: i64, form: Form<Mutant>) -> Vec<Option<Trig>> {
    let half = Poly::rational(q(1, 2));
    let weight = match form {
        Form::Printed => Trig::constant(half),
        Form::Corrected => Trig::cos(Freq::of(beta(), 2)).scale(&half),
        Form::Mutant(Mutant::Sin2beta) => Trig::sin(Freq::of(beta(), 2)).scale(&half),
        Form::Mutant(Mutant::CosBeta) => Trig::cos(Freq::of(beta(), 1)).scale(&half),
        Form::Mutant(_) => Trig::cos(Freq::of(beta(), 2)),
    };
    (1..=HARMONICS)
        .flat_map(|m| braces(n, m))
        .map(|brace| Some(weight.scale(&brace)))
        .collect()
}

/// Derived minus printed, as the correction declares it.
fn declared(n: i64) -> Vec<Trig> {
    let half = Poly::rational(q(1, 2));
    let weight = &Trig::cos(Freq::of(beta(), 2)).scale(&half) - &Trig::constant(half);
    (1..=HARMONICS)
        .flat_map(|m| braces(n, m))
        .map(|brace| weight.scale(&brace))
        .collect()
}

fn check() -> ExactReport {
    let instances: Vec<i64> = (3..=6).collect();
    exact::judge(
        &META,
        "the absorber equation with Eqs. (14)-(15) substituted (j = 1, 2), times each printed multiplier, averaged over a period; N = 3..=6",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let parts = projections(n);
            let mut derivation = Derivation::new("s3-projection-phase");
            if record {
                let whole = record_translational(&mut derivation, n, HARMONICS);
                let multipliers: Vec<Trig> = (1..=HARMONICS)
                    .flat_map(|m| [sin_tb(m * n - 1, 1), sin_tb(m * n + 1, -1)])
                    .collect();
                for (k, p) in parts.iter().enumerate() {
                    let product = &whole * &multipliers[k];
                    let m = k as i64 / 2 + 1;
                    let multiplier = if k % 2 == 0 {
                        format!("sin[({m}N - 1) Omega t + beta]")
                    } else {
                        format!("sin[({m}N + 1) Omega t - beta]")
                    };
                    derivation.certified(
                        format!("average of the equation times {multiplier}, N = {n}"),
                        p.latex(),
                        vec![
                            Certificate::Products {
                                took: vec![(whole.clone(), multipliers[k].clone())],
                                gave: product.clone(),
                            },
                            Certificate::Slice {
                                angle: theta(),
                                order: 0,
                                took: product,
                                gave: p.clone(),
                            },
                        ],
                    );
                }
            }
            Ok(Derived { parts, derivation })
        },
        |&n, form| Ok(stated(n, form)),
        |&n| Ok(Declared::Difference(declared(n))),
    )
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::new(&META, check);
