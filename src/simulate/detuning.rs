//! The first-order detuning of a circular path, and the steady state it
//! predicts at large amplitude (beyond the paper).
//!
//! An absorber on a circular path of radius `r` swinging with the angle
//! `theta(t)` on its path feels the restoring term `n^2 Omega^2 sin(theta)`
//! where the linear model has `n^2 Omega^2 theta`: for small swings it is
//! a pendulum whose order falls with the amplitude `theta_0` as `n (1 -
//! theta_0^2 / 16)` ([`circular_order_ratio`]; claim x-circular-detuning
//! checks it on the free nonlinear model). [`detuned_steady`] applies that
//! law to the forced steady state: the damped Eq. (8) at one order with
//! each absorber's restoring stiffness scaled by the square of its order
//! ratio at the swing amplitude the solve itself gives (a fixed point: the
//! detuned absorber swings differently, which detunes it differently).
//!
//! **The mean speed.** A swinging absorber sits on average closer to the
//! rotor's centre: the mean inertia falls by `m l r theta_0^2 / 2` per
//! absorber. Held by a constant drive torque (as [`crate::simulate`] holds
//! it) the angular momentum's mean is kept, so the mean speed rises by
//! `sum(m l r theta_0^2) / (2 J_tot)` of itself while the loads keep their
//! frequency in time: the absorbers then sit above the order of the load,
//! against their own softening ([`Drive::Torque`]). A governor that holds
//! the speed has no such rise ([`Drive::Speed`]).
//!
//! Only the stiffness is detuned and only the mean speed raised; the
//! path's other nonlinear terms (the absorber's torque on the rotor, `m l
//! r (sin theta)''`, and its coupling to the rotor's acceleration, `m l
//! cos(theta) mu''`) are left linear: the claim x-large-amplitude bounds
//! what that leaves out.

use crate::response::Harmonic;
use crate::system::System;
use crate::system::linear::{Linear, S1};
use nalgebra::DVector;
use num_complex::Complex64 as C64;

/// The first-order law of a circular path: its order at the swing
/// amplitude `theta` (radians on the path) over its linear order, `1 -
/// theta^2 / 16` (the reciprocal of the pendulum's period series `1 +
/// theta^2 / 16 + ...`, to first order).
pub fn circular_order_ratio(theta: f64) -> f64 {
    1.0 - theta * theta / 16.0
}

/// The steady state of [`detuned_steady`].
#[derive(Clone, Debug)]
pub struct Detuned {
    /// Complex amplitudes of every coordinate, `x, y, mu, s_1, ...`
    /// (`q(t) = Re(q e^{i n Omega t})`).
    pub q: Vec<C64>,
    /// Each absorber's swing amplitude on its path, `|s| / r`, radians.
    pub swings: Vec<f64>,
    /// The rise of the mean speed over the nominal speed, `delta / Omega`
    /// (zero under [`Drive::Speed`]).
    pub speed_rise: f64,
    /// Fixed-point iterations taken.
    pub iterations: usize,
}

/// What holds the rotor's mean speed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Drive {
    /// A governor: the mean speed is the nominal speed.
    Speed,
    /// A constant drive torque: the mean angular momentum is kept, so the
    /// mean speed rises as the swings lower the mean inertia.
    Torque,
}

/// Iterations allowed before the fixed point is declared lost.
pub const MAX_ITERATIONS: usize = 500;

/// The damped Eq. (8) at the frequency of `h` (its order times the
/// nominal speed) with each absorber's restoring stiffness `m n^2 Omega^2`
/// scaled by `ratio(theta)^2` at its own swing amplitude `theta`, and under
/// [`Drive::Torque`] the whole model taken at the risen mean speed,
/// iterated from the linear steady state (`theta = 0`) until the swings
/// change by less than `1e-13` of the largest. `ratio` is
/// [`circular_order_ratio`] for a circular path (other laws serve as
/// planted errors). Fails where the damped dynamic stiffness is singular
/// (an undamped system at a mode) or where the iteration does not settle
/// (near the jump of a softening path, where the steady state near the
/// linear one ceases to exist).
pub fn detuned_steady(
    system: &System,
    h: &Harmonic,
    ratio: &dyn Fn(f64) -> f64,
    drive: Drive,
) -> Result<Detuned, String> {
    detuned_steady_from(system, h, ratio, drive, &vec![0.0; system.absorbers.len()])
}

