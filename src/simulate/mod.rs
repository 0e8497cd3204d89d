//! The forced time domain: the nonlinear equations of motion from the
//! Lagrangian ([`crate::system::dynamics`]) driven by the substructure
//! loads of §2, integrated in time, and the steady harmonics read off the
//! simulated motion.
//!
//! **The loads.** Substructure `k` pushes on the rotor at its attachment,
//! radius `L` at angle `psi_k` on the rotor body, with the reactions
//! `(R_1, R_2)(Omega t + psi_k)` of Eq. (2) in the body's own radial and
//! tangential directions (`R_2` against the rotation,
//! [`Substructures::reaction_vector`]). The loads are prescribed functions
//! of time at the mean speed, as Eq. (2) writes them. Each substructure's
//! force is summed directly at every instant (no Fourier series of the net
//! loads, no Eq. (4)-(7)); its virtual work in the frame turning at
//! `Omega` gives the generalized forces: on `x, y` the force turned by the
//! body's rotation `mu` into that frame, on `mu` its moment about the
//! rotor centre. The absorbers carry none of it.
//!
//! **The mean speed is held.** The constant part of the load torque
//! (`-N L S_0`, the term of Eq. (21) that would spin the rotor up) is
//! balanced by a constant drive torque of the opposite sign, computed as
//! the mean of the directly summed torque over one revolution. What it
//! leaves, the mean torques of second order in the vibration, makes the
//! rotation drift (claim x-drive-drift), unless a [`Governor`] holds it
//! ([`simulate_governed`]; `cpva simulate`'s default). The rotor
//! starts at rest in the turning frame (`q = 0`, absorbers at the bottom
//! of their paths, no vibration) except for its rotation rate:
//! `mu'(0) = P(0) / J_tot`, with `P` the zero-mean antiderivative of the
//! load torque, so that the angular momentum about the bearing centre
//! oscillates about its steady value and the rigid-body rotation does not
//! drift (from rest it would drift at `-P(0) / J_tot` forever: nothing
//! damps it).
//!
//! **Settling.** The transients die out at the rate of the least damped
//! mode of the damped linear model (beyond the paper: the paper's model
//! is undamped and its transients never die); [`settling_rate`] computes
//! it, and a system with an undamped mode is refused for a steady-state
//! reading.

use crate::numeric::Tolerance;
use crate::system::dynamics::lagrange_parts;
use crate::system::linear::{Linear, MU, S1};
use crate::system::{Substructures, System};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64 as C64;
use ode_solvers::dop853::Dop853;
use std::f64::consts::TAU;

pub mod detuning;
pub mod strategy;

/// Why a simulation or its reading failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimulateError {
    /// The system file has no substructures.
    #[error(
        "the file has no [substructures]: nothing forces the rotor (the simulation is driven by the substructure loads of §2)"
    )]
    NoLoads,
    /// The loads are invalid.
    #[error("{0}")]
    Loads(String),
    /// The damped linear model cannot be analysed.
    #[error("{0}")]
    Model(String),
    /// A mode of the damped linear model does not decay.
    #[error(
        "a mode of the linear model does not decay (rate {rate:e} 1/s at {frequency:e} rad/s): transients never die out, so no steady state can be read; give the bearing and the absorbers some damping (rotor.bearing_damping, damping of the groups)"
    )]
    Undamped {
        /// Its decay rate `-Re(lambda)`.
        rate: f64,
        /// Its frequency `|Im(lambda)|`.
        frequency: f64,
    },
    /// The integration failed.
    #[error("the integration failed at t = {t} s: {reason}")]
    Integration {
        /// Where.
        t: f64,
        /// Why.
        reason: String,
    },
    /// A reading of the motion was asked outside it.
    #[error("{0}")]
    Window(String),
}

