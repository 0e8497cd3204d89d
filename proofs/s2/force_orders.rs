//! §2, the sentence after Eqs. (4)-(5) on the orders of the net force:
//! "only the harmonics of order jN +- 1". The amplitude of each order of
//! the directly summed force against the orders the sentence lists.

use super::common::{Branch, branch, load_tolerance, net_loads};
use super::common::{amplitudes, j_min_plus, sentence_cases};
use crate::claim::*;
use crate::system::strategy::LoadCase;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TorqueOrders = "torque-orders": "the orders jN (those of the torque) in place of jN +- 1",
        FirstHarmonicOnly = "first-harmonic-only": "only the orders N - 1, N + 1 (and 1): the harmonics j >= 2 forgotten",
    }
}

static META: Meta = Meta {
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
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<LoadCase> {
    sentence_cases()
}

fn counterexample() -> Option<LoadCase> {
    Some(LoadCase::sparse(4, &[('q', 1, 2.0)]))
}

fn reference(case: &LoadCase) -> Result<Reference, Undecided> {
    let net = net_loads(case)?;
    Ok(Reference {
        values: amplitudes(&net),
        scale: net.force_scale,
    })
}

fn candidate(case: &LoadCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let l = &case.loads;
    let big_n = l.n as usize;
    let values = (0..=l.truncation() + 1)
        .flat_map(|n| {
            let listed = match form {
                Form::Mutant(Mutant::TorqueOrders) => n % big_n == 0,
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

fn declared(case: &LoadCase) -> Result<Declared<f64>, Undecided> {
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

fn tolerance(case: &LoadCase) -> Tolerance {
    load_tolerance(case)
}

fn component(_: &LoadCase, index: usize) -> String {
    let axis = if index.is_multiple_of(2) {
        "F_x"
    } else {
        "F_y"
    };
    format!("amplitude of {axis} at order {}", index / 2)
}

/// Catalogue entry: the orders of the net force.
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
