//! §2 of the paper: the loads of `N` identical substructures and what of
//! them reaches the rotor.
//!
//! # Overview
//!
//! Each substructure's reaction (Eq. (1)) is one load history (Eq. (2))
//! shifted by its place `psi_k`; summed over `k` with the cyclic-sum rule the
//! net force keeps only the orders `jN +- 1` (Eqs. (3)-(5)) and the net
//! torque only `jN` (Eqs. (6)-(7)). Each claim is checked numerically on
//! drawn loads and, where it is an identity, exactly for every `N` (and for
//! every `N` and `j` at once through the series of `crate::algebra::series`).
//! What the claims share lives in [`common`].
//!
//! # Key results (as the verdicts stand; the snapshots hold them)
//!
//! - The force reaches the rotor at `jN +- 1` and the torque at `jN`, but
//!   the `jN + 1` branch starts at `j = 0`: order 1 is always excited (Eqs.
//!   (4), (5) and the list of orders are errata), and at `N = 1` the steady
//!   load appears too.
//! - The sign of `R_2k` in Eq. (1) disagrees with Eq. (6); the phase
//!   sentence after Eq. (5) holds with the opposite sign convention.
//!
//! # Contents
//!
//! - [`cyclic_sums`]: the cyclic sums
//! - [`eq01`]: Eq. (1), the reaction in the rotor frame
//! - [`r2_sign`]: the sign of `R_2k`, Eq. (1) against Eq. (6)
//! - [`eq02`]: Eq. (2), identical substructures
//! - [`spacing_sentence`]: which turn brings `k` to `k + 1`
//! - [`eq03`]: Eq. (3), the product-to-sum expansion
//! - [`eq04`]: Eq. (4), `F_x`
//! - [`eq05`]: Eq. (5), `F_y`
//! - [`force_orders`], [`equal_amplitudes`], [`force_phase`]: the sentences after Eq. (5): the orders, equal amplitudes, the phase
//! - [`eq06`]: Eq. (6), the torque expansion
//! - [`eq07`]: Eq. (7), the net torque
//! - [`torque_orders`]: the torque's orders
//! - [`dimensions`]: dimensions of Eqs. (1)-(7)
//! - [`common`]: what the §2 claims share: the direct sums, the closed forms' assembly and its slips

pub mod common;
pub mod cyclic_sums;
pub mod dimensions;
pub mod eq01;
pub mod eq02;
pub mod eq03;
pub mod eq04;
pub mod eq05;
pub mod eq06;
pub mod eq07;
pub mod equal_amplitudes;
pub mod force_orders;
pub mod force_phase;
pub mod r2_sign;
pub mod spacing_sentence;
pub mod torque_orders;
