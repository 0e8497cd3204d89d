//! §2, the sentences after Eqs. (4)-(5): which orders the net force has,
//! that its two components have equal amplitudes, and how their phases are
//! related.
//!
//! All three compare quantities of the directly summed force (projected on
//! each order) with what the sentence says about them. Phases are read as
//! the book's conventions fix them: writing each component of order `n` as
//! `Re(X e^{i n Omega t})`, "`F_x` is `phi` relative to `F_y`" means
//! `X_x = e^{i phi} X_y`.

use super::common::{Branch, branch, load_tolerance, net_loads};
use crate::claim::*;
use crate::system::NetLoads;
use crate::system::strategy::{LoadCase, arb_load_case};
use num_complex::Complex64;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum OrdersMutant {
        TorqueOrders = "torque-orders": "the orders jN (those of the torque) in place of jN +- 1",
        FirstHarmonicOnly = "first-harmonic-only": "only the orders N - 1, N + 1 (and 1): the harmonics j >= 2 forgotten",
    }
}

static ORDERS_META: Meta = Meta {
    id: "s2-force-orders",
    title: "the net force has only the orders jN +- 1",
    source: Source {
        equation: "Eqs. (4)-(5)",
        section: "§2",
    },
    statement: r"\text{the harmonic of order } n \text{ of } (F_x, F_y) \text{ vanishes unless } n = jN \pm 1",
    printed: r"The frequencies of the periodic excitation forces $F_x$ and $F_y$ are $(jN - 1)\Omega$ and $(jN + 1)\Omega$ for $j = 1, 2, \dots, \infty$.",
    correction: Some(Correction {
        latex: r"n \in \{jN - 1 : j \ge 1\} \cup \{jN + 1 : j \ge 0\} \text{ (order 1 always; order 0 for } N = 1)",
        why: "Order 1 = 0 N + 1 is missing from the printed list: the first harmonic of the substructure loads, a steady force in the fixed frame, reaches the rotor at order 1 for every N (see eq04).",
        kind: ErratumKind::Error,
        difference: r"\text{for } N \ge 3\text{, at order 1 only: } |F_{x,1}| = |F_{y,1}| = \frac{N}{2}\sqrt{(P_1+T_1)^2 + (Q_1-S_1)^2} \text{ where the printed list implies 0; no other order differs}",
    }),
    reference: "amplitude of each order of the directly summed F_x and F_y",
    candidate: "zero at every order outside the stated list",
    mutations: OrdersMutant::LIST,
};

crate::mutations! {
    /// The declared mutations.
    pub enum AmplitudesMutant {
        PairEqual = "pair-equal": "the amplitude of F_x at jN - 1 equal to that of F_y at jN + 1",
    }
}

static AMPLITUDES_META: Meta = Meta {
    id: "s2-equal-amplitudes",
    title: "F_x and F_y have equal amplitudes",
    source: Source {
        equation: "Eqs. (4)-(5)",
        section: "§2",
    },
    statement: r"|F_{x,n}| = |F_{y,n}| \text{ at every order } n \ge 1",
    printed: r"According to Eqs. (4) and (5), the forces $F_x$ and $F_y$ have equal amplitudes.",
    correction: Some(Correction {
        latex: r"|F_{x,n}| = |F_{y,n}| \text{ at every order } n \ge 1 \text{ reached by only one of } jN-1 \ (j\ge1),\ jN+1 \ (j\ge0) \text{: every order when } N \ge 3",
        why: "Term by term the amplitudes are equal, since each order carries a circular whirl. For N = 1 and N = 2 the orders jN - 1 and j'N + 1 coincide (for N = 2, 2(j+1) - 1 = 2j + 1): a forward and a backward whirl share one frequency, their sum is an ellipse, and F_x and F_y no longer have equal amplitudes.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"|F_{x,n}| - |F_{y,n}| = N\left(\sqrt{P_n^2 + Q_n^2} - \sqrt{S_n^2 + T_n^2}\right) \text{ at the orders both branches reach (every } n \ge 1 \text{ for } N = 1\text{, odd } n \text{ for } N = 2\text{), and 0 elsewhere}",
    }),
    reference: "amplitude of each order of the directly summed F_x",
    candidate: "amplitude of the same order of the directly summed F_y",
    mutations: AmplitudesMutant::LIST,
};

crate::mutations! {
    /// The declared mutations.
    pub enum PhaseMutant {
        InPhase = "in-phase": "phi = 0 on both branches",
        SameSign = "same-sign": "phi = +90 degrees on both branches",
    }
}

