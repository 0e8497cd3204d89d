//! The modes of the undamped rotor-absorber system: the eigen-solutions of
//! Eq. (11), `(lambda^2 M + lambda Omega G + K) phi = 0` with
//! `K = K_b - Omega^2 K_Omega`, for a balanced layout about `q = 0`, and
//! (beyond the paper) for an unbalanced one about its relative equilibrium
//! ([`about_equilibrium`]).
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
//! **Two routes.** Where the stiffness `K_b - Omega^2 K_Omega` is positive
//! definite off the rotation (below the speed at which it loses that, a
//! little under the bearing critical speed; see claim s3-orthogonality),
//! the undamped first-order form is similar to a real skew-symmetric matrix (see `skew_route`): its
//! eigen-decomposition is that of a Hermitian matrix, with orthonormal
//! eigenvectors that span every repeated eigenvalue's eigenspace by
//! themselves and eigenvalues exactly imaginary; each of its modes is
//! checked against round-off in the reduced, scaled equation it solves.
//! About an unbalanced layout's relative equilibrium the same holds for
//! the stiffness raised by the rotation's gyroscopic coupling (see
//! [`about_equilibrium`]). That check catches a decomposition that failed,
//! not a slip in forming the reduced matrix: `tests/modal.rs` holds the
//! modes to Eq. (11) in the model's coordinates and to an undeflated Schur
//! form. Elsewhere
//! (above that speed, with damping, or where that check fails) the general
//! route below is taken; [`general`] forces it, for comparison.
//!
//! **Repeated frequencies as subspaces, on the general route.**
//! Eigenvalues closer than [`CLUSTER`] (relative to the largest) form one
//! cluster: the absorber modes of a group of `N_g >= 4` absorbers share
//! one frequency exactly. A cluster of `k` eigenvalues gets `k` vectors
//! spanning its invariant subspace, found by block inverse iteration and
//! accepted only if its residual is within [`SUBSPACE`] and its `k`
//! vectors are far from parallel (orthonormal for an exactly repeated
//! eigenvalue), never `k` separately computed and nearly parallel vectors (the
//! eigenvectors a dense solve returns for a repeated eigenvalue need not
//! span its eigenspace, and for a value repeated many times its
//! back-substitution overflows). The cluster at the conjugate eigenvalue
//! takes the conjugate vectors. The `mu` entry of each shape follows from
//! the first row of Eq. (11) divided by `lambda`.
//!
//! Cost: `O(n^3)` in the number of coordinates `n = 3 + N_a`. The
//! skew-symmetric route: one Cholesky factorization of order `n - 1`, one
//! orthogonal reduction of the skew matrix of order `2n - 2` to a
//! tridiagonal, a divide-and-conquer eigen-solve of that, and the
//! back-transformation of half the vectors. The general route: one dense
//! eigen-decomposition of the real first-order matrix of order `2n - 2`
//! (Hessenberg reduction, multishift QR with aggressive early deflation,
//! back-substitution on the Schur form), and per cluster of `k > 1`
//! eigenvalues one LU of order `n - 1` and `O(n^2 k)` besides. The `modal`
//! benchmark measures both up to 1000 absorbers and, with `-- lapack`,
//! against LAPACK's general eigen-solver on the same matrix (at 1000
//! absorbers on one core: the skew-symmetric route 1.0 to 1.1 times
//! LAPACK's time on two balanced groups, 0.6 to 0.75 times about an
//! unbalanced layout's equilibrium; the general route about 4 times, most
//! of it the Schur iteration, which is `faer`'s, and the inverse iteration
//! of two clusters of 500).

use crate::numeric::Tolerance;
use crate::system::linear::{Linear, MU, X, Y};
use nalgebra::{Complex, DMatrix, DVector};

pub mod classify;
pub mod cyclic;
mod dense;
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

/// About a relative equilibrium the rigid rotation `v` must leave `|K v|`
/// below this bound relative to `|K|`: it vanishes with the equilibrium's
/// residual force, which Newton's steps leave at `1e-12` of its scale.
pub const EQUILIBRIUM: Tolerance = Tolerance::iterative(1e-10);

/// A cluster's invariant subspace is accepted when its residual `|A W - W
/// H|` (orthonormal `W`, `H = W^H A W`) is below this bound on the scale of
/// the reduced matrix (backward round-off of the decomposition, with a
/// margin: the Ritz values it gives a cluster are as good as this
/// residual, not round-off).
pub const SUBSPACE: Tolerance = Tolerance::iterative(1e-7);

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
    /// The rigid-body rotation: the unit vector along `mu`, or about the
    /// relative equilibrium of an unbalanced layout `(z x c0, 1, 0)`
    /// normalized (its eigenvalue zero is double, with this one
    /// eigenvector).
    pub rigid: DVector<f64>,
    /// The relative equilibrium the modes are about, for an unbalanced
    /// layout ([`about_equilibrium`]); `None` for `q = 0`.
    pub equilibrium: Option<Vec<f64>>,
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
    /// The dense eigen-decomposition did not converge (or gave a value
    /// that is not finite).
    #[error("the eigen-decomposition of the first-order form did not converge")]
    NoConvergence,
    /// A cluster has no invariant subspace of eigenvectors of its size:
    /// the eigenvalue is defective, or the cluster ill-separated (its
    /// subspace's residual above [`SUBSPACE`], or its Ritz vectors all but
    /// parallel, below [`DISTINCT`]).
    #[error(
        "the eigenvalue {lambda} (repeated {count} times) has no invariant subspace of {count} eigenvectors (residual {residual:e} against bound {bound:e})"
    )]
    Defective {
        /// The eigenvalue.
        lambda: C64,
        /// How often it is repeated.
        count: usize,
        /// The residual of the subspace that should have been invariant.
        residual: f64,
        /// The bound it exceeds.
        bound: f64,
    },
    /// An unbalanced layout with a bearing damper has no relative
    /// equilibrium (its offset rotor whirls in the fixed frame).
    #[error(
        "rotor.bearing_damping = {0}: an unbalanced layout with a bearing damper has no relative equilibrium (the offset rotor whirls in the fixed frame); its modes are not computed"
    )]
    DampedImbalance(f64),
    /// The relative equilibrium of an unbalanced layout was not found.
    #[error("no relative equilibrium: {0}")]
    NoEquilibrium(String),
    /// A balanced layout whose rigid rotation is lost in the round-off of
    /// its matrices (arms far longer than the rest of the system).
    #[error("{0}")]
    LostRotation(String),
    /// The reduced matrix has a zero eigenvalue: a second rigid-body motion.
    #[error("a zero eigenvalue besides the rigid-body rotation (|lambda| = {0:e})")]
    ExtraZero(f64),
}

