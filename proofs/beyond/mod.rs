//! Checks the paper does not make: of the model itself, and of rotors the
//! paper's theorems do not cover (mistuned, unevenly spaced, damped).

pub mod conservation;
pub mod damping;
