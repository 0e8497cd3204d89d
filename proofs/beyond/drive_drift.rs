//! Beyond the paper: why a rotor held by a constant drive torque drifts,
//! and at what rate. The drive of [`crate::simulate::simulate`] balances
//! the loads' mean torque about the rotor centre, `-N L S_0` (the term of
//! Eq. (21) that would spin the rotor up). What it leaves are the mean
//! torques of second order in the vibration: the angular momentum about
//! the bearing centre changes at the external torques' moment about that
//! centre, and besides the prescribed moment about the rotor centre two of
//! them have a mean when the rotor centre whirls:
//!
//! - the net load force acting at the displaced rotor centre, `R_c x F`,
//!   whose mean over a period of order `n` is `(1/2) Re(X conj(F_y) - Y
//!   conj(F_x))` (rotating-frame amplitudes of the rotor centre `X, Y` and
//!   of the force `F_x, F_y`; the cross product does not depend on the
//!   frame);
//! - the bearing damper, `-c_b R_c x V` with `V` the rotor centre's
//!   velocity in the fixed frame: with `z = x + i y` in the turning frame
//!   `Im(conj(Z) dZ/dt) = (x y' - y x') + Omega |z|^2`, whose mean is `n
//!   Omega Im(X conj(Y)) + (Omega / 2)(|X|^2 + |Y|^2)`.
//!
//! The bearing spring is central and isotropic (no moment), the absorbers'
//! damping is internal, and in the steady state the orbital angular
//! momentum and the absorbers' are constant on average, so the rotor's
//! rotation speeds up at `J_tot mu'' = T_2`, the sum of the two over the
//! forced orders: `mu` grows as `T_2 t^2 / (2 J_tot)`. That is the drift a
//! user of `cpva simulate --drive torque` sees (the default drive holds
//! the mean speed with a governor and has none).
//!
//! **Check.** The reference simulates the damped nonlinear model as claim
//! x-time-domain does and reads the curvature `c` of the rotation's slow
//! part from the least-squares fit of its last revolutions (mean, drift,
//! curvature and harmonics together): `mu'' = 2 c`. The candidate is `T_2
//! / J_tot`, the two mean torques summed over the damped linear model's
//! steady state, order by order. The simulation never forms a mean
//! torque; the tolerance's scale, `(|load| + |damper|) / J_tot`, is taken
//! from the candidate's two terms (it sets how much is allowed, not what
//! is compared). The two terms nearly cancel (on the damped example 7.3e-8
//! and -6.9e-8 N m, generic for light absorbers), so the check pins `T_2`
//! only to the tolerance times the terms' sum: on the example the
//! simulated curvature gives `T_2` to 2.5e-4 of itself, which is a
//! measurement, not what the check guarantees. Negative controls: each
//! term alone, the damper written in the turning frame (its `Omega
//! |z|^2` missing), its rate term with a factor 1/2 (the mean of `x y' - y
//! x'` taken as if it were a product of two amplitudes), and the rotor's
//! inertia `J_r` for `J_tot`. Tolerance: as x-time-domain's (the terms
//! left out are third order, amplified by the least damped mode; the
//! integration's share is the run's relative tolerance, not derived for a
//! curvature).

use crate::claim::*;
use crate::response::Plant;
use crate::response::table::harmonics;
use crate::simulate::steady_run;
use crate::simulate::strategy::{ForcedCase, arb_forced_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        WithoutDamper = "without-damper": "the load force's moment at the whirling rotor centre alone (the bearing damper's mean torque left out)",
        WithoutLoadMoment = "without-load-moment": "the bearing damper's mean torque alone (the load force at the displaced centre left out)",
        DamperInTurningFrame = "damper-in-turning-frame": "the damper's torque from the rotating-frame velocity (its Omega |z|^2 part missing)",
        HalfRateTerm = "half-rate-term": "the mean of x y' - y x' taken with a factor 1/2, n Omega Im(X conj Y) / 2",
        RotorInertia = "rotor-inertia": "the rotor's own inertia J_r for J_tot (the absorbers' share of the spin left out)",
    }
}