/// The infinity norm (the largest row sum of moduli).
fn inf(m: &DMatrix<f64>) -> f64 {
    m.row_iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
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
/// ([`of`]) for any other balanced one, and about the relative equilibrium
/// ([`about_equilibrium`]) for an unbalanced one. The first two agree to round-off (`tests/modal.rs`);
/// the claims use [`of`], `cpva modes` this.
pub fn solve(system: &crate::system::System) -> Result<Modes, ModalError> {
    solve_reporting(system, &mut |_| {})
}

/// [`solve`], telling `progress` each [`Stage`] of a dense solve as it
/// starts (`cpva modes` shows them: a dense solve of a thousand absorbers
/// takes seconds).
pub fn solve_reporting(
    system: &crate::system::System,
    progress: &mut dyn FnMut(Stage),
) -> Result<Modes, ModalError> {
    if !system.is_balanced() {
        return equilibrium_modes(system, false, progress);
    }
    match cyclic::modes(system) {
        Ok(c) => Ok(c.to_modes(system)),
        // not symmetric, or a block the reduced solve could not take: the
        // dense solver decides
        Err(_) => modes_of(
            &Linear::of(system),
            system.rotor.speed,
            false,
            None,
            Route::Fastest,
            progress,
        )
        .map_err(|e| lost_rotation(system, e)),
    }
}

/// A balanced layout whose rigid rotation the dense solve cannot tell from
/// round-off (its column of `K` and `G` is a cancellation of terms that
/// grow with the arms): said in the file's terms, with the longest arm.
fn lost_rotation(system: &crate::system::System, e: ModalError) -> ModalError {
    match e {
        ModalError::Unbalanced {
            stiffness,
            gyroscopic,
        } => {
            let longest = system
                .absorbers
                .iter()
                .max_by(|a, b| a.arm().total_cmp(&b.arm()));
            let (arm, origin) =
                longest.map_or((0.0, String::new()), |a| (a.arm(), a.origin.clone()));
            ModalError::LostRotation(format!(
                "the layout is balanced, but the modal solve cannot tell its rigid rotation from round-off (|K e_mu| = {stiffness:.1e}, |G e_mu| = {gyroscopic:.1e} of the matrices): its arms are too long for the rest of the system in double precision (the longest, pivot_radius + path_radius = {arm:.6e} m, at {origin}); the modes are not computed"
            ))
        }
        other => other,
    }
}

/// A step of a dense modal solve, told as it starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stage {
    /// The relative equilibrium of an unbalanced layout (Newton's steps).
    Equilibrium,
    /// The mass-normalized first-order form, of this order.
    FirstOrder(usize),
    /// Its eigen-decomposition: by the skew-symmetric route (`true`) or
    /// the general one.
    Decomposition {
        /// The order of the matrix.
        order: usize,
        /// The skew-symmetric route.
        skew: bool,
    },
    /// The invariant subspace of a cluster of repeated eigenvalues: the
    /// `(done + 1)`-th of `total` (the general route).
    Subspace {
        /// Clusters done.
        done: usize,
        /// Clusters that need one.
        total: usize,
    },
    /// The mode shapes in the model's coordinates.
    Shapes,
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Stage::Equilibrium => write!(f, "the relative equilibrium"),
            Stage::FirstOrder(order) => write!(f, "the first-order form (order {order})"),
            Stage::Decomposition { order, skew: true } => write!(
                f,
                "eigen-decomposition of order {order}, skew-symmetric route"
            ),
            Stage::Decomposition { order, skew: false } => {
                write!(f, "eigen-decomposition of order {order}, general route")
            }
            Stage::Subspace { done, total } => write!(
                f,
                "invariant subspaces of repeated eigenvalues, {done} of {total} done"
            ),
            Stage::Shapes => write!(f, "the mode shapes"),
        }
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
    modes_of(lin, omega, false, None, Route::Fastest, &mut |_| {})
}

/// The modes of the undamped system of `lin` at speed `omega`, as
/// [`modes`] computes them but always by the general eigen-solver, also
/// where [`modes`] takes the skew-symmetric one (where the stiffness is
/// positive definite): the two routes share no eigen-decomposition, which is
/// what `tests/modal.rs` and the `modal` benchmark compare.
pub fn general(lin: &Linear, omega: f64) -> Result<Modes, ModalError> {
    modes_of(lin, omega, false, None, Route::General, &mut |_| {})
}

/// Which eigen-solver [`modes_of`] may use.
#[derive(Clone, Copy, PartialEq)]
enum Route {
    /// The skew-symmetric one where it applies, else the general one.
    Fastest,
    /// The general one.
    General,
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
    damped_reporting(system, &mut |_| {})
}

