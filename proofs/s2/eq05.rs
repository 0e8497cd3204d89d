//! §2, Eq. (5): the net substructure force along `e2` in closed form.
//!
//! Reference: the force of every substructure built from geometry, summed
//! over `k` at `M` rotor angles and projected onto each harmonic order.
//! Candidate: the printed closed form, order by order.
//!
//! As printed, Eq. (5) fails. The sum over `j` starts at `j = 1`, but the
//! cyclic sum of `cos[(i - 1) psi_k]` equals `N` also for `i - 1 = 0`: the
//! first harmonic of the substructure loads survives as
//! `(N/2)[(Q_1 - S_1) cos(Omega t) - (P_1 + T_1) sin(Omega t)]`, the
//! rotor-frame image of a steady force in the fixed frame. For `N = 1` the
//! steady `-S_0` survives too (the `jN - 1 = 0` term of the printed form
//! gives only half of it).

use super::common::{
    ForceSlip, closed_form, closed_form_spectrum, exact_closed_form, force_settings,
};
use super::common::{
    general_check, general_closed_form, load_tolerance, net_loads, real_families,
    spectrum_component, steady_family,
};
use crate::algebra::series::{Regime, Series, big_n};
use crate::algebra::{Poly, Trig};
use crate::claim::exact::ExactReport;
use crate::claim::*;
use crate::system::exact::loads::{Net, coefficient, coefficients, half, harmonic};
use crate::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        MinusBranchCosSign = "minus-branch-cos-sign": "+ (Q + S) cos in place of - (Q + S) cos at order jN - 1",
        OrderJN = "order-jN": "the jN - 1 terms placed at order jN",
        FactorN = "factor-N": "factor N in place of N/2",
        PlusBranchSinSign = "plus-branch-sin-sign": "+ (P + T) sin in place of - (P + T) sin at order jN + 1",
        MinusFromTwo = "minus-from-two": "the jN - 1 branch summed from j = 2 (an off-by-one in an index range)",
    }
}

static META: Meta = Meta {
    id: "eq05",
    title: "net force F_y in closed form",
    source: Source {
        equation: "Eq. (5)",
        section: "§2",
    },
    statement: r"F_y = \sum_k F_{y_k} \text{ has only the orders } jN \pm 1 \text{ with the coefficients of Eq. (5)}",
    printed: r"F_y = \frac{N}{2} \sum_{j=1}^{\infty} \left\{ (P_{jN-1} - T_{jN-1}) \sin[(jN - 1)\Omega t] - (Q_{jN-1} + S_{jN-1}) \cos[(jN - 1)\Omega t] + (Q_{jN+1} - S_{jN+1}) \cos[(jN + 1)\Omega t] - (P_{jN+1} + T_{jN+1}) \sin[(jN + 1)\Omega t] \right\} \quad (5)",
    correction: Some(Correction {
        latex: r"F_y = -\delta_{N1}S_0 + \frac{N}{2}\Big\{\sum_{j\ge1,\ jN-1\ge1}\big[(P_{jN-1}-T_{jN-1})\sin[(jN-1)\Omega t] - (Q_{jN-1}+S_{jN-1})\cos[(jN-1)\Omega t]\big] + \sum_{j\ge0}\big[(Q_{jN+1}-S_{jN+1})\cos[(jN+1)\Omega t] - (P_{jN+1}+T_{jN+1})\sin[(jN+1)\Omega t]\big]\Big\}",
        why: "The jN + 1 branch must start at j = 0: the cyclic sum of cos[(i-1) psi_k] is N also for i = 1, so the first harmonic of the loads (a steady force in the fixed frame) survives at order 1 for every N. For N = 1 the steady -S_0 survives whole, where the printed j = 1 term at order jN - 1 = 0 gives -S_0 / 2.",
        kind: ErratumKind::Error,
        difference: r"\frac{N}{2}\left[(Q_1 - S_1)\cos\Omega t - (P_1 + T_1)\sin\Omega t\right] - \delta_{N1}\frac{S_0}{2} \text{ (the } j = 0 \text{ term of the } jN + 1 \text{ branch; at } N = 1 \text{ the half of } -S_0 \text{ the printed order-0 term leaves out)}",
    }),
    reference: "sum over k of the geometric reaction vectors, projected on each order",
    candidate: "the closed form of Eq. (5), order by order",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<LoadCase> {
    arb_load_case().boxed()
}

fn counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(3, &[('p', 1, 1.0), ('t', 2, 0.5)]))
}

fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    Ok(Reference {
        values: net.fy.interleaved(),
        scale: net.force_scale,
    })
}

fn candidate(case: &LoadCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let l = &case.loads;
    let (settings, minus, plus) = settings(l.n, form);
    // the printed signs are - (Q + S) cos and - (P + T) sin
    let (minus_cos, plus_sin) = (-minus, -plus);
    // (coefficient of cos, coefficient of sin)
    let mut spectrum = closed_form_spectrum(
        l,
        settings,
        |(p, q, s, t)| (minus_cos * (q + s), p - t),
        |(p, q, s, t)| (q - s, plus_sin * (p + t)),
    );
    if form != Form::Printed && l.n == 1 {
        spectrum.add(0, -l.s[0], 0.0);
    }
    Ok(Candidate::all(spectrum.interleaved(), l.force_scale()))
}

