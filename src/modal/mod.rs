//! The modes of the undamped rotor-absorber system: the eigen-solutions of
//! Eq. (11), `(lambda^2 M + lambda Omega G + K) phi = 0` with
//! `K = K_b - Omega^2 K_Omega`, for a balanced layout.
//!
//! **The rigid-body rotation, treated explicitly.** For a balanced layout
//! `K e_mu = 0` and `G e_mu = 0`: a constant rotation and a constant
//! rotation rate of the rotor are solutions, so `lambda = 0` is a double
//! eigenvalue with a single eigenvector (a Jordan block of the first-order
//! form). A dense eigen-decomposition of the state matrix computes such a
//! root to only about half the digits (`sqrt(eps)`), and smears the error
//! into its neighbours. Here it is removed exactly: in mass-normalized
//! coordinates with the rotation first (see [`modes`]) the first-order
//! form's columns for the rotation and its rate vanish outside the
//! rotation's row, so the plane they span is invariant and the other
//! `2n - 2` eigenvalues are those of the first-order matrix with those two
//! rows and columns deleted. That matrix has no zero eigenvalue (a layout
//! whose reduced matrix has one is reported, not solved). The mass
//! normalization and a scaled time also give the matrix entries of one
//! size, so the eigenvalues come out with real parts of round-off size
//! (the undamped system's are exactly imaginary where it is stable).
//!
//! **Repeated frequencies as subspaces.** Eigenvalues closer than
//! [`CLUSTER`] (relative to the largest) form one cluster: the absorber
//! modes of a group of `N_g >= 4` absorbers share one frequency exactly.
//! A cluster of `k` eigenvalues gets `k` orthonormal vectors spanning the
//! null space of the shifted reduced matrix (the right singular vectors of
//! its `k` smallest singular values), never `k` separately computed and
//! nearly parallel vectors. The `mu` entry of each shape follows from the
//! first row of Eq. (11) divided by `lambda`.
//!
//! Cost: one real Schur decomposition of order `2n - 2` and one complex
//! singular value decomposition of that order per distinct eigenvalue:
//! `O(n^4)` in the number of coordinates `n = 3 + N_a` (the `modes`
//! benchmark measures it).

use crate::numeric::Tolerance;
use crate::system::linear::{Linear, MU};
use nalgebra::{Complex, DMatrix, DVector};

pub mod classify;
pub mod cyclic;
pub mod excite;
pub mod state;
pub mod strategy;
pub mod table;

/// A complex number.
pub type C64 = Complex<f64>;

/// Eigenvalues closer than this, relative to the largest modulus, are one
/// cluster (a repeated frequency). A Schur decomposition returns a
/// semisimple repeated eigenvalue spread by round-off times the
/// eigenvectors' condition, far below this; distinct frequencies of the
/// drawn layouts lie far above it.
pub const CLUSTER: Tolerance = Tolerance::iterative(1e-7);

/// A null space is accepted when its largest singular value is below this
/// bound on the scale of the reduced matrix (backward round-off of the
/// decomposition, with a margin for the cluster's spread).
pub const NULL_SPACE: Tolerance = Tolerance::iterative(1e-7);

/// One eigen-solution of Eq. (11).
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// The eigenvalue `lambda`.
    pub lambda: C64,
    /// The eigenvector `phi` over `q = (x, y, mu, s_1, ...)`, unit length.
    pub shape: DVector<C64>,
    /// Which cluster of equal eigenvalues it belongs to (index into
    /// [`Modes::clusters`]).
    pub cluster: usize,
}

/// The modes of a system.
#[derive(Clone, Debug, PartialEq)]
pub struct Modes {
    /// The speed `Omega`.
    pub omega: f64,
    /// The `2n - 2` modes other than the rigid-body rotation, in pairs of
    /// conjugates, sorted by the imaginary part of the eigenvalue.
    pub modes: Vec<Mode>,
    /// The clusters: for each, the indices of its modes in [`Modes::modes`].
    pub clusters: Vec<Vec<usize>>,
    /// The rigid-body rotation: the unit vector along `mu` (its eigenvalue
    /// zero is double, with this one eigenvector).
    pub rigid: DVector<f64>,
    /// Per cluster, [`Modes::separation`] (computed once: a cluster of
    /// many repeated absorber modes would otherwise cost its size times
    /// the spectrum per mode).
    separations: Vec<f64>,
}

