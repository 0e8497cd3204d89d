//! §2, Eq. (3): the product-to-sum expansion of the net force along `e1`.
//!
//! Term by term, per harmonic `i`: the second line of Eq. (3) (the products
//! of Eqs. (1a) and (2)) against its last line (sums and differences of
//! angles, with the cyclic sums evaluated by direct summation, not by the
//! lemma). The expansion is a trigonometric identity for every angle, so it
//! is also checked at a free angle off the cyclic grid, where the sine
//! brackets (which multiply zero sums on the grid) are seen too. The constant
//! `P_0`, `S_0` terms are dropped in the last line "because the sums of
//! `cos psi_k` and `sin psi_k` vanish": true for `N >= 2`, not for `N = 1`.

use super::common::load_tolerance;
use crate::algebra::derivation::Certificate;
use crate::algebra::{Freq, Poly, Trig, q};
use crate::claim::exact::{self, Derived, ExactReport};
use crate::claim::*;
use crate::numeric::cyclic::{direct_cyclic_sums, reduced_cos_sin};
use crate::system::exact::loads::{coefficients, freq, loads, psi, reaction, theta};
use crate::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        FirstBracketTSign = "first-bracket-T-sign": "(P_i + T_i) in place of (P_i - T_i) in the first bracket",
        ThirdBracketSign = "third-bracket-sign": "(P_i - T_i) sin in place of (T_i - P_i) sin in the third bracket",
        SwapIPlusMinus = "swap-i-plus-minus": "cyclic sums over (i - 1) psi_k and (i + 1) psi_k exchanged",
        FourthBracketSign = "fourth-bracket-sign": "+ (P_i + T_i) sin in place of - (P_i + T_i) sin in the fourth bracket",
    }
}

static META: Meta = Meta {
    id: "eq03",
    title: "product-to-sum expansion of F_x",
    source: Source {
        equation: "Eq. (3)",
        section: "§2",
    },
    statement: r"\sum_k F_{x_k} = \tfrac12\sum_{i\ge1}\{[(P_i-T_i)\cos i\Omega t+(Q_i+S_i)\sin i\Omega t]\textstyle\sum_k\cos(i+1)\psi_k + \dots\}",
    printed: r"F_x = \sum_{k=1}^N F_{x_k} = \sum_{k=1}^N P_0 \cos\psi_k + \sum_{k=1}^N S_0 \sin\psi_k + \sum_{k=1}^N \sum_{i=1}^{\infty} P_i \cos[i(\Omega t + \psi_k)] \cos\psi_k + \dots = \frac{1}{2} \left\{ \sum_{i=1}^{\infty} [(P_i - T_i) \cos(i\Omega t) + (Q_i + S_i) \sin(i\Omega t)] \sum_{k=1}^N \cos[(i+1)\psi_k] + \sum_{i=1}^{\infty} [(P_i + T_i) \cos(i\Omega t) + (Q_i - S_i) \sin(i\Omega t)] \sum_{k=1}^N \cos[(i-1)\psi_k] + \sum_{i=1}^{\infty} [(T_i - P_i) \sin(i\Omega t) + (Q_i + S_i) \cos(i\Omega t)] \sum_{k=1}^N \sin[(i+1)\psi_k] + \sum_{i=1}^{\infty} [(Q_i - S_i) \cos(i\Omega t) - (P_i + T_i) \sin(i\Omega t)] \sum_{k=1}^N \sin[(i-1)\psi_k] \right\} \quad (3)",
    correction: Some(Correction {
        latex: r"F_x = \delta_{N1} P_0 + \frac12\{\dots\} \text{ (the last line of Eq. (3) plus } P_0 \textstyle\sum_k\cos\psi_k + S_0\sum_k\sin\psi_k = \delta_{N1}P_0\text{)}",
        why: "The last line drops the constant terms because the sums of cos psi_k and sin psi_k vanish; for N = 1 (psi_1 = 0) the cosine sum is 1, and F_x keeps the constant P_0. The expansion of the harmonic terms is right for every N.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\delta_{N1} P_0 \text{ in the constant terms and in } F_x\text{; no harmonic term differs}",
    }),
    reference: "per harmonic: the products of Eqs. (1a) and (2) summed over k (and at a free angle); in total: sum_k F_xk",
    candidate: "the last line of Eq. (3), cyclic sums by direct summation",
    mutations: Mutant::LIST,
};

