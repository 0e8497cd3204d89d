//! The catalogue: one module per step of the paper, named after it.
//!
//! A reader holding the paper finds each step here by its equation number:
//! `s2_eq04_net_force_x` is Eq. (4) of §2. Each module stores the printed
//! equation verbatim, the corrected form where the printed one fails, the
//! two computations compared, and the declared negative controls.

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
pub mod s2_symbolic;
pub mod s2_torque_orders;
pub mod s3_dimensions;
pub mod s3_eq08_linear_model;
pub mod s3_eq10_force_vector;
pub mod s3_eq16_absorber_equation;
pub mod s3_eq17_harmonic_substitution;
pub mod s3_eq18_shared_orders;
pub mod s3_eq18_translation_amplitudes;
pub mod s3_eq21_secular;
pub mod s3_eq22_23_rotation;
pub mod s3_matrix_structure;
pub mod s3_projection_phase;
pub mod s3_symbolic;
pub mod s4_torque_coefficients;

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
        &s3_eq16_absorber_equation::CLAIM,
        &s3_eq17_harmonic_substitution::CLAIM,
        &s3_projection_phase::CLAIM,
        &s3_eq18_translation_amplitudes::CLAIM,
        &s3_eq18_shared_orders::CLAIM,
        &s3_eq21_secular::CLAIM,
        &s3_eq22_23_rotation::CLAIM_22,
        &s3_eq22_23_rotation::CLAIM_23,
        &s3_dimensions::CLAIM,
        &s4_torque_coefficients::CLAIM,
        &beyond::conservation::CLAIM,
        &beyond::damping::CLAIM,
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
