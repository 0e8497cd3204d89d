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
