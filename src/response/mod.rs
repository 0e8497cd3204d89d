//! The forced steady state of Eq. (8), one harmonic at a time.
//!
//! A harmonic of the force vector of Eq. (10) at order `n`,
//! `F(t) = Re(F e^{i n Omega t})` in the rotating basis, drives the steady
//! response `q(t) = Re(q e^{i n Omega t})` with
//! `Z(n Omega) q = F`, `Z(w) = -w^2 M + i w (Omega G + D) + K_b -
//! Omega^2 K_Omega + Omega H` (the matrices of [`crate::system::Linear`],
//! taken entry by entry).
//!
//! # Exact at exact tuning
//!
//! The absorbers couple only through the rotor, so the absorber block of
//! `Z` is diagonal, `d_i = m_i Omega^2 (n_i^2 - n^2) + i n Omega c_i`. An
//! absorber whose diagonal is not zero is eliminated exactly (a 3 x 3
//! Schur complement on the rotor, cost linear in the number of
//! absorbers). An undamped absorber tuned to the forcing order has
//! `d_i = 0`: it is decided so when `d_i` vanishes to the round-off of its
//! two terms, and then it is not eliminated. Its row says
//! `z_i . (x, y, mu) = 0`, a constraint on the rotor; its amplitude is an
//! unknown of the rotor rows. With `C` the tuned rows and `B` their columns
//! in the rotor rows, the rotor lies in the null space of `C` and the
//! rotor rows are solved in the complement of the range of `B`, both from
//! singular value decompositions with rank decided at round-off. A group
//! of three or more evenly spaced absorbers tuned to `n != 0, 1` gives `C`
//! rank three: the rotor response is then exactly zero, not small. The
//! tuned absorbers' amplitudes are the minimum-norm solution; the
//! dimension of what is left free (the absorber modes at this frequency,
//! which exert nothing on the rotor) is [`Steady::free`].
//!
//! A forcing that drives a free mode of the undamped model at its own
//! frequency has no steady state: reported as [`ResponseError::Resonance`],
//! never as large numbers. A rotor response the equations leave
//! undetermined is [`ResponseError::RotorUndetermined`].
//!
//! # Near tuning
//!
//! An absorber tuned close to the order but not to round-off (a mistuned
//! group, or one detuned by an imbalance) has a small `d_i` and an update
//! `z_i z_i^* / d_i` far larger than the rotor block. Subtracted from it,
//! the update would swamp the rotor block in the directions the absorber
//! does not constrain and lose digits in proportion. Such absorbers
//! ([`NEAR`]) are kept apart: in the basis of the singular vectors of their
//! couplings `C_T` (taken within what the exactly tuned ones leave free),
//! their update is exactly zero outside the row space of `C_T`, and large
//! and well resolved inside it; the rotor rows are solved by eliminating
//! that part first. As `d_i -> 0` the answer tends continuously to the
//! exact-tuning one. The update of a rotor block row `Z[r, s_i]` is the
//! conjugate of its column `Z[s_i, r]` (the model's `M`, `K` are symmetric
//! and `G` skew, its damping on the diagonal), which the solve uses.
//!
//! The linear model of Eq. (8) is about `q = 0`, the relative equilibrium
//! of a balanced layout. An unbalanced layout (beyond the paper: uneven
//! spacing, unequal masses or arms) responds about its own relative
//! equilibrium `q0` (the rotor centre offset by the absorbers' centrifugal
//! pull, each arc swung a little), with the matrices of the linearization
//! there ([`crate::system::linear::entries_at`]): `x, y, mu, s` are then
//! the deviations from `q0`. Where it has no equilibrium (Newton's method
//! fails) the response is refused ([`ResponseError::NoEquilibrium`]), and so
//! it is with a bearing damper ([`ResponseError::DampedImbalance`]): the
//! offset rotor then whirls in the fixed frame, the damper drags on it, and
//! a steady state needs a drive torque the model does not have. Order 0
//! (the steady torque drives the rigid rotation, Eq. (21)) is refused too.