/// The substructures' loads on the rotor at time `t` with the rotor body
/// turned by `mu` from the frame turning at `Omega`, plus the drive torque:
/// the generalized forces on `(x, y, mu)`.
pub fn load_forces(subs: &Substructures, omega: f64, t: f64, mu: f64, drive: f64) -> [f64; 3] {
    let (mut fx, mut fy, mut torque) = (0.0, 0.0, drive);
    for k in 1..=subs.n {
        // where substructure k acts and what it sees (psi_k, psi_k and 1
        // for an ideal one)
        let pose = subs.pose(k);
        let psi = pose.place;
        let (r1, r2) = subs.load(omega * t + pose.azimuth);
        let f = Substructures::reaction_vector(pose.amplitude * r1, pose.amplitude * r2, psi);
        let (c, s) = (psi.cos(), psi.sin());
        // the moment of the force at L (cos psi, sin psi) about the centre
        torque += subs.radius * (c * f.y - s * f.x);
        fx += f.x;
        fy += f.y;
    }
    // the body's basis is turned by mu from the turning frame
    let (sm, cm) = mu.sin_cos();
    [cm * fx - sm * fy, sm * fx + cm * fy, torque]
}

/// Samples per revolution that resolve the load torque's orders exactly.
fn samples(subs: &Substructures) -> usize {
    2 * (subs.truncation() + 1) + 3
}

/// The mean of the directly summed load torque over one revolution, and
/// `P(0)`: the zero-mean antiderivative of its oscillating part at
/// `t = 0`. Exact for the trigonometric polynomial the loads are (the
/// samples resolve every order).
pub fn torque_parts(subs: &Substructures, omega: f64) -> (f64, f64) {
    let m = samples(subs);
    let values: Vec<f64> = (0..m)
        .map(|i| load_forces(subs, omega, TAU * i as f64 / (m as f64 * omega), 0.0, 0.0)[2])
        .collect();
    let mean = values.iter().sum::<f64>() / m as f64;
    // T = sum a_n cos(n Omega t) + b_n sin(n Omega t): P(0) = -sum b_n / (n Omega)
    let mut p0 = 0.0;
    for n in 1..=subs.truncation() + 1 {
        let b: f64 = values
            .iter()
            .enumerate()
            .map(|(i, v)| v * (TAU * (n * i) as f64 / m as f64).sin())
            .sum::<f64>()
            * 2.0
            / m as f64;
        p0 -= b / (n as f64 * omega);
    }
    (mean, p0)
}

/// The eigenvalues of the damped linear model but the rigid-body
/// rotation's double zero: those of the first-order form of `M q'' +
/// (Omega G + D) q' + (K_b - Omega^2 K_Omega + Omega H) q = 0` less its
/// two of least modulus (the rotor's rotation has neither stiffness nor
/// damping; that defective pair is computed to about the square root of
/// the round-off, far below every other eigenvalue of the drawn layouts).
pub fn damped_modes(system: &System) -> Result<Vec<C64>, SimulateError> {
    let lin = Linear::of(system);
    let omega = system.rotor.speed;
    let n = system.dof();
    let k = lin.stiffness(omega) + &lin.H * omega;
    let c = &lin.G * omega + &lin.D;
    let chol = lin.M.clone().cholesky().ok_or_else(|| {
        SimulateError::Model("the mass matrix is not positive definite".to_string())
    })?;
    let minv_k = chol.solve(&k);
    let minv_c = chol.solve(&c);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -minv_k[(i, j)];
            a[(n + i, n + j)] = -minv_c[(i, j)];
        }
    }
    let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 10_000)
        .ok_or_else(|| SimulateError::Model("the damped modes did not converge".to_string()))?;
    let mut lambdas: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
    lambdas.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let largest = lambdas.last().map_or(0.0, |l| l.norm());
    let rigid = Tolerance::iterative(1e-6).bound(largest);
    if lambdas.len() < 3 || lambdas[1].norm() > rigid || lambdas[2].norm() <= rigid {
        return Err(SimulateError::Model(
            "the damped linear model's rigid-body rotation is not a clean double zero (an unbalanced layout, or a mode at a frequency near zero): no settling rate can be read from it".to_string(),
        ));
    }
    Ok(lambdas.split_off(2))
}

/// The decay rate of the least damped mode of the damped linear model,
/// and that mode's frequency: `min -Re(lambda)` over [`damped_modes`]. The
/// transients of a simulation die out at this rate; a mode that does not
/// decay is refused.
pub fn settling_rate(system: &System) -> Result<(f64, f64), SimulateError> {
    let modes = damped_modes(system)?;
    let largest = modes.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let worst = modes
        .iter()
        .map(|l| (-l.re, l.im.abs()))
        .fold((f64::INFINITY, 0.0), |w, v| if v.0 < w.0 { v } else { w });
    let n = system.dof();
    if worst.0 <= Tolerance::roundoff(8 * n * n).bound(largest) {
        return Err(SimulateError::Undamped {
            rate: worst.0,
            frequency: worst.1,
        });
    }
    Ok(worst)
}