static PHASE_META: Meta = Meta {
    id: "s2-force-phase",
    title: "phase of F_x relative to F_y",
    source: Source {
        equation: "Eqs. (4)-(5)",
        section: "§2",
    },
    statement: r"X_{x,n} = e^{i\varphi_n} X_{y,n}, \quad \varphi_n = +90^\circ \text{ at } n = jN-1,\ -90^\circ \text{ at } n = jN+1",
    printed: r"The first two terms of $F_x$ corresponding to frequency $(jN - 1)\Omega$ are $-90^\circ$ out-of-phase relative to the first two terms of $F_y$; the last two terms of $F_x$ corresponding to frequency $(jN + 1)\Omega$ are $90^\circ$ out-of-phase relative to the last two terms of $F_y$.",
    correction: Some(Correction {
        latex: r"X_{x,n} = +i\,X_{y,n} \ (n = jN - 1,\ j \ge 1), \qquad X_{x,n} = -i\,X_{y,n} \ (n = jN + 1,\ j \ge 0)",
        why: "Under the one reading the workbench uses (X is phi relative to Y when X = e^{i phi} Y), F_x leads F_y by 90 degrees at jN - 1 (a forward whirl, F_x + i F_y proportional to e^{+i n Omega t}) and lags it by 90 degrees at jN + 1 (a backward whirl). The paper's signs hold under the opposite reading, 'phi relative to' as a lag. Orders shared by both branches (N <= 2) carry no single phase and are left out.",
        kind: ErratumKind::Convention,
        difference: r"\text{every printed phase has the opposite sign: truth minus printed} = -2 \times \text{printed at each order one branch reaches; and for } N \le 2 \text{ at order 1, which the printed range gives to the } jN - 1 \text{ branch alone, both whirls are present: } X_{x,1} - \text{printed} = N[(P_1 - T_1) - i(Q_1 + S_1)]",
    }),
    reference: "complex amplitude X_x of each order of the directly summed F_x",
    candidate: "e^{i phi} times the complex amplitude X_y of the directly summed F_y",
    mutations: PhaseMutant::LIST,
};

fn cases() -> BoxedStrategy<LoadCase> {
    arb_load_case().boxed()
}

/// The corrected range of the `+` branch starts at `j = 0`.
fn j_min_plus<M: PartialEq>(form: Form<M>) -> u64 {
    if form == Form::Printed { 1 } else { 0 }
}

fn amplitudes(net: &NetLoads) -> Vec<f64> {
    (0..=net.fx.max_order())
        .flat_map(|n| [net.fx.amplitude(n), net.fy.amplitude(n)])
        .collect()
}

fn force_orders_cases() -> BoxedStrategy<LoadCase> {
    cases()
}

fn force_orders_counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(4, &[('q', 1, 2.0)]))
}

fn force_orders_reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    Ok(Reference {
        values: amplitudes(&net),
        scale: net.force_scale,
    })
}

fn force_orders_candidate(
    case: &LoadCase,
    form: Form<OrdersMutant>,
) -> Result<Candidate, Undecided> {
    let l = &case.loads;
    let big_n = l.n as usize;
    let values = (0..=l.truncation() + 1)
        .flat_map(|n| {
            let listed = match form {
                Form::Mutant(OrdersMutant::TorqueOrders) => n % big_n == 0,
                Form::Mutant(_first_harmonic_only) => n == 1 || n + 1 == big_n || n == big_n + 1,
                _ => branch(n, l.n, j_min_plus(form)) != Branch::None,
            };
            let v = if listed { None } else { Some(0.0) };
            [v, v]
        })
        .collect();
    Ok(Candidate {
        values,
        scale: l.force_scale(),
    })
}

fn force_orders_declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
    let l = &case.loads;
    let mut d = vec![0.0; 2 * (l.truncation() + 2)];
    if l.n >= 3 {
        // the j = 0 term of the jN + 1 branch, a circular whirl
        let (p1, q1, s1, t1) = l.coefficients(1);
        let amplitude = f64::from(l.n) / 2.0 * (p1 + t1).hypot(q1 - s1);
        d[2] = amplitude;
        d[3] = amplitude;
    }
    Ok(Declared::Difference(d))
}

fn force_orders_tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn force_orders_component(_: &LoadCase, index: usize) -> String {
    let axis = if index.is_multiple_of(2) {
        "F_x"
    } else {
        "F_y"
    };
    format!("amplitude of {axis} at order {}", index / 2)
}

/// Catalogue entry: the orders of the net force.
pub static ORDERS: Numeric<LoadCase, OrdersMutant> = Numeric {
    meta: &ORDERS_META,
    cases: force_orders_cases,
    counterexample: force_orders_counterexample,
    reference: force_orders_reference,
    candidate: force_orders_candidate,
    declared: Some(force_orders_declared),
    tolerance: force_orders_tolerance,
    case_budget: None,
    exact: None,
    component: Some(force_orders_component),
};

fn equal_amplitudes_cases() -> BoxedStrategy<LoadCase> {
    cases()
}

fn equal_amplitudes_counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(2, &[('p', 1, 1.0)]))
}

fn equal_amplitudes_reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    Ok(Reference {
        values: (1..=net.fx.max_order())
            .map(|n| net.fx.amplitude(n))
            .collect(),
        scale: net.force_scale,
    })
}

