//! §2, the sentence after Eqs. (4)-(5) on the phase between the two
//! components of the net force. Phases are read as the book's conventions
//! fix them: writing each component of order `n` as `Re(X e^{i n Omega t})`,
//! "`F_x` is `phi` relative to `F_y`" means `X_x = e^{i phi} X_y`.

use super::common::{Branch, branch, load_tolerance, net_loads};
use super::common::{j_min_plus, sentence_cases};
use crate::claim::*;
use crate::system::strategy::LoadCase;
use num_complex::Complex64;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        InPhase = "in-phase": "phi = 0 on both branches",
        SameSign = "same-sign": "phi = +90 degrees on both branches",
    }
}

static META: Meta = Meta {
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
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<LoadCase> {
    sentence_cases()
}

fn counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(3, &[('p', 2, 1.0), ('s', 4, 0.5)]))
}

fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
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

fn candidate(case: &LoadCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let net = net_loads(case)?;
    let i = Complex64::i();
    let values = (1..=net.fy.max_order())
        .flat_map(|n| {
            let y = net.fy.phasor(n);
            // e^{i phi} for phi = +-90 degrees is exactly +-i
            let rotation = match (branch(n, case.loads.n, j_min_plus(form)), form) {
                (Branch::Both | Branch::None, _) => None,
                (_, Form::Mutant(Mutant::InPhase)) => Some(Complex64::new(1.0, 0.0)),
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

fn declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
    // a sign convention: the truth is minus the printed value; and at
    // the order the printed range gives to one branch where the true
    // range reaches both (order 1 for N <= 2), both whirls are present,
    // X_x = N (P_1 - i Q_1), where the printed sentence gives
    // -i X_y = N (T_1 + i S_1)
    let l = &case.loads;
    let printed = candidate(case, Form::Printed)?;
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

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(_: &LoadCase, index: usize) -> String {
    let part = if index.is_multiple_of(2) { "re" } else { "im" };
    format!("{part} X_x at order {}", index / 2 + 1)
}

/// Catalogue entry: the phase sentence.
pub static CLAIM: Numeric<LoadCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
