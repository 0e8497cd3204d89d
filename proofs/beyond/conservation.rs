//! Beyond the paper: the model itself, validated by physics. The free
//! rotor-absorber system (no applied torque, no damping) conserves its
//! inertial energy and its angular momentum about the bearing centre. The
//! nonlinear equations of motion from the Lagrangian are integrated over
//! one revolution, or 40 periods of the bearing mode if that is shorter
//! (a slow rotor on a stiff bearing), with Dormand-Prince 8(5,3) at
//! relative tolerance 1e-10, and
//! both invariants, computed directly from positions and velocities, are
//! compared with their initial values. Layouts are random: symmetric
//! groups, mistuned and unevenly placed absorbers.
//!
//! The initial states are small vibrations: their energy is at most a
//! tenth of the smallest absorber's centrifugal barrier `2 m Omega^2 l r`
//! (the energy that takes a circular-path absorber over the top of its
//! path), so that no absorber whirls. Draws beyond it are scaled down to it.
//! A state far above the barrier is still a free motion that conserves both
//! invariants, but its absorbers whirl around their paths and its
//! integration takes some twenty times the steps (seed 3 once drew a stiff
//! rotor at 1.2 rad/s, 0.1 J of bearing vibration against a barrier of
//! 3e-4 J): such motions are not drawn, and not checked here.

use crate::claim::*;
use crate::system::System;
use crate::system::dynamics::{Law, accelerations, integrate_law, invariants, lagrange_parts};
use crate::system::strategy::arb_system;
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

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        WithoutVelocityTerms = "without-velocity-terms": "the equations of motion without their velocity-dependent (Coriolis, gyroscopic) terms",
    }
}

static META: Meta = Meta {
    id: "x-conservation",
    title: "the free model conserves energy and angular momentum",
    source: Source {
        equation: "Eq. (8)",
        section: "beyond §3",
    },
    statement: r"E(t) = E(0),\; H(t) = H(0) \text{ for the free nonlinear system from the Lagrangian, from small vibrations (energy below a tenth of every absorber's barrier } 2 m \Omega^2 l r\text{)}",
    printed: r"\text{(not in the paper: a check of the model the paper's Eq. (8) linearizes)}",
    correction: None,
    reference: "inertial energy and angular momentum at t = 0",
    candidate: "the same after one revolution (at most 40 bearing periods) of the integrated nonlinear equations",
    mutations: Mutant::LIST,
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
            let qd0: Vec<f64> = rates.iter().map(|v| v * system.rotor.speed * arm).collect();
            // small vibrations: at most a tenth of the lowest barrier
            let factor = (barrier(&system) / (10.0 * vibration_energy(&system, &q0, &qd0)))
                .sqrt()
                .min(1.0);
            let scale = |v: Vec<f64>| v.into_iter().map(|x| x * factor).collect();
            MotionCase {
                q0: scale(q0),
                qd0: scale(qd0),
                system,
            }
        })
}

/// Steps an integration may take: five times the most that a drawn motion
/// needed over seeds 1 to 20 (961). The negative control, whose equations
/// lack the velocity terms, can blow up; it then stops here at a bounded
/// cost, and the case counts neither for nor against it.
pub const STEPS: usize = 5_000;

/// Bearing periods integrated at most: with a slow rotor on a stiff
/// bearing one revolution holds hundreds of them, and the cost of the
/// integration grows with their number, not with what it shows.
pub const BEARING_PERIODS: f64 = 40.0;

/// How long a motion is integrated: one revolution, or [`BEARING_PERIODS`]
/// periods of the bearing mode `sqrt(k_r / (m_r + sum m))` if that is
/// shorter.
pub fn duration(system: &System) -> f64 {
    let r = &system.rotor;
    let bearing = (r.bearing_stiffness / system.total_mass()).sqrt();
    let tau = std::f64::consts::TAU;
    (tau / r.speed).min(BEARING_PERIODS * tau / bearing)
}

/// The lowest centrifugal barrier of the absorbers, `2 m Omega^2 l r`: the
/// energy that takes a circular-path absorber from the bottom of its path
/// to the top in the frame turning at the rotor's speed.
pub fn barrier(system: &System) -> f64 {
    let o2 = system.rotor.speed * system.rotor.speed;
    system
        .absorbers
        .iter()
        .map(|a| 2.0 * a.mass * o2 * a.pivot_radius * a.path_radius)
        .fold(f64::INFINITY, f64::min)
}

/// The energy of a small vibration about the steady rotation: the bearing
/// and the translation, the rotation's speed change, and each absorber's
/// small-angle oscillation (stiffness `m Omega^2 l / r`, Eq. (16)).
pub fn vibration_energy(system: &System, q: &[f64], qd: &[f64]) -> f64 {
    let r = &system.rotor;
    let mut e = 0.5 * r.bearing_stiffness * (q[0] * q[0] + q[1] * q[1])
        + 0.5 * system.total_mass() * (qd[0] * qd[0] + qd[1] * qd[1])
        + 0.5 * system.total_inertia() * qd[2] * qd[2];
    for (k, a) in system.absorbers.iter().enumerate() {
        let stiffness = a.mass * r.speed * r.speed * a.pivot_radius / a.path_radius;
        e += 0.5 * a.mass * qd[3 + k] * qd[3 + k] + 0.5 * stiffness * q[3 + k] * q[3 + k];
    }
    e
}

fn cases() -> BoxedStrategy<MotionCase> {
    arb_motion().boxed()
}

fn reference(c: &MotionCase) -> Result<Reference, Undecided> {
    let (e, h) = invariants(&c.system, &c.q0, &c.qd0);
    Ok(Reference {
        values: vec![e, h],
        scale: e.abs().max(h.abs() * c.system.rotor.speed),
    })
}

fn candidate(c: &MotionCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let system = &c.system;
    let lagrange = |q: &[f64], qd: &[f64]| accelerations(system, q, qd);
    // the mutant forgets the velocity term L_{q'q} q' of d/dt L_{q'}
    let without_velocity_terms = |q: &[f64], qd: &[f64]| {
        let parts = lagrange_parts(system, q, qd);
        parts.solve(&parts.forces)
    };
    let law: Law<'_> = match form {
        Form::Mutant(_) => &without_velocity_terms,
        _ => &lagrange,
    };
    let (q, qd, _) = integrate_law(law, &c.q0, &c.qd0, duration(system), RTOL, STEPS)?;
    let (e, h) = invariants(&c.system, &q, &qd);
    Ok(Candidate::all(
        vec![e, h],
        e.abs().max(h.abs() * c.system.rotor.speed),
    ))
}

fn tolerance(_: &MotionCase) -> Tolerance {
    Tolerance::integration(RTOL)
}

fn component(_: &MotionCase, index: usize) -> String {
    [
        "inertial energy",
        "angular momentum about the bearing centre",
    ][index]
        .to_string()
}

/// The catalogue entry.
pub static CLAIM: Numeric<MotionCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: Some(12),
    exact: None,
    component: Some(component),
};
