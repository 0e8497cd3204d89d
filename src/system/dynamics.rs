//! The nonlinear equations of motion, from the Lagrangian by automatic
//! differentiation, and their integration in time.
//!
//! In the frame that turns at `Omega` the Lagrangian has no explicit time,
//! so Lagrange's equations read `M(q, q') q'' = L_q - L_{q'q} q' + Q`, with
//! `M = L_{q'q'}`. Every derivative comes from [`super::lagrangian`]; none is
//! typed out. The free system (no applied torque, no damping) conserves the
//! inertial energy and the angular momentum about the bearing centre;
//! [`invariants`] computes both from positions and velocities directly.

use super::lagrangian::HyperDual;
use super::layout::System;
use nalgebra::{DMatrix, DVector};
use ode_solvers::dop853::Dop853;

/// The generalized forces of the viscous dampers at `(q, q')`, from their
/// physical definition: the bearing damper pushes against the rotor
/// centre's velocity in the fixed frame, `-c_b (x' - Omega y, y' + Omega x)`
/// in rotating coordinates; an absorber's damper against its speed along
/// the path, `-c s'`.
pub fn damping_forces(system: &System, q: &[HyperDual], qd: &[HyperDual]) -> Vec<HyperDual> {
    let omega = system.rotor.speed;
    let c_b = system.rotor.bearing_damping;
    let mut f = vec![HyperDual::constant(0.0); system.dof()];
    // the centre's inertial velocity, written in the turning frame
    let (vx, vy) = (qd[0] - q[1] * omega, qd[1] + q[0] * omega);
    f[0] = vx * -c_b;
    f[1] = vy * -c_b;
    for (k, a) in system.absorbers.iter().enumerate() {
        f[3 + k] = qd[3 + k] * -a.damping;
    }
    f
}

/// The parts of Lagrange's equations at `(q, q')`: the mass matrix
/// `M = L_{q'q'}`, the forces `L_q + Q` (with the dampers' generalized
/// forces `Q`), and the velocity term `L_{q'q} q'` of `d/dt L_{q'}`, so that
/// `M q'' = forces - velocity_terms`. A claim builds a wrong variant of the
/// equations from these pieces (for its negative control) without the model
/// knowing of it.
#[derive(Clone, Debug, PartialEq)]
pub struct LagrangeParts {
    /// `L_{q'q'}`.
    pub mass: DMatrix<f64>,
    /// `L_q + Q`.
    pub forces: DVector<f64>,
    /// `L_{q'q} q'`.
    pub velocity_terms: DVector<f64>,
}

impl LagrangeParts {
    /// `q''` from `M q'' = rhs`.
    pub fn solve(&self, rhs: &DVector<f64>) -> Result<Vec<f64>, String> {
        let chol = self
            .mass
            .clone()
            .cholesky()
            .ok_or_else(|| "the mass matrix is not positive definite".to_string())?;
        Ok(chol.solve(rhs).iter().copied().collect())
    }
}

/// The parts of Lagrange's equations at `(q, q')`, by automatic
/// differentiation of the Lagrangian, body by body: the Lagrangian is the
/// rotor's term, one term per absorber in `(x, y, mu, s_k)` and the
/// bearing's, so each derivative is the sum of the terms' derivatives over
/// the coordinates each term reads (the rotor's three, an absorber's four,
/// the bearing's two). That takes a fixed number of evaluations of each
/// term, a cost linear in the number of absorbers, where differentiating
/// the whole Lagrangian entry by entry is cubic; the sums are taken in the
/// order the whole Lagrangian adds its terms, so that both give the same
/// numbers (a test in `tests/model.rs` holds them equal).
pub fn lagrange_parts(system: &System, q: &[f64], qd: &[f64]) -> LagrangeParts {
    use super::lagrangian::{Angles, absorber_kinetic_at, bearing_potential, rotor_kinetic};
    let n = system.dof();
    let mut parts = LagrangeParts {
        mass: DMatrix::zeros(n, n),
        forces: DVector::zeros(n),
        velocity_terms: DVector::zeros(n),
    };
    let (q3, qd3) = ([q[0], q[1], q[2]], [qd[0], qd[1], qd[2]]);
    add_term(&mut parts, [0, 1, 2], q3, qd3, &|q, qd| {
        rotor_kinetic(system, q, qd)
    });
    for k in 0..system.absorbers.len() {
        let s = 3 + k;
        let angles = Angles::at(system, k, q[2], q[s]);
        add_term(
            &mut parts,
            [0, 1, 2, s],
            [q[0], q[1], q[2], q[s]],
            [qd[0], qd[1], qd[2], qd[s]],
            &|q, qd| absorber_kinetic_at(system, k, &angles, *q, *qd),
        );
    }
    add_term(&mut parts, [0, 1], [q[0], q[1]], [qd[0], qd[1]], &|q, _| {
        -bearing_potential(system, q[0], q[1])
    });
    let constant = |v: &[f64]| {
        v.iter()
            .map(|&x| HyperDual::constant(x))
            .collect::<Vec<_>>()
    };
    let damping = damping_forces(system, &constant(q), &constant(qd));
    for (f, d) in parts.forces.iter_mut().zip(&damping) {
        *f += d.a;
    }
    parts
}