/// The smallest damping ratio `-Re(lambda) / |lambda|` over
/// [`damped_modes`]: how much a lightly damped mode amplifies what reaches
/// it at its frequency (by `1 / (2 zeta)`).
pub fn least_damping_ratio(system: &System) -> Result<f64, SimulateError> {
    Ok(damped_modes(system)?
        .iter()
        .map(|l| -l.re / l.norm())
        .fold(f64::INFINITY, f64::min))
}

/// How a simulation is run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Revolutions integrated.
    pub revolutions: f64,
    /// Samples written per revolution.
    pub samples_per_revolution: usize,
    /// Local relative tolerance of the integrator.
    pub rtol: f64,
    /// At most this many steps per sample interval (the integration
    /// restarts at every sample).
    pub max_steps_per_sample: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            revolutions: 20.0,
            samples_per_revolution: 64,
            rtol: 1e-10,
            max_steps_per_sample: 20_000,
        }
    }
}

/// A simulated motion sampled on a uniform grid.
#[derive(Clone, Debug, PartialEq)]
pub struct History {
    /// The speed `Omega`.
    pub omega: f64,
    /// Sample times, `t_m = m 2 pi / (Omega M)`.
    pub t: Vec<f64>,
    /// Coordinates `q = (x, y, mu, s_1, ...)` at each sample.
    pub q: Vec<Vec<f64>>,
    /// Velocities at each sample.
    pub qd: Vec<Vec<f64>>,
    /// Samples per revolution `M`.
    pub per_revolution: usize,
    /// The drive torque that balances the loads' mean torque.
    pub drive: f64,
    /// The governor that held the mean speed, if one did.
    pub governor: Option<Governor>,
    /// Accepted integration steps.
    pub steps: usize,
}

struct Driven<'a> {
    system: &'a System,
    subs: Option<&'a Substructures>,
    drive: f64,
    /// The governor's stiffness and damping on `mu`.
    governor: (f64, f64),
    failed: std::rc::Rc<std::cell::RefCell<Option<String>>>,
}

impl ode_solvers::System<f64, DVector<f64>> for Driven<'_> {
    fn system(&self, _: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let n = self.system.dof();
        // time is carried as the last state variable (see [`simulate`])
        let t = y[2 * n];
        dy[2 * n] = 1.0;
        let (q, qd) = (&y.as_slice()[..n], &y.as_slice()[n..2 * n]);
        let parts = lagrange_parts(self.system, q, qd);
        let mut rhs = &parts.forces - &parts.velocity_terms;
        rhs[MU] -= self.governor.0 * q[MU] + self.governor.1 * qd[MU];
        if let Some(subs) = self.subs {
            let load = load_forces(subs, self.system.rotor.speed, t, q[MU], self.drive);
            for (i, f) in load.iter().enumerate() {
                rhs[i] += f;
            }
        }
        match parts.solve(&rhs) {
            Ok(a) => {
                for k in 0..n {
                    dy[k] = qd[k];
                    dy[n + k] = a[k];
                }
            }
            Err(e) => {
                self.failed.borrow_mut().get_or_insert(e);
                dy.fill(0.0);
                dy[2 * n] = 1.0;
            }
        }
    }
}

/// Simulate the forced nonlinear system from the start described in the
/// module documentation, one revolution at a time (`progress` hears the
/// fraction done after each).
pub fn simulate(
    system: &System,
    settings: &Settings,
    progress: &mut dyn FnMut(f64),
) -> Result<History, SimulateError> {
    simulate_governed(system, settings, None, progress)
}

/// [`simulate`] with a governor besides the constant drive torque (`None`:
/// the constant torque alone, which leaves the drift of claim
/// x-drive-drift).
pub fn simulate_governed(
    system: &System,
    settings: &Settings,
    governor: Option<Governor>,
    progress: &mut dyn FnMut(f64),
) -> Result<History, SimulateError> {
    let start = forced_start(system, governor, None)?;
    simulate_from(system, &start, settings, progress)
}

