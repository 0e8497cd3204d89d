//! §3, Eq. (12): the first-order (state-space) form of Eq. (8) that the
//! modal analysis uses.
//!
//! Reference: Eq. (8)'s left side `M q'' + Omega G q' + K q` from the
//! closed-form matrices, and zero for the second block row, at random
//! `(q, q', q'')` on random layouts. Candidate: `A`, `B` assembled as
//! Eqs. (12b)-(12c) print them, multiplied as Eq. (12a) prints
//! (`A z + B z'` with `z = (q, q')`), with the symmetry of `A` and the
//! skew-symmetry of `B` as further components. As printed the first row is
//! `M q + Omega G q' + K q''`: masses and stiffnesses change places. The
//! form consistent with the paper's own eigenproblem `lambda A u + B u = 0`
//! and `u_i = (lambda_i phi_i, phi_i)` is `A z' + B z` with `z = (q', q)`:
//! that is the correction, with the difference declared in closed form.

use crate::claim::*;
use crate::system::System;
use crate::system::linear::Linear;
use crate::system::strategy::{arb_magnitude, arb_system};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        StateOrder = "state-order": "A z' + B z with the printed state z = (q, q') (the eigenvector read as (phi, lambda phi))",
        BSymmetric = "b-symmetric": "B's lower-left block +K in place of -K (B symmetric, not skew)",
        AIdentity = "a-identity": "A's lower block the identity in place of K, with B as printed (the usual companion form's A with the paper's B)",
    }
}

static META: Meta = Meta {
    id: "eq12",
    title: "the state-space form of Eq. (8)",
    source: Source {
        equation: "Eq. (12)",
        section: "§3",
    },
    statement: r"\mathbf{A}\dot{\mathbf{z}} + \mathbf{B}\mathbf{z} = (\mathbf{F}, \mathbf{0})^T,\ \mathbf{z} = (\dot{\mathbf{q}}, \mathbf{q})^T \text{ with } \mathbf{A} = \mathrm{diag}(\mathbf{M}, \mathbf{K}) \text{ symmetric and } \mathbf{B} = \begin{pmatrix} \Omega\mathbf{G} & \mathbf{K} \\ -\mathbf{K} & \mathbf{0}\end{pmatrix} \text{ skew-symmetric is Eq. (8)}",
    printed: r"\mathbf{A}\mathbf{z} + \mathbf{B}\dot{\mathbf{z}} = \left(\mathbf{F} \quad \mathbf{0}_{1 \times (N_a+3)} \right)^T, \quad \mathbf{z} = (\mathbf{q} \quad \dot{\mathbf{q}})^T, \quad (12a) \qquad \mathbf{A} = \begin{pmatrix} \mathbf{M} & \mathbf{0} \\ \text{symmetric} & \mathbf{K}_b - \Omega^2\mathbf{K}_\Omega \end{pmatrix}, \quad (12b) \qquad \mathbf{B} = \begin{pmatrix} \mathbf{\Omega G} & \mathbf{K}_b - \Omega^2 \mathbf{K}_\Omega \\ \text{skew-symmetric} & \mathbf{0} \end{pmatrix} \quad (12c)",
    correction: Some(Correction {
        latex: r"\mathbf{A}\dot{\mathbf{z}} + \mathbf{B}\mathbf{z} = (\mathbf{F}, \mathbf{0})^T, \quad \mathbf{z} = (\dot{\mathbf{q}}, \mathbf{q})^T \text{ (Eqs. (12b), (12c) as printed)}",
        why: "Multiplied out as printed, A z + B z' with z = (q, q') gives M q + Omega G q' + K q'' in the first block row: the mass and the stiffness change places, which is not Eq. (8) for any layout with M != K. The paper's own eigenproblem, lambda A u + B u = 0 from z = u e^{lambda t}, and its eigenvectors u_i = (lambda_i phi_i, phi_i) fit only A z' + B z with z = (q', q); with that reading the first row is Eq. (8) and the second, K q' - K q' = 0, holds identically. A and B are as printed.",
        kind: ErratumKind::Typo,
        difference: r"(\mathbf{M} - \mathbf{K})(\ddot{\mathbf{q}} - \mathbf{q}) \text{ in the first block row (Eq. (8) minus the printed product); nothing in the second row or in the symmetries}",
    }),
    reference: "Eq. (8)'s left side M q'' + Omega G q' + K q from the closed-form matrices, and zero for the second block row; zero for A - A^T and B + B^T",
    candidate: "A and B assembled as Eqs. (12b)-(12c), multiplied as Eq. (12a) prints (or as corrected); the entries of A - A^T and B + B^T",
    mutations: Mutant::LIST,
};

/// A layout and a random state `(q, q', q'')`.
#[derive(Clone, Debug, Serialize)]
pub struct StateCase {
    /// The layout.
    pub system: System,
    /// `q`.
    pub q: Vec<f64>,
    /// `q'`.
    pub qd: Vec<f64>,
    /// `q''`.
    pub qdd: Vec<f64>,
}

fn arb_state_case() -> impl Strategy<Value = StateCase> {
    arb_system().prop_flat_map(|system| {
        let n = system.dof();
        let v = move || prop::collection::vec((-1.0f64..1.0, arb_magnitude(-2.0, 2.0)), n);
        (Just(system), v(), v(), v()).prop_map(|(system, q, qd, qdd)| {
            let scaled = |v: Vec<(f64, f64)>| v.into_iter().map(|(a, m)| a * m).collect();
            StateCase {
                system,
                q: scaled(q),
                qd: scaled(qd),
                qdd: scaled(qdd),
            }
        })
    })
}

