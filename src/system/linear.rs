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

impl Linear {
    /// The closed form for a system ([`entries`] collected into dense
    /// matrices).
    #[allow(non_snake_case)]
    pub fn of(system: &System) -> Linear {
        let n = system.dof();
        let zeros = || DMatrix::zeros(n, n);
        let mut l = Linear {
            M: zeros(),
            G: zeros(),
            K_b: zeros(),
            K_Omega: zeros(),
            D: zeros(),
            H: zeros(),
        };
        entries(system, |part, row, col, v| {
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
