//! §3: the structure of Eq. (8) that the state-space form (12) relies on:
//! `M` symmetric positive definite, `G` skew-symmetric, `K_b` and `K_Omega`
//! symmetric, for any layout.
//!
//! Reference: each matrix's transpose (negated for `G`) and a Cholesky
//! factorization of `M`, which succeeds only for a positive definite
//! matrix. Candidate: the closed-form matrices.

use crate::claim::*;
use crate::system::strategy::arb_system;
use crate::system::{Linear, System};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        GSymmetric = "g-symmetric": "G symmetric rather than skew-symmetric",
    }
}

static META: Meta = Meta {
    id: "s3-matrix-structure",
    title: "M symmetric positive definite, G skew, K symmetric",
    source: Source {
        equation: "Eqs. (8), (12)",
        section: "§3",
    },
    statement: r"\mathbf{M} = \mathbf{M}^T \succ 0,\ \mathbf{G} = -\mathbf{G}^T,\ \mathbf{K}_b = \mathbf{K}_b^T,\ \mathbf{K}_\Omega = \mathbf{K}_\Omega^T",
    printed: r"\mathbf{A} = \begin{pmatrix} \mathbf{M} & \mathbf{0} \\ \text{symmetric} & \mathbf{K}_b - \Omega^2\mathbf{K}_\Omega \end{pmatrix}, \quad \mathbf{B} = \begin{pmatrix} \mathbf{\Omega G} & \mathbf{K}_b - \Omega^2 \mathbf{K}_\Omega \\ \text{skew-symmetric} & \mathbf{0} \end{pmatrix} \quad (12b, c)",
    correction: None,
    reference: "the transposes (G negated), and whether a Cholesky factorization of M exists (1) or not (0)",
    candidate: "the closed-form matrices, and 1 for 'M is positive definite'",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<System> {
    arb_system().boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let l = Linear::of(system);
    let mut values: Vec<f64> = l.M.transpose().iter().copied().collect();
    values.extend((-l.G.transpose()).iter());
    values.extend(l.K_b.transpose().iter());
    values.extend(l.K_Omega.transpose().iter());
    values.push(if l.M.clone().cholesky().is_some() {
        1.0
    } else {
        0.0
    });
    let scale = values.iter().map(|v| v.abs()).sum();
    Ok(Reference { values, scale })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let l = Linear::of(system);
    let mut values: Vec<f64> = l.M.iter().copied().collect();
    // claimed value of -G^T entry by entry: G itself if skew, -G if symmetric
    let g = if matches!(form, Form::Mutant(_)) {
        -&l.G
    } else {
        l.G.clone()
    };
    values.extend(g.iter());
    values.extend(l.K_b.iter());
    values.extend(l.K_Omega.iter());
    values.push(1.0);
    let scale = values.iter().map(|v| v.abs()).sum();
    Ok(Candidate::all(values, scale))
}

fn tolerance(system: &System) -> Tolerance {
    Tolerance::roundoff(16 * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let n = system.dof();
    match index / (n * n) {
        0 => "M".to_string(),
        1 => "G".to_string(),
        2 => "K_b".to_string(),
        3 => "K_Omega".to_string(),
        _ => "M positive definite".to_string(),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<System, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
