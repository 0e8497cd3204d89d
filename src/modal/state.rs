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

/// `sum |u_i| |S_ij| |u_j|`: the size of the terms of `conj(u)^T S u`, the
/// scale against which that form vanishes.
pub fn form_scale(u: &DVector<C64>, s: &DMatrix<f64>) -> f64 {
    let m: Vec<f64> = u.iter().map(|v| v.norm()).collect();
    let mut out = 0.0;
    for j in 0..s.ncols() {
        for i in 0..s.nrows() {
            out += m[i] * s[(i, j)].abs() * m[j];
        }
    }
    out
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

/// The modes' state vectors normalized by the energy form:
/// `|conj(u)^T A u| = 1`, its sign kept.
///
/// Inside a cluster of close eigenvalues the vectors are recombined by a
/// Rayleigh-Ritz step on the pencil itself: with `W` the cluster's state
/// vectors, `conj(W)^T A W` (Hermitian) and `conj(W)^T B W` (skew) give a
/// small problem `lambda A_c y = -B_c y` whose eigenvectors are exactly
/// `A`- and `B`-orthogonal; that needs `A_c` definite (the cluster's modes of
/// one energy sign), else each group of exactly repeated eigenvalues is
/// only made `A`-orthogonal. Between clusters nothing is done: their
/// orthogonality is what a check may test. A form below `zero` times the
/// size of its terms ([`form_scale`]) counts as vanishing (`sign` 0: an
/// unstable mode).
pub fn energy_normalized(lin: &Linear, omega: f64, modes: &Modes, zero: f64) -> Vec<Normalized> {
    let (a, b) = state_space(lin, omega);
    let mut out: Vec<Option<Normalized>> = vec![None; modes.modes.len()];
    let state = |i: usize| state_vector(modes.modes[i].lambda, &modes.modes[i].shape);
    for members in &modes.clusters {
        if members.len() > 1
            && let Some(done) = ritz(
                &a,
                &b,
                &members.iter().map(|&i| state(i)).collect::<Vec<_>>(),
                zero,
            )
        {
            for (&slot, n) in members.iter().zip(done) {
                out[slot] = Some(n);
            }
            continue;
        }
        for group in modes.repeats().iter().filter(|g| members.contains(&g[0])) {
            let us: Vec<DVector<C64>> = group.iter().map(|&i| state(i)).collect();
            let k = us.len();
            let h = DMatrix::from_fn(k, k, |i, j| form(&us[i], &a, &us[j]));
            // Hermitian: diagonalize to make the group's basis A-orthogonal
            let eig = nalgebra::SymmetricEigen::new(h);
            for (col, &slot) in group.iter().enumerate() {
                let mut u = DVector::from_element(us[0].len(), C64::new(0.0, 0.0));
                for (row, v) in us.iter().enumerate() {
                    u += v * eig.eigenvectors[(row, col)];
                }
                let norm = u.norm();
                u /= C64::new(norm, 0.0);
                let energy = form(&u, &a, &u).re;
                let sign = if energy.abs() <= zero * form_scale(&u, &a) {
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
    }
    out.into_iter()
        .map(|n| n.expect("every mode is in a cluster"))
        .collect()
}

/// The Rayleigh-Ritz step of [`energy_normalized`] on one cluster, or
/// `None` where the cluster's energy form is not definite.
fn ritz(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    us: &[DVector<C64>],
    zero: f64,
) -> Option<Vec<Normalized>> {
    let k = us.len();
    let w = DMatrix::from_columns(us);
    let ac = DMatrix::from_fn(k, k, |i, j| form(&us[i], a, &us[j]));
    let bc = DMatrix::from_fn(k, k, |i, j| form(&us[i], b, &us[j]));
    let eig = nalgebra::SymmetricEigen::new(ac);
    let d = &eig.eigenvalues;
    let scale = us.iter().map(|u| form_scale(u, a)).fold(0.0, f64::max);
    if d.iter().any(|&x| x.abs() <= zero * scale) {
        return None;
    }
    let sign = d[0].signum();
    if d.iter().any(|&x| x.signum() != sign) {
        return None;
    }
    // y = V |D|^-1/2 t turns the problem into (i B~) t = mu t, Hermitian,
    // with B~ = |D|^-1/2 V^H B_c V |D|^-1/2 and lambda = i mu sign
    let half = DMatrix::from_diagonal(&d.map(|x| C64::new(1.0 / x.abs().sqrt(), 0.0)));
    let v = &eig.eigenvectors * &half;
    let bt = v.adjoint() * &bc * &v;
    let h = bt * C64::new(0.0, 1.0);
    let h = (&h + h.adjoint()) * C64::new(0.5, 0.0);
    let inner = nalgebra::SymmetricEigen::new(h);
    let mut out = Vec::with_capacity(k);
    for col in 0..k {
        let y = &v * inner.eigenvectors.column(col);
        out.push(Normalized {
            lambda: C64::new(0.0, inner.eigenvalues[col] * sign),
            u: &w * y,
            sign: sign as i8,
        });
    }
    // in the cluster's order: by the imaginary part
    out.sort_by(|x, y| x.lambda.im.total_cmp(&y.lambda.im));
    Some(out)
}