/// The four brackets of the last line of Eq. (3) for harmonic `i` at rotor
/// angle `theta`, combined with the sums `c(m)`, `s(m)` of cosines and sines
/// of `m psi`.
fn last_line_term(
    case: &LoadCase,
    i: usize,
    form: Form<Mutant>,
    c: &dyn Fn(i64) -> f64,
    s: &dyn Fn(i64) -> f64,
) -> f64 {
    let (p, q, ss, t) = case.loads.coefficients(i as i64);
    let (si, ci) = ((i as f64) * case.theta).sin_cos();
    let (up, down) = match form {
        Form::Mutant(Mutant::SwapIPlusMinus) => (i as i64 - 1, i as i64 + 1),
        _ => (i as i64 + 1, i as i64 - 1),
    };
    let first_t = if form == Form::Mutant(Mutant::FirstBracketTSign) {
        -t
    } else {
        t
    };
    let third = if form == Form::Mutant(Mutant::ThirdBracketSign) {
        (p - t) * si
    } else {
        (t - p) * si
    };
    let fourth = if form == Form::Mutant(Mutant::FourthBracketSign) {
        (p + t) * si
    } else {
        -(p + t) * si
    };
    0.5 * (((p - first_t) * ci + (q + ss) * si) * c(up)
        + ((p + t) * ci + (q - ss) * si) * c(down)
        + (third + (q + ss) * ci) * s(up)
        + ((q - ss) * ci + fourth) * s(down))
}

fn cases() -> BoxedStrategy<LoadCase> {
    arb_load_case().boxed()
}

fn counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(1, &[('p', 0, 1.0), ('p', 2, 0.5)]))
}

/// Components: `[constant, cyclic term i = 1..=I, free-angle term
/// i = 1..=I, total]`.
fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let l = &case.loads;
    let n = u64::from(l.n);
    let order = l.truncation();
    // the four products of Eqs. (1a) and (2) for harmonic i, given
    // (cos psi, sin psi) and (cos, sin) of the angle i (theta + psi)
    let product_terms = |i: usize, (cp, sp): (f64, f64), (ca, sa): (f64, f64)| {
        let (p, q, s, t) = l.coefficients(i as i64);
        p * ca * cp + q * sa * cp + s * ca * sp + t * sa * sp
    };
    let mut constant = 0.0;
    let mut total = 0.0;
    let mut cyclic = vec![0.0; order];
    for k in 1..=l.n {
        let psi_cs = reduced_cos_sin(i128::from(k - 1), n);
        constant += l.p[0] * psi_cs.0 + l.s[0] * psi_cs.1;
        for (slot, i) in cyclic.iter_mut().zip(1..=order) {
            let (cr, sr) = reduced_cos_sin((i as i128) * i128::from(k - 1), n);
            let (st, ct) = ((i as f64) * case.theta).sin_cos();
            // the angle i (theta + psi_k), composed from its reduced parts
            let angle = (ct * cr - st * sr, st * cr + ct * sr);
            *slot += product_terms(i, psi_cs, angle);
        }
        let (r1, r2) = l.load(case.theta + l.psi(k));
        total += crate::system::Substructures::reaction_vector(r1, r2, l.psi(k)).x;
    }
    let free: Vec<f64> = (1..=order)
        .map(|i| {
            let (sa, ca) = ((i as f64) * (case.theta + case.psi_free)).sin_cos();
            let (s, c) = case.psi_free.sin_cos();
            product_terms(i, (c, s), (ca, sa))
        })
        .collect();
    let mut values = vec![constant];
    values.extend(cyclic);
    values.extend(free);
    values.push(total);
    Ok(Reference {
        values,
        scale: l.force_scale(),
    })
}

fn candidate(case: &LoadCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let l = &case.loads;
    let n = u64::from(l.n);
    let order = l.truncation();
    let cyc_c = |m: i64| direct_cyclic_sums(n, m).0;
    let cyc_s = |m: i64| direct_cyclic_sums(n, m).1;
    let free_c = |m: i64| ((m as f64) * case.psi_free).cos();
    let free_s = |m: i64| ((m as f64) * case.psi_free).sin();
    let constant = match form {
        Form::Printed => 0.0,
        _ => {
            if l.n == 1 {
                l.p[0]
            } else {
                0.0
            }
        }
    };
    let cyclic: Vec<f64> = (1..=order)
        .map(|i| last_line_term(case, i, form, &cyc_c, &cyc_s))
        .collect();
    let free: Vec<f64> = (1..=order)
        .map(|i| last_line_term(case, i, form, &free_c, &free_s))
        .collect();
    let total = constant + cyclic.iter().sum::<f64>();
    let mut values = vec![constant];
    values.extend(cyclic);
    values.extend(free);
    values.push(total);
    Ok(Candidate::all(values, l.force_scale()))
}

fn declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
    let l = &case.loads;
    let steady = if l.n == 1 { l.p[0] } else { 0.0 };
    let mut d = vec![steady];
    d.extend(std::iter::repeat_n(0.0, 2 * l.truncation()));
    d.push(steady);
    Ok(Declared::Difference(d))
}

