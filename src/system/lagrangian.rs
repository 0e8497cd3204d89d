//! The model is its Lagrangian: the kinetic energy of the rigid rotor and
//! of point-mass absorbers on circular paths, and the potential energy of
//! the isotropic bearing, written once, in inertial terms, in the frame
//! that turns at the mean speed `Omega` (so that the Lagrangian does not
//! depend on time). The linearized equations come from it by automatic
//! differentiation: second derivatives by hyper-dual numbers, one entry of
//! the Hessian per evaluation, exact to rounding.
//!
//! Coordinates: `x, y` (rotor centre along `e1, e2` of the frame turning at
//! `Omega t`), `mu` (rotor angle relative to `Omega t`), `s_i` (arc of
//! absorber `i` from its rest point at distance `l_i + r_i`).

use super::layout::System;
use nalgebra::DMatrix;
use std::ops::{Add, Mul, Neg, Sub};

/// `a + b e1 + c e2 + d e1 e2` with `e1^2 = e2^2 = 0`: `d` carries the mixed
/// second derivative.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HyperDual {
    /// Value.
    pub a: f64,
    /// First derivative along `e1`.
    pub b: f64,
    /// First derivative along `e2`.
    pub c: f64,
    /// Mixed second derivative.
    pub d: f64,
}

impl HyperDual {
    /// A constant.
    pub fn constant(a: f64) -> Self {
        HyperDual {
            a,
            b: 0.0,
            c: 0.0,
            d: 0.0,
        }
    }

    fn chain(self, f: f64, f1: f64, f2: f64) -> Self {
        HyperDual {
            a: f,
            b: f1 * self.b,
            c: f1 * self.c,
            d: f1 * self.d + f2 * self.b * self.c,
        }
    }

    /// `sin`.
    pub fn sin(self) -> Self {
        let (s, c) = self.a.sin_cos();
        self.chain(s, c, -s)
    }

    /// `(sin, cos)`, from one evaluation of the sine and cosine of the
    /// value (the same numbers [`HyperDual::sin`] and [`HyperDual::cos`]
    /// give apart).
    pub fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.a.sin_cos();
        (self.chain(s, c, -s), self.chain(c, -s, -c))
    }

    /// `(sin, cos)` from the sine and cosine of the value, computed
    /// beforehand: `sin_cos_from(x.a.sin_cos())` is `sin_cos()`, for a
    /// caller that takes several derivatives at one value.
    pub fn sin_cos_from(self, (s, c): (f64, f64)) -> (Self, Self) {
        (self.chain(s, c, -s), self.chain(c, -s, -c))
    }

    /// `cos`.
    pub fn cos(self) -> Self {
        let (s, c) = self.a.sin_cos();
        self.chain(c, -s, -c)
    }
}

impl Add for HyperDual {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        HyperDual {
            a: self.a + o.a,
            b: self.b + o.b,
            c: self.c + o.c,
            d: self.d + o.d,
        }
    }
}

impl Sub for HyperDual {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + (-o)
    }
}

impl Neg for HyperDual {
    type Output = Self;
    fn neg(self) -> Self {
        HyperDual {
            a: -self.a,
            b: -self.b,
            c: -self.c,
            d: -self.d,
        }
    }
}

impl Mul for HyperDual {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        HyperDual {
            a: self.a * o.a,
            b: self.a * o.b + self.b * o.a,
            c: self.a * o.c + self.c * o.a,
            d: self.a * o.d + self.b * o.c + self.c * o.b + self.d * o.a,
        }
    }
}

impl Mul<f64> for HyperDual {
    type Output = Self;
    fn mul(self, k: f64) -> Self {
        HyperDual {
            a: self.a * k,
            b: self.b * k,
            c: self.c * k,
            d: self.d * k,
        }
    }
}

type V2 = (HyperDual, HyperDual);

fn v_add(p: V2, q: V2) -> V2 {
    (p.0 + q.0, p.1 + q.1)
}

fn v_scale(p: V2, k: HyperDual) -> V2 {
    (p.0 * k, p.1 * k)
}

/// `z x p` (a quarter turn forward).
fn perp(p: V2) -> V2 {
    (-p.1, p.0)
}

fn norm2(p: V2) -> HyperDual {
    p.0 * p.0 + p.1 * p.1
}

/// The rotor's kinetic energy: its centre's translation and its spin, from
/// `q = (x, y, mu)` and `qd = (x', y', mu')` (further entries unread).
pub fn rotor_kinetic(system: &System, q: &[HyperDual], qd: &[HyperDual]) -> HyperDual {
    let omega = HyperDual::constant(system.rotor.speed);
    let (x, y) = (q[0], q[1]);
    let (xd, yd, mud) = (qd[0], qd[1], qd[2]);
    let r = &system.rotor;
    norm2(inertial((x, y), (xd, yd), omega)) * (0.5 * r.mass)
        + (omega + mud) * (omega + mud) * (0.5 * r.inertia)
}