use crate::numeric::Tolerance;
use crate::system::System;
use crate::system::linear::{Part, S1, entries_at};
use nalgebra::{DMatrix, Matrix3, SVD, Vector3};
use num_complex::Complex64 as C64;
use serde::Serialize;

pub mod probe;
pub mod strategy;
pub mod table;
pub mod tolerance;

/// Singular values below this fraction of the largest are zero (the rank
/// of a matrix whose entries each come from a few operations on the
/// model's parameters).
pub const RANK: Tolerance = Tolerance::roundoff(64);

/// An absorber whose update to the rotor block is this many times the
/// block's size is near tuning (see the module's documentation): about as
/// many digits as its logarithm would be lost by eliminating it.
pub const NEAR: f64 = 1e4;

/// One harmonic of the force vector of Eq. (10) (it lives with the system,
/// below both the response and the modes, which share it).
pub use crate::system::forcing::Harmonic;

/// What a steady solve cannot give.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ResponseError {
    /// A force amplitude is NaN or infinite.
    #[error("order {order}: the force amplitudes must be finite, got {what}")]
    NotFinite {
        /// The order.
        order: f64,
        /// Which amplitude.
        what: &'static str,
    },
    /// The order is not positive and finite.
    #[error(
        "order {0}: the steady response is solved at positive orders (order 0, the steady torque, drives the rigid rotation: Eq. (21))"
    )]
    Order(f64),
    /// The layout is not balanced and has no relative equilibrium.
    #[error(
        "the layout is not balanced (sum m (l + r) e^{{i beta}} != 0), so it responds about its relative equilibrium, and there is none: {0}"
    )]
    NoEquilibrium(String),
    /// The layout is not balanced and the bearing is damped.
    #[error(
        "the layout is not balanced (sum m (l + r) e^{{i beta}} != 0) and the bearing is damped (rotor.bearing_damping = {0}): the offset rotor centre whirls in the fixed frame and the damper drags on it, so there is no steady state without a drive torque, which the model does not have; set rotor.bearing_damping = 0 or balance the layout"
    )]
    DampedImbalance(f64),
    /// The forcing drives a free undamped mode at its own frequency.
    #[error(
        "resonance at order {order}: a free mode of the undamped model has frequency {order} Omega and the forcing drives it, so no steady state exists (the response grows without bound)"
    )]
    Resonance {
        /// The order.
        order: f64,
    },
    /// The rotor response is not determined by the equations.
    #[error(
        "order {order}: a free mode with rotor motion has this frequency and the forcing does not drive it, so the rotor's steady response is not unique"
    )]
    RotorUndetermined {
        /// The order.
        order: f64,
    },
}

/// The steady response to one harmonic.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Steady {
    /// The order.
    pub order: f64,
    /// Complex amplitudes of `x, y, mu` (unique).
    pub rotor: [C64; 3],
    /// Complex amplitudes of the absorbers; where [`Steady::free`] is not
    /// zero, the minimum-norm one among the tuned absorbers.
    pub absorbers: Vec<C64>,
    /// The absorbers at exact tuning (a zero on the diagonal of `Z`).
    pub tuned: Vec<usize>,
    /// The absorbers near tuning, solved apart (see the module's
    /// documentation on near tuning).
    pub near: Vec<usize>,
    /// Dimension of the absorber motions the forcing leaves free: the
    /// absorber modes at this frequency, which exert nothing on the rotor.
    pub free: usize,
}

impl Steady {
    /// The forward whirl `(x + i y) / 2`: `x + i y = W_f e^{i n Omega t} +
    /// W_b e^{-i n Omega t}`; the paper's `A_j` at order `jN - 1`.
    pub fn forward(&self) -> C64 {
        (self.rotor[0] + C64::i() * self.rotor[1]) / 2.0
    }

    /// The backward whirl `W_b = conj(x - i y) / 2`; at order `jN + 1` the
    /// paper's `B_j`, real there, is `|W_b|`; with complex amplitudes
    /// (a forcing phase) it is the conjugate `(x - i y) / 2`.
    pub fn backward(&self) -> C64 {
        (self.rotor[0] - C64::i() * self.rotor[1]).conj() / 2.0
    }

