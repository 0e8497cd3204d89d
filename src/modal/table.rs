//! The modes of a user's layout as `cpva modes` lists them, and its
//! Campbell diagram: the mode frequencies against the rotor speed, each
//! with its type. Computed here; written by `report::modes`.

use super::classify::{Kind, census};
use super::excite::{Surveyed, survey};
use super::{ModalError, Modes};
use crate::numeric::Tolerance;
use crate::system::System;

/// The most speeds a Campbell diagram takes (each costs one modal solve).
pub const MAX_SPEEDS: usize = 10_000;

/// The modes of a layout at its own speed, listed.
#[derive(Clone, Debug)]
pub struct Table {
    /// The speed `Omega`.
    pub omega: f64,
    /// The modes with `Im lambda >= 0` (each stands for itself and its
    /// conjugate), by frequency.
    pub modes: Vec<Listed>,
    /// How many modes of each kind, conjugates counted, in the order of
    /// [`Kind::ALL`] (counted as subspaces inside clusters,
    /// [`census`]); the rigid-body rotation (a double zero) is not among
    /// them.
    pub counts: [usize; 4],
    /// Whether the census is resolved ([`super::classify::resolved`]).
    pub resolved: bool,
    /// Whether these are the damped model's modes ([`damped`]).
    pub damped: bool,
    /// The relative equilibrium the modes are about (an unbalanced
    /// layout, [`super::about_equilibrium`]); `None` for `q = 0`.
    pub equilibrium: Option<Vec<f64>>,
}

/// One listed mode.
#[derive(Clone, Debug)]
pub struct Listed {
    /// The survey: eigenvalue, kind, content, forcing, reaction.
    pub mode: Surveyed,
    /// The eigenvector over `q = (x, y, mu, s_1, ...)`, unit length.
    pub shape: nalgebra::DVector<super::C64>,
    /// How many eigenvalues share its cluster.
    pub cluster_size: usize,
    /// `Re lambda` where it exceeds the round-off of the eigenvalue, else
    /// zero: for the undamped model nonzero means the layout flutters (or
    /// diverges; both members of the quartet are listed with their real
    /// parts), for the damped model ([`damped`]) it is negative for a mode
    /// that decays.
    pub growth: f64,
}

impl Listed {
    /// `|Im lambda|` in rad/s.
    pub fn frequency(&self) -> f64 {
        self.mode.lambda.im.abs()
    }
}

/// The round-off of an eigenvalue of a cluster with this separation, for
/// a layout of `n` coordinates whose largest eigenvalue has modulus
/// `largest` (the rule of [`super::classify::absent_amplitude`], on the
/// spectrum's scale).
fn eigenvalue_roundoff(n: usize, separation: f64, largest: f64) -> f64 {
    Tolerance::roundoff(n).bound(separation * largest)
}

/// The listed modes of a layout at its own speed.
pub fn table(system: &System) -> Result<Table, ModalError> {
    table_reporting(system, &mut |_| {})
}

/// [`table`], telling `progress` each stage of a dense solve as it starts.
pub fn table_reporting(
    system: &System,
    progress: &mut dyn FnMut(super::Stage),
) -> Result<Table, ModalError> {
    let modes = super::solve_reporting(system, progress)?;
    Ok(list(system, &modes))
}

/// The listed modes of the damped model at the layout's own speed (beyond
/// the paper, [`super::damped`]): `growth` is then the (negative) decay
/// rate of each stable mode.
pub fn damped(system: &System) -> Result<Table, ModalError> {
    damped_reporting(system, &mut |_| {})
}

/// [`damped`], telling `progress` each stage as it starts.
pub fn damped_reporting(
    system: &System,
    progress: &mut dyn FnMut(super::Stage),
) -> Result<Table, ModalError> {
    let modes = super::damped_reporting(system, progress)?;
    Ok(Table {
        damped: true,
        ..list(system, &modes)
    })
}

fn list(system: &System, modes: &Modes) -> Table {
    let largest = modes
        .modes
        .iter()
        .map(|m| m.lambda.norm())
        .fold(0.0, f64::max);
    let surveyed = survey(system, modes);
    let mut listed: Vec<Listed> = surveyed
        .into_iter()
        .zip(&modes.modes)
        .filter(|(m, _)| m.lambda.im >= 0.0)
        .map(|(m, mode)| {
            let noise = eigenvalue_roundoff(system.dof(), modes.separation(m.cluster), largest);
            Listed {
                growth: if m.lambda.re.abs() > noise {
                    m.lambda.re
                } else {
                    0.0
                },
                cluster_size: modes.clusters[m.cluster].len(),
                shape: mode.shape.clone(),
                mode: m,
            }
        })
        .collect();
    listed.sort_by(|a, b| a.frequency().total_cmp(&b.frequency()));
    Table {
        omega: modes.omega,
        modes: listed,
        counts: census(system, modes),
        resolved: super::classify::resolved(system, modes),
        damped: false,
        equilibrium: modes.equilibrium.clone(),
    }
}

