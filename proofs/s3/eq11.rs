//! §3, Eq. (11): the eigenvalue problem of Eq. (8), with the sentences
//! around Eq. (12) about its solutions: they come in complex-conjugate
//! pairs, and the rigid-body rotation gives the pair `lambda_1 =
//! conj(lambda_1) = 0`.
//!
//! Reference: the modes of Eq. (8)'s first-order form `q' = v`,
//! `M v' = -Omega G v - K q` ([`crate::modal::modes`]: a dense
//! eigen-decomposition with the rigid-body rotation removed exactly, of
//! the skew-symmetric form where the stiffness is positive definite, otherwise of
//! the general one with repeated eigenvalues' subspaces by block inverse
//! iteration), for which the left side of the eigenproblem must vanish. Candidate: the left side of Eq. (11) as
//! printed, on every mode; the distance from each eigenvalue's conjugate to
//! the nearest eigenvalue; and, for the rigid-body rotation `phi = e_mu` at
//! `lambda = 0`, `K e_mu` (Eq. (11) there) and `Omega G e_mu` (the second
//! condition of a double root: `d/dlambda` of Eq. (11) at zero). Layouts:
//! balanced groups of two to six absorbers, speeds on both sides of the
//! bearing critical speed.

use crate::claim::*;
use crate::modal::{self, C64};
use crate::system::System;
use crate::system::linear::{Linear, MU};
use crate::system::strategy::arb_balanced_system;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        GyroscopicSign = "gyroscopic-sign": "lambda^2 M - lambda Omega G + K (the eigenproblem of the reversed rotation)",
        CentrifugalSign = "centrifugal-sign": "K_b + Omega^2 K_Omega (the centrifugal stiffening taken as softening's opposite)",
        NoLambdaOnG = "no-lambda-on-g": "lambda^2 M + Omega G + K (the gyroscopic term without its lambda)",
    }
}

static META: Meta = Meta {
    id: "eq11",
    title: "the eigenproblem of Eq. (8) and its conjugate pairs",
    source: Source {
        equation: "Eq. (11)",
        section: "§3",
    },
    statement: r"\text{the eigen-solutions of Eq. (8) solve } \lambda^2\mathbf{M}\phi + \lambda\Omega\mathbf{G}\phi + (\mathbf{K}_b - \Omega^2\mathbf{K}_\Omega)\phi = \mathbf{0}\text{, come in conjugate pairs, and } \lambda_1 = \bar\lambda_1 = 0 \text{ is the rigid-body rotation}",
    printed: r"\lambda^2\mathbf{M}\phi + \lambda\Omega\mathbf{G}\phi + (\mathbf{K}_b - \Omega^2\mathbf{K}_\Omega)\phi = \mathbf{0}. \quad (11) \qquad \text{The eigensolutions occur as complex conjugate pairs. [...] the pair of rigid body rotational modes with } \lambda_1 = \bar{\lambda}_1 = 0.",
    correction: None,
    reference: "the modes of Eq. (8)'s first-order form q' = v, M v' = -Omega G v - K q (dense eigen-decomposition with the rigid-body rotation removed exactly: of the skew-symmetric form where the stiffness is positive definite, otherwise of the general one with repeated eigenvalues' subspaces by block inverse iteration), on which the eigenproblem's left side vanishes",
    candidate: "Eq. (11)'s left side on every mode; the distance from each eigenvalue's conjugate to the nearest eigenvalue; K e_mu and Omega G e_mu for the rigid-body pair",
    mutations: Mutant::LIST,
};

