//! Floating-point building blocks shared by the numeric checks: angles on a
//! uniform grid reduced exactly in integers, direct cyclic sums, and the
//! projection of sampled periodic signals onto harmonic orders, and the one
//! tolerance type of the workbench.

pub mod cyclic;
pub mod spectrum;
pub mod tolerance;

pub use cyclic::{AngleTable, direct_cyclic_sums};
pub use spectrum::Spectrum;
pub use tolerance::Tolerance;