/// The exact check (the framework computes it once: it depends on
/// neither seed nor case count).
fn exact() -> ExactReport {
    let instances: Vec<u64> = (1..=32).collect();
    exact::judge(
        &META,
        "F_xk of Eqs. (1)-(2) expanded exactly against the last line of Eq. (3) at a free angle psi, and both summed over k by the cyclic-sum rule; N = 1..=32, I = 3N + 2",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let truncation = 3 * n as i64 + 2;
            let (r1, r2) = loads(truncation);
            let (fx, _) = reaction(&r1, &r2);
            let (p0, _, s0, _) = coefficients(0, truncation);
            let constant = &Trig::cos(Freq::of(psi(), 1)).scale(&p0)
                + &Trig::sin(Freq::of(psi(), 1)).scale(&s0);
            let harmonic_part = &fx - &constant;
            let mut derivation = crate::algebra::derivation::Derivation::new("eq03");
            if record {
                derivation.certified(
                format!("F_xk = R_1k cos psi + R_2k sin psi, I = {truncation}, expanded ({} terms); the constant terms P_0 cos psi + S_0 sin psi set apart", fx.len()),
                crate::algebra::derivation::abbreviate(&harmonic_part.latex()),
                vec![
                    Certificate::Given(vec![r1.clone(), r2.clone()]),
                    Certificate::Products {
                        took: vec![
                            (r1.clone(), Trig::cos(Freq::of(psi(), 1))),
                            (r2.clone(), Trig::sin(Freq::of(psi(), 1))),
                        ],
                        gave: fx.clone(),
                    },
                ],
            );
            }
            let total =
                crate::system::exact::loads::cyclic_sum_recorded(&fx, n, &mut derivation, record);
            Ok(Derived {
                parts: vec![harmonic_part, total],
                derivation,
            })
        },
        |&n, form| {
            let truncation = 3 * n as i64 + 2;
            let per_k = last_line_symbolic(truncation, form);
            let (mut total, _) = per_k.cyclic_sum(psi(), n);
            if form != Form::Printed && n == 1 {
                total = &total + &Trig::constant(coefficients(0, truncation).0);
            }
            Ok(vec![Some(per_k), Some(total)])
        },
        |&n| {
            // delta_{N1} P_0 in the total, nothing at the free angle
            let steady = if n == 1 {
                Trig::constant(coefficients(0, 3 * n as i64 + 2).0)
            } else {
                Trig::zero()
            };
            Ok(Declared::Difference(vec![Trig::zero(), steady]))
        },
    )
}

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(case: &LoadCase, index: usize) -> String {
    let order = case.loads.truncation();
    match index {
        0 => "constant terms (P_0, S_0)".to_string(),
        i if i <= order => format!("harmonic i = {i}, cyclic angles"),
        i if i <= 2 * order => format!("harmonic i = {}, free angle", i - order),
        _ => "F_x in total".to_string(),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<LoadCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: None,
    exact: Some(Exact {
        check: exact,
        general: false,
    }),
    component: Some(component),
};

/// The last line of Eq. (3) for one substructure at a free angle `psi`
/// (before the sum over `k`), harmonics `1..=truncation`, in exact algebra.
pub fn last_line_symbolic(truncation: i64, form: Form<Mutant>) -> Trig {
    let half = Poly::rational(q(1, 2));
    let mut out = Trig::zero();
    for i in 1..=truncation {
        let (p, qq, s, t) = coefficients(i, truncation);
        let ci = Trig::cos(Freq::of(theta(), i));
        let si = Trig::sin(Freq::of(theta(), i));
        let (up, down) = match form {
            Form::Mutant(Mutant::SwapIPlusMinus) => (i - 1, i + 1),
            _ => (i + 1, i - 1),
        };
        let first_t = if form == Form::Mutant(Mutant::FirstBracketTSign) {
            -&t
        } else {
            t.clone()
        };
        let third = if form == Form::Mutant(Mutant::ThirdBracketSign) {
            &p - &t
        } else {
            &t - &p
        };
        let fourth = if form == Form::Mutant(Mutant::FourthBracketSign) {
            &p + &t
        } else {
            -&(&p + &t)
        };
        let c = |m: i64| Trig::cos(freq(0, m));
        let sn = |m: i64| Trig::sin(freq(0, m));
        let b1 = &ci.scale(&(&p - &first_t)) + &si.scale(&(&qq + &s));
        let b2 = &ci.scale(&(&p + &t)) + &si.scale(&(&qq - &s));
        let b3 = &si.scale(&third) + &ci.scale(&(&qq + &s));
        let b4 = &ci.scale(&(&qq - &s)) + &si.scale(&fourth);
        let term =
            &(&(&b1 * &c(up)) + &(&b2 * &c(down))) + &(&(&b3 * &sn(up)) + &(&b4 * &sn(down)));
        out += &term.scale(&half);
    }
    out
}