fn case_declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
    let l = &case.loads;
    let half = f64::from(l.n) / 2.0;
    let (p1, q1, s1, t1) = l.coefficients(1);
    let mut d = crate::numeric::Spectrum::zeros(l.truncation() + 1);
    d.add(1, half * (q1 - s1), -half * (p1 + t1));
    if l.n == 1 {
        d.add(0, -l.s[0] / 2.0, 0.0);
    }
    Ok(Declared::Difference(d.interleaved()))
}

/// The exact check (the framework computes it once: it depends on
/// neither seed nor case count).
fn exact() -> ExactReport {
    let mut r = exact_closed_form(&META, Net::Fy, symbolic, Some(declared));
    r.general = Some(Box::new(general_check(
        &META,
        Net::Fy,
        general,
        symbolic,
        Some(general_declared),
    )));
    r
}

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(_: &LoadCase, index: usize) -> String {
    spectrum_component("F_y", index)
}

/// The catalogue entry.
pub static CLAIM: Numeric<LoadCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(case_declared),
    tolerance,
    case_budget: None,
    exact: Some(Exact {
        check: exact,
        general: true,
    }),
    component: Some(component),
};

/// The truncation of the exact check: `I = 3N + 2`.
pub fn truncation(n: u64) -> i64 {
    3 * n as i64 + 2
}

/// The closed form in exact algebra.
pub fn symbolic(n: u64, form: Form<Mutant>) -> Trig {
    let (settings, minus, plus) = settings(n as u32, form);
    let (minus_cos, plus_sin) = (-minus, -plus);
    let (mc, ps) = (Poly::int(minus_cos as i64), Poly::int(plus_sin as i64));
    let mut f = closed_form(
        n,
        truncation(n),
        settings,
        |(p, q, s, t)| (&mc * &(&q + &s), &p - &t),
        |(p, q, s, t)| (&q - &s, &ps * &(&p + &t)),
    );
    if form != Form::Printed && n == 1 {
        f = &f - &Trig::constant(coefficient("S", 0, truncation(n)));
    }
    f
}

/// What the correction declares the printed form leaves out, in exact
/// algebra (derived minus printed).
pub fn declared(n: u64) -> Trig {
    let t = truncation(n);
    let (p1, q1, s1, t1) = coefficients(1, t);
    let mut d = harmonic(1, &(&half(n) * &(&q1 - &s1)), &-&(&half(n) * &(&p1 + &t1)));
    if n == 1 {
        d = &d
            - &Trig::constant(&coefficient("S", 0, t) * &Poly::rational(crate::algebra::q(1, 2)));
    }
    d
}

/// The closed form for every `N` of a regime (see
/// [`general_closed_form`]): the same settings as [`symbolic`], nothing
/// truncated; the corrected form's `-delta_{N1} S_0` in the regime `N = 1`.
pub fn general(regime: Regime, form: Form<Mutant>) -> Result<Series, String> {
    // the factor's multiple of N is read from the settings at N = 1
    let (settings, minus, plus) = settings(1, form);
    let (minus_cos, plus_sin) = (-minus, -plus);
    let (mc, ps) = (Poly::int(minus_cos as i64), Poly::int(plus_sin as i64));
    let mut s = general_closed_form(
        regime,
        settings,
        |(p, q, s, t)| (&mc * &(&q + &s), &p - &t),
        |(p, q, s, t)| (&q - &s, &ps * &(&p + &t)),
    )?;
    if form != Form::Printed {
        match regime {
            Regime::Exactly(1) => s.families.push(steady_family("S", Poly::int(-1))),
            Regime::AtLeast(1) => return Err("N >= 1 does not decide delta_{N1}".into()),
            _ => {}
        }
    }
    Ok(s)
}

/// What the correction declares for every `N` of a regime: the `j = 0`
/// term of the `jN + 1` branch, and at `N = 1` minus half of `S_0`.
pub fn general_declared(regime: Regime) -> Result<Series, String> {
    let half_n = &Poly::var(big_n()) * &Poly::rational(crate::algebra::q(1, 2));
    let (p, q, s, t) = (
        Poly::sym("P"),
        Poly::sym("Q"),
        Poly::sym("S"),
        Poly::sym("T"),
    );
    let mut f = real_families((&q - &s, -&(&p + &t)), &half_n, 1, 0, Some(0), 0);
    match regime {
        Regime::Exactly(1) => f.push(steady_family("S", Poly::rational(crate::algebra::q(-1, 2)))),
        Regime::AtLeast(1) => return Err("N >= 1 does not decide delta_{N1}".into()),
        _ => {}
    }
    Ok(Series::new(regime, f))
}

/// The assembly of a form (see [`force_settings`]): each of this claim's
/// mutations is one of the shared slips.
fn settings(n: u32, form: Form<Mutant>) -> (super::common::ForceForm, f64, f64) {
    let slip = match form {
        Form::Mutant(m) => Some(match m {
            Mutant::MinusBranchCosSign => ForceSlip::MinusSign,
            Mutant::OrderJN => ForceSlip::OrderJn,
            Mutant::FactorN => ForceSlip::FactorN,
            Mutant::PlusBranchSinSign => ForceSlip::PlusSign,
            Mutant::MinusFromTwo => ForceSlip::MinusFromTwo,
        }),
        _ => None,
    };
    force_settings(n, form == Form::Printed, slip)
}
