//! §2, Eq. (6): the net substructure torque, expanded.
//!
//! Term by term, per harmonic `i`: `-L sum_k` of the `i`-th terms of
//! Eq. (2b) against the last line of Eq. (6) (cyclic sums by direct
//! summation), on the cyclic grid and at a free angle (where the bracket
//! multiplying the sine sum is seen too), and in total against
//! `-L sum_k R_2k`. The sign of the first line is checked against Eq. (1)
//! by virtual work in `s2-r2-sign`.

use super::common::load_tolerance;
use crate::algebra::derivation::Certificate;
use crate::algebra::{Freq, Poly, Trig};
use crate::claim::exact::{self, Derived, ExactReport};
use crate::claim::*;
use crate::numeric::cyclic::{direct_cyclic_sums, reduced_cos_sin};
use crate::system::exact::loads::{coefficients, freq, loads, psi, theta};
use crate::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        SineBracketSign = "sine-bracket-sign": "[T_i cos + S_i sin] in place of [T_i cos - S_i sin]",
        CosineBracketSwapped = "cosine-bracket-swapped": "[S_i sin + T_i cos] in place of [S_i cos + T_i sin]",
        NoMinus = "no-minus": "the leading minus sign dropped",
    }
}

static META: Meta = Meta {
    id: "eq06",
    title: "expansion of the net torque T",
    source: Source {
        equation: "Eq. (6)",
        section: "§2",
    },
    statement: r"-L\sum_k R_{2k} = -\{NLS_0 + L\sum_i [S_i\cos i\Omega t + T_i \sin i\Omega t]\textstyle\sum_k\cos i\psi_k + L\sum_i[T_i\cos i\Omega t - S_i\sin i\Omega t]\sum_k \sin i\psi_k\}",
    printed: r"T = -L \sum_{k=1}^N R_{2k} = - \left\{ NLS_0 + L \sum_{k=1}^N \sum_{i=1}^{\infty} S_i \cos[i(\Omega t + \psi_k)] + L \sum_{k=1}^N \sum_{i=1}^{\infty} T_i \sin[i(\Omega t + \psi_k)] \right\} = - \left\{ NLS_0 + L \sum_{i=1}^{\infty} [S_i \cos(i\Omega t) + T_i \sin(i\Omega t)] \sum_{k=1}^N \cos(i\psi_k) + L \sum_{i=1}^{\infty} [T_i \cos(i\Omega t) - S_i \sin(i\Omega t)] \sum_{k=1}^N \sin(i\psi_k) \right\} \quad (6)",
    correction: None,
    reference: "-L sum_k of the terms of Eq. (2b) (per harmonic, and at a free angle), and -L sum_k R_2k",
    candidate: "the last line of Eq. (6), cyclic sums by direct summation",
    mutations: Mutant::LIST,
};

fn last_line_term(
    case: &LoadCase,
    i: usize,
    form: Form<Mutant>,
    c: &dyn Fn(i64) -> f64,
    s: &dyn Fn(i64) -> f64,
) -> f64 {
    let (_, _, ss, t) = case.loads.coefficients(i as i64);
    let (si, ci) = ((i as f64) * case.theta).sin_cos();
    let first = match form {
        Form::Mutant(Mutant::CosineBracketSwapped) => ss * si + t * ci,
        _ => ss * ci + t * si,
    };
    let second = match form {
        Form::Mutant(Mutant::SineBracketSign) => t * ci + ss * si,
        _ => t * ci - ss * si,
    };
    let sign = if form == Form::Mutant(Mutant::NoMinus) {
        1.0
    } else {
        -1.0
    };
    sign * case.loads.radius * (first * c(i as i64) + second * s(i as i64))
}

fn cases() -> BoxedStrategy<LoadCase> {
    arb_load_case().boxed()
}

