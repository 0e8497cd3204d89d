//! The physical system: the rotor, its substructures and (later) its
//! absorbers.
//!
//! So far: the N identical substructures of §2 and the loads they exert on
//! the rotor, computed from the geometry (rotation of each substructure's
//! local basis, cross products for the torque) rather than from the paper's
//! component formulas, so that the paper's formulas can be checked against
//! them.

pub mod dynamics;
pub mod lagrangian;
pub mod layout;
pub mod linear;
pub mod substructures;

pub use layout::{Absorber, Group, ModelError, Rotor, Single, System, SystemBuilder, SystemSpec};
pub use linear::Linear;
pub use substructures::{LoadError, NetLoads, Substructures};