    /// The rotor translation's size at this order, `sqrt(|x|^2 + |y|^2)`.
    pub fn translation(&self) -> f64 {
        translation(&self.rotor)
    }

    /// `|mu|`.
    pub fn rotation(&self) -> f64 {
        self.rotor[2].norm()
    }
}

/// The blocks of `Z` for one system, built once from the entries of Eq. (8)
/// ([`crate::system::linear::entries`], in time linear in the number of
/// absorbers) and used at any order: the rotor block, the couplings, the
/// absorbers' diagonal, each as its three parts `M`, `Omega G + D` and
/// `K_b - Omega^2 K_Omega + Omega H`.
#[derive(Clone, Debug)]
pub struct Plant {
    omega: f64,
    /// Rotor block of the three parts.
    rotor: [Matrix3<f64>; 3],
    /// Per absorber `i`, per part: the column `Z[r, s_i]` over the rotor
    /// rows `r`.
    rows: Vec<[[f64; 3]; 3]>,
    /// Per absorber, per part: the row `Z[s_i, r]`.
    cols: Vec<[[f64; 3]; 3]>,
    /// Per absorber, per part: `Z[s_i, s_i]`.
    diagonal: Vec<[f64; 3]>,
}

impl Plant {
    /// The blocks of a system at its speed, about its relative equilibrium
    /// (`q = 0` for a balanced layout).
    pub fn of(system: &System) -> Result<Plant, ResponseError> {
        if system.is_balanced() {
            return Ok(Plant::about(system, None));
        }
        if system.rotor.bearing_damping != 0.0 {
            return Err(ResponseError::DampedImbalance(system.rotor.bearing_damping));
        }
        let (q0, _) = crate::system::lagrangian::relative_equilibrium(system)
            .map_err(ResponseError::NoEquilibrium)?;
        Ok(Plant::about(system, Some(&q0)))
    }

    /// The blocks about `q = 0`, whether or not it is the relative
    /// equilibrium (the expansion of Eq. (8) as printed): for comparing an
    /// unbalanced layout's response about its equilibrium with the one
    /// about the wrong place.
    pub fn about_origin(system: &System) -> Plant {
        Plant::about(system, None)
    }

    fn about(system: &System, q0: Option<&[f64]>) -> Plant {
        let omega = system.rotor.speed;
        let na = system.absorbers.len();
        let mut plant = Plant {
            omega,
            rotor: [Matrix3::zeros(); 3],
            rows: vec![[[0.0; 3]; 3]; na],
            cols: vec![[[0.0; 3]; 3]; na],
            diagonal: vec![[0.0; 3]; na],
        };
        let mut coupled = false;
        let zero;
        let q0 = match q0 {
            Some(q) => q,
            None => {
                zero = vec![0.0; system.dof()];
                &zero
            }
        };
        entries_at(system, q0, |part, row, col, v| {
            // the part of Z and its factor
            let (k, v) = match part {
                Part::M => (0, v),
                Part::G => (1, omega * v),
                Part::D => (1, v),
                Part::K_b => (2, v),
                Part::K_Omega => (2, -omega * omega * v),
                Part::H => (2, omega * v),
            };
            match (row < S1, col < S1) {
                (true, true) => plant.rotor[k][(row, col)] += v,
                (true, false) => plant.rows[col - S1][k][row] += v,
                (false, true) => plant.cols[row - S1][k][col] += v,
                (false, false) if row == col => plant.diagonal[row - S1][k] += v,
                (false, false) => coupled |= v != 0.0,
            }
        });
        // Eq. (8) couples absorbers only through the rotor
        assert!(!coupled, "an absorber-absorber entry off the diagonal");
        // and each absorber's row over the rotor is the conjugate of its
        // column at every frequency (M, K symmetric, G skew, the damping on
        // the diagonal): the near-tuned solve relies on it
        debug_assert!(plant.rows.iter().zip(&plant.cols).all(|(r, c)| {
            r[0] == c[0] && r[2] == c[2] && r[1].iter().zip(&c[1]).all(|(a, b)| *a == -*b)
        }));
        plant
    }

