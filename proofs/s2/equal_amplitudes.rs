//! §2, the sentence after Eqs. (4)-(5) that the two components of the net
//! force have equal amplitudes at each order: the amplitudes of the
//! directly summed `F_x` and `F_y`, order by order.

use super::common::sentence_cases;
use super::common::{Branch, branch, load_tolerance, net_loads};
use crate::claim::*;
use crate::system::strategy::LoadCase;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        PairEqual = "pair-equal": "the amplitude of F_x at jN - 1 equal to that of F_y at jN + 1",
    }
}

static META: Meta = Meta {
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
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<LoadCase> {
    sentence_cases()
}

fn counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(2, &[('p', 1, 1.0)]))
}

fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    Ok(Reference {
        values: (1..=net.fx.max_order())
            .map(|n| net.fx.amplitude(n))
            .collect(),
        scale: net.force_scale,
    })
}

fn candidate(case: &LoadCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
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

fn declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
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

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(_: &LoadCase, index: usize) -> String {
    format!("amplitude at order {}", index + 1)
}

/// Catalogue entry: equal amplitudes.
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
