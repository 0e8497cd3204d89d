//! §4 of the paper: the discussion, read as claims on the coupled model.
//!
//! # Overview
//!
//! The amplitudes off tuning follow one law, `1 / (1 - sum_g t_g)` of the
//! locked rotor's ([`detuning_amplitude`], its terms in [`common`]); the
//! section's sentences about unity tuning, forces not from substructures,
//! three groups per harmonic, a compromise tuning, spillover and the speed
//! are each checked against the model's steady response.
//!
//! # Key results (as the verdicts stand; the snapshots hold them)
//!
//! - One group between `jN -+ 1` keeps harmonic `j` below the locked level
//!   only above a mass threshold, `eps jN > 8 (1 - delta)` (an erratum of
//!   limited validity).
//! - A tuned group's cancellation holds at every speed; three groups are
//!   needed to remove harmonic `j` whole.
//!
//! # Contents
//!
//! - [`torque_coefficients`]: one slip of the text, the torque's coefficients
//! - [`unity_tuning`]: unity tuning at `N = 2`
//! - [`general_forces`]: forces not from substructures
//! - [`detuning_amplitude`]: the amplitudes off tuning
//! - [`three_groups`]: three groups per harmonic
//! - [`compromise_tuning`]: one group between `jN -+ 1`
//! - [`spillover`]: spillover at another order
//! - [`no_interference`]: a second group at the other order, and other groups beside
//! - [`two_orders`]: the layouts both share
//! - [`speed_independence`]: the speed
//! - [`common`]: what the §4 claims share: the law's terms and their conditioning

pub mod common;
pub mod compromise_tuning;
pub mod detuning_amplitude;
pub mod general_forces;
pub mod no_interference;
pub mod speed_independence;
pub mod spillover;
pub mod three_groups;
pub mod torque_coefficients;
pub mod two_orders;
pub mod unity_tuning;
