//! §3, the orthogonality relations after Eq. (12):
//! `conj(U)^T A U = diag(0, 0, 1, ..., 1)` and
//! `conj(U)^T B U = -diag(0, 0, lambda_2, conj(lambda_2), ...)`.
//!
//! Reference: the modes of Eq. (11) ([`crate::modal`]) as state vectors
//! `u = (lambda phi, phi)`, recombined on the pencil inside each cluster of
//! close eigenvalues and scaled to `|conj(u)^T A u| = 1`, with the
//! rigid-body vector `u_1 = (0, e_mu)` and its conjugate in the first two
//! columns; `A`, `B` as derived (claim eq12). Then both products, entry by
//! entry. What normalization cannot make true by itself is what the check
//! looks at: the off-diagonal entries, the relation `B_kk = -lambda_k A_kk`,
//! and the signs on the diagonal of `A`, counted. The printed `+1`
//! everywhere needs every mode's energy form `|lambda|^2 conj(phi)^T M phi +
//! conj(phi)^T K phi` to be positive: true where `K = K_b - Omega^2 K_Omega`
//! is positive semi-definite, false above the speed where `K` loses that.
//! There a stable mode carries negative energy: `conj(u)^T A u = -1`, and the
//! modal equation's sign turns with it (claim eq13). The number of such
//! eigenvectors (conjugates counted) is the number of negative eigenvalues
//! of `K` (the inertia of the energy form, Sylvester, split over the modes'
//! invariant planes, Krein): the correction states that count, computed from
//! `K` alone. The off-diagonal entries are round-off divided by the
//! distance between the two eigenvalues; the scale carries the largest such
//! factor.

use crate::claim::*;
use crate::modal::state::{energy_normalized, form, state_space};
use crate::modal::{self, C64};
use crate::system::System;
use crate::system::linear::{Linear, MU};
use crate::system::strategy::arb_balanced_system;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        BSign = "b-sign": "conj(U)^T B U = +diag(0, 0, lambda_2, ...)",
        OneZero = "one-zero": "diag(0, 1, 1, ..., 1): one zero for the rigid-body rotation, not two",
        TwiceNegative = "twice-negative": "two negative-energy eigenvectors (a mode and its conjugate) for every negative eigenvalue of K",
    }
}

static META: Meta = Meta {
    id: "s3-orthogonality",
    title: "orthogonality of the state-space modes",
    source: Source {
        equation: "Eq. (12)",
        section: "§3",
    },
    statement: r"\bar{\mathbf{U}}^T\mathbf{A}\mathbf{U} \text{ and } \bar{\mathbf{U}}^T\mathbf{B}\mathbf{U} \text{ are diagonal, } (\bar{\mathbf{U}}^T\mathbf{B}\mathbf{U})_{kk} = -\lambda_k(\bar{\mathbf{U}}^T\mathbf{A}\mathbf{U})_{kk}\text{, and the diagonal of } \bar{\mathbf{U}}^T\mathbf{A}\mathbf{U} \text{ is } 0, 0 \text{ then } \pm 1",
    printed: r"\bar{\mathbf{U}}^T \mathbf{A} \mathbf{U} = \text{diag} \left(0, 0, \underbrace{1, 1, \dots, 1}_{2N_a+4} \right) \text{ and } \bar{\mathbf{U}}^T \mathbf{B} \mathbf{U} = -\text{diag}(0, 0, \lambda_2, \bar{\lambda}_2, \dots, \lambda_{N_a+3}, \bar{\lambda}_{N_a+3})",
    correction: Some(Correction {
        latex: r"\text{for a stable system: } \bar{\mathbf{U}}^T \mathbf{A} \mathbf{U} = \text{diag}(0, 0, \sigma_2, \sigma_2, \dots), \quad \bar{\mathbf{U}}^T \mathbf{B} \mathbf{U} = -\text{diag}(0, 0, \sigma_2\lambda_2, \sigma_2\bar\lambda_2, \dots), \quad \sigma_k = \pm 1,\ \#\{k: \sigma_k = -1\} = \#\{\text{negative eigenvalues of } \mathbf{K}_b - \Omega^2\mathbf{K}_\Omega\}",
        why: "Normalization can scale conj(u)^T A u to magnitude one but not change its sign, and that sign is the sign of the mode's energy |lambda|^2 conj(phi)^T M phi + conj(phi)^T K phi. Where K = K_b - Omega^2 K_Omega is positive semi-definite every mode's energy is positive and the printed relations hold. Above the speed at which K loses that (for groups of three or more, Omega^2 = k_r / (m_tot + sum m r / (2 l)), below the bearing critical speed sqrt(k_r / m_tot)), the system stays stable through its gyroscopic terms, but modes carry negative energy: their diagonal entry is -1, and the B relation is -sigma lambda. Counted with their conjugates, there are as many as K has negative eigenvalues (the energy form q'^T M q' + q^T K q has that many negative directions, and each mode pair spans a plane on which it is definite; an odd count cannot be stabilized, by Thomson and Tait's theorem). Above that speed the undamped system can also lose stability: where two modes of opposite energy meet, they leave the imaginary axis as a quartet lambda, conj(lambda), -lambda, -conj(lambda) (a Krein collision); an unstable mode's energy form vanishes, it pairs with the mode at -conj(lambda), and half of the quartet's four negative directions are its. The correction says so: zeros on the diagonal for the unstable modes, nothing about the entries that pair them.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed relations fail exactly where } \mathbf{K}_b - \Omega^2\mathbf{K}_\Omega \text{ has a negative eigenvalue; then as many diagonal entries as it has negative eigenvalues are } -1 \text{ in place of } 1",
    }),
    reference: "the modes of Eq. (11) as state vectors (lambda phi, phi), recombined on the pencil within each cluster of close eigenvalues and scaled to |conj(u)^T A u| = 1, the rigid-body (0, e_mu) twice first; conj(U)^T A U and conj(U)^T B U with A, B as derived (B's entries over the largest |lambda|); the signs on the diagonal counted",
    candidate: "the printed diagonal matrices (or, corrected, the zero off-diagonals, B_kk = -lambda_k A_kk and the count of -1 from the negative eigenvalues of K)",
    mutations: Mutant::LIST,
};