/// [`damped`], telling `progress` each [`Stage`] as it starts.
pub fn damped_reporting(
    system: &crate::system::System,
    progress: &mut dyn FnMut(Stage),
) -> Result<Modes, ModalError> {
    if !system.is_balanced() {
        return equilibrium_modes(system, true, progress);
    }
    modes_of(
        &Linear::of(system),
        system.rotor.speed,
        true,
        None,
        Route::General,
        progress,
    )
    .map_err(|e| lost_rotation(system, e))
}

/// The modes of an unbalanced layout about its relative equilibrium `q0`
/// (beyond the paper, whose layouts are balanced): the eigen-solutions of
/// Eq. (11) with the matrices of the linearization at `q0`
/// ([`Linear::at`]), damped or not. There the rigid-body rotation turns
/// the whole offset configuration: `v = (z x c0, 1, 0)`, with `c0` the
/// rotor's centre at rest, and `K v = 0` but `G v != 0`, so `lambda = 0`
/// is still double with the one eigenvector `v` and a Jordan chain `(w,
/// v)` with `K w = -Omega G v`. It is removed exactly, in coordinates
/// whose rotation is `v`, mass-normalized as in [`modes`]: there the
/// rotation's row of Eq. (11) gives `lambda x_0 = g^T x_r` (`g = G~ e_1`),
/// and the other rows are the gyroscopic system
/// `(lambda^2 + lambda G~_rr + K~_rr + g g^T) x_r = 0`, whose `2n - 2`
/// eigenvalues are the others.
/// Its stiffness is positive definite wherever `K~_rr` is (below the
/// speed where that loses its definiteness; `g g^T` may keep it definite
/// a little beyond), and there the skew-symmetric route of [`modes`]
/// applies (exactly imaginary eigenvalues, orthonormal eigenvectors);
/// where it is not, the general one. With
/// `damped`, a bearing damper is refused (the offset rotor then whirls in
/// the fixed frame and has no relative equilibrium); the undamped model
/// leaves the dampers out, as for a balanced layout. [`Modes::equilibrium`]
/// holds `q0`. The kinetic shares of [`classify::content`] weigh the
/// rotation by the inertia at `q = 0`, which differs from the one at `q0`
/// at the order of the offset.
pub fn about_equilibrium(
    system: &crate::system::System,
    damped: bool,
) -> Result<Modes, ModalError> {
    equilibrium_modes(system, damped, &mut |_| {})
}

fn equilibrium_modes(
    system: &crate::system::System,
    damped: bool,
    progress: &mut dyn FnMut(Stage),
) -> Result<Modes, ModalError> {
    if damped && system.rotor.bearing_damping != 0.0 {
        return Err(ModalError::DampedImbalance(system.rotor.bearing_damping));
    }
    progress(Stage::Equilibrium);
    let (q0, lin, v) = offset_rotation(system)?;
    let mut modes = modes_of(
        &lin,
        system.rotor.speed,
        damped,
        Some(&v),
        Route::Fastest,
        progress,
    )?;
    modes.equilibrium = Some(q0);
    Ok(modes)
}

/// An unbalanced layout's relative equilibrium `q0`, the linearization
/// there and its rigid rotation `v = (z x c0, 1, 0)`.
fn offset_rotation(
    system: &crate::system::System,
) -> Result<(Vec<f64>, Linear, DVector<f64>), ModalError> {
    let (q0, _) = crate::system::lagrangian::relative_equilibrium(system)
        .map_err(ModalError::NoEquilibrium)?;
    let lin = Linear::at(system, &q0);
    let mut v = DVector::zeros(system.dof());
    v[X] = -q0[Y];
    v[Y] = q0[X];
    v[MU] = 1.0;
    Ok((q0, lin, v))
}

/// The real first-order matrix of order `2n - 2` that the dense modal
/// solve of the undamped `system` decomposes (about its relative
/// equilibrium if it is unbalanced): mass-normalized, in the scaled time of
/// [`modes`], with the rigid rotation and its rate eliminated (deleted for
/// a balanced layout; about an equilibrium through the raised stiffness of
/// [`about_equilibrium`]); its eigenvalues
/// times the returned time scale `s` are the modes' `lambda`. For
/// comparing the solve with another eigen-solver on the same matrix (the
/// `modal` benchmark does, against LAPACK's).
pub fn first_order(system: &crate::system::System) -> Result<(DMatrix<f64>, f64), ModalError> {
    let omega = system.rotor.speed;
    let reduced = if system.is_balanced() {
        reduce(&Linear::of(system), omega, false, None)?
    } else {
        let (_, lin, v) = offset_rotation(system)?;
        reduce(&lin, omega, false, Some(&v))?
    };
    Ok((reduced.reduced, reduced.s))
}

/// The scaled first-order form [`modes_of`] decomposes, with what it
/// takes to turn its eigenvectors back into mode shapes.
struct Reduced {
    /// The order `2n - 2` matrix without the rotation and its rate.
    reduced: DMatrix<f64>,
    /// The offset rigid rotation `v` (about a relative equilibrium): the
    /// coordinates `q = T q'` with `T = I + (v - e_mu) e_mu^T`.
    transform: Option<DVector<f64>>,
    /// The coordinates' order, the rotation first.
    order: Vec<usize>,
    /// The Cholesky factor of the permuted mass matrix.
    l: DMatrix<f64>,
    /// The mass-normalized gyroscopic matrix `G~`.
    gt: DMatrix<f64>,
    /// The time scale `s`.
    s: f64,
}

