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

impl Linear {
    /// The closed form for a system.
    #[allow(non_snake_case)]
    pub fn of(system: &System) -> Linear {
        let n = system.dof();
        let mut M = DMatrix::zeros(n, n);
        let mut G = DMatrix::zeros(n, n);
        let mut K_b = DMatrix::zeros(n, n);
        let mut K_Omega = DMatrix::zeros(n, n);
        let mut D = DMatrix::zeros(n, n);
        let mut H = DMatrix::zeros(n, n);
        let c_b = system.rotor.bearing_damping;
        D[(X, X)] = c_b;
        D[(Y, Y)] = c_b;
        H[(Y, X)] = c_b;
        H[(X, Y)] = -c_b;
        let m_tot = system.total_mass();
        M[(X, X)] = m_tot;
        M[(Y, Y)] = m_tot;
        M[(MU, MU)] = system.rotor.inertia;
        G[(Y, X)] = 2.0 * m_tot;
        G[(X, Y)] = -2.0 * m_tot;
        K_b[(X, X)] = system.rotor.bearing_stiffness;
        K_b[(Y, Y)] = system.rotor.bearing_stiffness;
        K_Omega[(X, X)] = m_tot;
        K_Omega[(Y, Y)] = m_tot;
        for (k, a) in system.absorbers.iter().enumerate() {
            let i = S1 + k;
            let (m, rho) = (a.mass, a.arm());
            let (s, c) = a.angle.sin_cos();
            M[(MU, MU)] += m * rho * rho;
            for (row, col, v) in [
                (X, MU, -m * rho * s),
                (Y, MU, m * rho * c),
                (X, i, -m * s),
                (Y, i, m * c),
                (MU, i, m * rho),
            ] {
                M[(row, col)] += v;
                M[(col, row)] += v;
            }
            M[(i, i)] = m;
            D[(i, i)] = a.damping;
            for (row, col, v) in [
                (MU, X, 2.0 * m * rho * c),
                (MU, Y, 2.0 * m * rho * s),
                (i, X, 2.0 * m * c),
                (i, Y, 2.0 * m * s),
            ] {
                G[(row, col)] += v;
                G[(col, row)] -= v;
            }
            for (row, col, v) in [
                (X, MU, -m * rho * s),
                (Y, MU, m * rho * c),
                (X, i, -m * s),
                (Y, i, m * c),
            ] {
                K_Omega[(row, col)] += v;
                K_Omega[(col, row)] += v;
            }
            K_Omega[(i, i)] = -m * a.pivot_radius / a.path_radius;
        }
        Linear {
            M,
            G,
            K_b,
            K_Omega,
            D,
            H,
        }
    }

    /// `K_b - Omega^2 K_Omega` at the system's speed.
    pub fn stiffness(&self, omega: f64) -> DMatrix<f64> {
        &self.K_b - &self.K_Omega * (omega * omega)
    }
}