/// One term of the Lagrangian, `term(q, q')` over the `M` coordinates
/// `own` of the model (`q` and `qd` are its values there), added into the
/// parts: `L_q`, `L_{q'q'}` and `L_{q'q} q'` over those coordinates.
fn add_term<const M: usize>(
    parts: &mut LagrangeParts,
    own: [usize; M],
    q: [f64; M],
    qd: [f64; M],
    term: &dyn Fn(&[HyperDual; M], &[HyperDual; M]) -> HyperDual,
) {
    // the values with infinitesimals e1 on coordinate `i` and e2 on `j`
    // (`M + k` is the rate of coordinate `k`)
    let seeded = |v: &[f64; M], i: Option<usize>, j: Option<usize>, offset: usize| {
        std::array::from_fn::<HyperDual, M, _>(|k| HyperDual {
            a: v[k],
            b: if Some(offset + k) == i { 1.0 } else { 0.0 },
            c: if Some(offset + k) == j { 1.0 } else { 0.0 },
            d: 0.0,
        })
    };
    let eval =
        |i: Option<usize>, j: Option<usize>| term(&seeded(&q, i, j, 0), &seeded(&qd, i, j, M));
    // q with its second infinitesimal along q' itself: a derivative along
    // q'_a of it is the directional one, sum_b L_{q'_a q_b} q'_b, in one
    // evaluation instead of one per b
    let along: [HyperDual; M] = std::array::from_fn(|k| HyperDual {
        a: q[k],
        b: 0.0,
        c: qd[k],
        d: 0.0,
    });
    for a in 0..M {
        parts.forces[own[a]] += eval(Some(a), None).b;
        for b in a..M {
            let v = eval(Some(M + a), Some(M + b)).d;
            parts.mass[(own[a], own[b])] += v;
            if a != b {
                parts.mass[(own[b], own[a])] += v;
            }
        }
        // d/dt (L_q'_a) contains L_{q'_a q_b} q'_b
        parts.velocity_terms[own[a]] += term(&along, &seeded(&qd, Some(a), None, 0)).d;
    }
}

/// `q''` at `(q, q')` by Lagrange's equations.
pub fn accelerations(system: &System, q: &[f64], qd: &[f64]) -> Result<Vec<f64>, String> {
    let parts = lagrange_parts(system, q, qd);
    parts.solve(&(&parts.forces - &parts.velocity_terms))
}

/// A law of motion: `q''` from `(q, q')`.
pub type Law<'a> = &'a (dyn Fn(&[f64], &[f64]) -> Result<Vec<f64>, String> + 'a);

/// Inertial energy (kinetic plus bearing) and angular momentum about the
/// bearing centre, from positions and velocities.
pub fn invariants(system: &System, q: &[f64], qd: &[f64]) -> (f64, f64) {
    let omega = system.rotor.speed;
    let (x, y, mu) = (q[0], q[1], q[2]);
    let (xd, yd, mud) = (qd[0], qd[1], qd[2]);
    let r = &system.rotor;
    // velocity in inertial terms, written in the frame turning at Omega
    let vel = |w: (f64, f64), wd: (f64, f64)| (wd.0 - omega * w.1, wd.1 + omega * w.0);
    let cross = |a: (f64, f64), b: (f64, f64)| a.0 * b.1 - a.1 * b.0;
    let vc = vel((x, y), (xd, yd));
    let mut energy = 0.5 * r.mass * (vc.0 * vc.0 + vc.1 * vc.1)
        + 0.5 * r.inertia * (omega + mud).powi(2)
        + 0.5 * r.bearing_stiffness * (x * x + y * y);
    let mut momentum = r.mass * cross((x, y), vc) + r.inertia * (omega + mud);
    let (sm, cm) = mu.sin_cos();
    let turn = |p: (f64, f64)| (cm * p.0 - sm * p.1, sm * p.0 + cm * p.1);
    for (k, a) in system.absorbers.iter().enumerate() {
        let (s, sd) = (q[3 + k], qd[3 + k]);
        let around = a.angle + s / a.path_radius;
        let u = (
            a.pivot_radius * a.angle.cos() + a.path_radius * around.cos(),
            a.pivot_radius * a.angle.sin() + a.path_radius * around.sin(),
        );
        let tu = turn(u);
        let along = turn((-around.sin(), around.cos()));
        let w = (x + tu.0, y + tu.1);
        let wd = (
            xd - mud * tu.1 + sd * along.0,
            yd + mud * tu.0 + sd * along.1,
        );
        let v = vel(w, wd);
        energy += 0.5 * a.mass * (v.0 * v.0 + v.1 * v.1);
        momentum += a.mass * cross(w, v);
    }
    (energy, momentum)
}

struct Free<'a> {
    dof: usize,
    law: Law<'a>,
    failed: std::rc::Rc<std::cell::RefCell<Option<String>>>,
}

