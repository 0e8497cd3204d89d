//! Dense linear algebra for the modal solve, of LAPACK's grade: the
//! eigen-decomposition of a general real matrix (Hessenberg reduction,
//! multishift QR with aggressive early deflation, back-substitution on the
//! real Schur form), thin QR, SVD and blocked products, by `faer`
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
/// converge or a value is not finite.
pub(crate) fn eigen(m: &DMatrix<f64>) -> Option<(Vec<C64>, DMatrix<C64>)> {
    let e = real(m).eigen().ok()?;
    let values: Vec<C64> = (0..m.nrows()).map(|i| e.S()[i]).collect();
    let vectors = back(e.U());
    if values
        .iter()
        .chain(vectors.iter())
        .any(|v| !v.re.is_finite() || !v.im.is_finite())
    {
        return None;
    }
    Some((values, vectors))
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
