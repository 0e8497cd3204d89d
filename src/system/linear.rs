//! The linearized equations of motion, Eq. (8), in closed form:
//! `M q'' + Omega G q' + (K_b - Omega^2 K_Omega) q = F` with
//! `q = (x, y, mu, s_1, ..., s_Na)`, for any layout of point-mass absorbers;
//! with viscous damping (beyond the paper) the equation gains
//! `D q' + Omega H q`: `D = diag(c_b, c_b, 0, c_1, ...)` and the circulatory
//! `H[y, x] = c_b = -H[x, y]` of a bearing damper that acts in the fixed
//! frame (its force `-c_b (x' - Omega y, y' + Omega x)` in rotating
//! coordinates).
//!
//! Derived by hand from the quadratic part of the Lagrangian about
//! `q = 0` (see the book's model chapter); checked against the automatic
//! linearization of the Lagrangian in [`super::lagrangian`]. With
//! `rho_i = l_i + r_i` and `beta_i` the pivot angle of absorber `i`:
//!
//! - `M`: `m_tot` on `x, y`; `J_r + sum m rho^2` on `mu`; `m_i` on `s_i`;
//!   `M[x, mu] = -sum m rho sin beta`, `M[y, mu] = sum m rho cos beta`;
//!   `M[x, s_i] = -m_i sin beta_i`, `M[y, s_i] = m_i cos beta_i`,
//!   `M[mu, s_i] = m_i rho_i`.
//! - `G` (skew): `G[y, x] = 2 m_tot`; `G[mu, x] = 2 sum m rho cos beta`,
//!   `G[mu, y] = 2 sum m rho sin beta`; `G[s_i, x] = 2 m_i cos beta_i`,
//!   `G[s_i, y] = 2 m_i sin beta_i`.
//! - `K_b = diag(k_r, k_r, 0, ...)`.
//! - `K_Omega` (symmetric): `m_tot` on `x, y`; `K_Omega[x, mu] =
//!   -sum m rho sin beta`, `K_Omega[y, mu] = sum m rho cos beta`;
//!   `K_Omega[x, s_i] = -m_i sin beta_i`, `K_Omega[y, s_i] = m_i cos beta_i`,
//!   `K_Omega[s_i, s_i] = -m_i l_i / r_i`. No stiffness on `mu`: the
//!   rotation is a rigid-body mode.

use super::layout::System;
use nalgebra::DMatrix;

/// The matrices of Eq. (8).
#[derive(Clone, Debug, PartialEq)]
#[allow(non_snake_case)] // the paper's names
pub struct Linear {
    /// Mass matrix `M`.
    pub M: DMatrix<f64>,
    /// Gyroscopic matrix `G` (multiplied by `Omega` in Eq. (8)).
    pub G: DMatrix<f64>,
    /// Bearing stiffness `K_b`.
    pub K_b: DMatrix<f64>,
    /// Centrifugal stiffness `K_Omega` (multiplied by `-Omega^2`).
    pub K_Omega: DMatrix<f64>,
    /// Viscous damping `D` (zero in the paper).
    pub D: DMatrix<f64>,
    /// Circulatory matrix `H` of the bearing damper (multiplied by `Omega`).
    pub H: DMatrix<f64>,
}

/// The index of `x`, `y`, `mu` in `q`.
pub const X: usize = 0;
/// The index of `y`.
pub const Y: usize = 1;
/// The index of `mu`.
pub const MU: usize = 2;
/// The index of the first absorber's `s`.
pub const S1: usize = 3;

/// Which matrix of Eq. (8) an entry belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(non_camel_case_types)] // the paper's names
pub enum Part {
    /// `M`.
    M,
    /// `G`.
    G,
    /// `K_b`.
    K_b,
    /// `K_Omega`.
    K_Omega,
    /// `D`.
    D,
    /// `H`.
    H,
}