/// The sines and cosines absorber `k`'s term takes at a configuration:
/// of its place `beta` on the rotor, of the angle `beta + s / r` around
/// its path's centre and of the rotor angle `mu`. Computed once for every
/// derivative taken there ([`super::dynamics::lagrange_parts`] takes
/// eighteen), they are most of the term's cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angles {
    beta: (f64, f64),
    around: (f64, f64),
    mu: (f64, f64),
}

impl Angles {
    /// The angles of absorber `k` at rotor angle `mu` and arc `s`.
    pub fn at(system: &System, k: usize, mu: f64, s: f64) -> Self {
        let a = &system.absorbers[k];
        Angles {
            beta: a.angle.sin_cos(),
            around: (a.angle + s * (1.0 / a.path_radius)).sin_cos(),
            mu: mu.sin_cos(),
        }
    }
}

/// Absorber `k`'s kinetic energy, from the rotor's coordinates and its own
/// arc: `q = (x, y, mu, s_k)`, `qd = (x', y', mu', s_k')`. An absorber's
/// energy depends on no other absorber's coordinates: the Lagrangian is a
/// sum of one such term per absorber, which
/// [`super::dynamics::lagrange_parts`] differentiates body by body.
pub fn absorber_kinetic(
    system: &System,
    k: usize,
    q: [HyperDual; 4],
    qd: [HyperDual; 4],
) -> HyperDual {
    let angles = Angles::at(system, k, q[2].a, q[3].a);
    absorber_kinetic_at(system, k, &angles, q, qd)
}

/// [`absorber_kinetic`] with the sines and cosines of the configuration
/// given (`angles` must be those of `q`'s values).
pub fn absorber_kinetic_at(
    system: &System,
    k: usize,
    angles: &Angles,
    q: [HyperDual; 4],
    qd: [HyperDual; 4],
) -> HyperDual {
    let omega = HyperDual::constant(system.rotor.speed);
    let a = &system.absorbers[k];
    let (x, y, mu, s) = (q[0], q[1], q[2], q[3]);
    let (xd, yd, mud, sd) = (qd[0], qd[1], qd[2], qd[3]);
    let (sm, cm) = mu.sin_cos_from(angles.mu);
    let turn = |p: V2| (cm * p.0 - sm * p.1, sm * p.0 + cm * p.1);
    let beta = HyperDual::constant(a.angle);
    let around = beta + s * (1.0 / a.path_radius);
    let (sb, cb) = beta.sin_cos_from(angles.beta);
    let (sa, ca) = around.sin_cos_from(angles.around);
    let pivot = (cb * a.pivot_radius, sb * a.pivot_radius);
    let on_path = (ca * a.path_radius, sa * a.path_radius);
    let u = v_add(pivot, on_path);
    let along = (-sa, ca);
    let w = v_add((x, y), turn(u));
    let wd = v_add(
        v_add((xd, yd), v_scale(perp(turn(u)), mud)),
        v_scale(turn(along), sd),
    );
    norm2(inertial(w, wd, omega)) * (0.5 * a.mass)
}

/// The bearing's potential energy at the centre `(x, y)`.
pub fn bearing_potential(system: &System, x: HyperDual, y: HyperDual) -> HyperDual {
    (x * x + y * y) * (0.5 * system.rotor.bearing_stiffness)
}

/// Inertial velocity of a point `w` moving at `wd` in the turning frame,
/// written in that frame: `w' + Omega z x w`.
fn inertial(w: V2, wd: V2, omega: HyperDual) -> V2 {
    v_add(wd, v_scale(perp(w), omega))
}

/// The coordinates absorber `k`'s term reads, `(x, y, mu, s_k)`, out of the
/// model's `q`.
pub fn absorber_coordinates<T: Copy>(v: &[T], k: usize) -> [T; 4] {
    [v[0], v[1], v[2], v[3 + k]]
}

/// The Lagrangian `T - V` at coordinates `q` and velocities `qd`: the
/// rotor's kinetic energy, each absorber's, less the bearing's potential.
pub fn lagrangian(system: &System, q: &[HyperDual], qd: &[HyperDual]) -> HyperDual {
    let mut t = rotor_kinetic(system, q, qd);
    for k in 0..system.absorbers.len() {
        t = t + absorber_kinetic(
            system,
            k,
            absorber_coordinates(q, k),
            absorber_coordinates(qd, k),
        );
    }
    t - bearing_potential(system, q[0], q[1])
}

