//! Layouts for the claims that classify modes.

use super::classify::resolved;
use crate::system::System;
use crate::system::strategy::arb_balanced_system;
use proptest::prelude::*;

/// A layout of [`arb_balanced_system`] whose modes the solve resolves
/// (see [`super::classify::RESOLVED`]): the claims that classify modes
/// speak of these only.
pub fn arb_resolved_system() -> impl Strategy<Value = System> {
    arb_balanced_system().prop_filter("a mode's rotor part is near round-off", |s| {
        super::of(s).is_ok_and(|m| resolved(s, &m))
    })
}

/// Whether a layout has a group of two absorbers (a pair makes every
/// translational mode elliptical).
pub fn has_pair(system: &System) -> bool {
    system.groups().iter().any(|g| g.len() == 2)
}

/// A pair beside a group of four: a layout whose translational modes whirl
/// on ellipses (the stored counterexample of the whirl claims).
pub fn elliptical_layout() -> Option<System> {
    crate::system::SystemBuilder::new(2.0, 0.5, 400.0, 3.0)
        .group(4, 0.05, 0.3, 4.0, 10.0)
        .group(2, 0.03, 0.25, 3.0, 0.0)
        .build()
        .ok()
}