/// The left side of Eq. (11) in a form, for `(lambda, phi)`: its entries
/// and the sum of the moduli of its terms.
fn left_side(
    lin: &Linear,
    omega: f64,
    form: Form<Mutant>,
    lambda: C64,
    phi: &[C64],
) -> (Vec<C64>, f64) {
    let n = phi.len();
    let k = if form == Form::Mutant(Mutant::CentrifugalSign) {
        &lin.K_b + &lin.K_Omega * (omega * omega)
    } else {
        lin.stiffness(omega)
    };
    let g_factor = match form {
        Form::Mutant(Mutant::GyroscopicSign) => -lambda,
        Form::Mutant(Mutant::NoLambdaOnG) => C64::new(1.0, 0.0),
        _ => lambda,
    };
    let mut scale = 0.0;
    let rows = (0..n)
        .map(|i| {
            let mut row = C64::new(0.0, 0.0);
            for j in 0..n {
                for t in [
                    lambda * lambda * lin.M[(i, j)] * phi[j],
                    g_factor * omega * lin.G[(i, j)] * phi[j],
                    k[(i, j)] * phi[j],
                ] {
                    row += t;
                    scale += t.norm();
                }
            }
            row
        })
        .collect();
    (rows, scale)
}

fn undecided(e: modal::ModalError) -> Undecided {
    Undecided(e.to_string())
}

fn count(system: &System) -> usize {
    let n = system.dof();
    // per mode: n complex entries (re, im) and the conjugate distance;
    // then K e_mu and Omega G e_mu
    (2 * n - 2) * (2 * n + 1) + 2 * n
}

fn cases() -> BoxedStrategy<System> {
    arb_balanced_system().boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let modes = modal::of(system).map_err(undecided)?;
    let lin = Linear::of(system);
    let omega = system.rotor.speed;
    let scale = modes
        .modes
        .iter()
        .map(|m| {
            left_side(&lin, omega, Form::Printed, m.lambda, m.shape.as_slice()).1 + m.lambda.norm()
        })
        .sum::<f64>();
    Ok(Reference {
        values: vec![0.0; count(system)],
        scale,
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let modes = modal::of(system).map_err(undecided)?;
    let lin = Linear::of(system);
    let omega = system.rotor.speed;
    let mut values = Vec::with_capacity(count(system));
    let mut scale = 0.0;
    for m in &modes.modes {
        let (rows, s) = left_side(&lin, omega, form, m.lambda, m.shape.as_slice());
        scale += s + m.lambda.norm();
        for r in rows {
            values.push(r.re);
            values.push(r.im);
        }
        let conj = m.lambda.conj();
        values.push(
            modes
                .modes
                .iter()
                .map(|o| (o.lambda - conj).norm())
                .fold(f64::INFINITY, f64::min),
        );
    }
    // the rigid-body pair: phi = e_mu at lambda = 0 solves Eq. (11)
    // (K e_mu = 0), and the root is double (Omega G e_mu = 0)
    let e_mu: Vec<C64> = (0..system.dof())
        .map(|i| C64::new(if i == MU { 1.0 } else { 0.0 }, 0.0))
        .collect();
    let (k_e, _) = left_side(&lin, omega, form, C64::new(0.0, 0.0), &e_mu);
    values.extend(k_e.iter().map(|v| v.re));
    values.extend((&lin.G * omega).column(MU).iter().copied());
    Ok(Candidate::all(values, scale))
}

fn tolerance(system: &System) -> Tolerance {
    Tolerance::roundoff(64 * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let n = system.dof();
    let names = system.coordinates();
    let per_mode = 2 * n + 1;
    let modes = 2 * n - 2;
    if index < modes * per_mode {
        let (mode, k) = (index / per_mode, index % per_mode);
        if k == 2 * n {
            format!(
                "mode {}: conjugate of lambda to the nearest eigenvalue",
                mode + 1
            )
        } else {
            format!(
                "mode {}: Eq. (11) row {}, {}",
                mode + 1,
                names[k / 2],
                if k % 2 == 0 {
                    "real part"
                } else {
                    "imaginary part"
                }
            )
        }
    } else {
        let k = index - modes * per_mode;
        if k < n {
            format!("rigid-body rotation: (K e_mu)[{}]", names[k])
        } else {
            format!("rigid-body rotation: (Omega G e_mu)[{}]", names[k - n])
        }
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