/// The zero below which an energy form vanishes, relative to `|A|`.
const ZERO: f64 = 1e-9;

/// What the reference computes once per case.
struct Products {
    /// The eigenvalues in column order (zero for the rigid pair).
    lambdas: Vec<C64>,
    /// `conj(U)^T A U`.
    a: DMatrix<C64>,
    /// `conj(U)^T B U`.
    b: DMatrix<C64>,
}

fn products(system: &System) -> Result<Products, Undecided> {
    let modes = modal::of(system)?;
    let lin = Linear::of(system);
    let omega = system.rotor.speed;
    let (a, b) = state_space(&lin, omega);
    let n = system.dof();
    let mut rigid = DVector::from_element(2 * n, C64::new(0.0, 0.0));
    rigid[n + MU] = C64::new(1.0, 0.0);
    let normalized = energy_normalized(&lin, omega, &modes, ZERO);
    let mut columns = vec![rigid.clone(), rigid];
    let mut lambdas = vec![C64::new(0.0, 0.0); 2];
    for m in normalized {
        columns.push(m.u);
        lambdas.push(m.lambda);
    }
    let size = columns.len();
    let pa = DMatrix::from_fn(size, size, |i, j| form(&columns[i], &a, &columns[j]));
    let pb = DMatrix::from_fn(size, size, |i, j| form(&columns[i], &b, &columns[j]));
    Ok(Products {
        lambdas,
        a: pa,
        b: pb,
    })
}

/// The largest `|lambda|` (at least the smallest positive number).
fn largest(lambdas: &[C64]) -> f64 {
    lambdas
        .iter()
        .map(|l| l.norm())
        .fold(f64::MIN_POSITIVE, f64::max)
}

/// `max |lambda| / min |lambda_i - lambda_k|` over eigenvalues of distinct
/// clusters (at least 1): inside a cluster the vectors are recombined on
/// the pencil (see [`crate::modal::state::energy_normalized`]).
fn separation(lambdas: &[C64]) -> f64 {
    let top = largest(lambdas);
    let mut gap = f64::INFINITY;
    for (i, a) in lambdas.iter().enumerate() {
        for b in &lambdas[i + 1..] {
            let d = (a - b).norm();
            if d > modal::CLUSTER.bound(top) {
                gap = gap.min(d);
            }
        }
    }
    (top / gap).max(1.0)
}

/// Negative eigenvalues of `K = K_b - Omega^2 K_Omega`, from `K` alone.
fn negative_stiffness(system: &System) -> usize {
    let lin = Linear::of(system);
    let k = lin.stiffness(system.rotor.speed);
    let size: f64 = k.iter().map(|v| v.abs()).sum();
    let bound = Tolerance::roundoff(8 * system.dof()).bound(size);
    nalgebra::SymmetricEigen::new(k)
        .eigenvalues
        .iter()
        .filter(|&&e| e < -bound)
        .count()
}

fn cases() -> BoxedStrategy<System> {
    arb_balanced_system().boxed()
}

