//! The catalogue: one module per step of the paper, named after it.
//!
//! # Overview
//!
//! A reader holding the paper finds each step here by its equation number:
//! `s2_eq04_net_force_x` is Eq. (4) of §2. Each module stores the printed
//! equation verbatim, the corrected form where the printed one fails with
//! the exact difference it declares, the two computations compared, and the
//! declared negative controls. What two claims share lives in a module both
//! import (`s2_common`), never in one of them; the physics they derive
//! from, in exact algebra, is `crate::system::exact`.
//!
//! # Key results (as the verdicts stand; the snapshots hold them)
//!
//! - The substructure forces reach the rotor at orders `jN +- 1` and the
//!   torque at `jN`, but the `jN + 1` branch starts at `j = 0`: order 1 is
//!   always excited (Eqs. (4), (5) and the list of orders are errata).
//! - Eq. (17) is the right equation for `N >= 3`; for `N <= 2` the two
//!   families share orders, and Eq. (18) follows there only for absorbers
//!   with `sin 2 beta != 0` (exact determinant).
//! - The steady drift of Eq. (21) is wrong in dimension and sign; the
//!   corrected one solves both Eqs. (20a)-(20b) and the model's rows.
//! - Eqs. (22)-(23) hold exactly: one group at `jN` removes the rotation.
//!
//! # Contents
//!
//! - §2, the substructure loads: the cyclic sums (`s2_cyclic_sums`), Eq. (1)
//!   (`s2_eq01_reactions`, `s2_r2_sign`), Eq. (2) (`s2_eq02_identical_substructures`,
//!   `s2_spacing_sentence`), Eqs. (3)-(5) and their sentences
//!   (`s2_eq03_expansion`, `s2_eq04_net_force_x`, `s2_eq05_net_force_y`,
//!   `s2_force_sentences`), Eqs. (6)-(7) (`s2_eq06_torque_expansion`, `s2_eq07_net_torque`,
//!   `s2_torque_orders`), dimensions (`s2_dimensions`).
//! - §3, the model and the tuning: Eq. (8) (`s3_eq08_linear_model`,
//!   `s3_matrix_structure`), Eq. (10) (`s3_eq10_force_vector`), Eqs.
//!   (16)-(18) (`s3_eq16_absorber_equation`,
//!   `s3_eq17_harmonic_substitution`, `s3_projection_phase`,
//!   the absorbers' phases of Eq. (15) in the modes, `s3_absorber_phase`,
//!   `s3_eq18_translation_amplitudes`, `s3_eq18_shared_orders`), Eqs.
//!   (19)-(23) (`s3_eq20_rotational`, `s3_eq21_secular`,
//!   `s3_secular_in_time`, `s3_eq22_23_rotation`), dimensions
//!   (`s3_dimensions`); the modes, Eqs. (11)-(13) (`s3_eq11_eigenproblem`,
//!   `s3_eq12_state_space` (the arrangement) and `s3_eq12_eigenproblem`
//!   (the matrices with their eigenproblem), `s3_orthogonality`, `s3_eq13_modal_equations`,
//!   `s3_rigid_body_mode`, `s3_mode_types`, `s3_mode_shapes`), which loads reach which modes
//!   (`s3_whirl_excitation`, `s3_mode_excitation`); the tuning on the
//!   forced model
//!   (`s3_translation_orders`, `s3_translation_tuning`,
//!   `s3_single_group`, `s3_higher_harmonic`, `s3_rotation_tuning`,
//!   `s3_near_tuning`, `s3_amplitudes_on_model`), and the rotation against
//!   the purely rotational model (`s3_classical_agreement`); what the
//!   checks for every `N` and `j` share: `s3_general`.
//! - §4: one slip of the text (`s4_torque_coefficients`), unity tuning
//!   (`s4_unity_tuning`), forces not from substructures
//!   (`s4_general_forces`), the amplitudes off tuning
//!   (`s4_detuning_amplitude`), three groups per harmonic
//!   (`s4_three_groups`), one group between `jN -+ 1`
//!   (`s4_compromise_tuning`), spillover and other groups
//!   (`s4_spillover`), the speed (`s4_speed_independence`); what they
//!   share: `s4_common`.
//! - Beyond the paper (`beyond`, its own contents): the model itself
//!   (conservation, dampers), the modes of layouts the paper does not
//!   treat, mistuning, imbalance, damping, and the nonlinear time domain.
//! - The coverage map of the whole paper (`coverage`, data in
//!   `coverage.toml`) and the book's figures (`figures`).
//!
//! Not yet checked: a few readings of §3 (see the coverage map).

use crate::claim::Claim;