/// The non-zero entries of the matrices of Eq. (8), each given once to
/// `add(part, row, column, value)` to be added in (an entry may come in
/// several parts that sum). The one place the closed form is written:
/// [`Linear::of`] collects it into dense matrices, the steady-state solver
/// into blocks ([`crate::response::Plant`]), in time linear in the number
/// of absorbers.
pub fn entries(system: &System, mut add: impl FnMut(Part, usize, usize, f64)) {
    let c_b = system.rotor.bearing_damping;
    add(Part::D, X, X, c_b);
    add(Part::D, Y, Y, c_b);
    add(Part::H, Y, X, c_b);
    add(Part::H, X, Y, -c_b);
    let m_tot = system.total_mass();
    add(Part::M, X, X, m_tot);
    add(Part::M, Y, Y, m_tot);
    add(Part::M, MU, MU, system.rotor.inertia);
    add(Part::G, Y, X, 2.0 * m_tot);
    add(Part::G, X, Y, -2.0 * m_tot);
    add(Part::K_b, X, X, system.rotor.bearing_stiffness);
    add(Part::K_b, Y, Y, system.rotor.bearing_stiffness);
    add(Part::K_Omega, X, X, m_tot);
    add(Part::K_Omega, Y, Y, m_tot);
    for (k, a) in system.absorbers.iter().enumerate() {
        let i = S1 + k;
        let (m, rho) = (a.mass, a.arm());
        let (s, c) = a.angle.sin_cos();
        add(Part::M, MU, MU, m * rho * rho);
        for (row, col, v) in [
            (X, MU, -m * rho * s),
            (Y, MU, m * rho * c),
            (X, i, -m * s),
            (Y, i, m * c),
            (MU, i, m * rho),
        ] {
            add(Part::M, row, col, v);
            add(Part::M, col, row, v);
        }
        add(Part::M, i, i, m);
        add(Part::D, i, i, a.damping);
        for (row, col, v) in [
            (MU, X, 2.0 * m * rho * c),
            (MU, Y, 2.0 * m * rho * s),
            (i, X, 2.0 * m * c),
            (i, Y, 2.0 * m * s),
        ] {
            add(Part::G, row, col, v);
            add(Part::G, col, row, -v);
        }
        for (row, col, v) in [
            (X, MU, -m * rho * s),
            (Y, MU, m * rho * c),
            (X, i, -m * s),
            (Y, i, m * c),
        ] {
            add(Part::K_Omega, row, col, v);
            add(Part::K_Omega, col, row, v);
        }
        add(Part::K_Omega, i, i, -m * a.pivot_radius / a.path_radius);
    }
}

/// One absorber's geometry at a rest configuration `(c, s)` of the turning
/// frame (`mu = 0`): with `phi = beta + s / r`, the mass sits at `u = l
/// e_beta + r e_phi` from the rotor centre, moves along the unit tangent
/// `t = e_phi^perp`, and `e = e_phi` points from the pivot to the mass.
/// Each is written as its value at `s = 0` plus what `s` adds, so that at
/// `s = 0` the additions vanish exactly.
struct AtRest {
    /// `u - rho e_beta = r (e_phi - e_beta)`.
    du: [f64; 2],
    /// `t - e_beta^perp`.
    dt: [f64; 2],
    /// `t` itself.
    t: [f64; 2],
    /// `u` itself.
    u: [f64; 2],
    /// `e_phi`.
    e: [f64; 2],
    /// `1 - cos(s / r)`.
    one_minus_cos: f64,
    /// `sin(s / r)`.
    sin: f64,
}

impl AtRest {
    fn of(a: &super::layout::Absorber, s: f64) -> AtRest {
        let (sb, cb) = a.angle.sin_cos();
        let (sp, cp) = (a.angle + s / a.path_radius).sin_cos();
        let r = a.path_radius;
        let rho = a.arm();
        let du = [r * (cp - cb), r * (sp - sb)];
        AtRest {
            du,
            dt: [-(sp - sb), cp - cb],
            t: [-sp, cp],
            u: [rho * cb + du[0], rho * sb + du[1]],
            e: [cp, sp],
            // 2 sin^2(s / 2r), without the cancellation of 1 - cos
            one_minus_cos: 2.0 * (s / (2.0 * r)).sin().powi(2),
            sin: (s / r).sin(),
        }
    }
}