fn reduce(
    lin: &Linear,
    omega: f64,
    damped: bool,
    rigid: Option<&DVector<f64>>,
) -> Result<Reduced, ModalError> {
    let n = lin.M.nrows();
    // an offset rigid rotation v: the coordinates q = T q' with T = I + (v
    // - e_mu) e_mu^T make it the rotation of q', and every matrix X becomes
    // T^T X T: X with its column mu replaced by X v, then its row mu by
    // v^T of that (a rank-one change, O(n^2))
    let transform = rigid.cloned();
    let moved;
    let lin = match &transform {
        Some(v) => {
            let c = |m: &DMatrix<f64>| {
                let mut y = m.clone();
                y.set_column(MU, &(m * v));
                let row = v.transpose() * &y;
                y.set_row(MU, &row);
                y
            };
            moved = Linear {
                M: c(&lin.M),
                G: c(&lin.G),
                K_b: c(&lin.K_b),
                K_Omega: c(&lin.K_Omega),
                D: c(&lin.D),
                H: c(&lin.H),
            };
            &moved
        }
        None => lin,
    };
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
    let offset = rigid.is_some();
    // about an equilibrium K v vanishes only as well as the equilibrium's
    // residual force (Newton stops at 1e-12 of its scale)
    if offset && ke > EQUILIBRIUM.bound(1.0) {
        return Err(ModalError::NoEquilibrium(format!(
            "the rigid rotation (z x c0, 1, 0) leaves K v = {ke:e} (relative) at the computed equilibrium, above {:e}",
            EQUILIBRIUM.bound(1.0)
        )));
    }
    if !offset && (ke > rigid_tolerance.bound(1.0) || ge > rigid_tolerance.bound(1.0)) {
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
    // L^-1 m L^-T by two blocked triangular solves
    let congruent = |m: &DMatrix<f64>| dense::congruent(&l, m);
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
    let mut kt = kt;
    if offset {
        // K v = 0 to round-off (checked above): exactly
        for i in 0..n {
            kt[(0, i)] = 0.0;
            kt[(i, 0)] = 0.0;
        }
    }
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
    // with G~ e_1 = g != 0 (an offset rotation; the rotation's row of G~
    // is -g^T, its skew part's, as no damper acts on the rigid rotation)
    // the rotation's row of the scaled Eq. (11) gives lambda x_0 = g^T x_r
    // for lambda != 0, and the other rows then read (lambda^2 + lambda
    // G~_rr + K~_rr + g g^T) x_r = 0: a gyroscopic system of its own, the
    // stiffness raised by g g^T; its determinant is that of the whole
    // pencil over lambda^2, so exactly the double zero with its Jordan
    // chain is left out (a further zero would be a triple zero of the
    // whole, which ExtraZero reports), and its first-order form is
    // skew-symmetric in the right coordinates where K~_rr + g g^T is
    // definite (wherever K~_rr is: g g^T only adds to it).
    // Written with the row and the column of G~ as they are
    if offset {
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                reduced[(n - 1 + i, j)] += gt[(i + 1, 0)] * gt[(0, j + 1)] / (s * s);
            }
        }
    }
    Ok(Reduced {
        reduced,
        transform,
        order,
        l,
        gt,
        s,
    })
}

