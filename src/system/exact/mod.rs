//! The paper's physics in exact algebra: what the exact checks derive
//! from, written once.
//!
//! - [`loads`]: §2, the substructure loads of Eqs. (1)-(2) with symbolic
//!   Fourier coefficients, and the net loads by the cyclic-sum rule.
//! - [`general`]: §2 for every `N`: the net loads without truncation, the
//!   cyclic-sum rule as a rewrite on index sets.
//! - [`absorber`]: §3, the absorber equation (16), the responses of Eqs.
//!   (14)-(15) and (21), their substitution and the harmonic balance.
//!
//! A printed form of the paper is not physics: it lives in the claim that
//! checks it.

pub mod absorber;
pub mod general;
pub mod loads;
