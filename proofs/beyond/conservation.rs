//! Beyond the paper: the model itself, validated by physics. The free
//! rotor-absorber system (no applied torque, no damping) conserves its
//! inertial energy and its angular momentum about the bearing centre. The
//! nonlinear equations of motion from the Lagrangian are integrated over
//! one revolution (Dormand-Prince 8(5,3), relative tolerance 1e-10), and
//! both invariants, computed directly from positions and velocities, are
//! compared with their initial values. Layouts are random: symmetric
//! groups, mistuned and unevenly placed absorbers.

use crate::claim::strategy::arb_system;
use crate::claim::*;
use crate::system::System;
use crate::system::dynamics::{Equations, integrate, invariants};
use proptest::prelude::*;
use serde::Serialize;

/// A free motion to integrate.
#[derive(Clone, Debug, Serialize)]
pub struct MotionCase {
    /// The system.
    pub system: System,
    /// Initial coordinates.
    pub q0: Vec<f64>,
    /// Initial velocities.
    pub qd0: Vec<f64>,
}

/// The local tolerance of the integration.
pub const RTOL: f64 = 1e-10;

/// The claim.
pub struct Conservation;

/// The catalogue entry.
pub static CLAIM: Conservation = Conservation;

static META: Meta = Meta {
    id: "x-conservation",
    title: "the free model conserves energy and angular momentum",
    source: Source {
        equation: "Eq. (8)",
        section: "beyond §3",
    },
    statement: r"E(t) = E(0),\; H(t) = H(0) \text{ for the free nonlinear system from the Lagrangian}",
    printed: r"\text{(not in the paper: a check of the model the paper's Eq. (8) linearizes)}",
    correction: None,
    reference: "inertial energy and angular momentum at t = 0",
    candidate: "the same after one revolution of the integrated nonlinear equations",
    mutations: &[Mutation {
        id: "without-velocity-terms",
        description: "the equations of motion without their velocity-dependent (Coriolis, gyroscopic) terms",
    }],
};

fn arb_motion() -> impl Strategy<Value = MotionCase> {
    arb_system()
        .prop_filter("small enough to integrate often", |s| {
            s.absorbers.len() <= 5
        })
        .prop_flat_map(|system| {
            let n = system.dof();
            let arm = system
                .absorbers
                .iter()
                .map(|a| a.path_radius)
                .fold(0.1f64, f64::min);
            (
                Just(system),
                prop::collection::vec(-1e-3f64..1e-3, 3),
                prop::collection::vec(-0.2f64..0.2, n - 3),
                prop::collection::vec(-0.1f64..0.1, n),
                Just(arm),
            )
        })
        .prop_map(|(system, rotor, arcs, rates, arm)| {
            let mut q0 = rotor;
            q0.extend(arcs.iter().map(|s| s * arm));
            let qd0 = rates.iter().map(|v| v * system.rotor.speed * arm).collect();
            MotionCase { system, q0, qd0 }
        })
}

impl Check for Conservation {
    type Case = MotionCase;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<MotionCase> {
        arb_motion().boxed()
    }

    fn case_budget(&self) -> Option<u32> {
        Some(12)
    }

    fn reference(&self, c: &MotionCase) -> Result<Reference, Undecided> {
        let (e, h) = invariants(&c.system, &c.q0, &c.qd0);
        Ok(Reference {
            values: vec![e, h],
            scale: e.abs().max(h.abs() * c.system.rotor.speed),
        })
    }

    fn candidate(&self, c: &MotionCase, form: Form) -> Result<Candidate, Undecided> {
        let equations = match form {
            Form::Mutant(_) => Equations::WithoutVelocityTerms,
            _ => Equations::Lagrange,
        };
        let period = std::f64::consts::TAU / c.system.rotor.speed;
        let (q, qd, _) =
            integrate(&c.system, &c.q0, &c.qd0, period, RTOL, equations).map_err(Undecided)?;
        let (e, h) = invariants(&c.system, &q, &qd);
        Ok(Candidate::all(
            vec![e, h],
            e.abs().max(h.abs() * c.system.rotor.speed),
        ))
    }

    fn tolerance(&self, _: &MotionCase) -> Tolerance {
        Tolerance::integration(RTOL)
    }

    fn component(&self, _: &MotionCase, index: usize) -> String {
        [
            "inertial energy",
            "angular momentum about the bearing centre",
        ][index]
            .to_string()
    }
}
