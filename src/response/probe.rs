//! What the modal sentences of §3.1 imply for the forced response,
//! measured on the steady response alone (which knows nothing of the
//! modes): the share of rotation under an in-plane force, of translation
//! under a torque, and the whirl of the response to a circular force.

use super::{Harmonic, Plant};
use crate::system::System;
use num_complex::Complex64 as C64;

/// The steady response of the forced model (the direct solve of Eq. (8),
/// [`super::Plant`], which knows nothing of the modes) to unit
/// loads at one order between the modes: what the modal sentences imply
/// for the response, measured without the modes.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Probe {
    /// The order: the midpoint of the widest gap between consecutive mode
    /// frequencies `|Im lambda| / Omega` (well conditioned there).
    pub order: f64,
    /// The rotation's share of the rotor response to a unit `F_x`, and to a
    /// unit `F_y` (the larger): `sqrt(J) |mu| / (sqrt(m_tot) |x, y| +
    /// sqrt(J) |mu|)`.
    pub in_plane_rotation: f64,
    /// The translation's share of the rotor response to a unit torque.
    pub torque_translation: f64,
    /// The whirl defect `|x - tau i y| / (|x| + |y|)` of the response to the
    /// circular force `F_x = tau i F_y`, for `tau = +1` and `tau = -1`.
    pub whirl_defect: [f64; 2],
}

/// The [`Probe`] of a layout at `order` (the modes choose it:
/// [`crate::modal::excite::order_between_modes`]).
pub fn probe(system: &System, order: f64) -> Result<Probe, String> {
    let plant = Plant::of(system).map_err(|e| e.to_string())?;
    let (m, j) = (system.total_mass().sqrt(), system.total_inertia().sqrt());
    let solve = |fx: C64, fy: C64, torque: C64| {
        plant
            .steady(&Harmonic {
                order,
                fx,
                fy,
                torque,
            })
            .map(|s| s.rotor)
            .map_err(|e| e.to_string())
    };
    let parts = |r: &[C64; 3]| {
        let t = m * (r[0].norm_sqr() + r[1].norm_sqr()).sqrt();
        let u = j * r[2].norm();
        (t, u, (t + u).max(f64::MIN_POSITIVE))
    };
    let (one, zero, i) = (C64::new(1.0, 0.0), C64::new(0.0, 0.0), C64::new(0.0, 1.0));
    let mut in_plane_rotation: f64 = 0.0;
    for (fx, fy) in [(one, zero), (zero, one)] {
        let (_, u, total) = parts(&solve(fx, fy, zero)?);
        in_plane_rotation = in_plane_rotation.max(u / total);
    }
    let (t, _, total) = parts(&solve(zero, zero, one)?);
    let mut whirl_defect = [0.0; 2];
    for (k, tau) in [1.0, -1.0].into_iter().enumerate() {
        let r = solve(i * tau, one, zero)?;
        whirl_defect[k] =
            (r[0] - i * tau * r[1]).norm() / (r[0].norm() + r[1].norm()).max(f64::MIN_POSITIVE);
    }
    Ok(Probe {
        order,
        in_plane_rotation,
        torque_translation: t / total,
        whirl_defect,
    })
}