/// A Campbell diagram: per speed, the frequencies and kinds of the modes
/// with `Im lambda >= 0`.
#[derive(Clone, Debug)]
pub struct Campbell {
    /// The speeds, rad/s.
    pub speeds: Vec<f64>,
    /// Per speed: `(frequency in rad/s, kind)` of each listed mode, or why
    /// the modes could not be computed at that speed.
    pub modes: Vec<Result<Vec<(f64, Kind)>, String>>,
    /// The groups' tuning orders (the lines `n_g Omega`).
    pub orders: Vec<f64>,
    /// The orders at which the substructure loads force the rotor (force
    /// or torque above the round-off of their sums; none without
    /// substructures).
    pub excitation: Vec<f64>,
    /// The number of substructures N (none without substructures).
    pub blades: Option<u32>,
    /// The system file's operating speed, rad/s.
    pub operating: f64,
}

/// The Campbell diagram of a layout over `points` evenly spaced speeds
/// from `from` to `to` (rad/s, both positive: at rest the absorbers have
/// no restoring force and their modes sit at zero).
pub fn campbell(
    system: &System,
    (from, to): (f64, f64),
    points: usize,
    progress: &mut dyn FnMut(usize),
) -> Result<Campbell, String> {
    for (name, v) in [("from", from), ("to", to)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!(
                "--speeds: the {name} speed must be a positive number of rad/s (at rest the absorbers have no restoring force), got {v}"
            ));
        }
    }
    if from >= to {
        return Err(format!(
            "--speeds {from}..{to}: the first speed must be below the last"
        ));
    }
    if !(2..=MAX_SPEEDS).contains(&points) {
        return Err(format!(
            "--points: between 2 and {MAX_SPEEDS}, got {points}"
        ));
    }
    let speeds: Vec<f64> = (0..points)
        .map(|k| from + (to - from) * k as f64 / (points - 1) as f64)
        .collect();
    let mut modes = Vec::with_capacity(points);
    for (k, &speed) in speeds.iter().enumerate() {
        let mut at = system.clone();
        at.rotor.speed = speed;
        modes.push(
            super::solve(&at)
                .map(|m| {
                    let mut listed: Vec<(f64, Kind)> = m
                        .modes
                        .iter()
                        .zip(m.kinds(&at))
                        .filter(|(mode, _)| mode.lambda.im >= 0.0)
                        .map(|(mode, kind)| (mode.lambda.im, kind))
                        .collect();
                    listed.sort_by(|a, b| a.0.total_cmp(&b.0));
                    listed
                })
                .map_err(|e| e.to_string()),
        );
        progress(k + 1);
    }
    let orders = system
        .groups()
        .iter()
        .map(|g| system.absorbers[g[0]].order())
        .collect();
    let (excitation, blades) = match &system.substructures {
        Some(s) => {
            let loads = s.net_loads(0.0)?;
            let floor = s.roundoff(&loads);
            let forced = (1..=loads.fx.max_order())
                .filter(|&n| {
                    loads.fx.amplitude(n) + loads.fy.amplitude(n) + loads.torque.amplitude(n)
                        > floor
                })
                .map(|n| n as f64)
                .collect();
            (forced, Some(s.n))
        }
        None => (Vec::new(), None),
    };
    Ok(Campbell {
        speeds,
        modes,
        orders,
        excitation,
        blades,
        operating: system.rotor.speed,
    })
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
    fn the_table_lists_half_the_modes_and_counts_all() {
        let system = layout();
        let t = table(&system).unwrap();
        // 2n - 2 modes, half listed
        assert_eq!(t.modes.len(), system.dof() - 1);
        assert_eq!(t.counts.iter().sum::<usize>(), 2 * system.dof() - 2);
        // two groups of three or more: 2 rotational, 2 (2 + 2 + 2)
        // translational, 2 (1 + 0) absorber modes
        assert_eq!(t.counts, [4, 12, 2, 0]);
        assert!(
            t.modes
                .windows(2)
                .all(|w| w[0].frequency() <= w[1].frequency())
        );
    }

    #[test]
    fn campbell_refuses_a_speed_at_rest_and_a_reversed_range() {
        let system = layout();
        let mut none = |_| {};
        assert!(campbell(&system, (0.0, 10.0), 5, &mut none).is_err());
        assert!(campbell(&system, (10.0, 5.0), 5, &mut none).is_err());
        assert!(campbell(&system, (1.0, 5.0), 1, &mut none).is_err());
        let c = campbell(&system, (1.0, 5.0), 3, &mut none).unwrap();
        assert_eq!(c.speeds, vec![1.0, 3.0, 5.0]);
        assert_eq!(c.orders.len(), 2);
        // an absorber mode of the group of four follows 4 Omega
        for (speed, modes) in c.speeds.iter().zip(&c.modes) {
            let modes = modes.as_ref().unwrap();
            assert!(
                modes
                    .iter()
                    .any(|(w, k)| *k == Kind::Absorber && (w / speed - 4.0).abs() < 1e-9),
                "{modes:?}"
            );
        }
    }
}
