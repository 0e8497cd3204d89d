//! The three mode types of §3.1, measured, not assumed: how much of a
//! mode's kinetic norm is rotor translation, rotor rotation and absorber
//! motion, and the type that follows.
//!
//! The measure of a shape `phi` weighs each part by its inertia:
//! translation `m_tot (|x|^2 + |y|^2)`, rotation `J |mu|^2` with `J` the
//! rotor's inertia including the absorbers, absorbers `sum m_i |s_i|^2`,
//! each divided by their sum. A part counts as absent when its amplitude is
//! below the round-off of the eigenvector ([`absent_amplitude`]); the type
//! is then categorical: rotational (no
//! translation, some rotation), translational (no rotation, some
//! translation), absorber (no rotor motion), or mixed (neither).

use super::C64;
use crate::numeric::Tolerance;
use crate::system::System;
use crate::system::linear::{MU, S1, X, Y};
use nalgebra::DVector;
use serde::Serialize;

/// The round-off of an eigenvector's entries, relative to the vector, is
/// that of the solve (about `n` operations chained per entry:
/// [`Tolerance::roundoff`] of `n`) times the separation of its cluster from
/// the rest of the spectrum, `max |lambda| / distance`. A part of a mode
/// whose amplitude (square root of its share of the kinetic norm) is below
/// that is absent. (Measured, the absent parts of the drawn layouts' modes
/// lie three decades and more below this bound; the weakest coupling a
/// translational mode near its group's order has lies above it.)
pub fn absent_amplitude(n: usize, separation: f64) -> f64 {
    Tolerance::roundoff(n).bound(separation)
}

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

/// The type of a mode with this content, a part being absent below the
/// amplitude `absent` (see [`absent_amplitude`]).
pub fn kind(c: Content, absent: f64) -> Kind {
    let absent = |share: f64| share.sqrt() <= absent;
    match (absent(c.translation), absent(c.rotation)) {
        (true, true) => Kind::Absorber,
        (true, false) => Kind::Rotational,
        (false, true) => Kind::Translational,
        (false, false) => Kind::Mixed,
    }
}

/// How far a mode is from the nearest of the three types: the amplitude
/// of the part that type lacks (the square root of its share), the lesser
/// of `sqrt(translation)` (as a rotational mode) and `sqrt(rotation)` (as
/// a translational one); as an absorber mode it lacks `sqrt(translation +
/// rotation)`, never the least of the three. Zero for a pure mode; a mixed
/// mode of a mistuned layout has it of the size of the mistuning.
pub fn impurity(c: Content) -> f64 {
    c.translation.sqrt().min(c.rotation.sqrt())
}

/// How many modes (eigenvectors, conjugates counted) of each kind, in the
/// order of [`Kind::ALL`].
///
/// Counted cluster by cluster, as subspaces: inside a cluster of equal
/// eigenvalues the basis is arbitrary (a weakly coupled translational mode
/// at a group's order mixes with that group's absorber modes), so the
/// counts are ranks. With the rotor's parts of the cluster's vectors
/// weighted by inertia (each vector of unit kinetic norm), `r` the rank of
/// the whole rotor part, `r_t` of the translation and `r_r` of the
/// rotation: `k - r` absorber modes, `r_t` translational and `r_r`
/// rotational when the two subspaces are apart (`r = r_t + r_r`), else `r`
/// mixed.
pub fn census(system: &System, modes: &super::Modes) -> [usize; 4] {
    census_by(system, modes, Detector::STANDARD)
}

/// The census's two decisions, as data: where a part counts as absent (a
/// factor on [`absent_amplitude`]) and whether a cluster's rotor part is
/// judged jointly (its rank against the separate ranks of translation and
/// rotation, as [`census`] does) or taken to split always. [`census`] uses
/// [`Detector::STANDARD`]; the tests plant slips here (a threshold raised,
/// the joint rank replaced by the sum of the separate ones) and show the
/// claims that count mode types reject them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Detector {
    /// The factor on [`absent_amplitude`].
    pub absent_factor: f64,
    /// Whether the rotor part's rank is taken jointly.
    pub joint_rank: bool,
}

impl Detector {
    /// The census as built.
    pub const STANDARD: Detector = Detector {
        absent_factor: 1.0,
        joint_rank: true,
    };
}

/// [`census`] with the decisions of `detector`.
pub fn census_by(system: &System, modes: &super::Modes, detector: Detector) -> [usize; 4] {
    census_with_margin(system, modes, detector).0
}

/// A classification is resolved when every rotor part of every cluster is
/// either [`RESOLVED`] times below the round-off bound or as many times
/// above it: a part in between (a translational mode so weakly coupled at
/// its group's order that its rotor motion is near the round-off of the
/// solve, or round-off itself near its bound) cannot be told from
/// round-off, and the layout's census is not decided. The claims that count
/// mode types speak of resolved layouts only.
pub const RESOLVED: f64 = 1e2;

/// Whether the census of these modes is resolved (see [`RESOLVED`]).
pub fn resolved(system: &System, modes: &super::Modes) -> bool {
    census_with_margin(system, modes, Detector::STANDARD).1
}

