//! Which loads reach which modes, and what the absorbers push on the rotor
//! with in each: the measures behind the §3 sentences on modal excitation.
//!
//! **Modal forcing.** Eq. (13) drives mode `i` by `conj(phi_i)^T F`. With
//! the shape scaled to unit kinetic norm (`sqrt(m_tot |x, y|^2 + J |mu|^2 +
//! sum m |s|^2) = 1`) and each load scaled by the square root of the
//! inertia it acts on, the forcing is a dimensionless number of modulus at
//! most one (Cauchy-Schwarz): the fraction of the mode that the load can
//! reach. [`forcing`] gives it for four unit loads: the two circular
//! in-plane forces `F_x = tau i F_y` (`tau = +1, -1`, the relation the
//! mode shapes' `x = sigma i y` is written in), the in-plane force along a
//! line (`F_x = F_y`, in phase), and the torque.
//!
//! **The absorbers' reaction.** The rotor rows of Eq. (8) split into the
//! rotor body's own terms (its mass, inertia and bearing, with the
//! rotating frame's terms of its own mass) and the absorbers' terms (their
//! masses' share of the rotor rows and their coupling columns). In a mode
//! the absorbers push on the rotor with minus their terms applied to the
//! mode: [`reaction`] assembles them from [`crate::system::linear::entries`]
//! (the full layout's entries less those of the rotor alone), never from
//! the rotor body's equation. It reports them for the mode at unit kinetic
//! norm, each over the inertia force that norm carries at the mode's
//! frequency, `(|lambda|^2 + Omega^2) sqrt(m_tot)` for the force and
//! `(|lambda|^2 + Omega^2) sqrt(J)` for the torque: dimensionless, and of
//! the round-off of the shape where the absorbers' push cancels. (Over the
//! sum of the terms' moduli instead, a heavy rotor's round-off rotation
//! would be amplified by the rotor's inertia against the absorbers'.)

use super::C64;
use super::classify::kinetic_norm;
use crate::system::System;
use crate::system::linear::{MU, Part, X, Y, entries, entries_at};
use nalgebra::{DMatrix, DVector};

/// The modal forcing of a unit-kinetic shape by four unit loads:
/// `[F_x = i F_y, F_x = -i F_y, F_x = F_y, T]` (moduli).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Forcing {
    /// By the circular in-plane force with `F_x = i F_y` (`tau = +1`).
    pub plus: f64,
    /// By the circular in-plane force with `F_x = -i F_y` (`tau = -1`).
    pub minus: f64,
    /// By the in-plane force along the line `F_x = F_y` (in phase).
    pub line: f64,
    /// By the torque.
    pub torque: f64,
}

impl Forcing {
    /// The forcing by the circular force with `F_x = tau i F_y`.
    pub fn circular(&self, tau: f64) -> f64 {
        if tau > 0.0 { self.plus } else { self.minus }
    }

    /// The larger of the in-plane forcings (either circular sense).
    pub fn in_plane(&self) -> f64 {
        self.plus.max(self.minus)
    }
}

/// The modal forcing `conj(phi)^T F` of the shape scaled to unit kinetic
/// norm, for the four unit loads of [`Forcing`].
pub fn forcing(system: &System, phi: &DVector<C64>) -> Forcing {
    let c = kinetic_norm(system, phi).max(f64::MIN_POSITIVE);
    let (x, y, mu) = (phi[X].conj() / c, phi[Y].conj() / c, phi[MU].conj() / c);
    let m = system.total_mass().sqrt();
    let half = std::f64::consts::FRAC_1_SQRT_2;
    let i = C64::new(0.0, 1.0);
    let planar = |fx: C64, fy: C64| ((x * fx + y * fy) * m * half).norm();
    Forcing {
        plus: planar(i, C64::new(1.0, 0.0)),
        minus: planar(-i, C64::new(1.0, 0.0)),
        line: planar(C64::new(1.0, 0.0), C64::new(1.0, 0.0)),
        torque: (mu * system.total_inertia().sqrt()).norm(),
    }
}