static META: Meta = Meta {
    id: "x-drive-drift",
    title: "under a constant drive torque the rotor's rotation drifts at the second-order mean torques",
    source: Source {
        equation: "Eq. (21)",
        section: "beyond §3",
    },
    statement: r"\text{with the loads' mean torque balanced by a constant drive, } J_{tot}\,\ddot\mu = T_2 = \sum_n \tfrac12\operatorname{Re}(X\bar F_y - Y\bar F_x) - c_b\big[n\Omega\operatorname{Im}(X\bar Y) + \tfrac{\Omega}{2}(|X|^2 + |Y|^2)\big]",
    printed: r"\text{(not in the paper: Eq. (21) has the mean load torque only)}",
    correction: None,
    reference: "the damped nonlinear model driven by the substructure loads with the constant drive torque, integrated 25 e-folds of its least damped mode; twice the curvature of the rotation's slow part (its acceleration), fitted by least squares with the harmonics over the last 4 revolutions",
    candidate: "the two mean torques summed over the damped linear model's steady state (response::Plant), order by order, over J_tot",
    mutations: Mutant::LIST,
};

/// The amplitudes drawn (those of x-time-domain).
pub const AMPLITUDES: std::ops::Range<f64> = super::time_domain::AMPLITUDES;

/// The two mean torques of the steady state: the load force's moment at
/// the whirling rotor centre, and the bearing damper's (with or without
/// its `Omega |z|^2` part), N m.
pub fn mean_torques(
    system: &crate::system::System,
    fixed_frame: bool,
) -> Result<(f64, f64), String> {
    torques(system, fixed_frame, 1.0)
}

/// [`mean_torques`] with the damper's rate term times `rate` (a planted
/// slip at 1/2).
fn torques(
    system: &crate::system::System,
    fixed_frame: bool,
    rate: f64,
) -> Result<(f64, f64), String> {
    let plant = Plant::of(system).map_err(|e| e.to_string())?;
    let omega = system.rotor.speed;
    let cb = system.rotor.bearing_damping;
    let (mut load, mut damper) = (0.0, 0.0);
    for h in harmonics(system)? {
        let s = plant.steady(&h).map_err(|e| e.to_string())?;
        let (x, y) = (s.rotor[0], s.rotor[1]);
        load += 0.5 * (x * h.fy.conj() - y * h.fx.conj()).re;
        let orbit = if fixed_frame {
            0.5 * omega * (x.norm_sqr() + y.norm_sqr())
        } else {
            0.0
        };
        damper -= cb * (rate * h.order * omega * (x * y.conj()).im + orbit);
    }
    Ok((load, damper))
}

/// The size the tolerance is taken against: the two terms' sizes over
/// `J_tot`, rad/s^2.
fn scale(case: &ForcedCase) -> Result<f64, Undecided> {
    let (load, damper) = mean_torques(&case.system, true)?;
    Ok((load.abs() + damper.abs()) / case.system.total_inertia())
}

fn cases() -> BoxedStrategy<ForcedCase> {
    arb_forced_case(AMPLITUDES).boxed()
}

fn reference(case: &ForcedCase) -> Result<Reference, Undecided> {
    let run = steady_run(&case.system, &mut |_| {})?;
    Ok(Reference {
        values: vec![2.0 * run.fitted.curvature[2]],
        scale: scale(case)?,
    })
}

fn candidate(case: &ForcedCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let s = &case.system;
    let fixed = form != Form::Mutant(Mutant::DamperInTurningFrame);
    let rate = if form == Form::Mutant(Mutant::HalfRateTerm) {
        0.5
    } else {
        1.0
    };
    let (load, damper) = torques(s, fixed, rate)?;
    let t2 = match form {
        Form::Mutant(Mutant::WithoutDamper) => load,
        Form::Mutant(Mutant::WithoutLoadMoment) => damper,
        _ => load + damper,
    };
    let inertia = if form == Form::Mutant(Mutant::RotorInertia) {
        s.rotor.inertia
    } else {
        s.total_inertia()
    };
    Ok(Candidate::all(vec![t2 / inertia], scale(case)?))
}

fn tolerance(case: &ForcedCase) -> Tolerance {
    super::time_domain::settled_tolerance(case)
}

fn component(_case: &ForcedCase, _index: usize) -> String {
    "mu'' = T_2 / J_tot (rad/s^2)".into()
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
