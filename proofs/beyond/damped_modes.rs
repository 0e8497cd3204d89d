//! Damped modes, for engineers: the decay rate light damping gives each
//! mode, to first order, from the undamped mode alone.
//!
//! With the model's viscous damping `D` (bearing and absorbers) and the
//! bearing damper's circulatory `H` (it acts in the fixed frame), Eq. (11)
//! becomes `(lambda^2 M + lambda (Omega G + D) + K + Omega H) phi = 0`
//! (beyond the paper, [`crate::modal::damped`]). For an undamped mode
//! `(lambda_0, phi)` of the gyroscopic system the left eigenvector is
//! `phi^H` (at `lambda_0 = i omega` the matrix `lambda_0^2 M + lambda_0
//! Omega G + K` is Hermitian), so the first-order shift is
//!
//! `delta lambda = -phi^H (lambda_0 D + Omega H) phi / phi^H (2 lambda_0 M
//! + Omega G) phi`,
//!
//! real: the damping sets the decay rate at first order and moves the
//! frequency only at second. The gyroscopic term in the denominator is
//! what a non-rotating system lacks (there the classical modal damping
//! `phi^H D phi / (2 phi^H M phi)` results); the circulatory term in the
//! numerator is the bearing damper's drag on a whirl, which depends on its
//! direction.
//!
//! Reference: the modes of the damped model (the dense solve of
//! [`crate::modal::damped`]) of a drawn balanced layout with damping
//! `c_b = kappa w_b 2 m_tot omega_max` on the bearing and `c_i = kappa w_i
//! 2 m_i omega_max` on each absorber (`w` drawn in `[0.2, 1]`, `omega_max`
//! the largest undamped frequency, `kappa = 1e-6`): `Re lambda` of the
//! damped eigenvalue nearest each undamped mode that stands apart (a
//! single eigenvalue, well separated and away from every absorber's own
//! frequency, as x-mode-purity selects). Candidate: `Re (lambda_0 + delta
//! lambda)` from the undamped mode ([`crate::modal::of`]), for modes on
//! the imaginary axis to round-off (a fluttering layout's modes are left
//! out: the formula needs `lambda_0 = i omega`). Tolerance: from the
//! check's own error terms on each case, the second order (ten times the
//! square of the largest shift over the mode's gap to the nearest other
//! eigenvalue) and the round-off of the damped solve's eigenvalue (that of
//! the largest eigenvalue times the mode's separation); the largest over
//! the modes chosen. (It was a stated thousandth of the largest shift, a
//! thousand times more than the residuals needed.) Repeated modes (clusters) are not covered: damping splits
//! them by degenerate perturbation, which the formula is not. The dense
//! damped solve is the same solver as the undamped one with the dampers
//! added (`tests/modal.rs` holds its shapes to the damped equation).

use super::mode_purity::standing_apart;
use crate::claim::*;
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self, C64};
use crate::system::System;
use nalgebra::DVector;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        NonGyroscopic = "non-gyroscopic": "the classical modal damping, -phi^H (lambda_0 D + Omega H) phi / (2 lambda_0 phi^H M phi), as if the rotor did not spin",
        NoCirculatory = "no-circulatory": "the bearing damper taken as a plain viscous damper in the rotating frame (no Omega H term)",
        OppositeCirculatory = "opposite-circulatory": "the circulatory term with the opposite sign (a damper turning with the rotor)",
        PhiTranspose = "phi-transpose": "the left eigenvector taken as phi^T instead of phi^H",
    }
}