fn modes_of(
    lin: &Linear,
    omega: f64,
    damped: bool,
    rigid: Option<&DVector<f64>>,
    route: Route,
    progress: &mut dyn FnMut(Stage),
) -> Result<Modes, ModalError> {
    let n = lin.M.nrows();
    progress(Stage::FirstOrder(2 * (n - 1)));
    let Reduced {
        reduced,
        transform,
        order,
        l,
        gt,
        s,
    } = reduce(lin, omega, damped, rigid)?;
    let r = 2 * (n - 1);
    let scale = inf(&reduced).max(1.0);
    // undamped with a positive definite reduced stiffness (at low enough
    // speed; about an equilibrium the raised one): the skew-symmetric
    // route, whose eigenvectors span every cluster's eigenspace by
    // themselves
    let skew = match route {
        Route::Fastest if !damped => {
            progress(Stage::Decomposition {
                order: r,
                skew: true,
            });
            skew_route(&reduced)
        }
        _ => None,
    };
    let exact = skew.is_some();
    let (values, vectors) = match skew {
        Some(solved) => solved,
        None => {
            progress(Stage::Decomposition {
                order: r,
                skew: false,
            });
            eigen(&reduced)?
        }
    };
    // sorted by the imaginary part, then the real part
    let mut by_im: Vec<usize> = (0..r).collect();
    by_im.sort_by(|&a, &b| {
        values[a]
            .im
            .total_cmp(&values[b].im)
            .then(values[a].re.total_cmp(&values[b].re))
    });
    let lambdas: Vec<C64> = by_im.iter().map(|&i| values[i]).collect();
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
    let mut found: Vec<Option<(Pair, usize)>> = vec![None; lambdas.len()];
    // a cluster's subspace, kept for its mirror: the matrix is real, so the
    // cluster at the conjugate eigenvalue has the conjugate vectors
    let mut solved: Vec<(C64, Vec<Pair>)> = Vec::new();
    let finite = |i: usize| {
        vectors
            .column(by_im[i])
            .iter()
            .all(|v| v.re.is_finite() && v.im.is_finite())
    };
    let direct = |members: &[usize]| exact || (members.len() == 1 && finite(members[0]));
    let total = clusters.iter().filter(|m| !direct(m)).count();
    let mut done = 0;
    for (ci, members) in clusters.iter().enumerate() {
        let count = members.len();
        let mean = members.iter().map(|&i| lambdas[i]).sum::<C64>() / count as f64;
        if !direct(members) {
            progress(Stage::Subspace { done, total });
            done += 1;
        }
        let pairs = if direct(members) {
            members
                .iter()
                .map(|&i| {
                    let v = vectors.column(by_im[i]).into_owned();
                    let norm = v.norm();
                    (lambdas[i], v / C64::new(norm, 0.0))
                })
                .collect()
        } else if let Some((_, mirror)) = solved.iter().find(|(first, pairs)| {
            // the mirror's members are exactly this cluster's conjugates (the
            // real solve returns exact conjugate pairs): its last member,
            // conjugated, is this cluster's first, and the sizes agree
            pairs.len() == count
                && (first.conj() - lambdas[members[0]]).norm() <= REPEAT.bound(largest)
        }) {
            mirror
                .iter()
                .map(|(t, z)| (t.conj(), z.map(|v| v.conj())))
                .collect()
        } else {
            let bound = SUBSPACE.bound(scale);
            let pairs = invariant_subspace(&reduced, mean, count, bound).map_err(|residual| {
                ModalError::Defective {
                    lambda: mean * s,
                    count,
                    residual,
                    bound,
                }
            })?;
            solved.push((lambdas[*members.last().expect("non-empty")], pairs.clone()));
            pairs
        };
        for (&slot, pair) in members.iter().zip(pairs) {
            found[slot] = Some((pair, ci));
        }
    }
    let found: Found = found.into_iter().map(|f| f.expect("filled")).collect();
    let found = if exact {
        found
    } else {
        neighbourhoods(&reduced, &clusters, found, largest, SUBSPACE.bound(scale))
    };
    progress(Stage::Shapes);
    let mut x = DMatrix::from_element(n, lambdas.len(), C64::new(0.0, 0.0));
    for (slot, ((scaled, z), _)) in found.iter().enumerate() {
        // x: the rotation from the first row of the scaled Eq. (11),
        // lambda x_0 + (G~ x)_0 / s = 0 (its stiffness row vanishes; G~'s
        // row vanishes too for a balanced layout)
        let mut g_row = C64::new(0.0, 0.0);
        for i in 1..n {
            x[(i, slot)] = z[i - 1];
            g_row += gt[(0, i)] / s * z[i - 1];
        }
        x[(0, slot)] = -g_row / scaled;
    }
    // q = P^T L^-T x, for every mode at once
    let y = dense::upper_solve(&l.transpose(), &x);
    let modes: Vec<Mode> = found
        .into_iter()
        .enumerate()
        .map(|(slot, ((scaled, _), cluster))| {
            let mut phi = DVector::from_element(n, C64::new(0.0, 0.0));
            for (i, &o) in order.iter().enumerate() {
                phi[o] = y[(i, slot)];
            }
            if let Some(v) = &transform {
                // phi = T phi' = phi' + (v - e_mu) phi'_mu
                let rotation = phi[MU];
                for i in (0..n).filter(|&i| i != MU) {
                    phi[i] += rotation * v[i];
                }
                phi[MU] = rotation * v[MU];
            }
            let norm = phi.norm();
            Mode {
                lambda: scaled * s,
                shape: phi / C64::new(norm, 0.0),
                cluster,
            }
        })
        .collect();
    let rigid = match rigid {
        Some(v) => v / v.norm(),
        None => {
            let mut e = DVector::zeros(n);
            e[MU] = 1.0;
            e
        }
    };
    let mut modes = modes;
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
            equilibrium: None,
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

/// The invariant subspace of a cluster of `k` close eigenvalues of the
/// companion matrix `matrix` around their mean `mu`, by block inverse
/// iteration from a fixed pseudo-random start (two steps, and up to
/// [`STEPS`] while the subspace is not yet invariant; each shrinks the
/// parts outside the cluster by the ratio of the cluster's spread to its
/// distance from the rest), and inside it the eigenpairs of the `k x k`
/// Rayleigh quotient (Rayleigh-Ritz): close but distinct eigenvalues get their own
/// vectors, exactly repeated ones (by symmetry) an orthonormal basis of
/// their common null space. The eigenvectors a dense solve computes for a
/// repeated eigenvalue need not span its eigenspace; this does not use
/// them. The subspace is accepted when it is invariant, the residual `|A
/// W - W H|` of its orthonormal basis `W` within `bound`, and the cluster
/// semisimple: its unit Ritz vectors far from parallel, their smallest
/// singular value at least [`DISTINCT`]. An exactly repeated eigenvalue
/// gets an orthonormal basis (singular values 1), close but distinct ones
/// (as damping makes of a repeated one) vectors at their own angles, and a
/// defective eigenvalue, which has no invariant subspace of eigenvectors of
/// its multiplicity, Ritz vectors all but parallel, of any block size (for
/// a block of size `k` with coupling `c`, about `(eps / c)^((k - 1) / k)`).
/// Refused, the larger of the residual and the spread `|H - mu I|` is
/// returned.
fn invariant_subspace(
    matrix: &DMatrix<f64>,
    mu: C64,
    k: usize,
    bound: f64,
) -> Result<Vec<(C64, DVector<C64>)>, f64> {
    let r = matrix.nrows();
    // the shift a little off the mean, so that an exactly repeated
    // eigenvalue does not leave a zero pivot
    let scale = matrix.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let shift = mu + C64::new(1.0, 1.0) * (1e-10 * scale);
    let shifted = dense::ShiftedCompanion::new(matrix, shift);
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut w = DMatrix::from_fn(r, k, |_, _| C64::new(next(), next()));
    let step = |w: &DMatrix<C64>| {
        let z = shifted.solve(&dense::orthonormal(w));
        if z.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
            z
        } else {
            w.clone()
        }
    };
    w = step(&step(&w));
    // two steps, then more (up to STEPS in all) while the subspace is not
    // yet invariant: a cluster with a near neighbour converges slowly
    let mut steps = 2;
    loop {
        let basis = dense::orthonormal(&w);
        let aw = dense::real_times(matrix, &basis);
        let h = dense::adjoint_times(&basis, &aw);
        let residual = dense::worst_column(&(&aw - dense::times(&basis, &h)));
        if (residual.is_nan() || residual > bound) && steps < STEPS {
            w = step(&w);
            steps += 1;
            continue;
        }
        // and its Ritz vectors far from parallel: a Jordan block's are not
        let spread = dense::norm2(&(&h - DMatrix::from_diagonal_element(k, k, mu)));
        let worst = if spread.is_nan() {
            spread
        } else {
            residual.max(spread)
        };
        if residual.is_nan() || residual > bound || spread.is_nan() {
            return Err(worst);
        }
        let pairs = ritz(&basis, &h).ok_or(f64::NAN)?;
        return if independent(&pairs) {
            Ok(pairs)
        } else {
            Err(worst)
        };
    }
}