/// The Hessian of the Lagrangian in `z = (q, qd)` at `(q0, qd0)`.
pub fn hessian(system: &System, q0: &[f64], qd0: &[f64]) -> DMatrix<f64> {
    let n = system.dof();
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..2 * n {
        for j in i..2 * n {
            let seed = |k: usize, v: f64| HyperDual {
                a: v,
                b: if k == i { 1.0 } else { 0.0 },
                c: if k == j { 1.0 } else { 0.0 },
                d: 0.0,
            };
            let q: Vec<HyperDual> = (0..n).map(|k| seed(k, q0[k])).collect();
            let qd: Vec<HyperDual> = (0..n).map(|k| seed(n + k, qd0[k])).collect();
            let l = lagrangian(system, &q, &qd);
            h[(i, j)] = l.d;
            h[(j, i)] = l.d;
        }
    }
    h
}

/// The linearization of the Lagrangian's equations of motion about
/// `q = 0, q' = 0`: `(M, Omega G, K_b - Omega^2 K_Omega)` from
/// `M = L_{q'q'}`, `Omega G = L_{q'q} - L_{q'q}^T`, `K = -L_{qq}`.
pub fn linearize(system: &System) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    linearize_at(system, &vec![0.0; system.dof()])
}

/// The generalized forces `L_q` at `(q, 0)` (rest in the turning frame),
/// by automatic differentiation: the reference for the closed form
/// [`super::linear::rest_forces`].
pub fn rest_forces(system: &System, q: &[f64]) -> Vec<f64> {
    let n = system.dof();
    (0..n)
        .map(|a| {
            let qs: Vec<HyperDual> = (0..n)
                .map(|k| HyperDual {
                    a: q[k],
                    b: if k == a { 1.0 } else { 0.0 },
                    c: 0.0,
                    d: 0.0,
                })
                .collect();
            let qd = vec![HyperDual::constant(0.0); n];
            lagrangian(system, &qs, &qd).b
        })
        .collect()
}

/// The Hessian `L_qq` at `(q, 0)`, entry by entry where it can be non-zero:
/// at rest two absorbers interact only through the rotor, so `L_qq` has
/// an arrow shape (full rows and columns for `x, y, mu`, the diagonal for
/// the arcs), and `L_{s_i s_j} = 0` for `i != j` by the form of the
/// Lagrangian (a sum of one term per absorber). About `4 n` entries of
/// `O(n)` each instead of the `(2 n)^2` of [`hessian`]; a test holds it
/// against the `q` block of [`hessian`].
pub fn rest_hessian(system: &System, q0: &[f64]) -> DMatrix<f64> {
    let n = system.dof();
    let mut h = DMatrix::zeros(n, n);
    let zero = vec![HyperDual::constant(0.0); n];
    let mut entry = |i: usize, j: usize| {
        let q: Vec<HyperDual> = (0..n)
            .map(|k| HyperDual {
                a: q0[k],
                b: if k == i { 1.0 } else { 0.0 },
                c: if k == j { 1.0 } else { 0.0 },
                d: 0.0,
            })
            .collect();
        let v = lagrangian(system, &q, &zero).d;
        h[(i, j)] = v;
        h[(j, i)] = v;
    };
    for i in 0..3.min(n) {
        for j in i..n {
            entry(i, j);
        }
    }
    for i in 3..n {
        entry(i, i);
    }
    h
}

/// Newton steps before the relative equilibrium is given up: from `q = 0`
/// it converges in a handful where it converges at all.
const NEWTON_STEPS: usize = 12;

/// Where Newton's method for the relative equilibrium stops: the largest
/// generalized force left, per unit of the force scale `k_r * arm + 1`.
const NEWTON_RESIDUAL: crate::numeric::Tolerance = crate::numeric::Tolerance::iterative(1e-12);

/// A residual this many times the first one means Newton runs away.
const NEWTON_DIVERGENCE: f64 = 1e6;

/// The arm (m) the force scale takes at least, so that a layout of tiny
/// absorbers still has a scale.
const SHORTEST_ARM: f64 = 1e-3;