/// Components: `[cyclic term i = 1..=I, free-angle term i = 1..=I,
/// total]`.
fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let l = &case.loads;
    let n = u64::from(l.n);
    let order = l.truncation();
    let term = |i: usize, (ca, sa): (f64, f64)| {
        let (_, _, s, t) = l.coefficients(i as i64);
        -l.radius * (s * ca + t * sa)
    };
    let mut cyclic = vec![0.0; order];
    let mut total = 0.0;
    for k in 1..=l.n {
        for (slot, i) in cyclic.iter_mut().zip(1..=order) {
            let (cr, sr) = reduced_cos_sin((i as i128) * i128::from(k - 1), n);
            let (st, ct) = ((i as f64) * case.theta).sin_cos();
            *slot += term(i, (ct * cr - st * sr, st * cr + ct * sr));
        }
        total += -l.radius * l.load(case.theta + l.psi(k)).1;
    }
    let mut values = cyclic;
    values.extend((1..=order).map(|i| {
        let (sa, ca) = ((i as f64) * (case.theta + case.psi_free)).sin_cos();
        term(i, (ca, sa))
    }));
    values.push(total);
    Ok(Reference {
        values,
        scale: l.radius * l.force_scale(),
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
    let cyclic: Vec<f64> = (1..=order)
        .map(|i| last_line_term(case, i, form, &cyc_c, &cyc_s))
        .collect();
    let sign = if form == Form::Mutant(Mutant::NoMinus) {
        1.0
    } else {
        -1.0
    };
    let total = sign * f64::from(l.n) * l.radius * l.s[0] + cyclic.iter().sum::<f64>();
    let mut values = cyclic;
    values.extend((1..=order).map(|i| last_line_term(case, i, form, &free_c, &free_s)));
    values.push(total);
    Ok(Candidate::all(values, l.radius * l.force_scale()))
}

/// The exact check (the framework computes it once: it depends on
/// neither seed nor case count).
fn exact() -> ExactReport {
    let instances: Vec<u64> = (1..=32).collect();
    exact::judge(
        &META,
        "-L R_2k of Eq. (2) expanded exactly against the last line of Eq. (6) at a free angle psi, and both summed over k by the cyclic-sum rule; N = 1..=32, I = 3N + 2",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let truncation = 3 * n as i64 + 2;
            let (_, r2) = loads(truncation);
            let per_k = r2.scale(&Poly::sym("L")).scale(&Poly::int(-1));
            let mut derivation = crate::algebra::derivation::Derivation::new("eq06");
            if record {
                derivation.certified(
                    format!("-L R_2k, I = {truncation} ({} terms)", per_k.len()),
                    crate::algebra::derivation::abbreviate(&per_k.latex()),
                    vec![
                        Certificate::Given(vec![r2.clone()]),
                        Certificate::Products {
                            took: vec![(r2.clone(), Trig::constant(-&Poly::sym("L")))],
                            gave: per_k.clone(),
                        },
                    ],
                );
            }
            let total = crate::system::exact::loads::cyclic_sum_recorded(
                &per_k,
                n,
                &mut derivation,
                record,
            );
            Ok(Derived {
                parts: vec![per_k, total],
                derivation,
            })
        },
        |&n, form| {
            let per_k = last_line_symbolic(3 * n as i64 + 2, form);
            let (total, _) = per_k.cyclic_sum(psi(), n);
            Ok(vec![Some(per_k), Some(total)])
        },
        exact::undeclared,
    )
}

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(case: &LoadCase, index: usize) -> String {
    let order = case.loads.truncation();
    match index {
        i if i < order => format!("harmonic i = {}, cyclic angles", i + 1),
        i if i < 2 * order => format!("harmonic i = {}, free angle", i + 1 - order),
        _ => "T in total".to_string(),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<LoadCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: None,
    exact: Some(Exact {
        check: exact,
        general: false,
    }),
    component: Some(component),
};

/// The last line of Eq. (6) for one substructure at a free angle `psi`
/// (the constant `N L S_0` as `L S_0` per substructure), in exact algebra.
pub fn last_line_symbolic(truncation: i64, form: Form<Mutant>) -> Trig {
    let l = Poly::sym("L");
    let sign = Poly::int(if form == Form::Mutant(Mutant::NoMinus) {
        1
    } else {
        -1
    });
    let mut inner = Trig::constant(&l * &coefficients(0, truncation).2);
    for i in 1..=truncation {
        let (_, _, s, t) = coefficients(i, truncation);
        let ci = Trig::cos(Freq::of(theta(), i));
        let si = Trig::sin(Freq::of(theta(), i));
        let first = match form {
            Form::Mutant(Mutant::CosineBracketSwapped) => &si.scale(&s) + &ci.scale(&t),
            _ => &ci.scale(&s) + &si.scale(&t),
        };
        let second = match form {
            Form::Mutant(Mutant::SineBracketSign) => &ci.scale(&t) + &si.scale(&s),
            _ => &ci.scale(&t) - &si.scale(&s),
        };
        let term = &(&first * &Trig::cos(freq(0, i))) + &(&second * &Trig::sin(freq(0, i)));
        inner += &term.scale(&l);
    }
    inner.scale(&sign)
}
