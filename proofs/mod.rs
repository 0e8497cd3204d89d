//! The catalogue: one folder per section of the paper, one file per claim,
//! named after the claim's id.
//!
//! # Overview
//!
//! A reader holding the paper finds each step by its section and equation:
//! `s2/eq04.rs` is Eq. (4) of §2, `s3/translation_tuning.rs` the claim
//! s3-translation-tuning (`cpva list --equation 18` lists every claim on
//! an equation). Each file stores the printed equation verbatim, the
//! corrected form where the printed one fails with the exact difference it
//! declares, the two computations compared, and the declared negative
//! controls. What claims of a section share lives in its `common` (or
//! `general`) module, never in one of them; the physics they derive from,
//! in exact algebra, is `crate::system::exact`.
//!
//! # Key results
//!
//! Each section's header gives its own; the book's errata chapter lists
//! every printed statement that fails, with its correction.
//!
//! # Contents
//!
//! - `s2`: the substructure loads, Eqs. (1)-(7).
//! - `s3`: the model, its modes and the tuning, Eqs. (8)-(23).
//! - `s4`: the discussion.
//! - `beyond`: beyond the paper: the model itself (conservation,
//!   dampers), the modes of layouts the paper does not treat, mistuning,
//!   imbalance, damping, and the nonlinear time domain.
//! - `coverage`: the coverage map of the whole paper (data in
//!   `coverage.toml`), and `figures`, the book's figures.
//!
//! A file holds one claim; what claims of a section share lives in a
//! module of its own beside them (`common`, `general`, `classical`,
//! `two_orders`), never in one of the claims.

use crate::claim::Claim;

pub mod beyond;
pub mod coverage;
pub mod figures;
pub mod s2;
pub mod s3;
pub mod s4;

/// Every claim, in the order of the paper.
pub fn catalogue() -> Vec<&'static dyn Claim> {
    vec![
        &s2::cyclic_sums::CLAIM,
        &s2::eq01::CLAIM,
        &s2::r2_sign::CLAIM,
        &s2::eq02::CLAIM,
        &s2::spacing_sentence::CLAIM,
        &s2::eq03::CLAIM,
        &s2::eq04::CLAIM,
        &s2::eq05::CLAIM,
        &s2::force_orders::CLAIM,
        &s2::equal_amplitudes::CLAIM,
        &s2::force_phase::CLAIM,
        &s2::eq06::CLAIM,
        &s2::eq07::CLAIM,
        &s2::torque_orders::CLAIM,
        &s2::dimensions::CLAIM,
        &s3::eq08::CLAIM,
        &s3::matrix_structure::CLAIM,
        &s3::eq10::CLAIM,
        &s3::eq11::CLAIM,
        &s3::eq12::CLAIM,
        &s3::eq12_eigenproblem::CLAIM,
        &s3::orthogonality::CLAIM,
        &s3::eq13::CLAIM,
        &s3::rigid_body_mode::CLAIM,
        &s3::mode_types::CLAIM,
        &s3::mode_shapes::CLAIM,
        &s3::whirl_excitation::CLAIM,
        &s3::mode_excitation::CLAIM,
        &s3::translation_orders::CLAIM,
        &s3::eq16::CLAIM,
        &s3::eq17::CLAIM,
        &s3::projection_phase::CLAIM,
        &s3::absorber_phase::CLAIM,
        &s3::eq18::CLAIM,
        &s3::eq18_shared_orders::CLAIM,
        &s3::amplitudes_on_model::CLAIM,
        &s3::translation_tuning::CLAIM,
        &s3::single_group::CLAIM,
        &s3::higher_harmonic::CLAIM,
        &s3::eq20::CLAIM,
        &s3::eq21::CLAIM,
        &s3::secular_in_time::CLAIM,
        &s3::eq22::CLAIM,
        &s3::eq23::CLAIM,
        &s3::rotation_tuning::CLAIM,
        &s3::near_tuning::CLAIM,
        &s3::classical_agreement::CLAIM,
        &s3::classical_modes::CLAIM,
        &s3::dimensions::CLAIM,
        &s4::torque_coefficients::CLAIM,
        &s4::unity_tuning::CLAIM,
        &s4::general_forces::CLAIM,
        &s4::detuning_amplitude::CLAIM,
        &s4::three_groups::CLAIM,
        &s4::compromise_tuning::CLAIM,
        &s4::spillover::CLAIM,
        &s4::no_interference::CLAIM,
        &s4::speed_independence::CLAIM,
        &beyond::conservation::CLAIM,
        &beyond::damping::CLAIM,
        &beyond::mode_counts::CLAIM,
        &beyond::uneven_types::CLAIM,
        &beyond::offset_modes::CLAIM,
        &beyond::mode_purity::CLAIM,
        &beyond::rotational_orders::CLAIM,
        &beyond::order_one::CLAIM,
        &beyond::dissimilar_loads::CLAIM,
        &beyond::mistuning::CLAIM,
        &beyond::imbalance::CLAIM,
        &beyond::damped_limit::CLAIM,
        &beyond::damped_modes::CLAIM,
        &beyond::time_domain::CLAIM,
        &beyond::drive_drift::CLAIM,
        &beyond::circular_detuning::CLAIM,
        &beyond::large_amplitude::CLAIM,
    ]
}

/// The claim with this id.
pub fn find(id: &str) -> Option<&'static dyn Claim> {
    catalogue().into_iter().find(|c| c.meta().id == id)
}

/// Every claim id, in catalogue order.
pub fn ids() -> Vec<&'static str> {
    catalogue().iter().map(|c| c.meta().id).collect()
}