/// A governor that holds the rotor's mean speed: besides the constant
/// drive torque, `-J_tot (2 zeta_g w_g mu' + w_g^2 mu)`, a torsional
/// spring and damper to the frame turning at `Omega` acting on the
/// rotation alone. It takes the slow mean torques of second order (claim
/// x-drive-drift) and the speed the start's transients leave, so the
/// rotation settles at an offset instead of drifting. It is a real drive's
/// stiffness, and the vibration feels it: on a rigid rotor the rotation at
/// order `n` changes in size by `1 / sqrt(1 + r^4)`, `r = w_g / (n
/// Omega)`, but where absorbers have taken most of the rotation the
/// governor's damping `2 zeta_g w_g J_tot` is first order against what is
/// left (0.7 % at order 4 of `examples/four-bladed-damped.toml`); the
/// governed linear model (the dynamic stiffness with `K_g + i w D_g` added
/// on `mu`) is what a governed run settles on (`tests/simulate.rs`), and
/// the constant torque alone is what the catalogue's time-domain claims
/// compare with the paper's model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Governor {
    /// Its natural frequency `w_g`, rad/s.
    pub rate: f64,
    /// Its damping ratio `zeta_g`.
    pub damping_ratio: f64,
}

impl Governor {
    /// The governor of `cpva simulate` at speed `omega`: `w_g = Omega /
    /// 20`, `zeta_g = 1 / sqrt(2)` (its own e-fold takes 4.5 revolutions:
    /// at `Omega / 100` what the start's transients leave of it is still
    /// half the vibration after 40 revolutions).
    pub fn at(omega: f64) -> Governor {
        Governor {
            rate: omega / 20.0,
            damping_ratio: std::f64::consts::FRAC_1_SQRT_2,
        }
    }

    /// Its stiffness and damping on `mu` for a rotor of inertia `j`.
    pub fn gains(&self, j: f64) -> (f64, f64) {
        (
            j * self.rate * self.rate,
            2.0 * self.damping_ratio * self.rate * j,
        )
    }
}

/// The start of a forced run (the module's documentation): the loads of
/// the file, the constant drive torque that balances their mean, the
/// rotation rate that keeps the rigid rotation from drifting, and
/// `governor`. With `swing` (radians on the path) every absorber starts
/// that far along its path, at rest, the rotor at rest: without
/// substructures that is a free vibration (no loads, no drive).
pub fn forced_start(
    system: &System,
    governor: Option<Governor>,
    swing: Option<f64>,
) -> Result<Start<'_>, SimulateError> {
    let n = system.dof();
    let mut q = vec![0.0; n];
    if let Some(theta) = swing {
        for (k, a) in system.absorbers.iter().enumerate() {
            q[S1 + k] = theta * a.path_radius;
        }
    }
    let Some(subs) = system.substructures.as_ref() else {
        return match swing {
            Some(_) => Ok(Start {
                q,
                qd: vec![0.0; n],
                loads: None,
                drive: 0.0,
                governor,
            }),
            None => Err(SimulateError::NoLoads),
        };
    };
    subs.validate()
        .map_err(|e| SimulateError::Loads(e.to_string()))?;
    let (mean, p0) = torque_parts(subs, system.rotor.speed);
    let mut qd = vec![0.0; n];
    qd[MU] = p0 / system.total_inertia();
    Ok(Start {
        q,
        qd,
        loads: Some(subs),
        drive: -mean,
        governor,
    })
}

/// Where a simulation starts and what drives it.
#[derive(Clone, Debug, PartialEq)]
pub struct Start<'a> {
    /// The coordinates at `t = 0`.
    pub q: Vec<f64>,
    /// The velocities at `t = 0`.
    pub qd: Vec<f64>,
    /// The substructure loads, or none (a free motion).
    pub loads: Option<&'a Substructures>,
    /// A constant torque on the rotor besides them.
    pub drive: f64,
    /// A governor on the rotation besides the constant torque, or none.
    pub governor: Option<Governor>,
}