/// The matrices of the linearization about a configuration `q0` at rest in
/// the turning frame, with `mu0 = 0` (the relative equilibrium of an
/// unbalanced layout, from [`super::lagrangian::relative_equilibrium`]):
/// the entries of [`entries`] (the expansion about `q = 0`) and, where
/// `q0` is not zero, what the offset adds, each given once to `add`.
///
/// With `c = (x0, y0)` and, per absorber, `u`, `t`, `e` as in the geometry
/// at rest (the mass at `w = c + u`), the quadratic part of the Lagrangian
/// about `q0` gives, besides the entries of [`entries`] with `rho e_beta`
/// replaced by `u` and `e_beta^perp` by `t`:
///
/// - `M[mu, mu] = m |u|^2`, `M[mu, s] = m u x t = m (l cos(s/r) + r)`;
/// - `G[mu, s] = -G[s, mu] = 2 m u . t = -2 m l sin(s/r)`;
/// - `K_Omega[mu, mu] = -m c . u`, `K_Omega[mu, s] = m c . (z x t)`,
///   `K_Omega[s, s] = -m (l cos(s/r) + c . e) / r`.
///
/// The structure stays an arrow (absorbers couple only through the
/// rotor), so the cost stays linear in the number of absorbers. Damping
/// is unchanged (its forces are linear in `q` and `q'`). Checked against
/// the automatic linearization [`super::lagrangian::linearize_at`].
///
/// # Panics
/// If `q0` has the wrong length or `mu0 != 0` (a caller's mistake: the
/// equilibrium is found with `mu` held at zero).
pub fn entries_at(system: &System, q0: &[f64], mut add: impl FnMut(Part, usize, usize, f64)) {
    assert_eq!(
        q0.len(),
        system.dof(),
        "one coordinate per degree of freedom"
    );
    assert_eq!(q0[MU], 0.0, "the rest configuration is taken with mu = 0");
    entries(system, &mut add);
    if q0.iter().all(|v| *v == 0.0) {
        return;
    }
    let c = [q0[X], q0[Y]];
    for (k, a) in system.absorbers.iter().enumerate() {
        let i = S1 + k;
        let g = AtRest::of(a, q0[i]);
        let (m, l, r) = (a.mass, a.pivot_radius, a.path_radius);
        // |u|^2 = rho^2 - 2 l r (1 - cos(s/r)); u x t = rho - l (1 - cos)
        add(Part::M, MU, MU, -2.0 * m * l * r * g.one_minus_cos);
        for (row, col, v) in [
            (X, MU, -m * g.du[1]),
            (Y, MU, m * g.du[0]),
            (X, i, m * g.dt[0]),
            (Y, i, m * g.dt[1]),
            (MU, i, -m * l * g.one_minus_cos),
        ] {
            add(Part::M, row, col, v);
            add(Part::M, col, row, v);
        }
        // G: the (mu, c) and (s, c) columns follow u and t
        for (row, col, v) in [
            (MU, X, 2.0 * m * g.du[0]),
            (MU, Y, 2.0 * m * g.du[1]),
            (i, X, 2.0 * m * g.dt[1]),
            (i, Y, -2.0 * m * g.dt[0]),
            (i, MU, 2.0 * m * l * g.sin),
        ] {
            add(Part::G, row, col, v);
            add(Part::G, col, row, -v);
        }
        for (row, col, v) in [
            (X, MU, -m * g.du[1]),
            (Y, MU, m * g.du[0]),
            (X, i, m * g.dt[0]),
            (Y, i, m * g.dt[1]),
            (MU, i, m * (-c[0] * g.t[1] + c[1] * g.t[0])),
        ] {
            add(Part::K_Omega, row, col, v);
            add(Part::K_Omega, col, row, v);
        }
        add(Part::K_Omega, MU, MU, -m * (c[0] * g.u[0] + c[1] * g.u[1]));
        add(
            Part::K_Omega,
            i,
            i,
            m * (l * g.one_minus_cos - (c[0] * g.e[0] + c[1] * g.e[1])) / r,
        );
    }
}

/// The generalized forces `L_q` at a configuration `q` at rest in the
/// turning frame (`q' = 0`), in closed form: on the centre `c = (x, y)`,
/// `Omega^2 (m_tot c + sum m u) - k_r c`; on `mu`, `Omega^2 sum m c . (z x
/// u)` (zero wherever the centre's forces vanish); on each arc, `m Omega^2
/// (c + u) . t`; with `u`, `t` as in [`entries_at`] (`mu` taken as zero).
/// Checked against the automatic derivative of the Lagrangian.
pub fn rest_forces(system: &System, q: &[f64]) -> Vec<f64> {
    let omega2 = system.rotor.speed * system.rotor.speed;
    let c = [q[X], q[Y]];
    let mut f = vec![0.0; system.dof()];
    let m_tot = system.total_mass();
    let k_r = system.rotor.bearing_stiffness;
    f[X] = (omega2 * m_tot - k_r) * c[0];
    f[Y] = (omega2 * m_tot - k_r) * c[1];
    for (k, a) in system.absorbers.iter().enumerate() {
        let g = AtRest::of(a, q[S1 + k]);
        let m = a.mass;
        f[X] += omega2 * m * g.u[0];
        f[Y] += omega2 * m * g.u[1];
        f[MU] += omega2 * m * (c[0] * -g.u[1] + c[1] * g.u[0]);
        // u . t = -l sin(s/r) exactly
        f[S1 + k] = omega2 * m * (c[0] * g.t[0] + c[1] * g.t[1] - a.pivot_radius * g.sin);
    }
    f
}