/// The net force and torque the absorbers exert on the rotor in a mode of
/// unit kinetic norm, each over the inertia force of that norm at the
/// mode's frequency (see the module header): `0` when the absorbers' push
/// cancels.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Reaction {
    /// `|(F_x, F_y)| / ((|lambda|^2 + Omega^2) sqrt(m_tot))`.
    pub force: f64,
    /// `|T| / ((|lambda|^2 + Omega^2) sqrt(J))`.
    pub torque: f64,
}

/// The rotor rows of `lambda^2 M + lambda Omega G + K_b - Omega^2 K_Omega`
/// as `entries` gives them about `q = 0`, or `entries_at` about `q0`
/// (undamped: `D` and `H` left out).
fn rotor_rows(system: &System, q0: Option<&[f64]>, lambda: C64) -> DMatrix<C64> {
    let n = system.dof();
    let omega = system.rotor.speed;
    let mut z = DMatrix::zeros(3, n);
    let mut add = |part: Part, row: usize, col: usize, v: f64| {
        if row > MU {
            return;
        }
        let factor = match part {
            Part::M => lambda * lambda,
            Part::G => lambda * omega,
            Part::K_b => C64::new(1.0, 0.0),
            Part::K_Omega => C64::new(-omega * omega, 0.0),
            Part::D | Part::H => return,
        };
        z[(row, col)] += factor * v;
    };
    match q0 {
        Some(q) => entries_at(system, q, &mut add),
        None => entries(system, &mut add),
    }
    z
}

/// The absorbers' net force and torque on the rotor in the mode `(lambda,
/// phi)`: minus the absorbers' terms of the rotor rows applied to `phi`.
pub fn reaction(system: &System, lambda: C64, phi: &DVector<C64>) -> Reaction {
    reaction_at(system, None, lambda, phi)
}

/// [`reaction`] for a mode about the relative equilibrium `q0` of an
/// unbalanced layout (`None`: about `q = 0`), from the rows linearized
/// there.
pub fn reaction_at(
    system: &System,
    q0: Option<&[f64]>,
    lambda: C64,
    phi: &DVector<C64>,
) -> Reaction {
    let mut absorbers = rotor_rows(system, q0, lambda);
    let alone = System {
        absorbers: Vec::new(),
        substructures: None,
        ..system.clone()
    };
    let body = rotor_rows(&alone, q0.map(|q| &q[..3]), lambda);
    for r in 0..3 {
        for c in 0..3 {
            absorbers[(r, c)] -= body[(r, c)];
        }
    }
    let c = kinetic_norm(system, phi).max(f64::MIN_POSITIVE);
    let row = |r: usize| -> C64 {
        (0..phi.len())
            .map(|k| -absorbers[(r, k)] * phi[k] / c)
            .sum()
    };
    let (fx, fy, t) = (row(X), row(Y), row(MU));
    let frequency = (lambda.norm_sqr() + system.rotor.speed.powi(2)).max(f64::MIN_POSITIVE);
    Reaction {
        force: (fx.norm_sqr() + fy.norm_sqr()).sqrt() / (frequency * system.total_mass().sqrt()),
        torque: t.norm() / (frequency * system.total_inertia().sqrt()),
    }
}

/// The whirl sign `sigma` for which `x = sigma i y` fits the shape best
/// (`|x - sigma i y| <= |x + sigma i y|`): `+1` or `-1`.
pub fn whirl_sign(phi: &DVector<C64>) -> f64 {
    let i = C64::new(0.0, 1.0);
    if (phi[X] - i * phi[Y]).norm() <= (phi[X] + i * phi[Y]).norm() {
        1.0
    } else {
        -1.0
    }
}

