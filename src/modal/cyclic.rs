//! The modes of a cyclically symmetric layout from its symmetry: the
//! rotational block, the translational block and the absorber modes in
//! closed form, so that the cost hardly grows with the number of
//! absorbers.
//!
//! **The split.** Within a group of `N_g` identical absorbers at `beta_i =
//! beta_0 + 2 pi i / N_g`, the rotor rows of Eq. (8) see the absorbers only
//! through three patterns: `sum_i s_i` (the rotation row's coupling `m
//! rho`), `sum_i cos(beta_i) s_i` and `sum_i sin(beta_i) s_i` (the
//! translation rows' `m cos beta`, `-m sin beta` and the Coriolis terms);
//! the absorbers' own block is the same diagonal for every absorber of the
//! group. An orthonormal basis of each group's coordinates made of the
//! uniform pattern `u_g`, the patterns `c_g`, `s_g` (one pattern `d_g` for
//! a pair, whose cosine and sine patterns coincide) and any completion
//! therefore block-diagonalizes `M`, `G`, `K_b` and `K_Omega`:
//!
//! - the **rotational block**, `(mu, u_1, ..., u_p)`: no gyroscopic or
//!   bearing terms, so `(K - omega^2 M) v = 0` is a symmetric-definite
//!   problem of order `1 + p` with one zero root (the rigid-body rotation)
//!   and `p` rotational modes `lambda = +-i omega`;
//! - the **translational block**, `(x, y, c_g, s_g ...)` (with `mu` kept
//!   as a decoupled coordinate so that [`super::modes`] removes its rigid
//!   pair exactly): a gyroscopic problem of order `3 + sum t_g`, `t_g = 2`
//!   for `N_g >= 3` and `1` for a pair, solved by [`super::modes`];
//! - the **completion**, `N_g - 1 - t_g` coordinates per group that the
//!   rotor does not see: each obeys `m s'' + m Omega^2 (l / r) s = 0`, an
//!   absorber mode pair at exactly `+-i n_g Omega`.
//!
//! The reduced matrices are assembled from [`crate::system::linear::entries`]
//! through the (sparse) basis in time linear in the number of absorbers;
//! the solves are of order `p` and `2 + 2p`, independent of the group
//! sizes. That the cross blocks between the rotational and translational
//! bases vanish is checked (to round-off, each part against its own size),
//! not assumed; a layout with a single absorber, a group of one, unequal
//! absorbers in a group or unevenly spaced pivots is refused
//! ([`super::solve`] then solves it densely).

use super::{C64, ModalError, Modes};
use crate::numeric::Tolerance;
use crate::system::System;
use crate::system::linear::{Linear, MU, Part, S1, X, Y, entries};
use nalgebra::{DMatrix, DVector};

/// Why a layout has no cyclic reduction.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CyclicError {
    /// An absorber belongs to no group.
    #[error("absorber {0} belongs to no group: the layout is not cyclically symmetric")]
    Single(usize),
    /// A group of one absorber (not balanced).
    #[error("group {0} has one absorber: not balanced")]
    Lone(usize),
    /// The absorbers of a group differ.
    #[error("the absorbers of group {0} are not identical")]
    Unequal(usize),
    /// A group's pivots are not evenly spaced.
    #[error("the pivots of group {0} are not evenly spaced")]
    Uneven(usize),
    /// The rotational and translational bases are coupled beyond round-off.
    #[error(
        "the rotational and translational patterns are coupled ({0:e}, relative): the layout is not cyclically symmetric"
    )]
    Coupled(f64),
    /// A block's modes could not be computed.
    #[error("{0}")]
    Modal(#[from] ModalError),
    /// The rotational block's mass matrix is not positive definite.
    #[error("the rotational block's mass matrix is not positive definite")]
    Mass,
}