fn census_with_margin(
    system: &System,
    modes: &super::Modes,
    detector: Detector,
) -> ([usize; 4], bool) {
    let m_tot = system.total_mass().sqrt();
    let j = system.total_inertia().sqrt();
    let mut out = [0; 4];
    let mut resolved = true;
    let n = system.dof();
    for (ci, members) in modes.clusters.iter().enumerate() {
        let k = members.len();
        let absent = detector.absent_factor * absent_amplitude(n, modes.separation(ci));
        let unit: Vec<DVector<C64>> = members
            .iter()
            .map(|&i| {
                let phi = &modes.modes[i].shape;
                let c = kinetic_norm(system, phi);
                phi / C64::new(c, 0.0)
            })
            .collect();
        let mut rank = |rows: &[(usize, f64)]| {
            let m =
                nalgebra::DMatrix::from_fn(rows.len(), k, |r, c| unit[c][rows[r].0] * rows[r].1);
            let values = m.svd(false, false).singular_values;
            if values
                .iter()
                .any(|&v| v > absent / RESOLVED && v <= RESOLVED * absent)
            {
                resolved = false;
            }
            values.iter().filter(|&&v| v > absent).count()
        };
        let r_t = rank(&[(X, m_tot), (Y, m_tot)]);
        let r_r = rank(&[(MU, j)]);
        let r = if detector.joint_rank {
            rank(&[(X, m_tot), (Y, m_tot), (MU, j)])
        } else {
            r_t + r_r
        };
        // (r <= k for the joint rank; the sum of the separate ranks, a
        // planted slip, can pass it)
        out[2] += k.saturating_sub(r);
        if r == r_t + r_r {
            out[0] += r_r;
            out[1] += r_t;
        } else {
            // the rotor-moving part does not split into translation and
            // rotation: every one of its modes counts as mixed
            out[3] += r;
        }
    }
    (out, resolved)
}

/// `sqrt(m_tot |x, y|^2 + J |mu|^2 + sum m |s|^2)`: the kinetic norm the
/// shares of [`content`] divide.
pub fn kinetic_norm(system: &System, phi: &DVector<C64>) -> f64 {
    let t = system.total_mass() * (phi[X].norm_sqr() + phi[Y].norm_sqr());
    let r = system.total_inertia() * phi[MU].norm_sqr();
    let a: f64 = system
        .absorbers
        .iter()
        .enumerate()
        .map(|(k, ab)| ab.mass * phi[S1 + k].norm_sqr())
        .sum();
    (t + r + a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::SystemBuilder;

    /// An eigenvector's scale is arbitrary: the census of the same modes
    /// with every shape scaled by `1e4` or `1e-4` is the same (each vector
    /// is brought to unit kinetic norm before its parts are measured).
    #[test]
    fn the_census_does_not_depend_on_the_eigenvectors_scale() {
        let system = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
            .group(4, 0.5, 0.3, 3.0, 0.0)
            .group(2, 0.4, 0.25, 5.0, 45.0)
            .build()
            .expect("valid");
        let modes = super::super::of(&system).expect("balanced");
        let counts = census(&system, &modes);
        for scale in [1e4, 1e-4] {
            let mut scaled = modes.clone();
            for m in &mut scaled.modes {
                m.shape *= C64::new(scale, 0.0);
            }
            assert_eq!(census(&system, &scaled), counts, "{scale}");
            assert!(resolved(&system, &scaled), "{scale}");
        }
    }

    /// A rotor part whose amplitude sits near the round-off bound (a tenth
    /// of it, or ten times) cannot be told from round-off: the census is
    /// not resolved there, and is again a thousandfold below or above.
    #[test]
    fn a_rotor_part_at_the_round_off_bound_is_not_resolved() {
        let system = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
            .group(4, 0.5, 0.3, 3.0, 0.0)
            .build()
            .expect("valid");
        let mut modes = super::super::of(&system).expect("balanced");
        assert!(resolved(&system, &modes));
        let n = system.dof();
        let bound = |modes: &super::super::Modes, i: usize| {
            absent_amplitude(n, modes.separation(modes.modes[i].cluster))
        };
        let i = (0..modes.modes.len())
            .find(|&i| {
                let m = &modes.modes[i];
                modes.clusters[m.cluster].len() == 1
                    && kind(content(&system, &m.shape), bound(&modes, i)) == Kind::Rotational
            })
            .expect("an isolated rotational mode");
        // a translation of amplitude `factor` times the bound at unit
        // kinetic norm
        let plant = |modes: &mut super::super::Modes, factor: f64| {
            let c = kinetic_norm(&system, &modes.modes[i].shape);
            let x = factor * bound(modes, i) * c / system.total_mass().sqrt();
            modes.modes[i].shape[X] = C64::new(x, 0.0);
            modes.modes[i].shape[Y] = C64::new(0.0, 0.0);
        };
        // on both sides of the bound, inside the band of a hundredfold
        for factor in [0.1, 10.0] {
            plant(&mut modes, factor);
            assert!(!resolved(&system, &modes), "{factor}");
        }
        for factor in [1e-3, 1e3] {
            plant(&mut modes, factor);
            assert!(resolved(&system, &modes), "{factor}");
        }
    }
}
