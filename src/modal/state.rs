//! The first-order form of Eq. (8) that the modal analysis of §3 uses,
//! and the modes' state vectors normalized by its energy form.
//!
//! Derived (claim eq12 checks the paper's printing against Eq. (8)): with
//! `z = (q', q)`, `A z' + B z = (F, 0)` for `A = [[M, 0], [0, K]]`
//! (symmetric) and `B = [[Omega G, K], [-K, 0]]` (skew-symmetric), where
//! `K = K_b - Omega^2 K_Omega`. The first block row is Eq. (8); the second,
//! `K q' - K q' = 0`, holds identically. For `z = u e^{lambda t}` it gives
//! `(lambda A + B) u = 0` with `u = (lambda phi, phi)`.
//!
//! The rotation direction `u_0 = (0, e_mu)` satisfies `A u_0 = B u_0 = 0`
//! for a balanced layout (`K e_mu = 0`): the pencil `lambda A + B` is
//! singular, every `lambda` is an eigenvalue on `u_0`. The modal analysis
//! therefore takes its modes from Eq. (11) ([`super::modes`]) and uses
//! `A`, `B` only for their bilinear forms.

use super::{C64, Modes};
use crate::system::Linear;
use nalgebra::{DMatrix, DVector};

/// `(A, B)` of the first-order form, for `z = (q', q)`.
pub fn state_space(lin: &Linear, omega: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = lin.M.nrows();
    let k = lin.stiffness(omega);
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    let mut b = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(&lin.M);
    a.view_mut((n, n), (n, n)).copy_from(&k);
    b.view_mut((0, 0), (n, n)).copy_from(&(&lin.G * omega));
    b.view_mut((0, n), (n, n)).copy_from(&k);
    b.view_mut((n, 0), (n, n)).copy_from(&(-&k));
    (a, b)
}

/// The state vector `u = (lambda phi, phi)` of a mode.
pub fn state_vector(lambda: C64, phi: &DVector<C64>) -> DVector<C64> {
    let n = phi.len();
    DVector::from_fn(
        2 * n,
        |i, _| if i < n { lambda * phi[i] } else { phi[i - n] },
    )
}

/// `conj(u)^T S v` for a real matrix `S`.
pub fn form(u: &DVector<C64>, s: &DMatrix<f64>, v: &DVector<C64>) -> C64 {
    let sv = s.map(|x| C64::new(x, 0.0)) * v;
    u.dotc(&sv)
}

/// A mode's state vector scaled so that its energy form `conj(u)^T A u`
/// is `sign` (+1 or -1), or left at unit length where that form vanishes
/// (`sign` 0: a mode with a real part, or a defective one).
#[derive(Clone, Debug, PartialEq)]
pub struct Normalized {
    /// The eigenvalue.
    pub lambda: C64,
    /// The scaled state vector `(lambda phi, phi)`.
    pub u: DVector<C64>,
    /// The sign of `conj(u)^T A u`: +1, -1, or 0.
    pub sign: i8,
}

/// The modes' state vectors, made `A`-orthogonal within each cluster of a
/// repeated eigenvalue (the Hermitian form `conj(U_c)^T A U_c` of the
/// cluster diagonalized) and scaled to `|conj(u)^T A u| = 1`. Between
/// distinct eigenvalues nothing is done: their orthogonality is what a
/// check may test. A form below `zero` (relative to `|u|^2 |A|`) counts as
/// vanishing.
pub fn energy_normalized(lin: &Linear, omega: f64, modes: &Modes, zero: f64) -> Vec<Normalized> {
    let (a, _) = state_space(lin, omega);
    let a_scale: f64 = a.iter().map(|v| v.abs()).sum::<f64>() / a.nrows() as f64;
    let mut out: Vec<Option<Normalized>> = vec![None; modes.modes.len()];
    for members in &modes.clusters {
        let us: Vec<DVector<C64>> = members
            .iter()
            .map(|&i| state_vector(modes.modes[i].lambda, &modes.modes[i].shape))
            .collect();
        let k = us.len();
        let h = DMatrix::from_fn(k, k, |i, j| form(&us[i], &a, &us[j]));
        // Hermitian: diagonalize to make the cluster's basis A-orthogonal
        let eig = nalgebra::SymmetricEigen::new(h);
        for (col, &slot) in members.iter().enumerate() {
            let mut u = DVector::from_element(us[0].len(), C64::new(0.0, 0.0));
            for (row, v) in us.iter().enumerate() {
                u += v * eig.eigenvectors[(row, col)];
            }
            let norm = u.norm();
            u /= C64::new(norm, 0.0);
            let energy = form(&u, &a, &u).re;
            let sign = if energy.abs() <= zero * a_scale {
                0
            } else if energy > 0.0 {
                1
            } else {
                -1
            };
            if sign != 0 {
                u /= C64::new(energy.abs().sqrt(), 0.0);
            }
            out[slot] = Some(Normalized {
                lambda: modes.modes[slot].lambda,
                u,
                sign,
            });
        }
    }
    out.into_iter()
        .map(|n| n.expect("every mode is in a cluster"))
        .collect()
}