    /// Number of absorbers.
    pub fn absorbers(&self) -> usize {
        self.diagonal.len()
    }

    /// `-w^2 a + i w b + c` for the parts `(a, b, c)` at `w = n Omega`.
    fn combine(&self, w: f64, a: f64, b: f64, c: f64) -> C64 {
        C64::new(c - w * w * a, w * b)
    }

    /// The magnitude of that combination's terms (for round-off bounds).
    fn magnitude(w: f64, a: f64, b: f64, c: f64) -> f64 {
        c.abs() + w * w * a.abs() + w * b.abs()
    }

    fn rotor_block(&self, w: f64) -> (Matrix3<C64>, f64) {
        let [m, b, k] = &self.rotor;
        let z = Matrix3::from_fn(|i, j| self.combine(w, m[(i, j)], b[(i, j)], k[(i, j)]));
        let size = (0..9)
            .map(|e| Self::magnitude(w, m[e], b[e], k[e]))
            .fold(0.0, f64::max);
        (z, size)
    }

    fn row(&self, w: f64, i: usize) -> Vector3<C64> {
        let [m, b, k] = &self.rows[i];
        Vector3::from_fn(|r, _| self.combine(w, m[r], b[r], k[r]))
    }

    fn col(&self, w: f64, i: usize) -> Vector3<C64> {
        let [m, b, k] = &self.cols[i];
        Vector3::from_fn(|c, _| self.combine(w, m[c], b[c], k[c]))
    }

    /// The absorber's diagonal entry and whether it is zero to round-off
    /// (an undamped absorber at exact tuning).
    fn diagonal(&self, w: f64, i: usize) -> (C64, bool) {
        let [m, b, k] = self.diagonal[i];
        let d = self.combine(w, m, b, k);
        let bound = Tolerance::roundoff(4).bound(Self::magnitude(w, m, b, k));
        let tuned = b == 0.0 && d.norm() <= bound;
        (d, tuned)
    }

    /// The rotor with its absorbers locked (`s = 0`, their masses carried
    /// rigidly): the baseline the tuning claims measure against.
    pub fn locked(&self, h: &Harmonic) -> Result<[C64; 3], ResponseError> {
        let w = self.frequency(h)?;
        let (z, size) = self.rotor_block(w);
        let r = solve_small(
            &DMatrix::from_iterator(3, 3, z.iter().copied()),
            &h.vector(),
            size,
            h,
        )?;
        Ok([r[0], r[1], r[2]])
    }

    fn frequency(&self, h: &Harmonic) -> Result<f64, ResponseError> {
        if !(h.order.is_finite() && h.order > 0.0) {
            return Err(ResponseError::Order(h.order));
        }
        for (what, v) in [("F_x", h.fx), ("F_y", h.fy), ("T", h.torque)] {
            if !v.is_finite() {
                return Err(ResponseError::NotFinite {
                    order: h.order,
                    what,
                });
            }
        }
        Ok(h.order * self.omega)
    }

