//! §3 of the paper: the linear model, its modes, and the tuning that
//! cancels harmonic `j`.
//!
//! # Overview
//!
//! Eq. (8) is checked against the model linearized from its Lagrangian
//! (`crate::system`), the modes of Eqs. (11)-(13) against dense
//! eigensolves, the harmonic balance of Eqs. (16)-(18) and (22)-(23)
//! exactly for every `N` and `j` ([`general`]), and the tuning theorems on
//! the forced coupled model (`crate::response`) and in time
//! (`crate::simulate`).
//!
//! # Key results (as the verdicts stand; the snapshots hold them)
//!
//! - Eq. (17) is the right equation for `N >= 3`; for `N <= 2` the two
//!   families share orders, and Eq. (18) follows there only for absorbers
//!   with `sin 2 beta != 0` (exact determinant).
//! - The steady drift of Eq. (21) is wrong in dimension and sign; the
//!   corrected one solves both Eqs. (20a)-(20b) and the model's rows.
//! - Eqs. (22)-(23) hold exactly: one group at `jN` removes the rotation;
//!   groups at `jN -+ 1` remove the translation, on the model, at every
//!   speed drawn.
//!
//! # Contents
//!
//! - [`eq08`]: Eq. (8), the linear model
//! - [`matrix_structure`]: the symmetries of `M`, `G`, `K`
//! - [`eq10`]: Eq. (10), the force vector
//! - [`eq11`]: Eq. (11), the eigenproblem
//! - [`eq12`]: Eq. (12), the state-space arrangement
//! - [`eq12_eigenproblem`]: Eq. (12), its matrices and eigenproblem
//! - [`orthogonality`]: the orthogonality of the modes
//! - [`eq13`]: Eq. (13), the modal equations
//! - [`rigid_body_mode`]: the rigid-body mode
//! - [`mode_types`]: the three mode types
//! - [`mode_shapes`]: their whirl, phases and orders
//! - [`whirl_excitation`]: which whirl a circular force reaches
//! - [`mode_excitation`]: which modes a force or torque reaches
//! - [`translation_orders`]: the orders of the steady translation
//! - [`eq16`]: Eq. (16), one absorber
//! - [`eq17`]: Eq. (17), the translational responses substituted
//! - [`projection_phase`]: the projection of Eq. (17)
//! - [`absorber_phase`]: the absorbers' phases of Eq. (15) in the modes
//! - [`eq18`]: Eq. (18), translation against absorber amplitude
//! - [`eq18_shared_orders`]: Eq. (18) at shared orders (`N <= 2`)
//! - [`amplitudes_on_model`]: Eqs. (14), (15), (18), (23) on the forced model
//! - [`translation_tuning`]: groups at `jN -+ 1` remove the translation
//! - [`single_group`]: one group alone
//! - [`higher_harmonic`]: a higher harmonic
//! - [`eq20`]: Eqs. (19)-(20), the rotational equations
//! - [`eq21`]: Eq. (21), the steady drift
//! - [`secular_in_time`]: Eq. (21) in time on the nonlinear model
//! - [`eq22`]: Eq. (22), the rotational responses substituted
//! - [`eq23`]: Eq. (23), rotation against absorber amplitude
//! - [`rotation_tuning`]: one group at `jN` removes the rotation
//! - [`near_tuning`]: tuning close to `jN`
//! - [`classical_agreement`], [`classical_modes`]: the rotation and the rotational modes against the purely rotational model ([`classical`])
//! - [`dimensions`]: dimensions of Eqs. (14)-(23)
//! - [`general`]: what the checks for every `N` and `j` share

pub mod absorber_phase;
pub mod amplitudes_on_model;
pub mod classical;
pub mod classical_agreement;
pub mod classical_modes;
pub mod dimensions;
pub mod eq08;
pub mod eq10;
pub mod eq11;
pub mod eq12;
pub mod eq12_eigenproblem;
pub mod eq13;
pub mod eq16;
pub mod eq17;
pub mod eq18;
pub mod eq18_shared_orders;
pub mod eq20;
pub mod eq21;
pub mod eq22;
pub mod eq23;
pub mod general;
pub mod higher_harmonic;
pub mod matrix_structure;
pub mod mode_excitation;
pub mod mode_shapes;
pub mod mode_types;
pub mod near_tuning;
pub mod orthogonality;
pub mod projection_phase;
pub mod rigid_body_mode;
pub mod rotation_tuning;
pub mod secular_in_time;
pub mod single_group;
pub mod translation_orders;
pub mod translation_tuning;
pub mod whirl_excitation;