pub mod beyond;
pub mod coverage;
pub mod figures;
pub mod s2_common;
pub mod s2_cyclic_sums;
pub mod s2_dimensions;
pub mod s2_eq01_reactions;
pub mod s2_eq02_identical_substructures;
pub mod s2_eq03_expansion;
pub mod s2_eq04_net_force_x;
pub mod s2_eq05_net_force_y;
pub mod s2_eq06_torque_expansion;
pub mod s2_eq07_net_torque;
pub mod s2_force_sentences;
pub mod s2_r2_sign;
pub mod s2_spacing_sentence;
pub mod s2_torque_orders;
pub mod s3_absorber_phase;
pub mod s3_amplitudes_on_model;
pub mod s3_classical_agreement;
pub mod s3_dimensions;
pub mod s3_eq08_linear_model;
pub mod s3_eq10_force_vector;
pub mod s3_eq11_eigenproblem;
pub mod s3_eq12_eigenproblem;
pub mod s3_eq12_state_space;
pub mod s3_eq13_modal_equations;
pub mod s3_eq16_absorber_equation;
pub mod s3_eq17_harmonic_substitution;
pub mod s3_eq18_shared_orders;
pub mod s3_eq18_translation_amplitudes;
pub mod s3_eq20_rotational;
pub mod s3_eq21_secular;
pub mod s3_eq22_23_rotation;
pub mod s3_general;
pub mod s3_higher_harmonic;
pub mod s3_matrix_structure;
pub mod s3_mode_excitation;
pub mod s3_mode_shapes;
pub mod s3_mode_types;
pub mod s3_near_tuning;
pub mod s3_orthogonality;
pub mod s3_projection_phase;
pub mod s3_rigid_body_mode;
pub mod s3_rotation_tuning;
pub mod s3_secular_in_time;
pub mod s3_single_group;
pub mod s3_translation_orders;
pub mod s3_translation_tuning;
pub mod s3_whirl_excitation;
pub mod s4_common;
pub mod s4_compromise_tuning;
pub mod s4_detuning_amplitude;
pub mod s4_general_forces;
pub mod s4_speed_independence;
pub mod s4_spillover;
pub mod s4_three_groups;
pub mod s4_torque_coefficients;
pub mod s4_unity_tuning;

/// Every claim, in the order of the paper.
pub fn catalogue() -> Vec<&'static dyn Claim> {
    vec![
        &s2_cyclic_sums::CLAIM,
        &s2_eq01_reactions::CLAIM,
        &s2_r2_sign::CLAIM,
        &s2_eq02_identical_substructures::CLAIM,
        &s2_spacing_sentence::CLAIM,
        &s2_eq03_expansion::CLAIM,
        &s2_eq04_net_force_x::CLAIM,
        &s2_eq05_net_force_y::CLAIM,
        &s2_force_sentences::ORDERS,
        &s2_force_sentences::EQUAL_AMPLITUDES,
        &s2_force_sentences::PHASE,
        &s2_eq06_torque_expansion::CLAIM,
        &s2_eq07_net_torque::CLAIM,
        &s2_torque_orders::CLAIM,
        &s2_dimensions::CLAIM,
        &s3_eq08_linear_model::CLAIM,
        &s3_matrix_structure::CLAIM,
        &s3_eq10_force_vector::CLAIM,
        &s3_eq11_eigenproblem::CLAIM,
        &s3_eq12_state_space::CLAIM,
        &s3_eq12_eigenproblem::CLAIM,
        &s3_orthogonality::CLAIM,
        &s3_eq13_modal_equations::CLAIM,
        &s3_rigid_body_mode::CLAIM,
        &s3_mode_types::CLAIM,
        &s3_mode_shapes::CLAIM,
        &s3_whirl_excitation::CLAIM,
        &s3_mode_excitation::CLAIM,
        &s3_translation_orders::CLAIM,
        &s3_eq16_absorber_equation::CLAIM,
        &s3_eq17_harmonic_substitution::CLAIM,
        &s3_projection_phase::CLAIM,
        &s3_absorber_phase::CLAIM,
        &s3_eq18_translation_amplitudes::CLAIM,
        &s3_eq18_shared_orders::CLAIM,
        &s3_amplitudes_on_model::CLAIM,
        &s3_translation_tuning::CLAIM,
        &s3_single_group::CLAIM,
        &s3_higher_harmonic::CLAIM,
        &s3_eq20_rotational::CLAIM,
        &s3_eq21_secular::CLAIM,
        &s3_secular_in_time::CLAIM,
        &s3_eq22_23_rotation::CLAIM_22,
        &s3_eq22_23_rotation::CLAIM_23,
        &s3_rotation_tuning::CLAIM,
        &s3_near_tuning::CLAIM,
        &s3_classical_agreement::CLAIM,
        &s3_classical_agreement::MODES,
        &s3_dimensions::CLAIM,
        &s4_torque_coefficients::CLAIM,
        &s4_unity_tuning::CLAIM,
        &s4_general_forces::CLAIM,
        &s4_detuning_amplitude::CLAIM,
        &s4_three_groups::CLAIM,
        &s4_compromise_tuning::CLAIM,
        &s4_spillover::CLAIM,
        &s4_spillover::NO_INTERFERENCE,
        &s4_speed_independence::CLAIM,
        &beyond::conservation::CLAIM,
        &beyond::damping::CLAIM,
        &beyond::mode_counts::CLAIM,
        &beyond::uneven_spacing::CLAIM,
        &beyond::offset_modes::CLAIM,
        &beyond::mode_purity::CLAIM,
        &beyond::rotational_orders::CLAIM,
        &beyond::order_one::CLAIM,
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
