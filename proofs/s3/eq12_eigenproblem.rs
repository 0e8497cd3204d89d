//! §3, Eqs. (12b)-(12c) and the sentence after them: "The associated
//! eigenvalue problem from `z = u e^{lambda t}` is `lambda A u + B u = 0`",
//! with `u_i = (lambda_i phi_i, phi_i)` and `phi_i` an eigenvector of Eq.
//! (11).
//!
//! The matrices as printed: `A` with `M` and `K_b - Omega^2 K_Omega` on its
//! diagonal blocks and "symmetric" below (so a zero block), `B` with `Omega
//! G` and `K_b - Omega^2 K_Omega` on top and "skew-symmetric" below (so
//! `-K`). With `u = (lambda phi, phi)`, `(lambda A + B) u` is `(lambda^2
//! M phi + lambda Omega G phi + K phi, -lambda K phi + lambda K phi)`: the
//! first block is Eq. (11) and the second vanishes identically. The matrices
//! hold; what eq12 finds wrong is only the arrangement of Eq. (12a), and
//! this claim checks the blocks apart from it.
//!
//! Reference: the modes of Eq. (11) from the modal solve ([`crate::modal`],
//! which never forms `A` or `B`), on which the eigenproblem's left side
//! vanishes, and zero for `A - A^T` and `B + B^T`. Candidate: `(lambda_i A +
//! B) u_i` with `A`, `B` assembled from the printed blocks (eq12's
//! assembly), and the entries of `A - A^T` and `B + B^T`. Cases: balanced
//! layouts of the modal claims whose modes the solve gives.

use super::eq12::{MatrixSlip, matrices};
use crate::claim::*;
use crate::modal::{self, C64};
use crate::system::System;
use crate::system::strategy::arb_balanced_system;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        BSymmetric = "b-symmetric": "B's lower-left block +K in place of -K (B symmetric, not skew)",
        AIdentity = "a-identity": "A's lower block the identity in place of K (the usual companion form's A with the paper's B)",
        UOrder = "u-order": "the eigenvector read as u_i = (phi_i, lambda_i phi_i), the order of the printed state z = (q, q')",
    }
}

static META: Meta = Meta {
    id: "eq12-eigenproblem",
    title: "the state-space matrices and their eigenproblem",
    source: Source {
        equation: "Eqs. (12b), (12c)",
        section: "§3",
    },
    statement: r"\lambda_i\mathbf A\mathbf u_i + \mathbf B\mathbf u_i = \mathbf 0,\ \mathbf u_i = (\lambda_i\phi_i, \phi_i)^T \text{ for every mode of Eq. (11), with } \mathbf A = \mathbf A^T,\ \mathbf B = -\mathbf B^T \text{ as Eqs. (12b)-(12c) print them}",
    printed: r"\mathbf{A} = \begin{pmatrix} \mathbf{M} & \mathbf{0}_{(N_a+3) \times (N_a+3)} \\ \text{symmetric} & \mathbf{K}_b - \Omega^2\mathbf{K}_\Omega \end{pmatrix}, \quad (12b) \qquad \mathbf{B} = \begin{pmatrix} \mathbf{\Omega G} & \mathbf{K}_b - \Omega^2 \mathbf{K}_\Omega \\ \text{skew-symmetric} & \mathbf{0}_{(N_a+3) \times (N_a+3)} \end{pmatrix} \quad (12c) \qquad \text{The associated eigenvalue problem from } \mathbf{z} = \mathbf{u}e^{\lambda t} \text{ is } \lambda \mathbf{A} \mathbf{u} + \mathbf{B} \mathbf{u} = \mathbf{0}.",
    correction: None,
    reference: "the modes of Eq. (11) from the modal solve (which forms neither A nor B), on which the eigenproblem's left side vanishes; zero for A - A^T and B + B^T",
    candidate: "(lambda_i A + B) u_i with u_i = (lambda_i phi_i, phi_i) and A, B assembled from the printed blocks of Eqs. (12b)-(12c); the entries of A - A^T and B + B^T",
    mutations: Mutant::LIST,
};

fn sum_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().map(|x| x.abs()).sum()
}

fn cases() -> BoxedStrategy<System> {
    arb_balanced_system()
        .prop_filter("the modal solve gives the modes", |s| modal::of(s).is_ok())
        .boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let modes = modal::of(system)?;
    let n = system.dof();
    let (a, b) = matrices(system, None);
    let (sa, sb) = (sum_abs(&a), sum_abs(&b));
    let scale = modes
        .modes
        .iter()
        .map(|m| (m.lambda.norm() * sa + sb) * (1.0 + m.lambda.norm()))
        .sum::<f64>();
    let count = modes.modes.len() * 4 * n + 2 * (2 * n) * (2 * n);
    Ok(Reference {
        values: vec![0.0; count],
        scale,
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let modes = modal::of(system)?;
    let n = system.dof();
    let slip = match form {
        Form::Mutant(Mutant::BSymmetric) => Some(MatrixSlip::BSymmetric),
        Form::Mutant(Mutant::AIdentity) => Some(MatrixSlip::AIdentity),
        Form::Mutant(Mutant::UOrder) | Form::Printed | Form::Corrected => None,
    };
    let (a, b) = matrices(system, slip);
    let c = |m: &DMatrix<f64>| m.map(|v| C64::new(v, 0.0));
    let (ac, bc) = (c(&a), c(&b));
    let mut values = Vec::new();
    let mut scale = 0.0;
    for m in &modes.modes {
        // unit shapes, so that every mode weighs alike
        let phi = &m.shape / C64::new(m.shape.norm(), 0.0);
        let (top, bottom) = if form == Form::Mutant(Mutant::UOrder) {
            (phi.clone(), &phi * m.lambda)
        } else {
            (&phi * m.lambda, phi.clone())
        };
        let u = DVector::from_iterator(2 * n, top.iter().chain(bottom.iter()).copied());
        let left = &ac * &u * m.lambda + &bc * &u;
        scale += (m.lambda.norm() * sum_abs(&a) + sum_abs(&b)) * (1.0 + m.lambda.norm());
        values.extend(left.iter().flat_map(|v| [Some(v.re), Some(v.im)]));
    }
    values.extend((&a - a.transpose()).iter().map(|v| Some(*v)));
    values.extend((&b + b.transpose()).iter().map(|v| Some(*v)));
    Ok(Candidate { values, scale })
}

fn tolerance(system: &System) -> Tolerance {
    // as eq11: the modes solve Eq. (11) to the round-off of the solve
    Tolerance::roundoff(64 * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let n = system.dof();
    let per_mode = 4 * n;
    match modal::of(system) {
        Ok(modes) if index < modes.modes.len() * per_mode => {
            let (mode, k) = (index / per_mode, index % per_mode);
            format!(
                "{} of row {} of (lambda A + B) u for mode {mode}",
                ["Re", "Im"][k % 2],
                k / 2
            )
        }
        _ => "an entry of A - A^T or B + B^T".into(),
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