/// [`detuned_steady`] iterated from the swings `start` (radians on the
/// path, one per absorber) instead of zero: from the linear steady state's
/// own swings, an undamped group at exact tuning (whose linear dynamic
/// stiffness is singular) is detuned before the first solve.
pub fn detuned_steady_from(
    system: &System,
    h: &Harmonic,
    ratio: &dyn Fn(f64) -> f64,
    drive: Drive,
    start: &[f64],
) -> Result<Detuned, String> {
    let linear = Linear::of(system);
    let omega = system.rotor.speed;
    let w = h.order * omega;
    let inertia = system.total_inertia();
    let mut f = DVector::from_element(system.dof(), C64::new(0.0, 0.0));
    f[0] = h.fx;
    f[1] = h.fy;
    f[2] = h.torque;
    let na = system.absorbers.len();
    let mut swings = start.to_vec();
    for iterations in 1..=MAX_ITERATIONS {
        let mut lin = linear.clone();
        for (k, theta) in swings.iter().enumerate() {
            lin.K_Omega[(S1 + k, S1 + k)] *= ratio(*theta).powi(2);
        }
        let speed_rise = match drive {
            Drive::Speed => 0.0,
            Drive::Torque => speed_rise(system, &swings, inertia),
        };
        let q = lin
            .dynamic_stiffness(omega * (1.0 + speed_rise), w)
            .lu()
            .solve(&f)
            .ok_or("the detuned dynamic stiffness is singular at this order")?;
        let next: Vec<f64> = (0..na)
            .map(|k| q[S1 + k].norm() / system.absorbers[k].path_radius)
            .collect();
        if next.iter().any(|v| !v.is_finite()) {
            return Err("the detuned steady state is not finite".into());
        }
        let largest = next.iter().fold(0.0f64, |a, v| a.max(*v));
        let change = next
            .iter()
            .zip(&swings)
            .fold(0.0f64, |a, (n, o)| a.max((n - o).abs()));
        swings = next;
        if change <= 1e-13 * largest {
            return Ok(Detuned {
                q: q.iter().copied().collect(),
                swings,
                speed_rise,
                iterations,
            });
        }
    }
    Err(format!(
        "the detuned steady state did not settle in {MAX_ITERATIONS} iterations (a softening path near its jump)"
    ))
}

/// The rise of the mean speed at constant mean angular momentum, `delta /
/// Omega = sum(m l r theta^2) / (2 J_tot)` (the mean of `2 l r (1 -
/// cos(theta))` is `l r theta_0^2 / 2` to leading order).
fn speed_rise(system: &System, swings: &[f64], inertia: f64) -> f64 {
    system
        .absorbers
        .iter()
        .zip(swings)
        .map(|(a, t)| a.mass * a.pivot_radius * a.path_radius * t * t)
        .sum::<f64>()
        / (2.0 * inertia)
}

/// The leading order of the departure of the rotation from the linear
/// steady state, for a layout whose absorbers form one group of `N_g`
/// tuned exactly to the order of a torque that drives them in unison (the
/// case of claim x-large-amplitude), at the group's complex swing `phi`
/// (radians on the path): the absorber row of Eq. (16) with the cubic part
/// of `sin(theta)` and the speed's rise carried to the right, solved with
/// the rotor row,
///
/// `E - E_lin = -(r / rho) phi |phi|^2 / 8 * (1 - s) / (1 + 2 i zeta J_tot
/// / (N_g m rho^2))`,
///
/// with `s = 8 N_g m l r / J_tot` under [`Drive::Torque`] (the speed's rise
/// against the softening) and `0` under [`Drive::Speed`], `zeta = c / (2 m
/// n Omega)` the absorbers' damping ratio. Undamped at held speed it is
/// `-(r / rho) phi |phi|^2 / 8`.
pub fn leading_departure(system: &System, phi: C64, drive: Drive) -> C64 {
    let a = &system.absorbers[0];
    let count = system.absorbers.len() as f64;
    let inertia = system.total_inertia();
    let (m, l, r, rho) = (a.mass, a.pivot_radius, a.path_radius, a.arm());
    let zeta = a.damping / (2.0 * m * a.order() * system.rotor.speed);
    let rise = match drive {
        Drive::Speed => 0.0,
        Drive::Torque => 8.0 * count * m * l * r / inertia,
    };
    let damped = C64::new(1.0, 2.0 * zeta * inertia / (count * m * rho * rho));
    -(r / rho) * phi * phi.norm_sqr() / 8.0 * (1.0 - rise) / damped
}

/// How far the circular paths' softening moves the rotor at one order, for
/// `cpva response`: the size of the detuned steady state's rotor motion
/// minus the linear one (`sqrt(|x|^2 + |y|^2) + L |mu|`, `L` the
/// substructure radius `arm`), over the locked rotor's `locked` (same
/// measure), at held speed, iterated from the linear swings. Only a
/// balanced layout (the linearization about `q = 0`).
pub fn departure(
    system: &System,
    h: &Harmonic,
    linear: &crate::response::Steady,
    locked: f64,
    arm: f64,
) -> Result<f64, String> {
    if !system.is_balanced() {
        return Err("an unbalanced layout (its response is about the relative equilibrium)".into());
    }
    let start: Vec<f64> = linear
        .absorbers
        .iter()
        .zip(&system.absorbers)
        .map(|(s, a)| s.norm() / a.path_radius)
        .collect();
    let d = detuned_steady_from(system, h, &circular_order_ratio, Drive::Speed, &start)?;
    let dx = d.q[0] - linear.rotor[0];
    let dy = d.q[1] - linear.rotor[1];
    let dmu = d.q[2] - linear.rotor[2];
    Ok(((dx.norm_sqr() + dy.norm_sqr()).sqrt() + arm * dmu.norm()) / locked)
}
