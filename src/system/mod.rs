//! The physical system: the rotor on its bearing, its absorbers, and its
//! substructures.
//!
//! - [`layout`]: the system description, its validation and file format.
//! - [`substructures`]: the N identical substructures of §2 and the loads
//!   they exert on the rotor, from geometry (rotation of each local basis,
//!   cross products for the torque) rather than from the paper's component
//!   formulas, so that those can be checked against them.
//! - [`lagrangian`]: the Lagrangian, its automatic linearization, the
//!   relative equilibrium.
//! - [`linear`]: the closed-form matrices of Eq. (8).
//! - [`dynamics`]: the nonlinear equations of motion, damping, integration.
//! - [`exact`]: the same physics in exact algebra, for the exact checks:
//!   the loads of §2 and the absorber equation of §3.
//! - [`strategy`]: the proptest strategies (`arb_*`) that draw rotors,
//!   layouts, substructure loads and cyclic indices for the claims and the
//!   tests.
//! - [`Summary`]: what `cpva model` shows of a system, computed here so that
//!   the report only renders it.

pub mod dynamics;
pub mod exact;
pub mod forcing;
pub mod lagrangian;
pub mod layout;
pub mod linear;
pub mod strategy;
pub mod substructures;

pub use layout::{Absorber, Group, ModelError, Rotor, Single, System, SystemBuilder, SystemSpec};
pub use linear::Linear;
pub use substructures::{Deviation, LoadError, NetLoads, Pose, Substructures};

/// What `cpva model` shows of a system: the matrices of Eq. (8), the
/// relative equilibrium, and (with substructures) the harmonic content of
/// the force vector of Eq. (10), summed directly over the substructures.
#[derive(Clone, Debug)]
pub struct Summary {
    /// The closed-form matrices.
    pub linear: Linear,
    /// The relative equilibrium and its remaining force, or why none was
    /// found.
    pub equilibrium: Result<(Vec<f64>, f64), String>,
    /// `F_x, F_y, T` order by order, where the system has substructures.
    pub forcing: Option<Result<NetLoads, String>>,
    /// The round-off bound of those direct sums: a coefficient below it is
    /// zero as far as the computation can tell.
    pub forcing_roundoff: f64,
    /// The imbalance `sum m (l + r) (cos beta, sin beta)`
    /// ([`System::imbalance`]).
    pub imbalance: (f64, f64),
    /// Whether it vanishes to round-off ([`System::is_balanced`]).
    pub balanced: bool,
}

impl Summary {
    /// Compute it.
    pub fn of(system: &System) -> Summary {
        let forcing = system.substructures.as_ref().map(|s| s.net_loads(0.0));
        let forcing_roundoff = match (&forcing, &system.substructures) {
            (Some(Ok(loads)), Some(s)) => s.roundoff(loads),
            _ => 0.0,
        };
        Summary {
            linear: Linear::of(system),
            equilibrium: lagrangian::relative_equilibrium(system),
            forcing,
            forcing_roundoff,
            imbalance: system.imbalance(),
            balanced: system.is_balanced(),
        }
    }
}