/// The modes of a cyclically symmetric layout, by block.
#[derive(Clone, Debug)]
pub struct CyclicModes {
    /// The rotational modes: `omega > 0` (the eigenvalues `+-i omega`) and
    /// the real shape over the full coordinates, unit length.
    pub rotational: Vec<(f64, DVector<f64>)>,
    /// The translational modes, on the reduced coordinates
    /// `(x, y, mu, c_1, s_1, ...)` (see [`CyclicModes::full_shape`]).
    pub translational: Modes,
    /// The absorber modes: `omega = n_g Omega` and how many independent
    /// shapes share `+i omega` (as many share `-i omega`).
    pub absorber: Vec<(f64, usize)>,
    /// The translational basis: per full coordinate, its `(reduced index,
    /// weight)` pairs.
    basis: Vec<Weights>,
}

/// A full coordinate's `(reduced index, weight)` pairs in one basis (at
/// most two: an absorber is in its group's cosine and sine patterns).
#[derive(Clone, Copy, Debug, Default)]
struct Weights {
    at: [(usize, f64); 2],
    len: usize,
}

impl Weights {
    fn push(&mut self, index: usize, weight: f64) {
        self.at[self.len] = (index, weight);
        self.len += 1;
    }

    fn iter(&self) -> std::slice::Iter<'_, (usize, f64)> {
        self.at[..self.len].iter()
    }
}

impl CyclicModes {
    /// Every eigenvalue but the rigid-body pair, with multiplicity, sorted
    /// by imaginary then real part (the order of [`super::Modes::modes`]).
    pub fn eigenvalues(&self) -> Vec<C64> {
        let mut all: Vec<C64> = Vec::new();
        for (w, _) in &self.rotational {
            all.push(C64::new(0.0, *w));
            all.push(C64::new(0.0, -*w));
        }
        all.extend(self.translational.modes.iter().map(|m| m.lambda));
        for &(w, k) in &self.absorber {
            for _ in 0..k {
                all.push(C64::new(0.0, w));
                all.push(C64::new(0.0, -w));
            }
        }
        all.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
        all
    }

    /// The same modes in the dense solver's form ([`Modes`]): every
    /// eigenvalue with a unit shape over the full coordinates (the
    /// absorber modes' shapes are the Fourier patterns `e^{i k beta_i} /
    /// sqrt(N_g)`, `k = 2, ..., N_g - 2`, of their group), sorted by
    /// imaginary part, clustered as the dense solver clusters
    /// ([`super::CLUSTER`]). What the dense solver gives costs `O(n^3)`;
    /// this costs the reduced solves plus the shapes, `O(n)` each.
    pub fn to_modes(&self, system: &System) -> Modes {
        let n = system.dof();
        let omega = self.translational.omega;
        let mut all: Vec<(C64, DVector<C64>)> = Vec::new();
        for (w, v) in &self.rotational {
            let shape = v.map(|x| C64::new(x, 0.0));
            all.push((C64::new(0.0, *w), shape.clone()));
            all.push((C64::new(0.0, -*w), shape));
        }
        for m in &self.translational.modes {
            all.push((m.lambda, self.full_shape(&m.shape)));
        }
        for members in system.groups() {
            let count = members.len();
            if count < 4 {
                continue;
            }
            let w = omega * system.absorbers[members[0]].order();
            let norm = 1.0 / (count as f64).sqrt();
            for k in 2..=count - 2 {
                let mut shape = DVector::zeros(n);
                for &i in &members {
                    shape[S1 + i] = C64::from_polar(norm, k as f64 * system.absorbers[i].angle);
                }
                all.push((C64::new(0.0, w), shape.clone()));
                all.push((C64::new(0.0, -w), shape));
            }
        }
        all.sort_by(|a, b| a.0.im.total_cmp(&b.0.im).then(a.0.re.total_cmp(&b.0.re)));
        let largest = all.iter().map(|m| m.0.norm()).fold(0.0, f64::max);
        let mut clusters: Vec<Vec<usize>> = Vec::new();
        let mut modes = Vec::with_capacity(all.len());
        for (i, (lambda, shape)) in all.into_iter().enumerate() {
            let joins = clusters.last().is_some_and(|c| {
                let first: &super::Mode = &modes[c[0]];
                (first.lambda - lambda).norm() <= super::CLUSTER.bound(largest)
            });
            if !joins {
                clusters.push(Vec::new());
            }
            let cluster = clusters.len() - 1;
            clusters[cluster].push(i);
            modes.push(super::Mode {
                lambda,
                shape,
                cluster,
            });
        }
        let mut rigid = DVector::zeros(n);
        rigid[MU] = 1.0;
        Modes::new(omega, modes, clusters, rigid)
    }