/// Why the modes could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModalError {
    /// The rigid-body rotation is not a mode of the linearization at
    /// `q = 0`: the layout is unbalanced.
    #[error(
        "the rotation mu is not a rigid-body mode of this layout (|K e_mu| = {stiffness:e}, |G e_mu| = {gyroscopic:e}, relative): an unbalanced layout needs its relative equilibrium"
    )]
    Unbalanced {
        /// `|K e_mu|` relative to `|K|`.
        stiffness: f64,
        /// `|G e_mu|` relative to `|G|`.
        gyroscopic: f64,
    },
    /// The mass matrix is not positive definite.
    #[error("the mass matrix is not positive definite")]
    Mass,
    /// The Schur decomposition did not converge.
    #[error("the Schur decomposition of the state matrix did not converge")]
    Schur,
    /// A cluster's null space is smaller than its number of eigenvalues:
    /// the eigenvalue is defective (or the cluster ill-separated).
    #[error(
        "the eigenvalue {lambda} (repeated {count} times) has a null space of dimension below {count} (singular value {sigma:e} against bound {bound:e})"
    )]
    Defective {
        /// The eigenvalue.
        lambda: C64,
        /// How often it is repeated.
        count: usize,
        /// The singular value that should have been zero.
        sigma: f64,
        /// The bound it exceeds.
        bound: f64,
    },
    /// The reduced matrix has a zero eigenvalue: a second rigid-body motion.
    #[error("a zero eigenvalue besides the rigid-body rotation (|lambda| = {0:e})")]
    ExtraZero(f64),
}

fn norm1(m: &DMatrix<f64>) -> f64 {
    m.iter().map(|v| v.abs()).sum()
}

/// The modes of a system at its own speed, from the closed-form matrices
/// of Eq. (8).
pub fn of(system: &crate::system::System) -> Result<Modes, ModalError> {
    modes(&Linear::of(system), system.rotor.speed)
}

/// The modes of a system at its own speed, by the cheaper solver: block by
/// block ([`cyclic`]) for a cyclically symmetric layout, densely
/// ([`of`]) for any other. The two agree to round-off (`tests/modal.rs`);
/// the claims use [`of`], `cpva modes` this.
pub fn solve(system: &crate::system::System) -> Result<Modes, ModalError> {
    match cyclic::modes(system) {
        Ok(c) => Ok(c.to_modes(system)),
        // not symmetric, or a block the reduced solve could not take: the
        // dense solver decides
        Err(_) => of(system),
    }
}

/// The modes of the undamped system of `lin` at speed `omega`.
///
/// The first-order form is taken in mass-normalized coordinates and a
/// scaled time, so that its entries are of one size: with the coordinates
/// ordered `mu` first, `M = L L^T` (Cholesky, `L` lower triangular) and
/// `x = L^T q`, Eq. (11) reads `(lambda^2 + lambda G~ + K~) x = 0` with
/// `K~ = L^-1 K L^-T` symmetric and `G~ = L^-1 Omega G L^-T` skew; because
/// `L`'s first row is `(L_00, 0, ...)`, the rotation stays the first
/// coordinate, and `K~ e_1 = G~ e_1 = 0` for a balanced layout. Time is
/// scaled by `s = sqrt(|K~| + |G~|^2)`.
pub fn modes(lin: &Linear, omega: f64) -> Result<Modes, ModalError> {
    modes_of(lin, omega, false)
}

/// The modes of the damped system of `lin` at speed `omega` (beyond the
/// paper): the eigen-solutions of `(lambda^2 M + lambda (Omega G + D) + K +
/// Omega H) phi = 0`, with the model's viscous damping `D` and the bearing
/// damper's circulatory `H`. Solved as [`modes`] does, the damping's parts
/// kept with their own symmetry (`D` symmetric, `H` skew) in the
/// mass-normalized form; the rigid-body rotation stays a double zero (no
/// damper acts on `mu`). The eigenvalues leave the imaginary axis: `Re
/// lambda < 0` is the decay rate of a stable mode.
pub fn damped(system: &crate::system::System) -> Result<Modes, ModalError> {
    modes_of(&Linear::of(system), system.rotor.speed, true)
}