    /// The steady response to one harmonic.
    pub fn steady(&self, h: &Harmonic) -> Result<Steady, ResponseError> {
        let w = self.frequency(h)?;
        let na = self.absorbers();
        let (mut z, block) = self.rotor_block(w);
        let mut size = block;
        let mut tuned = Vec::new();
        let mut near = Vec::new();
        let mut diagonals = Vec::with_capacity(na);
        for i in 0..na {
            let (d, is_tuned) = self.diagonal(w, i);
            diagonals.push(d);
            if is_tuned {
                tuned.push(i);
                continue;
            }
            let (row, col) = (self.row(w, i), self.col(w, i));
            if row.norm() * col.norm() > NEAR * block * d.norm() {
                near.push(i);
                continue;
            }
            let update = row * col.transpose() / d;
            z -= update;
            size = size.max(update.iter().map(|e| e.norm()).fold(0.0, f64::max));
        }
        let f = h.vector();
        let mut absorbers = vec![C64::new(0.0, 0.0); na];
        let mut solved = vec![false; na];
        let (rotor, tuned_amplitudes, free) = if !near.is_empty() {
            let near_tuned: Vec<(usize, C64)> = near.iter().map(|&i| (i, diagonals[i])).collect();
            let (rotor, near_amplitudes, tuned_amplitudes, free) =
                self.near_tuned(w, &z, size, &tuned, &near_tuned, &f, h)?;
            for (k, &i) in near.iter().enumerate() {
                absorbers[i] = near_amplitudes[k];
                solved[i] = true;
            }
            (rotor, tuned_amplitudes, free)
        } else if tuned.is_empty() {
            let zd = DMatrix::from_iterator(3, 3, z.iter().copied());
            (solve_small(&zd, &f, size, h)?, Vec::new(), 0)
        } else {
            self.bordered(w, &z, size, &tuned, &f, h)?
        };
        for (k, &i) in tuned.iter().enumerate() {
            absorbers[i] = tuned_amplitudes[k];
            solved[i] = true;
        }
        for (i, a) in absorbers.iter_mut().enumerate() {
            if !solved[i] {
                *a = -self.col(w, i).dot(&rotor) / diagonals[i];
            }
        }
        Ok(Steady {
            order: h.order,
            rotor: [rotor[0], rotor[1], rotor[2]],
            absorbers,
            tuned,
            near,
            free,
        })
    }