/// The smallest singular value the unit Ritz vectors of a cluster must
/// have for it to be taken as semisimple (see `invariant_subspace`): two
/// unit vectors at an angle `phi` have `sqrt(1 - cos phi)`, about `phi /
/// sqrt 2`, so this admits eigenvectors about 1.4e-3 rad apart, far above
/// the `sqrt(eps)` of a double eigenvalue's defective pair and far below
/// the angles between the modes of distinct frequencies.
pub const DISTINCT: f64 = 1e-3;

/// Whether unit vectors are far from parallel: their smallest singular
/// value at least [`DISTINCT`] (NaN is not).
fn independent(pairs: &[Pair]) -> bool {
    let vectors = DMatrix::from_columns(&pairs.iter().map(|(_, z)| z.clone()).collect::<Vec<_>>());
    let smallest = dense::smallest_singular_value(&vectors);
    !smallest.is_nan() && smallest >= DISTINCT
}

/// The most steps of block inverse iteration a cluster gets before its
/// subspace is judged (see `invariant_subspace`): two suffice where the
/// cluster stands apart; a near neighbour slows the convergence.
pub const STEPS: usize = 6;

/// The Ritz pairs of the subspace with orthonormal basis `w` and Rayleigh
/// quotient `h = w^H A w`: close but distinct Ritz values get their own
/// vectors, exactly repeated ones (within [`REPEAT`]) an orthonormal basis
/// of their common null space; `None` if a decomposition of the quotient
/// does not converge.
fn ritz(w: &DMatrix<C64>, h: &DMatrix<C64>) -> Option<Vec<Pair>> {
    let k = h.nrows();
    let thetas: Vec<C64> = dense::eigenvalues(h)?;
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
        // the right singular vectors of the m smallest singular values
        let null = dense::null_space(&(h - DMatrix::from_diagonal_element(k, k, mean)), m)?;
        let vectors = dense::times(w, &null);
        for (t, z) in g.iter().zip(vectors.column_iter()) {
            let norm = z.norm();
            out.push((*t, z / C64::new(norm, 0.0)));
        }
    }
    Some(out)
}

/// An eigenvalue of the scaled first-order form with its vector.
type Pair = (C64, DVector<C64>);

/// The modes found, each with its cluster: `((lambda, z), cluster)`.
type Found = Vec<(Pair, usize)>;

/// The most clusters a chain of close eigenvalues may hold for its vectors
/// to be refined on their joint span (beyond it, its Ritz pairs would cost
/// a singular value decomposition per cluster).
pub const CHAIN: usize = 16;

/// Eigenvalues nearer than this to another cluster's (relative to the
/// largest modulus) have their vectors refined together with it.
pub const NEIGHBOUR: Tolerance = Tolerance::iterative(1e-3);

/// Close eigenvalues' vectors, refined together. A dense solve returns each
/// eigenvector with an error of round-off over the distance to the nearest
/// other eigenvalue, mostly along that eigenvalue's vector; two close
/// modes then fail to be orthogonal in the energy form by that much. Their
/// span is accurate to round-off over the distance to the rest of the
/// spectrum, so within each chain of clusters closer than [`NEIGHBOUR`]
/// the vectors are replaced by the Ritz vectors of their span (each to the
/// slot whose eigenvalue is nearest its Ritz value; the eigenvalues are
/// kept), if that span is invariant to within
/// `bound`; otherwise they are left as they are. The chain at the
/// conjugate eigenvalues of a chain already taken takes its conjugate
/// vectors, as a cluster's mirror does. A chain of more than
/// [`CHAIN`] clusters (a spectrum dense everywhere) is left too: its Ritz
/// pairs would cost a singular value decomposition per cluster.
fn neighbourhoods(
    matrix: &DMatrix<f64>,
    clusters: &[Vec<usize>],
    mut found: Found,
    largest: f64,
    bound: f64,
) -> Found {
    let scale = matrix.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let near = |a: &[usize], b: &[usize]| {
        a.iter().any(|&i| {
            b.iter()
                .any(|&j| (found[i].0.0 - found[j].0.0).norm() <= NEIGHBOUR.bound(largest))
        })
    };
    let mut chains: Vec<Vec<usize>> = Vec::new();
    for c in 0..clusters.len() {
        match chains.last_mut() {
            Some(chain) if near(&clusters[*chain.last().expect("non-empty")], &clusters[c]) => {
                chain.push(c)
            }
            _ => chains.push(vec![c]),
        }
    }
    // the chains already taken, for their mirrors: the matrix is real, so
    // the chain at the conjugate eigenvalues takes the conjugate vectors
    let mut taken: Vec<Vec<usize>> = Vec::new();
    for chain in chains
        .into_iter()
        .filter(|c| c.len() > 1 && c.len() <= CHAIN)
    {
        let slots: Vec<usize> = chain.iter().flat_map(|&c| clusters[c].clone()).collect();
        if let Some(pairs) = taken
            .iter()
            .find_map(|earlier| mirrored(&found, earlier, &slots, largest))
        {
            for (d, c) in pairs {
                found[d].0.1 = found[c].0.1.map(|v| v.conj());
            }
            continue;
        }
        taken.push(slots.clone());
        let start = DMatrix::from_columns(
            &slots
                .iter()
                .map(|&i| found[i].0.1.clone())
                .collect::<Vec<_>>(),
        );
        let w = dense::orthonormal(&start);
        let aw = dense::real_times(matrix, &w);
        let h = dense::adjoint_times(&w, &aw);
        let residual = dense::worst_column(&(&aw - dense::times(&w, &h)));
        if residual.is_nan() || residual > bound {
            continue;
        }
        let Some(pairs) = ritz(&w, &h) else {
            continue;
        };
        let mut free = slots.clone();
        let mut refined = found.clone();
        for (t, z) in pairs {
            let k = (0..free.len())
                .min_by(|&a, &b| {
                    (found[free[a]].0.0 - t)
                        .norm()
                        .total_cmp(&(found[free[b]].0.0 - t).norm())
                })
                .expect("as many Ritz pairs as slots");
            // the vector only: the dense solve's eigenvalue is backward
            // stable, the Ritz value only as good as the span's residual
            refined[free.swap_remove(k)].0.1 = z;
        }
        // kept only if no vector got worse for its own eigenvalue (a Ritz
        // vector matched to the wrong slot would be off by the gap)
        let own = |f: &Found| {
            let z =
                DMatrix::from_columns(&slots.iter().map(|&i| f[i].0.1.clone()).collect::<Vec<_>>());
            let az = dense::real_times(matrix, &z);
            slots
                .iter()
                .enumerate()
                .map(|(c, &i)| (az.column(c) - z.column(c) * f[i].0.0).norm())
                .collect::<Vec<f64>>()
        };
        let floor = f64::EPSILON * scale;
        if own(&refined)
            .iter()
            .zip(own(&found))
            .all(|(new, old)| *new <= 10.0 * old.max(floor))
        {
            found = refined;
        }
    }
    found
}

