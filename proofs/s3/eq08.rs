//! §3, Eq. (8): the linearized equations of motion of the rotor-absorber
//! system, for any layout.
//!
//! Reference: the Lagrangian of the rigid rotor and point-mass absorbers
//! (kinetic and potential energy written once, in inertial terms), linearized
//! about steady rotation by automatic differentiation. Candidate: the closed
//! forms of `M`, `G`, `K_b`, `K_Omega` assembled entry by entry. Layouts are
//! random: symmetric groups, mistuned and unevenly placed single absorbers.
//! For a layout that is not balanced, `q = 0` is not the rotor's relative
//! equilibrium (the absorbers' centrifugal pull offsets the centre;
//! [`crate::system::lagrangian::relative_equilibrium`] finds it and `cpva
//! model` reports the offset); the comparison is then of the quadratic part
//! of the Lagrangian at `q = 0`, which is what the closed form states.

use crate::claim::*;
use crate::system::System;
use crate::system::lagrangian::linearize;
use crate::system::linear::{Linear, MU, S1, X, Y};
use crate::system::strategy::arb_system;
use proptest::prelude::*;

/// The closed form of Eq. (8), or one of the negative controls' slips
/// planted in it: the Coriolis coupling of `x` and `y` with its sign turned,
/// `M[mu, s_i]` with the pivot distance `l_i` in place of the arm
/// `l_i + r_i`, the absorbers' centrifugal stiffness `(l_i + r_i) / r_i` in
/// place of `l_i / r_i`.
fn mutated(system: &System, form: Form<Mutant>) -> Linear {
    let mut lin = Linear::of(system);
    match form {
        Form::Mutant(Mutant::CoriolisSign) => {
            // G[y, x] = 2 m_tot = -G[x, y] holds the rotor part alone
            lin.G[(Y, X)] = -lin.G[(Y, X)];
            lin.G[(X, Y)] = -lin.G[(X, Y)];
        }
        Form::Mutant(Mutant::PivotArm) => {
            for (k, a) in system.absorbers.iter().enumerate() {
                let v = a.mass * a.pivot_radius;
                lin.M[(MU, S1 + k)] = v;
                lin.M[(S1 + k, MU)] = v;
            }
        }
        Form::Mutant(Mutant::CentrifugalStiffness) => {
            for (k, a) in system.absorbers.iter().enumerate() {
                lin.K_Omega[(S1 + k, S1 + k)] = -a.mass * a.arm() / a.path_radius;
            }
        }
        _ => {}
    }
    lin
}

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        CoriolisSign = "coriolis-sign": "the Coriolis coupling of x and y with the wrong sign",
        PivotArm = "pivot-arm": "M[mu, s] with the pivot distance l in place of the arm l + r",
        CentrifugalStiffness = "centrifugal-stiffness": "the absorbers' centrifugal stiffness (l + r) / r in place of l / r",
    }
}

static META: Meta = Meta {
    id: "eq08",
    title: "the linearized equations of motion",
    source: Source {
        equation: "Eq. (8)",
        section: "§3",
    },
    statement: r"\mathbf{M}\ddot{\mathbf{q}} + \Omega\mathbf{G}\dot{\mathbf{q}} + (\mathbf{K}_b - \Omega^2\mathbf{K}_\Omega)\mathbf{q} \text{ is the linearization of the Lagrangian, with the closed forms of } \mathbf{M}, \mathbf{G}, \mathbf{K}_b, \mathbf{K}_\Omega",
    printed: r"\mathbf{M}\ddot{\mathbf{q}} + \Omega\mathbf{G}\dot{\mathbf{q}} + (\mathbf{K}_b - \Omega^2\mathbf{K}_\Omega)\mathbf{q} = \mathbf{F}, \quad (8)",
    correction: None,
    reference: "the Lagrangian's Hessian by automatic differentiation: M = L_q'q', Omega G = L_q'q - L_q'q^T, K = -L_qq",
    candidate: "the closed-form M, Omega G and K_b - Omega^2 K_Omega",
    mutations: Mutant::LIST,
};

fn flatten(
    m: &nalgebra::DMatrix<f64>,
    g: &nalgebra::DMatrix<f64>,
    k: &nalgebra::DMatrix<f64>,
) -> Vec<f64> {
    m.iter().chain(g.iter()).chain(k.iter()).copied().collect()
}

fn cases() -> BoxedStrategy<System> {
    arb_system().boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let (m, g, k) = linearize(system);
    let values = flatten(&m, &g, &k);
    let scale = values.iter().map(|v| v.abs()).sum();
    Ok(Reference { values, scale })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let lin = mutated(system, form);
    let omega = system.rotor.speed;
    let values = flatten(&lin.M, &(&lin.G * omega), &lin.stiffness(omega));
    let scale = values.iter().map(|v| v.abs()).sum();
    Ok(Candidate::all(values, scale))
}

fn tolerance(system: &System) -> Tolerance {
    Tolerance::roundoff(64 * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let n = system.dof();
    let names = system.coordinates();
    let (which, rest) = (index / (n * n), index % (n * n));
    // nalgebra iterates column by column
    let (row, col) = (rest % n, rest / n);
    let matrix = ["M", "Omega G", "K_b - Omega^2 K_Omega"][which];
    format!("{matrix}[{}, {}]", names[row], names[col])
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