    /// The rotor rows with near-tuned absorbers `T` (index, `d_i`) kept
    /// apart, and exactly tuned ones as constraints. With `N` an
    /// orthonormal basis of what the exactly tuned rows leave free (all of
    /// `C^3` when there are none), the rotor is `r = N y` and its rows are
    /// taken along `N` (the complement of the tuned columns' range, by the
    /// conjugate symmetry of rows and columns). There the near-tuned
    /// update is `C'^H D^-1 C'` with `C' = C_T N`; in the basis `V = (V_1,
    /// V_0)` of the right singular vectors of `C'` it is exactly zero but
    /// for its `V_1` block `W = S_1 U_1^H D^-1 U_1 S_1`. With `A = V^H N^H
    /// Z N V` and `g = V^H N^H F`, the block `A_11 - W` is eliminated
    /// first (its inverse is of the size of `d`), and what is left on
    /// `V_0` is solved with the rank decided at round-off. Returns the
    /// rotor, the near-tuned amplitudes `-D^-1 U_1 S_1 a`, the tuned ones
    /// (as in [`Plant::bordered`]) and the free dimension.
    #[allow(clippy::too_many_arguments)]
    fn near_tuned(
        &self,
        w: f64,
        z: &Matrix3<C64>,
        size: f64,
        tuned: &[usize],
        near: &[(usize, C64)],
        f: &Vector3<C64>,
        h: &Harmonic,
    ) -> Result<NearSolution, ResponseError> {
        let zd = DMatrix::from_iterator(3, 3, z.iter().copied());
        let fd = DMatrix::from_iterator(3, 1, f.iter().copied());
        // what the exactly tuned rows leave free
        let basis = if tuned.is_empty() {
            DMatrix::<C64>::identity(3, 3)
        } else {
            let mut c = DMatrix::<C64>::zeros(tuned.len().max(3), 3);
            for (k, &i) in tuned.iter().enumerate() {
                c.set_row(k, &self.col(w, i).transpose());
            }
            null_vectors(&SVD::new(c, false, true), true)
        };
        let m = basis.ncols();
        let t = near.len();
        let mut rotor = DMatrix::<C64>::zeros(3, 1);
        let mut near_amplitudes = vec![C64::new(0.0, 0.0); t];
        if m > 0 {
            // C' = C_T N, padded so that all m right singular vectors come
            let mut c = DMatrix::<C64>::zeros(t.max(m), 3);
            for (k, &(i, _)) in near.iter().enumerate() {
                c.set_row(k, &self.col(w, i).transpose());
            }
            // the rank is decided against the couplings themselves: a near-
            // tuned row lying in the span of the tuned ones leaves C' at
            // round-off of its own size, which is no direction at all
            let top = near
                .iter()
                .map(|&(i, _)| self.col(w, i).norm())
                .fold(0.0, f64::max);
            let c = c * &basis;
            let svd = SVD::new(c, true, true);
            let rank = svd
                .singular_values
                .iter()
                .filter(|&&s| s > RANK.bound(top))
                .count();
            // nalgebra orders the singular values decreasingly
            let v = svd.v_t.as_ref().expect("asked for V").adjoint();
            let u = svd.u.as_ref().expect("asked for U");
            let frame = &basis * &v;
            let a = frame.adjoint() * &zd * &frame;
            let g = frame.adjoint() * &fd;
            // W = S_1 U_1^H D^-1 U_1 S_1 on the first `rank` coordinates
            let mut big = DMatrix::<C64>::zeros(rank, rank);
            for p in 0..rank {
                for q in 0..rank {
                    let mut sum = C64::new(0.0, 0.0);
                    for (k, &(_, d)) in near.iter().enumerate() {
                        sum += u[(k, p)].conj() * u[(k, q)] / d;
                    }
                    big[(p, q)] = sum * svd.singular_values[p] * svd.singular_values[q];
                }
            }
            let a11 = a.view((0, 0), (rank, rank)) - &big;
            let inverse = if rank == 0 {
                DMatrix::zeros(0, 0)
            } else {
                a11.full_piv_lu()
                    .try_inverse()
                    .ok_or(ResponseError::Resonance { order: h.order })?
            };
            let rest = m - rank;
            let a10 = a.view((0, rank), (rank, rest)).into_owned();
            let a01 = a.view((rank, 0), (rest, rank)).into_owned();
            let a00 = a.view((rank, rank), (rest, rest)).into_owned();
            let g1 = g.rows(0, rank).into_owned();
            let g0 = g.rows(rank, rest).into_owned();
            let b = if rest == 0 {
                DMatrix::zeros(0, 1)
            } else {
                let s = &a00 - &a01 * &inverse * &a10;
                let rhs = &g0 - &a01 * &inverse * &g1;
                solve_reduced(&s, &rhs, size, h)?
            };
            let first = &inverse * (&g1 - &a10 * &b);
            let mut y = DMatrix::<C64>::zeros(m, 1);
            y.rows_mut(0, rank).copy_from(&first);
            y.rows_mut(rank, rest).copy_from(&b);
            rotor = &frame * &y;
            // C' V = U_1 S_1 exactly on the first `rank` columns, zero beyond
            for (k, &(_, d)) in near.iter().enumerate() {
                let mut along = C64::new(0.0, 0.0);
                for p in 0..rank {
                    along += u[(k, p)] * svd.singular_values[p] * first[p];
                }
                near_amplitudes[k] = -along / d;
            }
        }
        let r = Vector3::new(rotor[0], rotor[1], rotor[2]);
        if tuned.is_empty() {
            return Ok((r, near_amplitudes, Vec::new(), 0));
        }
        // the tuned absorbers balance what is left: F - Z r - B_T s_T
        let mut rest = &fd - &zd * &rotor;
        let mut scale = f.norm() + size * rotor.norm();
        for (k, &(i, _)) in near.iter().enumerate() {
            let row = self.row(w, i);
            for e in 0..3 {
                rest[e] -= row[e] * near_amplitudes[k];
            }
            scale += row.norm() * near_amplitudes[k].norm();
        }
        let (amplitudes, free) = self.tuned_amplitudes(w, tuned, &rest, scale, h)?;
        Ok((r, near_amplitudes, amplitudes, free))
    }