    /// A translational mode's shape over the full coordinates (unit
    /// length: the basis is orthonormal).
    pub fn full_shape(&self, reduced: &DVector<C64>) -> DVector<C64> {
        DVector::from_fn(self.basis.len(), |i, _| {
            self.basis[i]
                .iter()
                .map(|&(k, w)| reduced[k] * w)
                .sum::<C64>()
        })
    }
}

/// Per full coordinate: its `(index, weight)` in the rotational basis
/// `(mu, u_1, ...)` and in the translational basis `(x, y, mu, c_1, s_1,
/// ...)`, and the completion's absorber modes.
type Bases = (Vec<Weights>, Vec<Weights>, usize, usize, Vec<(f64, usize)>);

fn bases(system: &System) -> Result<Bases, CyclicError> {
    let n = system.dof();
    if let Some(k) = system.absorbers.iter().position(|a| a.group.is_none()) {
        return Err(CyclicError::Single(k));
    }
    let mut rot = vec![Weights::default(); n];
    let mut trans = vec![Weights::default(); n];
    rot[MU].push(0, 1.0);
    trans[X].push(0, 1.0);
    trans[Y].push(1, 1.0);
    trans[MU].push(2, 1.0);
    let (mut r, mut t) = (1, 3);
    let mut absorber = Vec::new();
    for (g, members) in system.groups().iter().enumerate() {
        let count = members.len();
        if count < 2 {
            return Err(CyclicError::Lone(g));
        }
        let first = &system.absorbers[members[0]];
        let same = |a: &crate::system::Absorber| {
            a.mass == first.mass
                && a.pivot_radius == first.pivot_radius
                && a.path_radius == first.path_radius
                && a.damping == first.damping
        };
        if !members.iter().all(|&k| same(&system.absorbers[k])) {
            return Err(CyclicError::Unequal(g));
        }
        // evenly spaced: every gap between the sorted pivots is 2 pi / N_g
        // (what makes the patterns orthonormal and the completion
        // decoupled)
        let mut angles: Vec<f64> = members.iter().map(|&k| system.absorbers[k].angle).collect();
        angles.sort_by(f64::total_cmp);
        let step = std::f64::consts::TAU / count as f64;
        let spacing = Tolerance::roundoff(4 * count).bound(std::f64::consts::TAU);
        let even = angles
            .windows(2)
            .all(|w| (w[1] - w[0] - step).abs() <= spacing)
            && (angles[0] + std::f64::consts::TAU - angles[count - 1] - step).abs() <= spacing;
        if !even {
            return Err(CyclicError::Uneven(g));
        }
        let uniform = 1.0 / (count as f64).sqrt();
        for &k in members {
            rot[S1 + k].push(r, uniform);
        }
        r += 1;
        if count == 2 {
            // cos and sin patterns coincide: one pattern (e_1 - e_2) / sqrt 2
            let beta0 = first.angle;
            for &k in members {
                let sign = (system.absorbers[k].angle - beta0).cos().signum();
                trans[S1 + k].push(t, sign * std::f64::consts::FRAC_1_SQRT_2);
            }
            t += 1;
        } else {
            let norm = (count as f64 / 2.0).sqrt();
            for &k in members {
                let (sin, cos) = system.absorbers[k].angle.sin_cos();
                trans[S1 + k].push(t, cos / norm);
                trans[S1 + k].push(t + 1, sin / norm);
            }
            t += 2;
            if count > 3 {
                absorber.push((system.rotor.speed * first.order(), count - 3));
            }
        }
    }
    Ok((rot, trans, r, t, absorber))
}