/// The slots of `earlier` whose eigenvalues are the conjugates of those of
/// `slots` (each within [`REPEAT`] of the largest, nearest first), as
/// `(slot, earlier slot)` pairs; `None` unless every slot has one.
fn mirrored(
    found: &Found,
    earlier: &[usize],
    slots: &[usize],
    largest: f64,
) -> Option<Vec<(usize, usize)>> {
    if earlier.len() != slots.len() {
        return None;
    }
    let mut free = earlier.to_vec();
    let mut pairs = Vec::with_capacity(slots.len());
    for &d in slots {
        let target = found[d].0.0.conj();
        let k = (0..free.len()).min_by(|&a, &b| {
            (found[free[a]].0.0 - target)
                .norm()
                .total_cmp(&(found[free[b]].0.0 - target).norm())
        })?;
        if (found[free[k]].0.0 - target).norm() > REPEAT.bound(largest) {
            return None;
        }
        pairs.push((d, free.swap_remove(k)));
    }
    Some(pairs)
}

/// The eigenvalues and eigenvectors (columns, in the order of the values)
/// of the scaled first-order matrix `A = [[0, I], [-K, -G]]` of order `2m`
/// (the rotation removed) of an undamped layout, where `K` is positive
/// definite (at speeds below the one where `K_b - Omega^2 K_Omega` loses
/// its definiteness; about an unbalanced layout's equilibrium `K` is the
/// raised stiffness of [`about_equilibrium`]), by a skew-symmetric
/// eigen-decomposition;
/// `None` where `K` is not, or where a mode's residual is not of round-off
/// size (then the general solver decides). With `K = L L^T` (Cholesky) and
/// `y = (a, b) = (L^T x, x')`, `x' = A x` reads `y' = S y` with `S = [[0,
/// L^T], [-L, -G]]` real and skew-symmetric, so the eigenvalues are `+-i
/// w` and the eigenvectors of `i S`, a Hermitian matrix, are orthonormal:
/// a repeated eigenvalue's span its eigenspace, and a close pair's are as
/// accurate as a Hermitian solver makes them, with no inverse iteration or
/// refinement after it. The state `(x, lambda x)` is recovered as `x = b
/// / lambda`, and each mode's residual in the scaled Eq. (11), `|K x +
/// lambda G x + lambda^2 x|`, is checked against round-off of its terms
/// (near the speed where `K` loses its definiteness a slow mode has a
/// small `b`; there the route still holds to round-off, `tests/modal.rs`,
/// and where it did not the general route would decide). The eigenvalues
/// of negative imaginary part take the conjugate vectors.
fn skew_route(reduced: &DMatrix<f64>) -> Option<(Vec<C64>, DMatrix<C64>)> {
    let r = reduced.nrows();
    let m = r / 2;
    let k = DMatrix::from_fn(m, m, |i, j| {
        -0.5 * (reduced[(m + i, j)] + reduced[(m + j, i)])
    });
    let g = DMatrix::from_fn(m, m, |i, j| -reduced[(m + i, m + j)]);
    let l = dense::cholesky(&k)?;
    let s = DMatrix::from_fn(r, r, |i, j| match (i < m, j < m) {
        (true, true) => 0.0,
        (true, false) => l[(j - m, i)],
        (false, true) => -l[(i - m, j)],
        (false, false) => reduced[(i, j)],
    });
    let (w, z) = dense::skew_eigen(&s)?;
    let half = w.len();
    let lambda = |k: usize| C64::new(0.0, w[k]);
    let (nk, ng) = (inf(&k), inf(&g));
    // x from b, and each mode's residual in the scaled Eq. (11), relative
    // to its terms; where one fails the round-off bound the general route
    // decides
    let x = DMatrix::from_fn(m, half, |i, k| z[(m + i, k)] / lambda(k));
    let (kx, gx) = (dense::real_times(&k, &x), dense::real_times(&g, &x));
    let worst: Vec<f64> = (0..half)
        .map(|c| {
            let l = lambda(c);
            let column = x.column(c);
            let residual = (kx.column(c) + gx.column(c) * l + column * (l * l)).norm();
            residual / ((nk + w[c] * ng + w[c] * w[c]) * column.norm())
        })
        .collect();
    let tolerance = Tolerance::roundoff(8 * r);
    if worst
        .iter()
        .any(|v| v.is_nan() || *v > tolerance.bound(1.0))
    {
        return None;
    }
    let mut values = Vec::with_capacity(r);
    let mut vectors = DMatrix::from_element(r, r, C64::new(0.0, 0.0));
    for c in 0..half {
        for (slot, conj) in [false, true].into_iter().enumerate() {
            let column = 2 * c + slot;
            let l = if conj { lambda(c).conj() } else { lambda(c) };
            for i in 0..m {
                let xi = if conj { x[(i, c)].conj() } else { x[(i, c)] };
                vectors[(i, column)] = xi;
                vectors[(m + i, column)] = xi * l;
            }
            values.push(l);
        }
    }
    Some((values, vectors))
}