/// The blocks of Eqs. (12b)-(12c) as printed (or mutated).
/// A slip in the matrices of Eq. (12), shared with eq12 (each claim maps
/// its own mutations onto it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixSlip {
    /// B's lower-left block `+K` in place of `-K`.
    BSymmetric,
    /// A's lower block the identity in place of `K`.
    AIdentity,
}

/// The matrices `A`, `B` of Eq. (12), with a slip if any.
pub fn matrices(system: &System, slip: Option<MatrixSlip>) -> (DMatrix<f64>, DMatrix<f64>) {
    let lin = Linear::of(system);
    let omega = system.rotor.speed;
    let n = system.dof();
    let k = lin.stiffness(omega);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    let mut b = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(&lin.M);
    let lower = if slip == Some(MatrixSlip::AIdentity) {
        DMatrix::identity(n, n)
    } else {
        k.clone()
    };
    a.view_mut((n, n), (n, n)).copy_from(&lower);
    b.view_mut((0, 0), (n, n)).copy_from(&(&lin.G * omega));
    b.view_mut((0, n), (n, n)).copy_from(&k);
    let skew = if slip == Some(MatrixSlip::BSymmetric) {
        k.clone()
    } else {
        -&k
    };
    b.view_mut((n, 0), (n, n)).copy_from(&skew);
    (a, b)
}

fn stacked(a: &[f64], b: &[f64]) -> DVector<f64> {
    DVector::from_iterator(a.len() + b.len(), a.iter().chain(b).copied())
}

fn sum_abs(m: &DMatrix<f64>, v: &DVector<f64>) -> f64 {
    m.iter().map(|x| x.abs()).sum::<f64>() * v.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

fn cases() -> BoxedStrategy<StateCase> {
    arb_state_case().boxed()
}

fn counterexample() -> Option<StateCase> {
    // one group of three at twice the bearing critical speed, unit
    // rates: any layout with M != K shows the swap
    let system = crate::system::SystemBuilder::new(2.0, 0.5, 400.0, 28.0)
        .group(3, 0.05, 0.3, 2.0, 0.0)
        .build()
        .ok()?;
    let n = system.dof();
    Some(StateCase {
        system,
        q: vec![1.0; n],
        qd: vec![0.5; n],
        qdd: vec![-2.0; n],
    })
}

fn reference(c: &StateCase) -> Result<Reference, Undecided> {
    let lin = Linear::of(&c.system);
    let omega = c.system.rotor.speed;
    let n = c.system.dof();
    let (q, qd, qdd) = (
        DVector::from_column_slice(&c.q),
        DVector::from_column_slice(&c.qd),
        DVector::from_column_slice(&c.qdd),
    );
    let k = lin.stiffness(omega);
    let g = &lin.G * omega;
    let row = &lin.M * &qdd + &g * &qd + &k * &q;
    let mut values: Vec<f64> = row.iter().copied().collect();
    values.extend(std::iter::repeat_n(0.0, n));
    // A - A^T and B + B^T vanish
    values.extend(std::iter::repeat_n(0.0, 2 * (2 * n) * (2 * n)));
    let scale = sum_abs(&lin.M, &qdd) + sum_abs(&g, &qd) + sum_abs(&k, &q);
    Ok(Reference { values, scale })
}

fn candidate(c: &StateCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let slip = match form {
        Form::Mutant(Mutant::BSymmetric) => Some(MatrixSlip::BSymmetric),
        Form::Mutant(Mutant::AIdentity) => Some(MatrixSlip::AIdentity),
        Form::Mutant(Mutant::StateOrder) | Form::Printed | Form::Corrected => None,
    };
    let (a, b) = matrices(&c.system, slip);
    // the state and its rate, as each form reads them
    let (z, zd) = match form {
        Form::Printed | Form::Mutant(Mutant::StateOrder) => {
            (stacked(&c.q, &c.qd), stacked(&c.qd, &c.qdd))
        }
        _ => (stacked(&c.qd, &c.q), stacked(&c.qdd, &c.qd)),
    };
    let product = match form {
        Form::Printed => &a * &z + &b * &zd,
        _ => &a * &zd + &b * &z,
    };
    let mut values: Vec<f64> = product.iter().copied().collect();
    values.extend((&a - a.transpose()).iter().copied());
    values.extend((&b + b.transpose()).iter().copied());
    let scale = sum_abs(&a, &zd.abs().sup(&z.abs())) + sum_abs(&b, &zd.abs().sup(&z.abs()));
    Ok(Candidate::all(values, scale))
}

fn declared(c: &StateCase) -> Result<Declared<f64>, Undecided> {
    let lin = Linear::of(&c.system);
    let k = lin.stiffness(c.system.rotor.speed);
    let n = c.system.dof();
    let diff = DVector::from_iterator(n, c.qdd.iter().zip(&c.q).map(|(a, b)| a - b));
    let first = (&lin.M - &k) * diff;
    let mut values: Vec<f64> = first.iter().copied().collect();
    values.extend(std::iter::repeat_n(0.0, n + 2 * (2 * n) * (2 * n)));
    Ok(Declared::Difference(values))
}

fn tolerance(c: &StateCase) -> Tolerance {
    Tolerance::roundoff(16 * c.system.dof())
}

fn component(c: &StateCase, index: usize) -> String {
    let n = c.system.dof();
    let names = c.system.coordinates();
    let m = 2 * n;
    if index < n {
        format!("first block row, {}", names[index])
    } else if index < 2 * n {
        format!("second block row, {}", names[index - n])
    } else {
        let k = index - 2 * n;
        let (which, rest) = (k / (m * m), k % (m * m));
        format!(
            "{}[{}, {}]",
            ["A - A^T", "B + B^T"][which],
            rest % m,
            rest / m
        )
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<StateCase, Mutant> = Numeric {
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
