//! Beyond the paper: viscous damping. The paper's rotor is undamped; a real
//! one has dampers on the absorbers' paths and in the bearing. A bearing
//! damper acts on the rotor centre's velocity in the fixed frame, so in the
//! paper's rotating coordinates it brings circulatory terms proportional to
//! `Omega` that a damper written in the rotating frame would miss.
//!
//! Reference: the dampers' generalized forces from their physical
//! definition, differentiated automatically (`D = -dQ/dq'`, `Omega H =
//! -dQ/dq`). Candidate: the closed-form `D` and `Omega H`.

use crate::claim::*;
use crate::system::System;
use crate::system::dynamics::damping_matrices;
use crate::system::linear::Linear;
use crate::system::strategy::arb_damped_system;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        RotatingDamper = "rotating-damper": "the bearing damper written in the rotating frame (no circulatory terms)",
        CirculatorySign = "circulatory-sign": "the circulatory terms with the wrong sign",
    }
}

static META: Meta = Meta {
    id: "x-damping",
    title: "damping and circulatory matrices of the dampers",
    source: Source {
        equation: "Eq. (8)",
        section: "beyond §3",
    },
    statement: r"\mathbf{M}\ddot{\mathbf{q}} + (\Omega\mathbf{G} + \mathbf{D})\dot{\mathbf{q}} + (\mathbf{K}_b - \Omega^2\mathbf{K}_\Omega + \Omega\mathbf{H})\mathbf{q} = \mathbf{F},\ \mathbf{D} = \mathrm{diag}(c_b, c_b, 0, c_1, \dots),\ H_{yx} = -H_{xy} = c_b",
    printed: r"\text{(not in the paper, whose rotor is undamped)}",
    correction: None,
    reference: "the dampers' generalized forces from their definition, differentiated automatically",
    candidate: "the closed-form D and Omega H",
    mutations: Mutant::LIST,
};

fn flatten(a: &nalgebra::DMatrix<f64>, b: &nalgebra::DMatrix<f64>) -> Vec<f64> {
    a.iter().chain(b.iter()).copied().collect()
}

fn cases() -> BoxedStrategy<System> {
    arb_damped_system().boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let (d, h) = damping_matrices(system);
    let values = flatten(&d, &h);
    let scale = values.iter().map(|v| v.abs()).sum();
    Ok(Reference { values, scale })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let mut lin = Linear::of(system);
    match form {
        // the bearing damper taken to act in the rotating frame
        Form::Mutant(Mutant::RotatingDamper) => lin.H.fill(0.0),
        // the circulatory terms with their sign turned
        Form::Mutant(Mutant::CirculatorySign) => lin.H = -lin.H,
        _ => {}
    }
    let values = flatten(&lin.D, &(&lin.H * system.rotor.speed));
    let scale = values.iter().map(|v| v.abs()).sum();
    Ok(Candidate::all(values, scale))
}

fn tolerance(system: &System) -> Tolerance {
    Tolerance::roundoff(8 * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let n = system.dof();
    let names = system.coordinates();
    let (which, rest) = (index / (n * n), index % (n * n));
    let (row, col) = (rest % n, rest / n);
    format!(
        "{}[{}, {}]",
        ["D", "Omega H"][which],
        names[row],
        names[col]
    )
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