static META: Meta = Meta {
    id: "x-damped-modes",
    title: "damped modes: light damping sets the decay rate from the undamped mode",
    source: Source {
        equation: "extends Eq. (11)",
        section: "beyond",
    },
    statement: r"\operatorname{Re}\lambda = \operatorname{Re}\left(-\frac{\phi^H(\lambda_0 D + \Omega H)\phi}{\phi^H(2\lambda_0 M + \Omega G)\phi}\right) + O(c^2) \text{ for each well-separated undamped mode } (\lambda_0, \phi)",
    printed: r"\text{(not in the paper: its model is undamped)}",
    correction: None,
    reference: "the modes of the damped model of a drawn balanced layout (bearing and absorber dampers, kappa = 1e-6 of critical at the largest frequency): Re lambda of the damped eigenvalue nearest each well-separated undamped mode",
    candidate: "Re (lambda_0 + delta lambda) with delta lambda = -phi^H (lambda_0 D + Omega H) phi / phi^H (2 lambda_0 M + Omega G) phi, from the undamped mode",
    mutations: Mutant::LIST,
};

/// A balanced, undamped layout and the weights of its dampers.
#[derive(Clone, Debug, serde::Serialize)]
pub struct DampedCase {
    /// The layout (undamped).
    pub system: System,
    /// The bearing damper's weight `w_b`.
    pub bearing: f64,
    /// Each absorber's damper's weight `w_i`.
    pub absorbers: Vec<f64>,
}

/// The damping's size relative to critical at the largest frequency.
const KAPPA: f64 = 1e-6;

/// The factor on the second-order estimate `|delta lambda|^2 / gap` in the
/// tolerance: the estimate is of the order of the neglected term, not a
/// bound on it.
const SECOND_ORDER: f64 = 10.0;

impl DampedCase {
    /// The layout with its dampers, for the largest undamped frequency
    /// `omega_max`.
    pub fn damped(&self, omega_max: f64) -> System {
        let mut s = self.system.clone();
        s.rotor.bearing_damping = KAPPA * self.bearing * 2.0 * s.total_mass() * omega_max;
        for (a, w) in s.absorbers.iter_mut().zip(&self.absorbers) {
            a.damping = KAPPA * w * 2.0 * a.mass * omega_max;
        }
        s
    }
}

/// Undamped modes `(lambda_0, phi, separation)` (the separation of
/// [`modal::Modes::separation`], the largest `|lambda|` over the distance
/// to the nearest other eigenvalue), and the largest frequency.
type Separated = (Vec<(C64, DVector<C64>, f64)>, f64);

/// The well-separated undamped modes `(lambda_0, phi, separation)` of a
/// layout with `Im lambda_0 > 0`, and the largest frequency.
fn separated(system: &System) -> Result<Separated, Undecided> {
    let modes = modal::of(system)?;
    let largest = modes
        .modes
        .iter()
        .map(|m| m.lambda.norm())
        .fold(0.0, f64::max);
    // on the imaginary axis to round-off (the rule of `cpva modes`'s
    // growth): the formula needs lambda_0 = i omega
    let n = system.dof();
    let on_axis = |m: &modal::Mode| {
        m.lambda.re.abs()
            <= crate::numeric::Tolerance::roundoff(n).bound(modes.separation(m.cluster) * largest)
    };
    let chosen = standing_apart(system, &modes)
        .filter(|m| m.lambda.im > 0.0 && on_axis(m))
        .map(|m| (m.lambda, m.shape.clone(), modes.separation(m.cluster)))
        .collect();
    Ok((chosen, largest))
}

/// The first-order shift of an undamped mode by the dampers of `damped`,
/// the candidate's form: with or without the gyroscopic term and the
/// circulatory term.
fn shift(damped: &System, lambda: C64, phi: &DVector<C64>, form: Form<Mutant>) -> C64 {
    let lin = crate::system::Linear::of(damped);
    let omega = damped.rotor.speed;
    let c = |m: &nalgebra::DMatrix<f64>| m.map(|v| C64::new(v, 0.0));
    let left = if form == Form::Mutant(Mutant::PhiTranspose) {
        phi.transpose()
    } else {
        phi.adjoint()
    };
    let quad = |m: &nalgebra::DMatrix<C64>| (&left * m * phi)[(0, 0)];
    let circulatory = match form {
        Form::Mutant(Mutant::NoCirculatory) => C64::new(0.0, 0.0),
        Form::Mutant(Mutant::OppositeCirculatory) => -quad(&c(&(&lin.H * omega))),
        _ => quad(&c(&(&lin.H * omega))),
    };
    let numerator = lambda * quad(&c(&lin.D)) + circulatory;
    let gyroscopic = if form == Form::Mutant(Mutant::NonGyroscopic) {
        C64::new(0.0, 0.0)
    } else {
        quad(&c(&(&lin.G * omega)))
    };
    let denominator = lambda * 2.0 * quad(&c(&lin.M)) + gyroscopic;
    -numerator / denominator
}

