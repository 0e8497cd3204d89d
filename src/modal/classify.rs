//! The three mode types of §3.1, measured, not assumed: how much of a
//! mode's kinetic norm is rotor translation, rotor rotation and absorber
//! motion, and the type that follows.
//!
//! The measure of a shape `phi` weighs each part by its inertia:
//! translation `m_tot (|x|^2 + |y|^2)`, rotation `J |mu|^2` with `J` the
//! rotor's inertia including the absorbers, absorbers `sum m_i |s_i|^2`,
//! each divided by their sum. A part counts as absent when its share is
//! below [`PURITY`]; the type is then categorical: rotational (no
//! translation, some rotation), translational (no rotation, some
//! translation), absorber (no rotor motion), or mixed (neither).

use super::C64;
use crate::numeric::Tolerance;
use crate::system::System;
use crate::system::linear::{MU, S1, X, Y};
use nalgebra::DVector;
use serde::Serialize;

/// A part of a mode whose share of the kinetic norm is below this is
/// absent. The shares are squares of amplitudes: this admits an amplitude
/// of `1e-7` of the mode's, far above the round-off of the eigenvectors of
/// the drawn layouts and far below the share of any part a mode really
/// carries.
pub const PURITY: Tolerance = Tolerance::iterative(1e-14);

/// The shares of a mode's kinetic norm.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Content {
    /// Rotor translation.
    pub translation: f64,
    /// Rotor rotation.
    pub rotation: f64,
    /// Absorber motion.
    pub absorbers: f64,
}

/// The mode types of §3.1, and the type the paper says does not occur.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// The rotor turns and does not translate.
    Rotational,
    /// The rotor translates and does not turn.
    Translational,
    /// The rotor is at rest.
    Absorber,
    /// The rotor translates and turns.
    Mixed,
}

impl Kind {
    /// Every kind, in order.
    pub const ALL: [Kind; 4] = [
        Kind::Rotational,
        Kind::Translational,
        Kind::Absorber,
        Kind::Mixed,
    ];

    /// The name, for tables.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Rotational => "rotational",
            Kind::Translational => "translational",
            Kind::Absorber => "absorber",
            Kind::Mixed => "mixed",
        }
    }
}

/// The shares of a shape's kinetic norm.
pub fn content(system: &System, shape: &DVector<C64>) -> Content {
    let m_tot = system.total_mass();
    let j = system.total_inertia();
    let t = m_tot * (shape[X].norm_sqr() + shape[Y].norm_sqr());
    let r = j * shape[MU].norm_sqr();
    let a: f64 = system
        .absorbers
        .iter()
        .enumerate()
        .map(|(k, ab)| ab.mass * shape[S1 + k].norm_sqr())
        .sum();
    let total = (t + r + a).max(f64::MIN_POSITIVE);
    Content {
        translation: t / total,
        rotation: r / total,
        absorbers: a / total,
    }
}

/// The type of a mode with this content.
pub fn kind(c: Content) -> Kind {
    let absent = |share: f64| share <= PURITY.bound(1.0);
    match (absent(c.translation), absent(c.rotation)) {
        (true, true) => Kind::Absorber,
        (true, false) => Kind::Rotational,
        (false, true) => Kind::Translational,
        (false, false) => Kind::Mixed,
    }
}