impl ode_solvers::System<f64, DVector<f64>> for Free<'_> {
    fn system(&self, _t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let n = self.dof;
        let (q, qd) = (&y.as_slice()[..n], &y.as_slice()[n..]);
        match (self.law)(q, qd) {
            Ok(a) => {
                for k in 0..n {
                    dy[k] = qd[k];
                    dy[n + k] = a[k];
                }
            }
            Err(e) => {
                self.failed.borrow_mut().get_or_insert(e);
                dy.fill(0.0);
            }
        }
    }
}

/// At most this many steps per integration: a regular motion of the
/// catalogue's layouts takes a few thousand per revolution; an integration
/// that needs more (a wrong variant of the equations blowing up, or a
/// motion far outside the drawn regime) stops with an error at a bounded
/// cost instead of running towards a step-size underflow.
pub const MAX_STEPS: usize = 100_000;

/// Integrate the free system by Lagrange's equations from `(q0, qd0)` over
/// `duration` seconds with the Dormand-Prince 8(5,3) method at relative
/// tolerance `rtol`, in at most [`MAX_STEPS`] steps; returns the final
/// `(q, q')` and the number of accepted steps.
pub fn integrate(
    system: &System,
    q0: &[f64],
    qd0: &[f64],
    duration: f64,
    rtol: f64,
) -> Result<(Vec<f64>, Vec<f64>, usize), String> {
    let law = |q: &[f64], qd: &[f64]| accelerations(system, q, qd);
    integrate_law(&law, q0, qd0, duration, rtol, MAX_STEPS)
}

/// Integrate a law of motion (Lagrange's equations, or a variant a claim
/// builds from [`lagrange_parts`]) in at most `max_steps` steps.
pub fn integrate_law(
    law: Law<'_>,
    q0: &[f64],
    qd0: &[f64],
    duration: f64,
    rtol: f64,
    max_steps: usize,
) -> Result<(Vec<f64>, Vec<f64>, usize), String> {
    let n = q0.len();
    if qd0.len() != n {
        return Err(format!(
            "{} positions but {} velocities",
            q0.len(),
            qd0.len()
        ));
    }
    let mut y0 = DVector::zeros(2 * n);
    for k in 0..n {
        y0[k] = q0[k];
        y0[n + k] = qd0[k];
    }
    let failed = std::rc::Rc::new(std::cell::RefCell::new(None));
    let free = Free {
        dof: n,
        law,
        failed: failed.clone(),
    };
    // absolute tolerance scaled to the initial state, sparse output (one
    // record per accepted step: the last is at the end time exactly)
    let scale = y0
        .iter()
        .fold(0.0f64, |a, v| a.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let mut stepper = Dop853::from_param(
        free,
        0.0,
        duration,
        duration,
        y0,
        rtol,
        rtol * scale,
        0.9,
        0.0,
        0.333,
        6.0,
        duration,
        0.0,
        u32::try_from(max_steps).unwrap_or(u32::MAX),
        1000,
        ode_solvers::dop_shared::OutputType::Sparse,
    );
    let stats = stepper
        .integrate()
        .map_err(|e| format!("integration failed: {e}"))?;
    if let Some(e) = failed.borrow().clone() {
        return Err(e);
    }
    let y = stepper
        .y_out()
        .last()
        .cloned()
        .ok_or_else(|| "integration produced no output".to_string())?;
    let v: Vec<f64> = y.iter().copied().collect();
    Ok((
        v[..n].to_vec(),
        v[n..].to_vec(),
        stats.accepted_steps as usize,
    ))
}

/// `(D, Omega H)` of the dampers from their physical definition, by
/// automatic differentiation: `D = -dQ/dq'`, `Omega H = -dQ/dq` at rest.
pub fn damping_matrices(system: &System) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = system.dof();
    let mut d = DMatrix::zeros(n, n);
    let mut h = DMatrix::zeros(n, n);
    for j in 0..2 * n {
        let q: Vec<HyperDual> = (0..n)
            .map(|k| HyperDual {
                a: 0.0,
                b: if k == j { 1.0 } else { 0.0 },
                c: 0.0,
                d: 0.0,
            })
            .collect();
        let qd: Vec<HyperDual> = (0..n)
            .map(|k| HyperDual {
                a: 0.0,
                b: if n + k == j { 1.0 } else { 0.0 },
                c: 0.0,
                d: 0.0,
            })
            .collect();
        let f = damping_forces(system, &q, &qd);
        for i in 0..n {
            if j < n {
                h[(i, j)] = -f[i].b;
            } else {
                d[(i, j - n)] = -f[i].b;
            }
        }
    }
    (d, h)
}
