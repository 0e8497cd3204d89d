//! Beyond the paper: its linear steady state against the nonlinear model in
//! time. The rotor-absorber system of the Lagrangian, driven by the
//! substructure loads of §2 summed blade by blade at every instant (the
//! reactions of Eq. (1) at each attachment, not the Fourier terms of Eqs.
//! (4)-(7)), with light damping and the mean load torque balanced by a
//! drive torque, is integrated from rest (but for the rotor's rotation
//! rate, set so that the rigid rotation does not drift) until its
//! transients have died out; the harmonics of its motion, fitted over whole revolutions, are
//! compared with the frequency-domain steady state of the same damped
//! linear model ([`crate::response`]), order by order, for every
//! coordinate.
//!
//! The two do not share the formula under test: the simulation never forms
//! Eq. (8), Eq. (10) or a net load (it uses the linear model only to choose
//! how long to run, and the case's strategy to scale the loads); the linear
//! solve never integrates. Both take a substructure's reaction as a vector
//! from Eq. (1) (`Substructures::reaction_vector`), which claims eq01 and
//! s2-r2-sign check.
//!
//! **Tolerance, fixed in advance.** In dimensionless coordinates (rotor
//! translation over the absorber arm, rotation in radians, each absorber's
//! arc over its path radius) the terms the linear model leaves out are
//! smaller than the linear ones by the amplitude `a` (the largest
//! dimensionless amplitude of the case, at most `1e-4` here), and a lightly
//! damped mode amplifies them by at most `1 / (2 zeta)`, `zeta` the damping
//! ratio of the least damped mode (the smallest `-Re(lambda) / |lambda|`):
//! the residual may be `a / (2 zeta)` of the largest amplitude (each
//! amplitude's error is measured against the largest of the case, not its
//! own: a small component is held in absolute terms), plus the integration's global error
//! ([`Tolerance::integration`] at the run's tolerance) and what is left of
//! the transients after [`SETTLE`] e-folds of
//! that mode, amplified the same way. At the default seed the residual uses
//! about a hundredth of it (the claims table shows the ratio);
//! `tests/simulate.rs` holds the residual's share of the response at
//! `0.02 a` on the four-bladed example at amplitudes `1e-2`, `1e-3` and
//! `1e-5` (first order in the amplitude), the fit recovering what was
//! written into a history, and the loads summed blade by blade agreeing
//! with their Fourier series.
//!
//! Cases: the four-bladed example rotor of the book (one group at the
//! blade order, two at 3 and 5, one at 3, one off every order), damping
//! ratios 0.02 to 0.08 on the absorbers and the bearing, loads of
//! truncation 4 or 5 with random coefficients (net force at orders 1, 3,
//! 5, torque at order 4), scaled to amplitudes `1e-5` to `1e-4`.
//! Each case integrates 16 to 70 revolutions (25 e-folds of its least
//! damped mode, and 4 to fit), so the claim runs few.

use crate::claim::*;
use crate::response::table::harmonics;
use crate::response::{Harmonic, Plant};
use crate::simulate::strategy::{ForcedCase, arb_forced_case, weights};
use crate::simulate::{RTOL, SETTLE, least_damping_ratio, steady_run};
use crate::system::Linear;
use nalgebra::DVector;
use num_complex::Complex64 as C64;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TorqueNegated = "torque-negated": "the torque T of Eq. (10) with its sign turned (the forces kept)",
        WithoutCoriolis = "without-coriolis": "the linear model without its gyroscopic matrix G (no Coriolis forces in the turning frame)",
        GyroscopicSign = "gyroscopic-sign": "the gyroscopic matrix with its sign turned (the frame taken to turn the other way)",
        BearingDamperRotating = "bearing-damper-rotating": "the bearing damper written in the turning frame (no circulatory matrix H)",
        ConjugatePhase = "conjugate-phase": "the phasors read as e^{-i n Omega t} (the time convention reversed)",
    }
}

static META: Meta = Meta {
    id: "x-time-domain",
    title: "the nonlinear simulation settles on the linear steady state",
    source: Source {
        equation: "Eq. (8), Eq. (10)",
        section: "beyond §3",
    },
    statement: r"\text{at small amplitude the damped nonlinear model driven by the substructure loads settles, order by order and coordinate by coordinate, on the steady state of the damped Eq. (8) forced by Eq. (10)}",
    printed: r"\text{(not in the paper: its steady state is linear, its model undamped)}",
    correction: None,
    reference: "the nonlinear equations from the Lagrangian, driven by each substructure's reaction at its attachment, integrated from rest (the rotation at the rate that keeps it from drifting) for 25 e-folds of the least damped mode; harmonics fitted by least squares over the last 4 revolutions (with a mean, a drift and a curvature)",
    candidate: "the damped linear model's steady state, order by order (response::Plant), in the same dimensionless coordinates",
    mutations: Mutant::LIST,
};