/// One mode, surveyed: what it is and what reaches it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Surveyed {
    /// The eigenvalue.
    pub lambda: C64,
    /// The kind ([`super::Modes::kinds`]).
    pub kind: super::classify::Kind,
    /// The shares of its kinetic norm.
    pub content: super::classify::Content,
    /// The whirl sign of its translation ([`whirl_sign`]).
    pub sigma: f64,
    /// Whether its eigenvalue is alone in its cluster (a mode of a cluster
    /// is one vector of a subspace, its basis arbitrary).
    pub isolated: bool,
    /// Its cluster ([`super::Modes::clusters`]).
    pub cluster: usize,
    /// The modal forcing by the unit loads.
    pub forcing: Forcing,
    /// The absorbers' net force and torque on the rotor.
    pub reaction: Reaction,
    /// The round-off of the shape's parts ([`super::classify::absent_amplitude`]
    /// at its cluster's separation).
    pub absent: f64,
}

/// Every mode of a layout, surveyed.
pub fn survey(system: &System, modes: &super::Modes) -> Vec<Surveyed> {
    let kinds = modes.kinds(system);
    modes
        .modes
        .iter()
        .zip(kinds)
        .map(|(m, kind)| Surveyed {
            lambda: m.lambda,
            kind,
            content: super::classify::content(system, &m.shape),
            sigma: whirl_sign(&m.shape),
            isolated: modes.clusters[m.cluster].len() == 1,
            cluster: m.cluster,
            forcing: forcing(system, &m.shape),
            reaction: reaction_at(system, modes.equilibrium.as_deref(), m.lambda, &m.shape),
            absent: super::classify::absent_amplitude(system.dof(), modes.separation(m.cluster)),
        })
        .collect()
}

/// The order of [`crate::response::probe::Probe`]: the midpoint of the widest gap between
/// consecutive mode frequencies, in orders of `Omega`.
pub fn order_between_modes(modes: &super::Modes) -> f64 {
    let mut w: Vec<f64> = modes
        .modes
        .iter()
        .filter(|m| m.lambda.im > 0.0)
        .map(|m| m.lambda.im / modes.omega)
        .collect();
    w.sort_by(f64::total_cmp);
    let mut best = (0.0, w.first().map_or(1.0, |f| f / 2.0));
    for pair in w.windows(2) {
        let gap = pair[1] - pair[0];
        if gap > best.0 {
            best = (gap, (pair[0] + pair[1]) / 2.0);
        }
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::SystemBuilder;

    fn layout() -> System {
        SystemBuilder::new(2.0, 0.5, 400.0, 3.0)
            .group(4, 0.05, 0.3, 4.0, 10.0)
            .group(3, 0.03, 0.25, 3.0, 0.0)
            .build()
            .unwrap()
    }

    #[test]
    fn forcing_of_a_pure_translation_follows_its_whirl() {
        let system = layout();
        let n = system.dof();
        // x = i y: driven by F_x = i F_y, not by F_x = -i F_y
        let mut phi = DVector::zeros(n);
        phi[X] = C64::new(0.0, 1.0);
        phi[Y] = C64::new(1.0, 0.0);
        let f = forcing(&system, &phi);
        assert!(f.minus < 1e-15, "{f:?}");
        assert!((f.plus - 1.0).abs() < 1e-12, "{f:?}");
        assert!(f.torque == 0.0 && f.line > 0.5);
    }

    #[test]
    fn the_absorbers_masses_push_back_on_a_moving_rotor() {
        let system = layout();
        let mut phi = DVector::zeros(system.dof());
        phi[X] = C64::new(1.0, 0.0);
        phi[MU] = C64::new(0.0, 1.0);
        // the rotor moves, the absorbers do not: their masses still follow
        // the rotor, so they push back on it
        let r = reaction(&system, C64::new(0.0, 7.0), &phi);
        assert!(r.force > 1e-2 && r.torque > 1e-2, "{r:?}");
    }
}