/// Balanced layouts whose modes the solve resolves and that have a
/// well-separated mode, with damper weights.
pub fn arb_damped_case() -> impl Strategy<Value = DampedCase> {
    (
        arb_resolved_system(),
        0.2f64..1.0,
        prop::collection::vec(0.2f64..1.0, 40),
    )
        .prop_filter_map(
            "weights for every absorber, and a well-separated mode",
            |(system, bearing, weights)| {
                let absorbers = weights.get(..system.absorbers.len())?.to_vec();
                if !separated(&system).is_ok_and(|(chosen, _)| !chosen.is_empty()) {
                    return None;
                }
                Some(DampedCase {
                    system,
                    bearing,
                    absorbers,
                })
            },
        )
}

fn cases() -> BoxedStrategy<DampedCase> {
    arb_damped_case().boxed()
}

fn reference(case: &DampedCase) -> Result<Reference, Undecided> {
    let (chosen, largest) = separated(&case.system)?;
    if chosen.is_empty() {
        return Err(Undecided("no well-separated mode".into()));
    }
    let damped = case.damped(largest);
    let modes = modal::damped(&damped)?;
    let mut values = Vec::with_capacity(chosen.len());
    for (lambda, _, _) in &chosen {
        let nearest = modes
            .modes
            .iter()
            .map(|m| m.lambda)
            .min_by(|a, b| (a - lambda).norm().total_cmp(&(b - lambda).norm()))
            .ok_or(Undecided("no damped mode".into()))?;
        values.push(nearest.re);
    }
    // the size of the computed decay rates
    let scale = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    Ok(Reference { values, scale })
}

fn candidate(case: &DampedCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (chosen, largest) = separated(&case.system)?;
    let damped = case.damped(largest);
    let shifts: Vec<C64> = chosen
        .iter()
        .map(|(lambda, phi, _)| shift(&damped, *lambda, phi, form))
        .collect();
    let values = chosen
        .iter()
        .zip(&shifts)
        .map(|((lambda, _, _), d)| (lambda + d).re)
        .collect();
    // the size of the shifts (not of lambda_0's round-off real part)
    let scale = shifts.iter().fold(0.0f64, |m, d| m.max(d.norm()));
    Ok(Candidate::all(values, scale))
}

fn tolerance(case: &DampedCase) -> Tolerance {
    // the error terms, per mode: the second order, the square of the
    // largest first-order shift over the gap to the nearest other
    // eigenvalue (largest / separation), times SECOND_ORDER; and the
    // round-off of the damped solve's eigenvalue, that of the largest
    // eigenvalue amplified by the mode's separation
    let Ok((chosen, largest)) = separated(&case.system) else {
        return Tolerance::exact();
    };
    let damped = case.damped(largest);
    let shift_max = chosen
        .iter()
        .map(|(lambda, phi, _)| shift(&damped, *lambda, phi, Form::Printed).norm())
        .fold(0.0, f64::max);
    let n = case.system.dof();
    let bound = chosen
        .iter()
        .map(|&(_, _, separation)| {
            SECOND_ORDER * shift_max * shift_max * separation / largest
                + Tolerance::roundoff(n).bound(largest * separation)
        })
        .fold(0.0, f64::max);
    Tolerance::absolute(bound)
}

fn component(_case: &DampedCase, index: usize) -> String {
    format!("Re lambda of well-separated mode {index} (Im > 0, by frequency)")
}

/// The catalogue entry.
pub static CLAIM: Numeric<DampedCase, Mutant> = Numeric {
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