/// The modes of a cyclically symmetric layout at its own speed, block by
/// block (see the module header).
pub fn modes(system: &System) -> Result<CyclicModes, CyclicError> {
    let omega = system.rotor.speed;
    let (rot, trans, r, t, absorber) = bases(system)?;
    // the reduced matrices, and the rotational-translational cross block
    let zeros = |a, b| DMatrix::<f64>::zeros(a, b);
    let mut lin = Linear {
        M: zeros(t, t),
        G: zeros(t, t),
        K_b: zeros(t, t),
        K_Omega: zeros(t, t),
        D: zeros(t, t),
        H: zeros(t, t),
    };
    let (mut m_r, mut k_r, mut g_r) = (zeros(r, r), zeros(r, r), zeros(r, r));
    // the cross blocks T_rot^T Z T_trans, signed, for M, G and K
    let mut blocks = vec![zeros(r, t); 3];
    let mut sizes = [0.0f64; 3];
    entries(system, |part, row, col, v| {
        let (target, cross, factor) = match part {
            Part::M => (&mut lin.M, 0, 1.0),
            Part::G => (&mut lin.G, 1, omega),
            Part::K_b => (&mut lin.K_b, 2, 1.0),
            Part::K_Omega => (&mut lin.K_Omega, 2, -omega * omega),
            Part::D | Part::H => return,
        };
        sizes[cross] += (v * factor).abs();
        for &(a, wa) in trans[row].iter() {
            for &(b, wb) in trans[col].iter() {
                target[(a, b)] += wa * v * wb;
            }
        }
        for &(a, wa) in rot[row].iter() {
            let w = wa * v * factor;
            for &(b, wb) in rot[col].iter() {
                match part {
                    Part::M => m_r[(a, b)] += w * wb,
                    Part::G => g_r[(a, b)] += w * wb,
                    _ => k_r[(a, b)] += w * wb,
                }
            }
            for &(b, wb) in trans[col].iter() {
                // mu's column: the rotation is in both bases (the
                // translational block keeps it decoupled, which the row
                // a = 0 checks)
                if b != 2 {
                    blocks[cross][(a, b)] += w * wb;
                }
            }
        }
    });
    // the gyroscopic terms inside the rotational block must vanish too
    // each part's cross block against that part's own size (mass against
    // mass, stiffness against stiffness), and the rotational block's
    // gyroscopic terms against the gyroscopic part
    let largest = |m: &DMatrix<f64>| m.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let relative = |v: f64, k: usize| v / sizes[k].max(f64::MIN_POSITIVE);
    let coupling = (0..3)
        .map(|k| relative(largest(&blocks[k]), k))
        .fold(relative(largest(&g_r), 1), f64::max);
    if coupling > Tolerance::roundoff(system.dof()).bound(1.0) {
        return Err(CyclicError::Coupled(coupling));
    }
    // the rotational block: K v = w^2 M v, symmetric-definite
    let chol = m_r.clone().cholesky().ok_or(CyclicError::Mass)?;
    let l = chol.l();
    let left = l.solve_lower_triangular(&k_r).expect("L is regular");
    let c = l
        .solve_lower_triangular(&left.transpose())
        .expect("L is regular")
        .transpose();
    let c = (&c + c.transpose()) * 0.5;
    let eigen = c.symmetric_eigen();
    let mut order: Vec<usize> = (0..r).collect();
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
    // the smallest is the rigid-body rotation (zero to round-off)
    let n = system.dof();
    let rotational = order[1..]
        .iter()
        .map(|&k| {
            let w = eigen.eigenvalues[k].max(0.0).sqrt();
            let v = l
                .transpose()
                .solve_upper_triangular(&eigen.eigenvectors.column(k).into_owned())
                .expect("L is regular");
            let mut full = DVector::<f64>::zeros(n);
            for (i, pairs) in rot.iter().enumerate() {
                full[i] = pairs.iter().map(|&(a, wa)| v[a] * wa).sum();
            }
            let norm = full.norm().max(f64::MIN_POSITIVE);
            (w, full / norm)
        })
        .collect();
    let translational = super::modes(&lin, omega)?;
    Ok(CyclicModes {
        rotational,
        translational,
        absorber,
        basis: trans,
    })
}