/// The relative equilibrium of the undamped system: the configuration at
/// rest in the frame turning at `Omega` where every generalized force
/// vanishes, found by Newton's method from `q = 0` with `mu = 0` held (the
/// whole configuration may be turned about the centre without changing
/// anything, so `mu` is fixed to choose one). For a balanced layout it is
/// `q = 0`; otherwise the centrifugal pull of the absorbers offsets the
/// rotor centre and the absorbers. Returns the equilibrium and the largest
/// remaining generalized force.
///
/// The forces and the Newton matrix are the closed forms of
/// [`super::linear::rest_forces`] and [`super::linear::entries_at`] (the
/// stiffness `K_b - Omega^2 K_Omega` about the current configuration, an
/// arrow: the rotor's rows and columns and the arcs' diagonal), so each
/// step is solved by eliminating the arcs, in time linear in the number
/// of absorbers. At the equilibrium the force on `mu` vanishes by itself
/// (the centre's balance makes it zero); it is not held. A configuration
/// where an arc has no positive stiffness along its path (the absorber
/// swung to the side of its path or past it) is refused: it is not a rest
/// the absorber returns to.
pub fn relative_equilibrium(system: &System) -> Result<(Vec<f64>, f64), String> {
    use super::linear::{Part, S1, X, Y, entries_at, rest_forces};
    let n = system.dof();
    let na = system.absorbers.len();
    let omega2 = system.rotor.speed * system.rotor.speed;
    let mut q = vec![0.0; n];
    let force_scale = system.rotor.bearing_stiffness
        * system
            .absorbers
            .iter()
            .map(|a| a.arm())
            .fold(SHORTEST_ARM, f64::max)
        + 1.0;
    let mut first = None;
    for _ in 0..NEWTON_STEPS {
        let f = rest_forces(system, &q);
        let residual = f.iter().map(|v| v.abs()).fold(0.0, f64::max);
        if residual <= NEWTON_RESIDUAL.bound(force_scale) {
            return Ok((q, residual));
        }
        // Newton converges in a few steps or not at all: stop a run away
        let start = *first.get_or_insert(residual);
        if !residual.is_finite() || residual > NEWTON_DIVERGENCE * start {
            return Err(format!(
                "no relative equilibrium: Newton's method diverges from q = 0 (the generalized force grew from {start:.3e} to {residual:.3e}; is the speed above a critical speed?)"
            ));
        }
        // K over (x, y, s_i): the 2 x 2 centre block, its coupling to each
        // arc, and the arcs' diagonal
        let mut centre = nalgebra::Matrix2::<f64>::zeros();
        let mut coupling = vec![[0.0; 2]; na];
        let mut diagonal = vec![0.0; na];
        entries_at(system, &q, |part, row, col, v| {
            let v = match part {
                Part::K_b => v,
                Part::K_Omega => -omega2 * v,
                _ => return,
            };
            match (row, col) {
                (r @ (X | Y), c @ (X | Y)) => centre[(r, c)] += v,
                (r @ (X | Y), c) if c >= S1 => coupling[c - S1][r] += v,
                (r, c) if r >= S1 && r == c => diagonal[r - S1] += v,
                _ => {}
            }
        });
        // K step = f, the arcs eliminated
        let singular = || "no relative equilibrium: the stiffness about it is singular".to_string();
        let mut reduced = centre;
        let mut rhs = nalgebra::Vector2::new(f[X], f[Y]);
        for k in 0..na {
            // an arc's own stiffness, m Omega^2 (l cos(s/r) + c . e) / r,
            // is positive about a stable rest on the path; zero or negative,
            // the absorber has swung to or past the side of its path
            if !(diagonal[k] > 0.0 && diagonal[k].is_finite()) {
                return Err(format!(
                    "no relative equilibrium: absorber {} (s{}) has no stiffness along its path at the configuration Newton's method reached ({:.3e}); the imbalance swings it too far",
                    system.absorbers[k].origin,
                    k + 1,
                    diagonal[k]
                ));
            }
            let b = nalgebra::Vector2::new(coupling[k][0], coupling[k][1]);
            reduced -= b * b.transpose() / diagonal[k];
            rhs -= b * (f[S1 + k] / diagonal[k]);
        }
        let dc = reduced.lu().solve(&rhs).ok_or_else(singular)?;
        q[X] += dc[0];
        q[Y] += dc[1];
        for k in 0..na {
            let b = nalgebra::Vector2::new(coupling[k][0], coupling[k][1]);
            q[S1 + k] += (f[S1 + k] - b.dot(&dc)) / diagonal[k];
        }
    }
    Err(format!(
        "no relative equilibrium found in {NEWTON_STEPS} Newton steps (is the speed above a critical speed?)"
    ))
}

/// The linearization about a configuration `q0` at rest.
pub fn linearize_at(system: &System, q0: &[f64]) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let n = system.dof();
    let h = hessian(system, q0, &vec![0.0; n]);
    let m = h.view((n, n), (n, n)).into_owned();
    let c = h.view((n, 0), (n, n)).into_owned();
    let omega_g = &c - c.transpose();
    let k = -h.view((0, 0), (n, n)).into_owned();
    (m, omega_g, k)
}