/// Simulate the nonlinear system from `start` (the forced run of
/// [`simulate`], or a free motion without loads).
pub fn simulate_from(
    system: &System,
    start: &Start<'_>,
    settings: &Settings,
    progress: &mut dyn FnMut(f64),
) -> Result<History, SimulateError> {
    let omega = system.rotor.speed;
    let n = system.dof();
    if start.q.len() != n || start.qd.len() != n {
        return Err(SimulateError::Window(format!(
            "a start of {} coordinates and {} velocities for a system of {n}",
            start.q.len(),
            start.qd.len()
        )));
    }
    let drive = start.drive;
    // the state is (q, q', t): the time is integrated as a state variable,
    // not taken from the integrator's clock, whose twelfth stage of the
    // Dormand-Prince 8(5,3) step is evaluated at the step's start instead
    // of its end (c_12 = 0 in the tableau of the ode_solvers crate, 1 in
    // Hairer's): a forced oscillator then loses the method's order and
    // the step size collapses; autonomous, the method is exact to order
    let mut y = DVector::zeros(2 * n + 1);
    for k in 0..n {
        y[k] = start.q[k];
        y[n + k] = start.qd[k];
    }
    let per = settings.samples_per_revolution.max(1);
    let period = TAU / omega;
    let dt = period / per as f64;
    let whole = settings.revolutions.ceil().max(0.0) as usize;
    let mut history = History {
        omega,
        t: vec![0.0],
        q: vec![y.as_slice()[..n].to_vec()],
        qd: vec![y.as_slice()[n..2 * n].to_vec()],
        per_revolution: per,
        drive,
        governor: start.governor,
        steps: 0,
    };
    let atol = absolute_tolerance(system, start, settings.rtol);
    // the first step of each interval: the mean accepted step of the
    // last one (a fresh start would ramp up from a tiny trial step)
    let mut first = dt / 8.0;
    for rev in 0..whole {
        for m in 1..=per {
            // one sample interval per integration (sparse output: the last
            // record is at its end exactly)
            let t0 = (rev * per + m - 1) as f64 * dt;
            let failed = std::rc::Rc::new(std::cell::RefCell::new(None));
            let driven = Driven {
                system,
                subs: start.loads,
                drive,
                governor: start
                    .governor
                    .map_or((0.0, 0.0), |g| g.gains(system.total_inertia())),
                failed: failed.clone(),
            };
            let mut stepper = Dop853::from_param(
                driven,
                t0,
                t0 + dt,
                dt,
                y.clone(),
                settings.rtol,
                atol,
                0.9,
                0.0,
                0.333,
                6.0,
                dt,
                first,
                u32::try_from(settings.max_steps_per_sample).unwrap_or(u32::MAX),
                1000,
                ode_solvers::dop_shared::OutputType::Sparse,
            );
            let outcome = stepper.integrate();
            if let Some(reason) = failed.borrow().clone() {
                return Err(SimulateError::Integration { t: t0, reason });
            }
            let stats = outcome.map_err(|e| SimulateError::Integration {
                t: t0,
                reason: e.to_string(),
            })?;
            history.steps += stats.accepted_steps as usize;
            first = dt / stats.accepted_steps.max(1) as f64;
            y = stepper
                .y_out()
                .last()
                .cloned()
                .ok_or_else(|| SimulateError::Integration {
                    t: t0,
                    reason: "no output".to_string(),
                })?;
            history.t.push((rev * per + m) as f64 * dt);
            history.q.push(y.as_slice()[..n].to_vec());
            history.qd.push(y.as_slice()[n..2 * n].to_vec());
        }
        progress((rev + 1) as f64 / whole as f64);
    }
    Ok(history)
}

/// The integrator's absolute tolerance: `rtol` times the size of the
/// motion the loads drive (the static deflection of the bearing under the
/// largest load, the rotation of the rotor under its torque at the speed,
/// and the arc an absorber moves with it, and their rates at the loads'
/// highest order) or of the start's largest coordinate, but never below the round-off of the equations
/// themselves: the centrifugal forces balanced at rest leave a noise of
/// `eps Omega^2 rho` in every acceleration, so of `eps Omega rho` in a
/// velocity over a revolution and `eps rho` in a position, which no step
/// size can integrate below (the floor is a few times that: `8 eps rho (1 +
/// Omega)`). One tolerance serves positions and velocities, so the
/// velocities' scale `(1 + n_max Omega)` loosens the positions' by as much.
pub fn absolute_tolerance(system: &System, start: &Start<'_>, rtol: f64) -> f64 {
    let r = &system.rotor;
    let (radius, force, orders) = start.loads.map_or((0.0, 0.0, 1), |s| {
        (s.radius, s.force_scale(), s.truncation() + 1)
    });
    let rho = system
        .absorbers
        .iter()
        .map(|a| a.arm())
        .fold(radius, f64::max);
    let translation = force / r.bearing_stiffness;
    let rotation = force * radius / (system.total_inertia() * r.speed * r.speed);
    // a free motion: the size of its start
    let started = start.q.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let motion = translation.max(rotation).max(rotation * rho).max(started);
    let rate = r.speed * orders as f64;
    let floor = Tolerance::roundoff(1).bound(rho * (1.0 + r.speed));
    (rtol * motion * (1.0 + rate)).max(floor)
}