/// The amplitudes drawn.
pub const AMPLITUDES: std::ops::Range<f64> = 1e-5..1e-4;

/// The orders compared, `1..=I+1` (those [`crate::system::Substructures::net_loads`]
/// projects onto; the loads reach `1..=I`).
fn orders(case: &ForcedCase) -> usize {
    case.system
        .substructures
        .as_ref()
        .map_or(0, |s| s.truncation() + 1)
}

/// `(Re, Im)` of each weighted amplitude, order by order.
fn flatten(per_order: &[Vec<C64>], w: &[f64]) -> Vec<f64> {
    per_order
        .iter()
        .flat_map(|row| row.iter().zip(w).flat_map(|(v, wi)| [v.re * wi, v.im * wi]))
        .collect()
}

fn largest(values: &[f64]) -> f64 {
    values.iter().fold(0.0f64, |a, v| a.max(v.abs()))
}

fn cases() -> BoxedStrategy<ForcedCase> {
    arb_forced_case(AMPLITUDES).boxed()
}

fn reference(case: &ForcedCase) -> Result<Reference, Undecided> {
    let run = steady_run(&case.system, &mut |_| {})?;
    let per_order: Vec<Vec<C64>> = (0..orders(case))
        .map(|k| run.fitted.amplitudes.iter().map(|a| a[k]).collect())
        .collect();
    let values = flatten(&per_order, &weights(&case.system));
    let scale = largest(&values);
    Ok(Reference { values, scale })
}

fn candidate(case: &ForcedCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let system = &case.system;
    let plant = Plant::of(system)?;
    let mut per_order = Vec::new();
    for mut h in harmonics(system)? {
        if form == Form::Mutant(Mutant::TorqueNegated) {
            h.torque = -h.torque;
        }
        let variant = match form {
            Form::Mutant(Mutant::WithoutCoriolis) => Some((0.0, 1.0)),
            Form::Mutant(Mutant::GyroscopicSign) => Some((-1.0, 1.0)),
            Form::Mutant(Mutant::BearingDamperRotating) => Some((1.0, 0.0)),
            _ => None,
        };
        let q: Vec<C64> = if let Some((g, h_factor)) = variant {
            dense_variant(system, &h, g, h_factor)?
        } else {
            let s = plant.steady(&h)?;
            s.rotor.iter().chain(&s.absorbers).copied().collect()
        };
        per_order.push(if form == Form::Mutant(Mutant::ConjugatePhase) {
            q.iter().map(|v| v.conj()).collect()
        } else {
            q
        });
    }
    let values = flatten(&per_order, &weights(system));
    let scale = largest(&values);
    Ok(Candidate::all(values, scale))
}

fn tolerance(case: &ForcedCase) -> Tolerance {
    settled_tolerance(case)
}

fn component(case: &ForcedCase, index: usize) -> String {
    let names = case.system.coordinates();
    let per = 2 * names.len();
    format!(
        "{} of {} at order {}",
        ["Re", "Im"][index % 2],
        names[(index % per) / 2],
        index / per + 1
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<ForcedCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: Some(4),
    exact: None,
    component: Some(component),
};

/// The tolerance of a settled simulation against the linear model, fixed
/// in advance (the module's documentation): the terms the linear model
/// leaves out, `a / (2 zeta)`, the integration's global error and what is
/// left of the transients, amplified the same way. `zeta` is the smallest
/// damping ratio of the modes (the reference fails on a case without
/// damping, so the value here is then never used). Claim x-drive-drift
/// takes the same.
pub fn settled_tolerance(case: &ForcedCase) -> Tolerance {
    let zeta = least_damping_ratio(&case.system).unwrap_or(1.0);
    let amplified = 1.0 / (2.0 * zeta);
    let integration = Tolerance::integration(RTOL).rel;
    Tolerance::truncation(case.amplitude * amplified + integration + (-SETTLE).exp() * amplified)
}

/// The steady state of a variant of the damped Eq. (8), its gyroscopic
/// matrix times `g` and its circulatory matrix times `h_factor`, by a dense
/// LU solve of `Z(n Omega) q = F` (regular with damping).
fn dense_variant(
    system: &crate::system::System,
    h: &Harmonic,
    g: f64,
    h_factor: f64,
) -> Result<Vec<C64>, Undecided> {
    let mut lin = Linear::of(system);
    lin.G *= g;
    lin.H *= h_factor;
    let z = lin.dynamic_stiffness(system.rotor.speed, h.order * system.rotor.speed);
    let n = system.dof();
    let mut f = DVector::from_element(n, C64::new(0.0, 0.0));
    f[0] = h.fx;
    f[1] = h.fy;
    f[2] = h.torque;
    let q = z
        .lu()
        .solve(&f)
        .ok_or_else(|| Undecided("the variant of the model is singular here".into()))?;
    Ok(q.iter().copied().collect())
}