fn counterexample() -> Option<System> {
    // above the speed where K stops being positive semi-definite
    crate::system::SystemBuilder::new(2.0, 0.5, 400.0, 30.0)
        .group(4, 0.05, 0.3, 4.0, 10.0)
        .group(3, 0.02, 0.2, 2.0, 33.0)
        .build()
        .ok()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let p = products(system)?;
    let size = p.lambdas.len();
    // every entry of order one: B's divided by the largest |lambda|
    let unit = largest(&p.lambdas);
    let mut values = Vec::new();
    for (m, factor) in [(&p.a, 1.0), (&p.b, unit)] {
        for j in 0..size {
            for i in 0..size {
                values.push(m[(i, j)].re / factor);
                values.push(m[(i, j)].im / factor);
            }
        }
    }
    let (mut negative, mut zero) = (0, 0);
    for k in 0..size {
        let r = (p.b[(k, k)] + p.lambdas[k] * p.a[(k, k)]) / unit;
        values.push(r.re);
        values.push(r.im);
        let d = p.a[(k, k)].re;
        if d.abs() <= 0.5 {
            zero += 1;
        } else if d < 0.0 {
            negative += 1;
        }
    }
    values.push(negative as f64);
    values.push(zero as f64);
    // entries of order one, each the sum of about 4 n^2 products;
    // between two clusters the round-off of the eigenvectors grows as
    // the inverse of their relative distance
    Ok(Reference {
        values,
        scale: separation(&p.lambdas[2..]),
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    // the eigenvalues, in the reference's column order
    let p = products(system)?;
    let size = p.lambdas.len();
    // the mutants of the count keep the rest of the correction
    let corrected = matches!(form, Form::Corrected | Form::Mutant(Mutant::TwiceNegative));
    // unstable modes (real part): their energy form vanishes, and each
    // pairs with the mode at -conj(lambda) instead of with itself
    let largest = p.lambdas.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let unstable = |l: C64| l.re.abs() > modal::CLUSTER.bound(largest);
    let partners = |i: usize, j: usize| {
        unstable(p.lambdas[i])
            && (p.lambdas[i] + p.lambdas[j].conj()).norm() <= modal::CLUSTER.bound(largest)
    };
    let mut values = Vec::new();
    for which in 0..2 {
        for j in 0..size {
            for i in 0..size {
                let v = if i != j {
                    if corrected && partners(i, j) {
                        None
                    } else {
                        Some(C64::new(0.0, 0.0))
                    }
                } else if corrected {
                    None
                } else if which == 0 {
                    let zeros = if form == Form::Mutant(Mutant::OneZero) {
                        1
                    } else {
                        2
                    };
                    Some(C64::new(if i < zeros { 0.0 } else { 1.0 }, 0.0))
                } else {
                    let sign = if form == Form::Mutant(Mutant::BSign) {
                        1.0
                    } else {
                        -1.0
                    };
                    Some(p.lambdas[i] * sign / largest)
                };
                values.push(v.map(|c| c.re));
                values.push(v.map(|c| c.im));
            }
        }
    }
    values.extend(std::iter::repeat_n(Some(0.0), 2 * size));
    let unstable_count = p.lambdas.iter().filter(|&&l| unstable(l)).count();
    let negative = match form {
        Form::Printed | Form::Mutant(Mutant::BSign) | Form::Mutant(Mutant::OneZero) => 0,
        Form::Mutant(Mutant::TwiceNegative) => {
            (2 * negative_stiffness(system)).saturating_sub(unstable_count)
        }
        // the negative directions of K, less the half of each unstable
        // quartet's four that it holds
        _ => negative_stiffness(system).saturating_sub(unstable_count / 2),
    };
    let zeros = match form {
        Form::Mutant(Mutant::OneZero) => 1,
        _ if corrected => 2 + unstable_count,
        _ => 2,
    };
    values.push(Some(negative as f64));
    values.push(Some(zeros as f64));
    Ok(Candidate { values, scale: 1.0 })
}

fn declared(system: &System) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(negative_stiffness(system) > 0))
}

fn tolerance(system: &System) -> Tolerance {
    Tolerance::roundoff(16 * system.dof() * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let size = 2 * system.dof();
    let block = 2 * size * size;
    if index < 2 * block {
        let (which, rest) = (index / block, index % block);
        let (entry, part) = (rest / 2, rest % 2);
        format!(
            "{}[{}, {}] {}",
            ["conj(U)^T A U", "conj(U)^T B U"][which],
            entry % size + 1,
            entry / size + 1,
            ["real part", "imaginary part"][part]
        )
    } else if index < 2 * block + 2 * size {
        let k = (index - 2 * block) / 2;
        format!("B_kk + lambda_k A_kk at k = {}", k + 1)
    } else if index == 2 * block + 2 * size {
        "number of -1 on the diagonal of conj(U)^T A U".to_string()
    } else {
        "number of 0 on the diagonal of conj(U)^T A U".to_string()
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<System, Mutant> = Numeric {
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