/// The harmonics of a simulated motion over whole revolutions.
#[derive(Clone, Debug, PartialEq)]
pub struct Fitted {
    /// The orders fitted, `1..=max_order`.
    pub max_order: usize,
    /// Per coordinate: the complex amplitude `q_n` of each order, index
    /// `n - 1` (`q(t) = Re(q_n e^{i n Omega t})` plus the rest).
    pub amplitudes: Vec<Vec<C64>>,
    /// Per coordinate: the constant part, at the window's start.
    pub mean: Vec<f64>,
    /// Per coordinate: the linear drift `dq/dt` at the window's start (a
    /// rigid rotation's, for `mu`).
    pub drift: Vec<f64>,
    /// Per coordinate: half the second derivative of the slow part,
    /// `d^2 q / dt^2 / 2` (for `mu`, a mean torque of second order in the
    /// amplitude that the drive does not balance makes the rotation's
    /// rate drift).
    pub curvature: Vec<f64>,
    /// Per coordinate: the root-mean-square of what the fit leaves.
    pub residual: Vec<f64>,
}

/// Fit `mean + drift (t - t_0) + curvature (t - t_0)^2 + sum_n (a_n cos n
/// Omega t + b_n sin n Omega t)`, `n = 1..=max_order`, by least squares to
/// the samples in the `revolutions` whole revolutions that end the history
/// (`t_0` the first of them).
pub fn fit(
    history: &History,
    revolutions: usize,
    max_order: usize,
) -> Result<Fitted, SimulateError> {
    let per = history.per_revolution;
    let count = revolutions * per;
    if revolutions == 0 || count + 1 > history.t.len() {
        return Err(SimulateError::Window(format!(
            "a fit over {revolutions} revolutions needs {} samples, the history has {}",
            count + 1,
            history.t.len()
        )));
    }
    if 2 * max_order >= per {
        return Err(SimulateError::Window(format!(
            "{per} samples per revolution cannot resolve order {max_order}"
        )));
    }
    let start = history.t.len() - count;
    let t0 = history.t[start];
    let omega = history.omega;
    // the slow part's columns: 1, (t - t0) Omega, ((t - t0) Omega)^2
    const SLOW: usize = 3;
    let columns = SLOW + 2 * max_order;
    let basis = DMatrix::from_fn(count, columns, |row, col| {
        let t = history.t[start + row];
        let tau = (t - t0) * omega;
        match col {
            0 => 1.0,
            1 => tau,
            2 => tau * tau,
            _ => {
                let n = ((col - SLOW) / 2 + 1) as f64;
                if (col - SLOW).is_multiple_of(2) {
                    (n * omega * t).cos()
                } else {
                    (n * omega * t).sin()
                }
            }
        }
    });
    let svd = basis.clone().svd(true, true);
    let dof = history.q[0].len();
    let mut out = Fitted {
        max_order,
        amplitudes: Vec::with_capacity(dof),
        mean: Vec::with_capacity(dof),
        drift: Vec::with_capacity(dof),
        curvature: Vec::with_capacity(dof),
        residual: Vec::with_capacity(dof),
    };
    for c in 0..dof {
        let values = DVector::from_fn(count, |row, _| history.q[start + row][c]);
        let coef = svd
            .solve(&values, 0.0)
            .map_err(|e| SimulateError::Window(e.to_string()))?;
        let left = &values - &basis * &coef;
        out.mean.push(coef[0]);
        out.drift.push(coef[1] * omega);
        out.curvature.push(coef[2] * omega * omega);
        out.amplitudes.push(
            (0..max_order)
                .map(|k| C64::new(coef[SLOW + 2 * k], -coef[SLOW + 1 + 2 * k]))
                .collect(),
        );
        out.residual.push(left.norm() / (count as f64).sqrt());
    }
    Ok(out)
}

