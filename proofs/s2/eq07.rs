//! §2, Eq. (7): the net substructure torque in closed form.
//!
//! Reference: the torque about the rotor centre of every substructure's
//! reaction (cross product of its attachment point with its force vector,
//! both from geometry), summed over `k` at `M` rotor angles and projected
//! onto each order. Candidate: the printed closed form: a constant
//! `-N L S_0` and the orders `jN` only.

use super::common::{exact_closed_form, general_check, real_families, steady_family};
use super::common::{load_tolerance, net_loads, spectrum_component};
use crate::algebra::series::{Regime, Series, big_n};
use crate::algebra::{Poly, Trig};
use crate::claim::exact::ExactReport;
use crate::claim::*;
use crate::numeric::Spectrum;
use crate::system::exact::loads::{Net, coefficient, harmonic};
use crate::system::strategy::{LoadCase, arb_load_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        NoMinus = "no-minus": "the leading minus sign dropped",
        CosSinSwapped = "cos-sin-swapped": "S_jN with sin and T_jN with cos",
        SteadyWithoutN = "steady-without-N": "steady torque -L S_0 in place of -N L S_0",
        FromJZero = "from-j-zero": "the sum over j from j = 0 (an off-by-one in an index range: S_0 counted twice)",
        FromJTwo = "from-j-two": "the sum over j from j = 2 (an off-by-one in an index range: order N left out)",
    }
}

static META: Meta = Meta {
    id: "eq07",
    title: "net torque T in closed form",
    source: Source {
        equation: "Eq. (7)",
        section: "§2",
    },
    statement: r"T = -NL\{S_0 + \sum_{j\ge1}[S_{jN}\cos(jN\Omega t) + T_{jN}\sin(jN\Omega t)]\}",
    printed: r"T = -NL \left\{ S_0 + \sum_{j=1}^{\infty} \left[S_{jN} \cos(jN\Omega t) + T_{jN} \sin(jN\Omega t) \right] \right\}. \quad (7)",
    correction: None,
    reference: "sum over k of (attachment point x reaction vector), projected on each order",
    candidate: "the closed form of Eq. (7), order by order",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<LoadCase> {
    arb_load_case().boxed()
}

fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    Ok(Reference {
        values: net.torque.interleaved(),
        scale: case.loads.radius * net.force_scale,
    })
}

fn candidate(case: &LoadCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let l = &case.loads;
    let max = l.truncation() + 1;
    let nl = f64::from(l.n) * l.radius;
    let sign = if form == Form::Mutant(Mutant::NoMinus) {
        1.0
    } else {
        -1.0
    };
    let mut spectrum = Spectrum::zeros(max);
    let steady = if form == Form::Mutant(Mutant::SteadyWithoutN) {
        l.radius
    } else {
        nl
    };
    spectrum.add(0, sign * steady * l.s[0], 0.0);
    let n = l.n as usize;
    for order in (n * first_j(form) as usize..=max).step_by(n) {
        let (_, _, s, t) = l.coefficients(order as i64);
        let (a, b) = if form == Form::Mutant(Mutant::CosSinSwapped) {
            (t, s)
        } else {
            (s, t)
        };
        spectrum.add(order, sign * nl * a, sign * nl * b);
    }
    Ok(Candidate::all(
        spectrum.interleaved(),
        l.radius * l.force_scale(),
    ))
}

/// The exact check (the framework computes it once: it depends on
/// neither seed nor case count).
fn exact() -> ExactReport {
    let mut r = exact_closed_form(&META, Net::Torque, symbolic, None);
    r.general = Some(Box::new(general_check(
        &META,
        Net::Torque,
        general,
        symbolic,
        None,
    )));
    r
}

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(_: &LoadCase, index: usize) -> String {
    spectrum_component("T", index)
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
        general: true,
    }),
    component: Some(component),
};

/// Eq. (7) in exact algebra, truncated at `I = 3N + 2`.
pub fn symbolic(n: u64, form: Form<Mutant>) -> Trig {
    let truncation = 3 * n as i64 + 2;
    let l = Poly::sym("L");
    let sign = if form == Form::Mutant(Mutant::NoMinus) {
        1
    } else {
        -1
    };
    let nl = &Poly::int(sign * n as i64) * &l;
    let steady = if form == Form::Mutant(Mutant::SteadyWithoutN) {
        &Poly::int(sign) * &l
    } else {
        nl.clone()
    };
    let mut t = Trig::constant(&steady * &coefficient("S", 0, truncation));
    let n = n as i64;
    let mut order = n * first_j(form);
    while order <= truncation + 1 {
        let (s, tt) = (
            coefficient("S", order, truncation),
            coefficient("T", order, truncation),
        );
        let (a, b) = if form == Form::Mutant(Mutant::CosSinSwapped) {
            (tt, s)
        } else {
            (s, tt)
        };
        t += &harmonic(order, &(&nl * &a), &(&nl * &b));
        order += n;
    }
    t
}

/// The first `j` of the sum (1 as printed).
fn first_j(form: Form<Mutant>) -> i64 {
    match form {
        Form::Mutant(Mutant::FromJZero) => 0,
        Form::Mutant(Mutant::FromJTwo) => 2,
        _ => 1,
    }
}

/// Eq. (7) for every `N` of a regime, nothing truncated.
pub fn general(regime: Regime, form: Form<Mutant>) -> Result<Series, String> {
    let l = Poly::sym("L");
    let sign = if form == Form::Mutant(Mutant::NoMinus) {
        1
    } else {
        -1
    };
    let nl = &(&Poly::int(sign) * &Poly::var(big_n())) * &l;
    let steady = if form == Form::Mutant(Mutant::SteadyWithoutN) {
        &Poly::int(sign) * &l
    } else {
        nl.clone()
    };
    let (s, t) = (Poly::sym("S"), Poly::sym("T"));
    let (a, b) = if form == Form::Mutant(Mutant::CosSinSwapped) {
        (t, s)
    } else {
        (s, t)
    };
    let mut families = vec![steady_family("S", steady)];
    families.extend(real_families((a, b), &nl, 0, first_j(form), None, 0));
    Ok(Series::new(regime, families))
}
