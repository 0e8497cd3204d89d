//! Dense linear algebra for the modal solve, of LAPACK's grade: the
//! eigen-decomposition of a general real matrix (Hessenberg reduction,
//! multishift QR with aggressive early deflation, back-substitution on the
//! real Schur form) and of a real skew-symmetric one (Hessenberg reduction
//! to a tridiagonal, divide and conquer), Cholesky, triangular solves,
//! thin QR, SVD and blocked products, by `faer`
//! (single-threaded: the claims already run in parallel). The modal code
//! keeps its matrices in `nalgebra`; these functions convert at the
//! boundary, which costs a copy, `O(r^2)`, against the `O(r^3)` they save.

use super::C64;
use faer::Mat;
use nalgebra::DMatrix;

fn real(m: &DMatrix<f64>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

fn complex(m: &DMatrix<C64>) -> Mat<C64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

fn back(m: faer::MatRef<'_, C64>) -> DMatrix<C64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

/// The eigenvalues and eigenvectors (unit columns, in the order of the
/// values) of a real square matrix; `None` if the QR iteration did not
/// converge or a value is not finite. A vector may be non-finite: the
/// back-substitution on the Schur form divides by the differences of equal
/// eigenvalues, and a value repeated many times (the absorber modes of a
/// large group) overflows it; the caller takes such a value's eigenspace
/// by other means.
pub(crate) fn eigen(m: &DMatrix<f64>) -> Option<(Vec<C64>, DMatrix<C64>)> {
    let e = real(m).eigen().ok()?;
    let values: Vec<C64> = (0..m.nrows()).map(|i| e.S()[i]).collect();
    if values
        .iter()
        .any(|v| !v.re.is_finite() || !v.im.is_finite())
    {
        return None;
    }
    Some((values, back(e.U())))
}

/// The eigenvalues of a complex square matrix; `None` if the iteration did
/// not converge.
pub(crate) fn eigenvalues(m: &DMatrix<C64>) -> Option<Vec<C64>> {
    complex(m).eigenvalues().ok()
}

/// An orthonormal basis of the span of the columns of `m` (thin QR).
pub(crate) fn orthonormal(m: &DMatrix<C64>) -> DMatrix<C64> {
    back(complex(m).qr().compute_thin_Q().as_ref())
}

/// `a b` for a real `a` and a complex `b`, as two real products.
pub(crate) fn real_times(a: &DMatrix<f64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    let a = real(a);
    let re = Mat::from_fn(b.nrows(), b.ncols(), |i, j| b[(i, j)].re);
    let im = Mat::from_fn(b.nrows(), b.ncols(), |i, j| b[(i, j)].im);
    let (pr, pi) = (&a * &re, &a * &im);
    DMatrix::from_fn(a.nrows(), b.ncols(), |i, j| {
        C64::new(pr[(i, j)], pi[(i, j)])
    })
}

/// `a^H b`.
pub(crate) fn adjoint_times(a: &DMatrix<C64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    let p = complex(a).adjoint() * complex(b);
    back(p.as_ref())
}

/// `a b`.
pub(crate) fn times(a: &DMatrix<C64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    let p = complex(a) * complex(b);
    back(p.as_ref())
}

/// The right singular vectors of the `count` smallest singular values of a
/// square matrix, as columns (an orthonormal basis of its numerical null
/// space of that dimension); `None` if the SVD does not converge.
pub(crate) fn null_space(m: &DMatrix<C64>, count: usize) -> Option<DMatrix<C64>> {
    let k = m.ncols();
    // singular values in non-increasing order: the last columns of V
    let svd = complex(m).svd().ok()?;
    Some(back(svd.V().subcols(k - count, count)))
}

/// The largest column norm of a matrix, NaN if any entry is NaN (so that
/// a bound compared with `<=` rejects it).
pub(crate) fn worst_column(m: &DMatrix<C64>) -> f64 {
    m.column_iter()
        .map(|c| c.norm())
        .fold(0.0, |a, b| if b.is_nan() || b > a { b } else { a })
}

/// Solves with `A - mu I` for the first-order matrix `A = [[0, P], [-K,
/// -G]]` of order `2m` through a matrix of half the order. With `P = I`
/// (the companion form), `(A - mu I)(a; b) = (c; d)` gives `(K + mu G +
/// mu^2 I) a = -(d + (G + mu I) c)` and `b = c + mu a`; with any `P` (the
/// form of an offset rotation, `P = I - w g^T`), `(K P + mu G + mu^2 I) b =
/// K c - mu d` and `a = (P b - c) / mu`. One LU of order `m` (an eighth of
/// the cost of the first-order matrix's), then `O(m^2)` per right-hand
/// side.
pub(crate) struct ShiftedCompanion {
    lu: faer::linalg::solvers::PartialPivLu<C64>,
    g_mu: Mat<C64>,
    /// `K` and `P`, where `P` is not the identity.
    general: Option<(Mat<C64>, Mat<C64>)>,
    mu: C64,
    m: usize,
}

impl ShiftedCompanion {
    /// The shift `mu` of the first-order matrix `companion` (of order
    /// `2m`, its blocks read off it; its upper left block is zero).
    pub(crate) fn new(companion: &DMatrix<f64>, mu: C64) -> ShiftedCompanion {
        let m = companion.nrows() / 2;
        debug_assert_eq!(companion.nrows(), 2 * m);
        debug_assert!((0..m).all(|i| (0..m).all(|j| companion[(i, j)] == 0.0)));
        let k = |i: usize, j: usize| -companion[(m + i, j)];
        let g = |i: usize, j: usize| -companion[(m + i, m + j)];
        let p = |i: usize, j: usize| companion[(i, m + j)];
        let diag = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
        let identity = (0..m).all(|i| (0..m).all(|j| p(i, j) == diag(i, j)));
        let g_mu = Mat::from_fn(m, m, |i, j| C64::new(g(i, j), 0.0) + mu * diag(i, j));
        if identity {
            let q = Mat::from_fn(m, m, |i, j| {
                C64::new(k(i, j), 0.0) + mu * g(i, j) + mu * mu * diag(i, j)
            });
            return ShiftedCompanion {
                lu: q.partial_piv_lu(),
                g_mu,
                general: None,
                mu,
                m,
            };
        }
        let kc = Mat::from_fn(m, m, |i, j| C64::new(k(i, j), 0.0));
        let pc = Mat::from_fn(m, m, |i, j| C64::new(p(i, j), 0.0));
        let kp = &kc * &pc;
        let q = Mat::from_fn(m, m, |i, j| {
            kp[(i, j)] + mu * g(i, j) + mu * mu * diag(i, j)
        });
        ShiftedCompanion {
            lu: q.partial_piv_lu(),
            g_mu,
            general: Some((kc, pc)),
            mu,
            m,
        }
    }

    /// `(A - mu I)^-1 w`.
    pub(crate) fn solve(&self, w: &DMatrix<C64>) -> DMatrix<C64> {
        use faer::linalg::solvers::Solve;
        let (m, k) = (self.m, w.ncols());
        let c = Mat::from_fn(m, k, |i, j| w[(i, j)]);
        let d = Mat::from_fn(m, k, |i, j| w[(m + i, j)]);
        if let Some((kc, pc)) = &self.general {
            let rhs = kc * &c - &d * faer::Scale(self.mu);
            let b = self.lu.solve(&rhs);
            let pb = pc * &b;
            return DMatrix::from_fn(2 * m, k, |i, j| {
                if i < m {
                    (pb[(i, j)] - c[(i, j)]) / self.mu
                } else {
                    b[(i - m, j)]
                }
            });
        }
        let rhs = &d + &self.g_mu * &c;
        let a = self.lu.solve(&rhs);
        DMatrix::from_fn(2 * m, k, |i, j| {
            if i < m {
                -a[(i, j)]
            } else {
                c[(i - m, j)] - self.mu * a[(i - m, j)]
            }
        })
    }
}

/// The largest singular value of a matrix (its spectral norm); infinite if
/// the SVD does not converge.
pub(crate) fn norm2(m: &DMatrix<C64>) -> f64 {
    complex(m)
        .singular_values()
        .ok()
        .and_then(|s| s.first().copied())
        .unwrap_or(if m.is_empty() { 0.0 } else { f64::INFINITY })
}

/// The smallest singular value of a matrix with at least as many rows as
/// columns; NaN if the SVD does not converge.
pub(crate) fn smallest_singular_value(m: &DMatrix<C64>) -> f64 {
    complex(m)
        .singular_values()
        .ok()
        .and_then(|s| s.last().copied())
        .unwrap_or(f64::NAN)
}

/// `u^-1 b` for a real upper triangular `u` and a complex `b` (blocked
/// triangular solves of the real and imaginary parts).
pub(crate) fn upper_solve(u: &DMatrix<f64>, b: &DMatrix<C64>) -> DMatrix<C64> {
    let u = real(u);
    let mut re = Mat::from_fn(b.nrows(), b.ncols(), |i, j| b[(i, j)].re);
    let mut im = Mat::from_fn(b.nrows(), b.ncols(), |i, j| b[(i, j)].im);
    for part in [&mut re, &mut im] {
        faer::linalg::triangular_solve::solve_upper_triangular_in_place(
            u.as_ref(),
            part.as_mut(),
            faer::Par::Seq,
        );
    }
    DMatrix::from_fn(b.nrows(), b.ncols(), |i, j| {
        C64::new(re[(i, j)], im[(i, j)])
    })
}

/// `L^-1 m L^-T` for a real lower triangular `L` (two blocked triangular
/// solves).
pub(crate) fn congruent(l: &DMatrix<f64>, m: &DMatrix<f64>) -> DMatrix<f64> {
    use faer::linalg::triangular_solve::solve_lower_triangular_in_place;
    let l = real(l);
    let mut left = real(m);
    solve_lower_triangular_in_place(l.as_ref(), left.as_mut(), faer::Par::Seq);
    let mut both = left.transpose().to_owned();
    solve_lower_triangular_in_place(l.as_ref(), both.as_mut(), faer::Par::Seq);
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| both[(j, i)])
}

/// The lower triangular Cholesky factor `L` of a real symmetric matrix,
/// `m = L L^T` (its lower half read); `None` if `m` is not numerically
/// positive definite.
pub(crate) fn cholesky(m: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let llt = real(m).llt(faer::Side::Lower).ok()?;
    let l = llt.L();
    let out = DMatrix::from_fn(
        m.nrows(),
        m.ncols(),
        |i, j| if i >= j { l[(i, j)] } else { 0.0 },
    );
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// The eigen-decomposition of a real skew-symmetric matrix `s` of even
/// order `r` with no zero eigenvalue: its eigenvalues `i w_k` with `w_k >
/// 0` (`k = 1, ..., r / 2`, ascending) and their unit eigenvectors, as
/// columns; the other half are their conjugates. `None` if `s` is not
/// finite, a decomposition does not converge, or a `w_k` is not above
/// round-off (`r eps max |s_ij|`).
///
/// The orthogonal Hessenberg reduction `Q^T S Q = T` leaves `T` skew and
/// Hessenberg, so tridiagonal: its entries beyond the two bands are
/// round-off and are dropped, a backward error of the reduction's own
/// size. `i T` is Hermitian and tridiagonal, and its eigen-decomposition
/// (divide and conquer on the real tridiagonal of the moduli, then the
/// phases) gives orthonormal eigenvectors, which span a repeated
/// eigenvalue's eigenspace and are accurate to round-off over the gap to
/// the nearest other eigenvalue, as a Hermitian solver's are. `i T u = h
/// u` is `T u = -i h u`: the negative `h` give the eigenvalues of positive
/// imaginary part. Cost: the reduction, `10/3 r^3`, the tridiagonal
/// solve, and the reflectors applied to the half of the vectors wanted,
/// `2 r^3`, against about `25 r^3` for a general real eigen-decomposition
/// with vectors.
pub(crate) fn skew_eigen(s: &DMatrix<f64>) -> Option<(Vec<f64>, DMatrix<C64>)> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::{evd, householder};
    let r = s.nrows();
    if r < 2 || !r.is_multiple_of(2) || s.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let par = faer::Par::Seq;
    let bs = faer::linalg::qr::no_pivoting::factor::recommended_block_size::<f64>(r - 1, r - 1);
    let mut t = real(s);
    let mut factors = Mat::<f64>::zeros(bs, r - 1);
    let mut memory = MemBuffer::new(evd::hessenberg::hessenberg_in_place_scratch::<f64>(
        r,
        bs,
        par,
        Default::default(),
    ));
    evd::hessenberg::hessenberg_in_place(
        t.as_mut(),
        factors.as_mut(),
        par,
        MemStack::new(&mut memory),
        Default::default(),
    );
    // T's subdiagonal (the mean of its two bands, equal but for round-off)
    let diagonal = faer::Col::<C64>::zeros(r);
    let sub = faer::Col::<C64>::from_fn(r, |k| {
        if k + 1 < r {
            C64::new(0.0, 0.5 * (t[(k + 1, k)] - t[(k, k + 1)]))
        } else {
            C64::new(0.0, 0.0)
        }
    });
    let mut h = faer::Col::<C64>::zeros(r);
    let mut u = Mat::<C64>::zeros(r, r);
    let mut memory = MemBuffer::new(evd::self_adjoint_evd_scratch::<C64>(
        r,
        evd::ComputeEigenvectors::Yes,
        par,
        Default::default(),
    ));
    evd::tridiagonal_self_adjoint_evd(
        diagonal.as_diagonal(),
        sub.as_diagonal(),
        h.as_diagonal_mut(),
        Some(u.as_mut()),
        par,
        MemStack::new(&mut memory),
        Default::default(),
    )
    .ok()?;
    let half = r / 2;
    // ascending h: the first half negative
    let w: Vec<f64> = (0..half).map(|k| -h[half - 1 - k].re).collect();
    // a zero eigenvalue comes out as round-off of either sign
    let floor = r as f64 * f64::EPSILON * s.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if w.iter().any(|v| v.is_nan() || *v <= floor) {
        return None;
    }
    // the vectors Q u, in the order of ascending w: Q's reflectors applied
    // to the real and imaginary parts side by side (Q leaves the first
    // coordinate fixed)
    let mut parts = Mat::from_fn(r, 2 * half, |i, k| {
        let z = u[(i, half - 1 - k % half)];
        if k < half { z.re } else { z.im }
    });
    let mut memory = MemBuffer::new(
        householder::apply_block_householder_sequence_on_the_left_in_place_scratch::<f64>(
            r - 1,
            bs,
            2 * half,
        ),
    );
    householder::apply_block_householder_sequence_on_the_left_in_place_with_conj(
        t.as_ref().submatrix(1, 0, r - 1, r - 1),
        factors.as_ref(),
        faer::Conj::No,
        parts.as_mut().submatrix_mut(1, 0, r - 1, 2 * half),
        par,
        MemStack::new(&mut memory),
    );
    let vectors = DMatrix::from_fn(r, half, |i, k| {
        C64::new(parts[(i, k)], parts[(i, half + k)])
    });
    if vectors
        .iter()
        .any(|v| !v.re.is_finite() || !v.im.is_finite())
    {
        return None;
    }
    Some((w, vectors))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A real skew-symmetric matrix of pseudo-random entries, with its
    /// eigenvalues spread.
    fn skew(r: usize, seed: u64) -> DMatrix<f64> {
        let mut state = seed;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let a = DMatrix::from_fn(r, r, |_, _| next());
        &a - a.transpose()
    }

    fn worst_residual(s: &DMatrix<f64>, w: &[f64], z: &DMatrix<C64>) -> f64 {
        let sc = s.map(|v| C64::new(v, 0.0));
        (0..w.len())
            .map(|k| (&sc * z.column(k) - z.column(k) * C64::new(0.0, w[k])).norm())
            .fold(0.0, f64::max)
    }

    /// Every pair solves `S z = i w z` to round-off, the vectors are
    /// orthonormal, and the eigenvalues are the general solver's.
    #[test]
    fn skew_eigenpairs_solve_and_match_the_general_solver() {
        for r in [2, 4, 10, 64] {
            let s = skew(r, r as u64);
            let (w, z) = skew_eigen(&s).expect("no zero eigenvalue");
            assert_eq!(w.len(), r / 2);
            assert!(w.windows(2).all(|p| p[0] <= p[1]), "ascending");
            let scale = s.norm();
            assert!(worst_residual(&s, &w, &z) < 1e-14 * scale * r as f64);
            let gram = z.adjoint() * &z;
            let eye = DMatrix::<C64>::identity(r / 2, r / 2);
            assert!((gram - eye).norm() < 1e-13 * r as f64);
            let (values, _) = eigen(&s).expect("converges");
            let mut upper: Vec<f64> = values.iter().filter(|v| v.im > 0.0).map(|v| v.im).collect();
            upper.sort_by(f64::total_cmp);
            assert_eq!(upper.len(), w.len());
            for (a, b) in upper.iter().zip(&w) {
                assert!((a - b).abs() < 1e-13 * scale, "{a} against {b}");
            }
        }
    }

    /// A repeated eigenvalue (two copies of one skew block, turned by an
    /// orthogonal matrix) gets as many orthonormal vectors as its
    /// multiplicity, spanning its eigenspace.
    #[test]
    fn a_repeated_skew_eigenvalue_gets_its_eigenspace() {
        let block = skew(4, 7);
        let mut s = DMatrix::zeros(8, 8);
        s.view_mut((0, 0), (4, 4)).copy_from(&block);
        s.view_mut((4, 4), (4, 4)).copy_from(&block);
        let q = skew(8, 11).exp();
        let s = &q * s * q.transpose();
        let s = (&s - s.transpose()) * 0.5;
        let (w, z) = skew_eigen(&s).expect("no zero eigenvalue");
        for pair in w.chunks(2) {
            assert!((pair[0] - pair[1]).abs() < 1e-13, "{pair:?}");
        }
        assert!(worst_residual(&s, &w, &z) < 1e-13);
        let gram = z.adjoint() * &z;
        assert!((gram - DMatrix::<C64>::identity(4, 4)).norm() < 1e-13);
    }

    /// A singular skew matrix (a zero eigenvalue) and a matrix with a NaN
    /// are refused.
    #[test]
    fn a_zero_eigenvalue_or_nan_is_refused() {
        let mut s = skew(6, 3);
        for i in 0..6 {
            s[(0, i)] = 0.0;
            s[(i, 0)] = 0.0;
        }
        // order 6 with a zero row: at least two zero eigenvalues
        assert!(skew_eigen(&s).is_none());
        let mut s = skew(4, 5);
        s[(1, 2)] = f64::NAN;
        assert!(skew_eigen(&s).is_none());
    }
}