    /// The amplitudes of the exactly tuned absorbers from what their columns
    /// must balance, `B s = rest` (minimum norm), and the dimension left
    /// free; `rest` outside the range of `B` (beyond round-off of `scale`)
    /// is a resonance.
    fn tuned_amplitudes(
        &self,
        w: f64,
        tuned: &[usize],
        rest: &DMatrix<C64>,
        scale: f64,
        h: &Harmonic,
    ) -> Result<(Vec<C64>, usize), ResponseError> {
        let t = tuned.len();
        let mut b = DMatrix::<C64>::zeros(3, t.max(3));
        for (k, &i) in tuned.iter().enumerate() {
            b.set_column(k, &self.row(w, i));
        }
        let b_svd = SVD::new(b, true, true);
        let complement = null_vectors(&b_svd, false);
        if (complement.adjoint() * rest).norm() > RANK.bound(scale) {
            return Err(ResponseError::Resonance { order: h.order });
        }
        let top = b_svd.singular_values.max();
        let s = b_svd
            .solve(rest, RANK.bound(top))
            .map_err(|_| ResponseError::Resonance { order: h.order })?;
        let rank_b = 3 - complement.ncols();
        Ok(((0..t).map(|k| s[k]).collect(), t - rank_b.min(t)))
    }

    /// The rotor rows with the tuned absorbers as unknowns and their rows as
    /// constraints: `[Z B; C 0] (r, s) = (F, 0)`.
    fn bordered(
        &self,
        w: f64,
        z: &Matrix3<C64>,
        size: f64,
        tuned: &[usize],
        f: &Vector3<C64>,
        h: &Harmonic,
    ) -> Result<(Vector3<C64>, Vec<C64>, usize), ResponseError> {
        let t = tuned.len();
        let padded = t.max(3);
        // C: the tuned rows (t x 3), padded with zero rows so that the
        // decomposition returns all three right singular vectors
        let mut c = DMatrix::<C64>::zeros(padded, 3);
        let mut b = DMatrix::<C64>::zeros(3, padded);
        for (k, &i) in tuned.iter().enumerate() {
            c.set_row(k, &self.col(w, i).transpose());
            b.set_column(k, &self.row(w, i));
        }
        let c_svd = SVD::new(c, false, true);
        let c_null = null_vectors(&c_svd, true);
        let b_svd = SVD::new(b.clone(), true, true);
        let b_complement = null_vectors(&b_svd, false);
        let zd = DMatrix::from_iterator(3, 3, z.iter().copied());
        let fd = DMatrix::from_iterator(3, 1, f.iter().copied());
        let scale = f.norm();
        // r = N y with P^H Z N y = P^H F
        let rotor: DMatrix<C64> = if c_null.ncols() == 0 {
            DMatrix::zeros(3, 1)
        } else {
            let e = b_complement.adjoint() * &zd * &c_null;
            let rhs = b_complement.adjoint() * &fd;
            if e.nrows() == 0 {
                return Err(ResponseError::RotorUndetermined { order: h.order });
            }
            let e_svd = SVD::new(e.clone(), true, true);
            let top = e_svd.singular_values.max();
            let bound = RANK.bound(size.max(top));
            let rank = e_svd.singular_values.iter().filter(|&&s| s > bound).count();
            if rank < e.ncols() {
                // the constrained rotor has a free mode here: driven by the
                // forcing (a resonance) or not (the rotor is undetermined)
                // the part of P^H F outside the range of e
                let u = e_svd.u.as_ref().expect("asked for U");
                let mut outside = rhs.clone();
                for (k, &s) in e_svd.singular_values.iter().enumerate() {
                    if s > bound {
                        let c = u.column(k);
                        let along = (c.adjoint() * &rhs)[(0, 0)];
                        outside -= c * along;
                    }
                }
                let driven = outside.norm() > RANK.bound(scale);
                return Err(if driven {
                    ResponseError::Resonance { order: h.order }
                } else {
                    ResponseError::RotorUndetermined { order: h.order }
                });
            }
            let y = e_svd
                .solve(&rhs, RANK.bound(size.max(top)))
                .map_err(|_| ResponseError::RotorUndetermined { order: h.order })?;
            &c_null * y
        };
        // what the tuned absorbers must balance: F - Z r, in the range of B
        let rest = &fd - &zd * &rotor;
        let outside = b_complement.adjoint() * &rest;
        if outside.norm() > RANK.bound(scale + size * rotor.norm()) {
            return Err(ResponseError::Resonance { order: h.order });
        }
        let top = b_svd.singular_values.max();
        let s = b_svd
            .solve(&rest, RANK.bound(top))
            .map_err(|_| ResponseError::Resonance { order: h.order })?;
        let rank_b = 3 - b_complement.ncols();
        let amplitudes = (0..t).map(|k| s[k]).collect();
        Ok((
            Vector3::new(rotor[0], rotor[1], rotor[2]),
            amplitudes,
            t - rank_b.min(t),
        ))
    }
}