/// The eigenvalues and eigenvectors of a real matrix (columns, in the
/// order of the values), by a dense eigen-decomposition: Hessenberg
/// reduction, multishift QR with aggressive early deflation and
/// back-substitution on the real Schur form, `O(r^3)` for order `r`.
fn eigen(matrix: &DMatrix<f64>) -> Result<(Vec<C64>, DMatrix<C64>), ModalError> {
    dense::eigen(matrix).ok_or(ModalError::NoConvergence)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn companion(k: &[f64], g: &[f64], m: usize) -> DMatrix<f64> {
        DMatrix::from_fn(2 * m, 2 * m, |i, j| match (i < m, j < m) {
            (true, false) => f64::from(u8::from(j - m == i)),
            (false, true) => -k[(i - m) * m + j],
            (false, false) => -g[(i - m) * m + j - m],
            _ => 0.0,
        })
    }

    /// A semisimple repeated eigenvalue (two uncoupled unit oscillators:
    /// `+-i`, each twice) gets two orthonormal eigenvectors.
    #[test]
    fn a_semisimple_repeat_gets_its_eigenspace() {
        let a = companion(&[1.0, 0.0, 0.0, 1.0], &[0.0; 4], 2);
        let pairs = invariant_subspace(&a, C64::new(0.0, 1.0), 2, 1e-12).expect("semisimple");
        assert_eq!(pairs.len(), 2);
        for (t, z) in &pairs {
            assert!((t - C64::new(0.0, 1.0)).norm() < 1e-12, "{t}");
            let a_c = a.map(|v| C64::new(v, 0.0));
            assert!((&a_c * z - z * *t).norm() < 1e-12);
        }
        let overlap = pairs[0].1.dotc(&pairs[1].1).norm();
        assert!(overlap < 1e-12, "not orthogonal: {overlap}");
    }

    /// Two close but distinct eigenvalues in one cluster (unit oscillators
    /// of squared frequencies 1 and 1 + 4e-7: `i` and about `i (1 + 2e-7)`)
    /// are a semisimple cluster although its Rayleigh quotient's spread
    /// passes the bound: their Ritz vectors are far from parallel.
    #[test]
    fn close_distinct_eigenvalues_are_not_taken_for_a_jordan_block() {
        let a = companion(&[1.0, 0.0, 0.0, 1.0 + 4e-7], &[0.0; 4], 2);
        let top = (1.0f64 + 4e-7).sqrt();
        let mean = C64::new(0.0, 0.5 * (1.0 + top));
        let pairs = invariant_subspace(&a, mean, 2, 1e-9).expect("semisimple");
        for (t, z) in &pairs {
            let a_c = a.map(|v| C64::new(v, 0.0));
            assert!((&a_c * z - z * *t).norm() < 1e-9);
        }
        assert!((pairs[0].0 - pairs[1].0).norm() > 1e-7);
    }

    /// Two unit vectors 1e-2 rad apart are independent, 1e-4 rad apart are
    /// not: the threshold lies between (at about 1.4e-3 rad).
    #[test]
    fn independence_is_judged_by_the_angle() {
        let at = |phi: f64| -> Vec<Pair> {
            let one = C64::new(1.0, 0.0);
            let e =
                |a: f64| DVector::from_vec(vec![one * a.cos(), one * a.sin(), C64::new(0.0, 0.0)]);
            vec![(one, e(0.0)), (one, e(phi))]
        };
        assert!(independent(&at(1e-2)));
        assert!(independent(&at(2e-3)));
        assert!(!independent(&at(1e-3)));
        assert!(!independent(&at(1e-4)));
    }

    /// A Jordan block of size four (`lambda^2 I + lambda G + K` with `K =
    /// [[1, 1], [0, 1]]`, `G = 2 I`: `(lambda + 1)^4`, one eigenvector at
    /// `-1`), whose computed eigenvalues a dense solve spreads by about
    /// `eps^(1/4)`, is refused too.
    #[test]
    fn a_larger_jordan_block_is_refused() {
        let a = companion(&[1.0, 1.0, 0.0, 1.0], &[2.0, 0.0, 0.0, 2.0], 2);
        assert!(invariant_subspace(&a, C64::new(-1.0, 0.0), 4, 1e-7).is_err());
    }

    /// A defective double eigenvalue (the critically damped oscillator
    /// `lambda^2 + 2 lambda + 1`: `-1` twice, one eigenvector) is refused
    /// with its residual, not given two vectors.
    #[test]
    fn a_defective_repeat_is_refused() {
        let a = companion(&[1.0], &[2.0], 1);
        let residual = invariant_subspace(&a, C64::new(-1.0, 0.0), 2, 1e-7)
            .expect_err("a Jordan block has one eigenvector");
        assert!(residual > 0.1, "{residual}");
    }
}