impl Linear {
    /// The closed form for a system ([`entries`] collected into dense
    /// matrices).
    pub fn of(system: &System) -> Linear {
        Linear::collect(system.dof(), |add| entries(system, add))
    }

    /// The closed form of the linearization about a rest configuration
    /// `q0` with `mu0 = 0` ([`entries_at`] collected).
    pub fn at(system: &System, q0: &[f64]) -> Linear {
        Linear::collect(system.dof(), |add| entries_at(system, q0, add))
    }

    #[allow(non_snake_case)]
    fn collect(n: usize, emit: impl FnOnce(&mut dyn FnMut(Part, usize, usize, f64))) -> Linear {
        let zeros = || DMatrix::zeros(n, n);
        let mut l = Linear {
            M: zeros(),
            G: zeros(),
            K_b: zeros(),
            K_Omega: zeros(),
            D: zeros(),
            H: zeros(),
        };
        emit(&mut |part, row, col, v| {
            let m = match part {
                Part::M => &mut l.M,
                Part::G => &mut l.G,
                Part::K_b => &mut l.K_b,
                Part::K_Omega => &mut l.K_Omega,
                Part::D => &mut l.D,
                Part::H => &mut l.H,
            };
            m[(row, col)] += v;
        });
        l
    }

    /// `K_b - Omega^2 K_Omega` at the system's speed.
    pub fn stiffness(&self, omega: f64) -> DMatrix<f64> {
        &self.K_b - &self.K_Omega * (omega * omega)
    }

    /// The speed at which `K_b - Omega^2 K_Omega`, off the rotation `mu`,
    /// stops being positive definite (a balanced layout about `q = 0`):
    /// above it some modes carry negative energy (claim s3-orthogonality).
    /// With `s = 1 / Omega^2` the smallest eigenvalue of `s K_b - K_Omega`
    /// grows with `s` (`K_b` is semi-definite), so the speed is where it
    /// crosses zero, found by bisection in `log s` between `10^{-4}` and
    /// `10^4` times `1 / Omega_c^2`, `Omega_c = sqrt(k_r / m_tot)` the
    /// bearing critical speed; to a relative `1e-12` in the speed. `None`
    /// where there is no crossing in that range.
    pub fn definiteness_speed(&self, critical: f64) -> Option<f64> {
        let keep: Vec<usize> = (0..self.M.nrows()).filter(|&i| i != MU).collect();
        let reduced = |m: &DMatrix<f64>| {
            DMatrix::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])])
        };
        let (kb, ko) = (reduced(&self.K_b), reduced(&self.K_Omega));
        let smallest = |log_s: f64| {
            let m = &kb * log_s.exp() - &ko;
            m.symmetric_eigenvalues().min()
        };
        let base = (1.0 / (critical * critical)).ln();
        let (mut lo, mut hi) = (
            base - 4.0 * std::f64::consts::LN_10,
            base + 4.0 * std::f64::consts::LN_10,
        );
        if !(smallest(lo) < 0.0 && smallest(hi) > 0.0) {
            return None;
        }
        // a relative 1e-12 in the speed is 2e-12 in log s: 44 halvings of
        // the bracket; a bracket that does not shrink is a slip, not a wait
        for _ in 0..64 {
            if hi - lo <= 2e-12 {
                break;
            }
            let mid = 0.5 * (lo + hi);
            if smallest(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        if hi - lo > 2e-12 {
            return None;
        }
        Some((-0.5 * hi).exp())
    }

    /// The dynamic stiffness of the damped Eq. (8) at speed `omega` and
    /// frequency `w`: `Z = K_b - Omega^2 K_Omega + Omega H - w^2 M + i w
    /// (Omega G + D)`, so that `Z q = F` for `q(t) = Re(q e^{i w t})` (a
    /// dense matrix; [`crate::response`] solves the same system by blocks).
    pub fn dynamic_stiffness(&self, omega: f64, w: f64) -> DMatrix<num_complex::Complex64> {
        let k = self.stiffness(omega) + &self.H * omega;
        let c = &self.G * omega + &self.D;
        DMatrix::from_fn(self.M.nrows(), self.M.ncols(), |i, j| {
            num_complex::Complex64::new(k[(i, j)] - w * w * self.M[(i, j)], w * c[(i, j)])
        })
    }
}