/// The singular vectors of zero singular values, as columns of a 3-row
/// matrix: right ones (`right`, the null space of a matrix with 3 columns)
/// or left ones (the complement of the range of a matrix with 3 rows).
fn null_vectors(svd: &SVD<C64, nalgebra::Dyn, nalgebra::Dyn>, right: bool) -> DMatrix<C64> {
    let top = svd.singular_values.max();
    let zero = |s: f64| s <= RANK.bound(top);
    let mut out = Vec::new();
    if right {
        let v_t = svd.v_t.as_ref().expect("asked for V");
        for (k, &s) in svd.singular_values.iter().enumerate() {
            if zero(s) {
                out.push(v_t.row(k).adjoint());
            }
        }
    } else {
        let u = svd.u.as_ref().expect("asked for U");
        for (k, &s) in svd.singular_values.iter().enumerate() {
            if zero(s) {
                out.push(u.column(k).into_owned());
            }
        }
    }
    if out.is_empty() {
        DMatrix::zeros(3, 0)
    } else {
        DMatrix::from_columns(&out)
    }
}

/// The rotor, near-tuned amplitudes, tuned amplitudes and the free
/// dimension of a solve with near-tuned absorbers.
type NearSolution = (Vector3<C64>, Vec<C64>, Vec<C64>, usize);

/// `S b = g` for the small square system left on what the near-tuned
/// absorbers do not constrain: the solution, or a resonance (`g` outside
/// the range) or an undetermined rotor, with the rank decided at round-off
/// of `size`.
fn solve_reduced(
    s: &DMatrix<C64>,
    g: &DMatrix<C64>,
    size: f64,
    h: &Harmonic,
) -> Result<DMatrix<C64>, ResponseError> {
    let svd = SVD::new(s.clone(), true, true);
    let bound = RANK.bound(size.max(svd.singular_values.max()));
    if svd.singular_values.iter().all(|&v| v > bound) {
        return svd
            .solve(g, bound)
            .map_err(|_| ResponseError::Resonance { order: h.order });
    }
    let u = svd.u.as_ref().expect("asked for U");
    let mut outside = g.clone();
    for (k, &v) in svd.singular_values.iter().enumerate() {
        if v > bound {
            let c = u.column(k);
            let along = (c.adjoint() * g)[(0, 0)];
            outside -= c * along;
        }
    }
    Err(if outside.norm() > RANK.bound(h.norm()) {
        ResponseError::Resonance { order: h.order }
    } else {
        ResponseError::RotorUndetermined { order: h.order }
    })
}

/// `Z r = F` for a 3 x 3 `Z` with rank decided at round-off: the solution,
/// or a resonance (F outside the range), or an undetermined rotor
/// ([`solve_reduced`] on the rotor's three rows).
fn solve_small(
    z: &DMatrix<C64>,
    f: &Vector3<C64>,
    size: f64,
    h: &Harmonic,
) -> Result<Vector3<C64>, ResponseError> {
    let fd = DMatrix::from_iterator(3, 1, f.iter().copied());
    let r = solve_reduced(z, &fd, size, h)?;
    Ok(Vector3::new(r[0], r[1], r[2]))
}

/// `sqrt(|x|^2 + |y|^2)` of rotor amplitudes `(x, y, mu)`.
pub fn translation(rotor: &[C64; 3]) -> f64 {
    rotor[0].norm().hypot(rotor[1].norm())
}

/// The steady response of a system to one harmonic (the blocks built for
/// this call; build a [`Plant`] once to solve many).
pub fn steady(system: &System, h: &Harmonic) -> Result<Steady, ResponseError> {
    Plant::of(system)?.steady(h)
}