/// The e-folds of the least damped mode waited before the motion is read:
/// a transient as large as the response has fallen to `e^-25 = 1.4e-11`
/// of it.
pub const SETTLE: f64 = 25.0;

/// Whole revolutions over which the steady harmonics are fitted.
pub const FIT_REVOLUTIONS: usize = 4;

/// Samples per revolution of a steady-state run.
pub const SAMPLES: usize = 32;

/// Local relative tolerance of a steady-state run.
pub const RTOL: f64 = 1e-10;

/// A steady-state run: the motion after settling and its harmonics.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyRun {
    /// The decay rate of the least damped mode, and its frequency.
    pub rate: (f64, f64),
    /// Revolutions integrated.
    pub revolutions: usize,
    /// The fitted harmonics of the last [`FIT_REVOLUTIONS`] revolutions,
    /// orders `1..=2 (I + 1)` (the loads reach orders up to `I + 1`; the
    /// quadratic terms of the equations double them).
    pub fitted: Fitted,
    /// Accepted integration steps.
    pub steps: usize,
}

/// Simulate for [`SETTLE`] e-folds of the least damped mode and then
/// `extra` more revolutions, at [`SAMPLES`] per revolution and [`RTOL`]:
/// the history, the least damped mode's rate and frequency, and the
/// revolutions integrated.
pub fn settled(
    system: &System,
    extra: usize,
    progress: &mut dyn FnMut(f64),
) -> Result<(History, (f64, f64), usize), SimulateError> {
    let (settings, rate, revolutions) = settling_settings(system, extra)?;
    Ok((simulate(system, &settings, progress)?, rate, revolutions))
}

/// The settings of [`settled`]: [`SETTLE`] e-folds of the least damped
/// mode and `extra` revolutions more, at [`SAMPLES`] per revolution and
/// [`RTOL`]; with that mode's rate and frequency and the revolutions (for
/// a run from a start of one's own, [`simulate_from`]).
pub fn settling_settings(
    system: &System,
    extra: usize,
) -> Result<(Settings, (f64, f64), usize), SimulateError> {
    let rate = settling_rate(system)?;
    let period = TAU / system.rotor.speed;
    let settle = (SETTLE / (rate.0 * period)).ceil() as usize;
    let revolutions = settle + extra;
    let settings = Settings {
        revolutions: revolutions as f64,
        samples_per_revolution: SAMPLES,
        rtol: RTOL,
        ..Settings::default()
    };
    Ok((settings, rate, revolutions))
}

/// Simulate until the transients have died out ([`SETTLE`] e-folds of the
/// least damped mode), then fit the harmonics over [`FIT_REVOLUTIONS`]
/// revolutions.
pub fn steady_run(
    system: &System,
    progress: &mut dyn FnMut(f64),
) -> Result<SteadyRun, SimulateError> {
    let subs = system
        .substructures
        .as_ref()
        .ok_or(SimulateError::NoLoads)?;
    let (history, rate, revolutions) = settled(system, FIT_REVOLUTIONS, progress)?;
    let max_order = (2 * (subs.truncation() + 1)).min(SAMPLES / 2 - 1);
    let fitted = fit(&history, FIT_REVOLUTIONS, max_order)?;
    Ok(SteadyRun {
        rate,
        revolutions,
        fitted,
        steps: history.steps,
    })
}

/// The times at which coordinate `c` of a history crosses zero upwards,
/// each located inside its sample interval on the cubic that matches the
/// coordinate and its velocity at both ends (Hermite; error of the fourth
/// order in the interval), by bisection to round-off.
pub fn upward_crossings(history: &History, c: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 1..history.t.len() {
        let (t0, t1) = (history.t[k - 1], history.t[k]);
        let (y0, y1) = (history.q[k - 1][c], history.q[k][c]);
        if !(y0 < 0.0 && y1 >= 0.0) {
            continue;
        }
        let h = t1 - t0;
        let (d0, d1) = (history.qd[k - 1][c] * h, history.qd[k][c] * h);
        let cubic = |u: f64| {
            let (u2, u3) = (u * u, u * u * u);
            (2.0 * u3 - 3.0 * u2 + 1.0) * y0
                + (u3 - 2.0 * u2 + u) * d0
                + (-2.0 * u3 + 3.0 * u2) * y1
                + (u3 - u2) * d1
        };
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if cubic(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        out.push(t0 + 0.5 * (lo + hi) * h);
    }
    out
}