fn modes_of(lin: &Linear, omega: f64, damped: bool) -> Result<Modes, ModalError> {
    let n = lin.M.nrows();
    let (k, g) = if damped {
        (
            lin.stiffness(omega) + &lin.H * omega,
            &lin.G * omega + &lin.D,
        )
    } else {
        (lin.stiffness(omega), &lin.G * omega)
    };
    // the rigid-body rotation must be a mode
    let ke = k.column(MU).iter().map(|v| v.abs()).sum::<f64>() / norm1(&k).max(f64::MIN_POSITIVE);
    let ge = g.column(MU).iter().map(|v| v.abs()).sum::<f64>() / norm1(&g).max(f64::MIN_POSITIVE);
    let rigid_tolerance = Tolerance::roundoff(8 * n);
    if ke > rigid_tolerance.bound(1.0) || ge > rigid_tolerance.bound(1.0) {
        return Err(ModalError::Unbalanced {
            stiffness: ke,
            gyroscopic: ge,
        });
    }
    // mu first
    let order: Vec<usize> = std::iter::once(MU)
        .chain((0..n).filter(|&i| i != MU))
        .collect();
    let permute = |m: &DMatrix<f64>| DMatrix::from_fn(n, n, |i, j| m[(order[i], order[j])]);
    let chol = permute(&lin.M).cholesky().ok_or(ModalError::Mass)?;
    let l = chol.l();
    let congruent = |m: &DMatrix<f64>| {
        // L^-1 m L^-T by two triangular solves
        let left = l.solve_lower_triangular(m).expect("L is regular");
        let both = l
            .solve_lower_triangular(&left.transpose())
            .expect("L is regular");
        both.transpose()
    };
    let sym = |m: DMatrix<f64>| (&m + m.transpose()) * 0.5;
    let skew = |m: DMatrix<f64>| (&m - m.transpose()) * 0.5;
    // exact symmetries, up to the round-off the solves left: K~ symmetric,
    // G~ skew; with damping, D~ symmetric and H~ skew beside them
    let (kt, gt) = if damped {
        let stiffness = lin.stiffness(omega);
        let circulatory = &lin.H * omega;
        let gyroscopic = &lin.G * omega;
        (
            sym(congruent(&permute(&stiffness))) + skew(congruent(&permute(&circulatory))),
            skew(congruent(&permute(&gyroscopic))) + sym(congruent(&permute(&lin.D))),
        )
    } else {
        (sym(congruent(&permute(&k))), skew(congruent(&permute(&g))))
    };
    let inf = |m: &DMatrix<f64>| {
        m.row_iter()
            .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    let s = (inf(&kt) + inf(&gt).powi(2)).sqrt().max(f64::MIN_POSITIVE);
    // the first-order form without the rotation (index 0) and its rate
    let r = 2 * (n - 1);
    let mut reduced = DMatrix::zeros(r, r);
    for i in 0..n - 1 {
        reduced[(i, n - 1 + i)] = 1.0;
        for j in 0..n - 1 {
            reduced[(n - 1 + i, j)] = -kt[(i + 1, j + 1)] / (s * s);
            reduced[(n - 1 + i, n - 1 + j)] = -gt[(i + 1, j + 1)] / s;
        }
    }
    let scale = inf(&reduced).max(1.0);
    let schur = nalgebra::linalg::Schur::try_new(reduced.clone(), f64::EPSILON, 10_000)
        .ok_or(ModalError::Schur)?;
    let mut lambdas: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
    lambdas.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    let largest = lambdas.iter().map(|l| l.norm()).fold(0.0, f64::max);
    if let Some(z) = lambdas
        .iter()
        .map(|l| l.norm())
        .find(|&m| m <= CLUSTER.bound(largest))
    {
        return Err(ModalError::ExtraZero(z * s));
    }
    // clusters of equal eigenvalues
    let mut clusters: Vec<Vec<usize>> = Vec::new();
    for (i, l) in lambdas.iter().enumerate() {
        match clusters.last_mut() {
            Some(last) if (lambdas[last[0]] - l).norm() <= CLUSTER.bound(largest) => last.push(i),
            _ => clusters.push(vec![i]),
        }
    }
    let complex = reduced.map(|v| C64::new(v, 0.0));
    let lt = l.transpose();
    let mut modes = vec![None; lambdas.len()];
    for (ci, members) in clusters.iter().enumerate() {
        let count = members.len();
        let mean = members.iter().map(|&i| lambdas[i]).sum::<C64>() / count as f64;
        let shifted = &complex - DMatrix::from_diagonal_element(r, r, mean);
        let svd = shifted.clone().svd(false, true);
        let v_t = svd.v_t.expect("requested");
        // the null space: the right singular vectors of the `count`
        // smallest singular values
        let mut by_size: Vec<usize> = (0..r).collect();
        by_size.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
        let sigma = svd.singular_values[by_size[r - count]];
        let bound = NULL_SPACE.bound(scale);
        if sigma > bound {
            return Err(ModalError::Defective {
                lambda: mean * s,
                count,
                sigma,
                bound,
            });
        }
        let start: Vec<DVector<C64>> = by_size[r - count..]
            .iter()
            .map(|&row| v_t.row(row).adjoint())
            .collect();
        let pairs = if count == 1 {
            vec![(lambdas[members[0]], start[0].clone())]
        } else {
            invariant_subspace(&complex, &shifted, start)
        };
        for (&slot, (scaled, z)) in members.iter().zip(pairs) {
            // x: the rotation from the first row of the scaled Eq. (11),
            // lambda x_0 + (G~ x)_0 / s = 0 (its stiffness row vanishes)
            let mut x = DVector::from_element(n, C64::new(0.0, 0.0));
            let mut g_row = C64::new(0.0, 0.0);
            for i in 1..n {
                x[i] = z[i - 1];
                g_row += gt[(0, i)] / s * x[i];
            }
            x[0] = -g_row / scaled;
            // q = P^T L^-T x
            let lt_c = lt.map(|v| C64::new(v, 0.0));
            let y = lt_c.solve_upper_triangular(&x).expect("L is regular");
            let mut phi = DVector::from_element(n, C64::new(0.0, 0.0));
            for (i, &o) in order.iter().enumerate() {
                phi[o] = y[i];
            }
            let norm = phi.norm();
            modes[slot] = Some(Mode {
                lambda: scaled * s,
                shape: phi / C64::new(norm, 0.0),
                cluster: ci,
            });
        }
    }
    let mut rigid = DVector::zeros(n);
    rigid[MU] = 1.0;
    let mut modes: Vec<Mode> = modes.into_iter().map(|m| m.expect("filled")).collect();
    // the Ritz values inside a cluster refine its eigenvalues: keep the
    // order by imaginary part within each cluster
    for members in &clusters {
        let mut sorted: Vec<Mode> = members.iter().map(|&i| modes[i].clone()).collect();
        sorted.sort_by(|a, b| a.lambda.im.total_cmp(&b.lambda.im));
        for (&i, m) in members.iter().zip(sorted) {
            modes[i] = m;
        }
    }
    Ok(Modes::new(omega, modes, clusters, rigid))
}

/// Eigenvalues of a cluster's Rayleigh quotient closer than this (relative
/// to the largest) are one repeated eigenvalue: its eigenvectors are taken
/// as one null space.
pub const REPEAT: Tolerance = Tolerance::iterative(1e-12);

impl Modes {
    /// The modes with their clusters and the rigid-body rotation.
    pub fn new(
        omega: f64,
        modes: Vec<Mode>,
        clusters: Vec<Vec<usize>>,
        rigid: DVector<f64>,
    ) -> Modes {
        let largest = modes.iter().map(|m| m.lambda.norm()).fold(0.0, f64::max);
        let separations = clusters
            .iter()
            .enumerate()
            .map(|(c, inside)| {
                let mut gap = f64::INFINITY;
                for &i in inside {
                    for m in &modes {
                        if m.cluster != c {
                            gap = gap.min((m.lambda - modes[i].lambda).norm());
                        }
                    }
                }
                (largest / gap).max(1.0)
            })
            .collect();
        Modes {
            omega,
            modes,
            clusters,
            rigid,
            separations,
        }
    }

    /// `max |lambda| / d`, with `d` the distance from the cluster's
    /// eigenvalues to the nearest eigenvalue outside it (at least 1): how
    /// much the round-off of the solve is amplified in the cluster's
    /// vectors.
    pub fn separation(&self, cluster: usize) -> f64 {
        self.separations[cluster]
    }

    /// The kind of each mode (see [`classify::kind`]), a part absent below
    /// the round-off of its cluster.
    pub fn kinds(&self, system: &crate::system::System) -> Vec<classify::Kind> {
        let n = system.dof();
        self.modes
            .iter()
            .map(|m| {
                classify::kind(
                    classify::content(system, &m.shape),
                    classify::absent_amplitude(n, self.separation(m.cluster)),
                )
            })
            .collect()
    }

    /// The groups of exactly repeated eigenvalues (within [`REPEAT`]):
    /// indices into [`Modes::modes`]. Inside a group any basis of the
    /// eigenspace is as good as another; a cluster may hold several groups
    /// whose eigenvalues are close but distinct.
    pub fn repeats(&self) -> Vec<Vec<usize>> {
        let largest = self
            .modes
            .iter()
            .map(|m| m.lambda.norm())
            .fold(0.0, f64::max);
        let mut out: Vec<Vec<usize>> = Vec::new();
        for members in &self.clusters {
            let mut groups: Vec<Vec<usize>> = Vec::new();
            for &i in members {
                match groups.iter_mut().find(|g| {
                    (self.modes[g[0]].lambda - self.modes[i].lambda).norm() <= REPEAT.bound(largest)
                }) {
                    Some(g) => g.push(i),
                    None => groups.push(vec![i]),
                }
            }
            out.extend(groups);
        }
        out
    }
}

/// The invariant subspace of a cluster of `k` close eigenvalues, from the
/// null space of the shifted matrix refined by two steps of block inverse
/// iteration, and inside it the eigenpairs of the `k x k` Rayleigh quotient
/// (Rayleigh-Ritz): close but distinct eigenvalues get their own vectors,
/// exactly repeated ones (by symmetry) an orthonormal basis of their common
/// null space.
fn invariant_subspace(
    matrix: &DMatrix<C64>,
    shifted: &DMatrix<C64>,
    start: Vec<DVector<C64>>,
) -> Vec<(C64, DVector<C64>)> {
    let k = start.len();
    let mut w = DMatrix::from_columns(&start);
    let lu = shifted.clone().lu();
    for _ in 0..2 {
        match lu.solve(&w) {
            Some(next) if next.iter().all(|v| v.re.is_finite() && v.im.is_finite()) => {
                w = next.qr().q();
            }
            _ => break,
        }
    }
    let h = w.adjoint() * matrix * &w;
    // the Ritz values: a Schur decomposition of the small matrix (bounded
    // iterations; the diagonal of the quotient if it does not converge)
    let thetas: Vec<C64> = nalgebra::linalg::Schur::try_new(h.clone(), f64::EPSILON, 1000)
        .and_then(|schur| schur.eigenvalues())
        .map(|e| e.iter().copied().collect())
        .unwrap_or_else(|| (0..k).map(|i| h[(i, i)]).collect());
    let largest = thetas.iter().map(|t| t.norm()).fold(0.0, f64::max);
    // group the Ritz values into repeated ones
    let mut sorted = thetas;
    sorted.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    let mut groups: Vec<Vec<C64>> = Vec::new();
    for t in sorted {
        match groups.last_mut() {
            Some(g) if (g[0] - t).norm() <= REPEAT.bound(largest) => g.push(t),
            _ => groups.push(vec![t]),
        }
    }
    let mut out = Vec::with_capacity(k);
    for g in groups {
        let m = g.len();
        let mean = g.iter().sum::<C64>() / m as f64;
        let svd = (&h - DMatrix::from_diagonal_element(k, k, mean)).svd(false, true);
        let v_t = svd.v_t.expect("requested");
        let mut by_size: Vec<usize> = (0..k).collect();
        by_size.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
        for (t, &row) in g.iter().zip(&by_size[k - m..]) {
            let y: DVector<C64> = v_t.row(row).adjoint();
            let z = &w * y;
            let norm = z.norm();
            out.push((*t, z / C64::new(norm, 0.0)));
        }
    }
    out
}