fn equal_amplitudes_candidate(
    case: &LoadCase,
    form: Form<AmplitudesMutant>,
) -> Result<Candidate, Undecided> {
    let net = net_loads(case)?;
    let max = net.fy.max_order();
    let values = (1..=max)
        .map(|n| {
            let b = branch(n, case.loads.n, 0);
            match form {
                Form::Printed => Some(net.fy.amplitude(n)),
                _ if b == Branch::Both => None,
                Form::Mutant(_) if b == Branch::Minus && n + 2 <= max => {
                    Some(net.fy.amplitude(n + 2))
                }
                _ => Some(net.fy.amplitude(n)),
            }
        })
        .collect();
    Ok(Candidate {
        values,
        scale: net.force_scale,
    })
}

fn equal_amplitudes_declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
    let l = &case.loads;
    let orders = net_loads(case)?.fx.max_order();
    let big_n = f64::from(l.n);
    Ok(Declared::Difference(
        (1..=orders)
            .map(|n| {
                if branch(n, l.n, 0) == Branch::Both {
                    let (p, q, s, t) = l.coefficients(n as i64);
                    big_n * (p.hypot(q) - s.hypot(t))
                } else {
                    0.0
                }
            })
            .collect(),
    ))
}

fn equal_amplitudes_tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn equal_amplitudes_component(_: &LoadCase, index: usize) -> String {
    format!("amplitude at order {}", index + 1)
}

/// Catalogue entry: equal amplitudes.
pub static EQUAL_AMPLITUDES: Numeric<LoadCase, AmplitudesMutant> = Numeric {
    meta: &AMPLITUDES_META,
    cases: equal_amplitudes_cases,
    counterexample: equal_amplitudes_counterexample,
    reference: equal_amplitudes_reference,
    candidate: equal_amplitudes_candidate,
    declared: Some(equal_amplitudes_declared),
    tolerance: equal_amplitudes_tolerance,
    case_budget: None,
    exact: None,
    component: Some(equal_amplitudes_component),
};

fn force_phase_cases() -> BoxedStrategy<LoadCase> {
    cases()
}

fn force_phase_counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(3, &[('p', 2, 1.0), ('s', 4, 0.5)]))
}

fn force_phase_reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    Ok(Reference {
        values: (1..=net.fx.max_order())
            .flat_map(|n| {
                let x = net.fx.phasor(n);
                [x.re, x.im]
            })
            .collect(),
        scale: net.force_scale,
    })
}

fn force_phase_candidate(case: &LoadCase, form: Form<PhaseMutant>) -> Result<Candidate, Undecided> {
    let net = net_loads(case)?;
    let i = Complex64::i();
    let values = (1..=net.fy.max_order())
        .flat_map(|n| {
            let y = net.fy.phasor(n);
            // e^{i phi} for phi = +-90 degrees is exactly +-i
            let rotation = match (branch(n, case.loads.n, j_min_plus(form)), form) {
                (Branch::Both | Branch::None, _) => None,
                (_, Form::Mutant(PhaseMutant::InPhase)) => Some(Complex64::new(1.0, 0.0)),
                (_, Form::Mutant(_same_sign)) => Some(i),
                (Branch::Minus, Form::Printed) => Some(-i),
                (Branch::Plus, Form::Printed) => Some(i),
                (Branch::Minus, _) => Some(i),
                (Branch::Plus, _) => Some(-i),
            };
            let v = rotation.map(|r| r * y);
            [v.map(|v| v.re), v.map(|v| v.im)]
        })
        .collect();
    Ok(Candidate {
        values,
        scale: net.force_scale,
    })
}

fn force_phase_declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
    // a sign convention: the truth is minus the printed value; and at
    // the order the printed range gives to one branch where the true
    // range reaches both (order 1 for N <= 2), both whirls are present,
    // X_x = N (P_1 - i Q_1), where the printed sentence gives
    // -i X_y = N (T_1 + i S_1)
    let l = &case.loads;
    let printed = force_phase_candidate(case, Form::Printed)?;
    let mut d: Vec<f64> = printed
        .values
        .iter()
        .map(|v| v.map_or(0.0, |v| -2.0 * v))
        .collect();
    for n in 1..=d.len() / 2 {
        if branch(n, l.n, 1) != Branch::Both && branch(n, l.n, 0) == Branch::Both {
            let (p, q, s, t) = l.coefficients(n as i64);
            let big_n = f64::from(l.n);
            d[2 * (n - 1)] = big_n * (p - t);
            d[2 * (n - 1) + 1] = -big_n * (q + s);
        }
    }
    Ok(Declared::Difference(d))
}

fn force_phase_tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn force_phase_component(_: &LoadCase, index: usize) -> String {
    let part = if index.is_multiple_of(2) { "re" } else { "im" };
    format!("{part} X_x at order {}", index / 2 + 1)
}

/// Catalogue entry: the phase sentence.
pub static PHASE: Numeric<LoadCase, PhaseMutant> = Numeric {
    meta: &PHASE_META,
    cases: force_phase_cases,
    counterexample: force_phase_counterexample,
    reference: force_phase_reference,
    candidate: force_phase_candidate,
    declared: Some(force_phase_declared),
    tolerance: force_phase_tolerance,
    case_budget: None,
    exact: None,
    component: Some(force_phase_component),
};
