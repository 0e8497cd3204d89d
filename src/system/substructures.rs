//! N identical substructures spaced evenly around the rotor (§2).
//!
//! Substructure `k` sits at `psi_k = 2 pi (k - 1) / N` from `e1` and exerts
//! a radial reaction `R_1k` (outward positive) and a tangential reaction
//! `R_2k` on the rotor at radius `L`. `R_2k` is positive **against** the
//! rotation: the virtual work of the substructure forces in a rotation
//! `delta mu` of the rotor is `-L sum_k R_2k delta mu`, which is the torque
//! of Eq. (6). Identical substructures carry one load history shifted by
//! their angle: `R_k(t) = f(Omega t + psi_k)` with `f` the Fourier series of
//! Eq. (2), whose coefficients do not depend on `k`.
//!
//! A real rotor's substructures are not all alike: one blade carries more
//! load, lags its neighbours or sits a little off its place. A
//! [`Deviation`] per substructure says how (the rest stay ideal), and every
//! load computed here (the direct sums, the time histories the simulation
//! drives with) honours it: substructure `k` then sits at
//! `alpha_k = psi_k + offset_k`, sees the azimuth
//! `Omega t + psi_k + offset_k - lag_k`, and carries `amplitude_k` times the
//! loads of Eq. (2) ([`Substructures::pose`]).

use crate::numeric::{AngleTable, Spectrum};
use nalgebra::{Rotation2, Vector2};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The substructures and their Fourier coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Substructures {
    /// Number of substructures `N`.
    pub n: u32,
    /// Radius `L` at which their forces act.
    pub radius: f64,
    /// `P_0 ..= P_I`: cosine coefficients of the radial reaction.
    pub p: Vec<f64>,
    /// `Q_0 ..= Q_I` with `Q_0 = 0`: sine coefficients of the radial reaction.
    pub q: Vec<f64>,
    /// `S_0 ..= S_I`: cosine coefficients of the tangential reaction.
    pub s: Vec<f64>,
    /// `T_0 ..= T_I` with `T_0 = 0`: sine coefficients of the tangential
    /// reaction.
    pub t: Vec<f64>,
    /// The substructures that depart from the ideal, at most one entry per
    /// substructure (none: all identical and evenly spaced, the paper's
    /// rotor). In a system file, `[[substructures.deviations]]` tables.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub deviations: Vec<Deviation>,
}

/// How one substructure departs from the paper's ideal: its loads scaled,
/// its load history delayed, or its place moved. Fields left out keep
/// their ideal value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Deviation {
    /// Which substructure, `1..=N` (substructure `k` sits at `psi_k`).
    pub k: u32,
    /// Its loads are this many times those of Eq. (2) (1 when left out; a
    /// blade 3 % more heavily loaded has 1.03).
    #[serde(default = "unit")]
    pub amplitude: f64,
    /// Its load history lags the ideal one by this rotor angle, in degrees
    /// (0 when left out): it sees the azimuth `Omega t + psi_k - lag`.
    #[serde(default)]
    pub lag_deg: f64,
    /// It sits this far forward of its even place `psi_k`, in degrees (0
    /// when left out), less than half a spacing `180 / N`; its loads turn
    /// with it (it sees the azimuth `Omega t + psi_k + offset`).
    #[serde(default)]
    pub offset_deg: f64,
}

fn unit() -> f64 {
    1.0
}

/// The largest factor a deviation may put on a blade's loads: past it the
/// blade is no longer one of the rotor's, and the loads leave the range in
/// which the file check keeps every answer finite.
pub const MAX_AMPLITUDE: f64 = 1e3;

/// Where substructure `k` acts and what it sees ([`Substructures::pose`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Its angle from `e1`, `alpha_k = psi_k + offset_k` (rad).
    pub place: f64,
    /// The azimuth its load history sees at `Omega t = 0`,
    /// `psi_k + offset_k - lag_k` (rad): it sees `Omega t + azimuth`.
    pub azimuth: f64,
    /// The factor on its loads.
    pub amplitude: f64,
}

/// What is wrong with a substructure description.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// `N = 0`.
    #[error("substructures.n: the number of substructures must be at least 1, got 0")]
    NoSubstructures,
    /// The four coefficient lists differ in length, or are empty.
    #[error(
        "substructures.{field}: expected {expected} coefficients (orders 0..=I, like p), got {got}"
    )]
    Length {
        /// Which list.
        field: &'static str,
        /// Length of `p`.
        expected: usize,
        /// Its length.
        got: usize,
    },
    /// A value is NaN or infinite.
    #[error("substructures.{field}[{index}]: must be finite, got {value}")]
    NotFinite {
        /// Which list.
        field: &'static str,
        /// Position in it.
        index: usize,
        /// The value.
        value: f64,
    },
    /// `Q_0` or `T_0` is not zero (Eq. (2) has no sine at order 0).
    #[error(
        "substructures.{field}[0]: Eq. (2) has no sine term at order 0, so it must be 0, got {value}"
    )]
    SineAtOrderZero {
        /// `q` or `t`.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// `L <= 0`.
    #[error("substructures.radius: must be positive and finite, got {0}")]
    Radius(f64),
    /// A deviation breaks a rule (which substructure, a factor or angle out
    /// of range, two entries for one substructure).
    #[error("substructures.deviations[{index}].{field}: {rule}")]
    Deviation {
        /// Position in the list.
        index: usize,
        /// Which field.
        field: &'static str,
        /// The rule and the value.
        rule: String,
    },
}

/// Loads of all substructures on the rotor, sampled over one revolution and
/// projected onto harmonic orders, in the rotor-fixed basis.
#[derive(Clone, Debug, PartialEq)]
pub struct NetLoads {
    /// Net force along `e1`.
    pub fx: Spectrum,
    /// Net force along `e2`.
    pub fy: Spectrum,
    /// Net torque about the rotor centre, counter-clockwise positive.
    pub torque: Spectrum,
    /// Magnitude of the force computation: `N sum_i (|P_i|+|Q_i|+|S_i|+|T_i|)`,
    /// times the largest amplitude factor of a deviation where it exceeds 1.
    pub force_scale: f64,
    /// Number of samples per revolution used.
    pub samples: usize,
}

impl Substructures {
    /// Check the description; every error names the field and the rule.
    pub fn validate(&self) -> Result<(), LoadError> {
        if self.n == 0 {
            return Err(LoadError::NoSubstructures);
        }
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return Err(LoadError::Radius(self.radius));
        }
        let expected = self.p.len();
        for (field, list) in self.lists() {
            if list.len() != expected || list.is_empty() {
                return Err(LoadError::Length {
                    field,
                    expected: expected.max(1),
                    got: list.len(),
                });
            }
            if let Some((index, &value)) = list.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(LoadError::NotFinite {
                    field,
                    index,
                    value,
                });
            }
        }
        for (field, list) in [("q", &self.q), ("t", &self.t)] {
            if list[0] != 0.0 {
                return Err(LoadError::SineAtOrderZero {
                    field,
                    value: list[0],
                });
            }
        }
        self.validate_deviations()
    }

    fn validate_deviations(&self) -> Result<(), LoadError> {
        let half_spacing = 180.0 / f64::from(self.n);
        for (index, d) in self.deviations.iter().enumerate() {
            let bad = |field, rule: String| Err(LoadError::Deviation { index, field, rule });
            if !(1..=self.n).contains(&d.k) {
                return bad(
                    "k",
                    format!("names substructure 1 to N = {}, got {}", self.n, d.k),
                );
            }
            if let Some(j) = self.deviations[..index].iter().position(|e| e.k == d.k) {
                return bad(
                    "k",
                    format!(
                        "substructure {} already has a deviation (entry {j}); give one entry per substructure",
                        d.k
                    ),
                );
            }
            if !(d.amplitude.is_finite() && (0.0..=MAX_AMPLITUDE).contains(&d.amplitude)) {
                return bad(
                    "amplitude",
                    format!(
                        "the factor on the loads must lie between 0 and {MAX_AMPLITUDE}, got {}",
                        super::layout::shown(d.amplitude)
                    ),
                );
            }
            if !(d.lag_deg.is_finite() && d.lag_deg.abs() <= 360.0) {
                return bad(
                    "lag_deg",
                    format!(
                        "must be finite, between -360 and 360 degrees, got {}",
                        super::layout::shown(d.lag_deg)
                    ),
                );
            }
            if !(d.offset_deg.is_finite() && d.offset_deg.abs() < half_spacing) {
                return bad(
                    "offset_deg",
                    format!(
                        "must be less than half a spacing (180 / N = {half_spacing} degrees) either way, so that the substructures keep their order, got {}",
                        super::layout::shown(d.offset_deg)
                    ),
                );
            }
        }
        Ok(())
    }

    /// Where substructure `k` (`1..=N`) acts, the azimuth it sees and the
    /// factor on its loads: `(psi_k, psi_k, 1)` for an ideal one.
    pub fn pose(&self, k: u32) -> Pose {
        let psi = self.psi(k);
        match self.deviations.iter().find(|d| d.k == k) {
            None => Pose {
                place: psi,
                azimuth: psi,
                amplitude: 1.0,
            },
            Some(d) => {
                let place = psi + d.offset_deg.to_radians();
                Pose {
                    place,
                    azimuth: place - d.lag_deg.to_radians(),
                    amplitude: d.amplitude,
                }
            }
        }
    }

    fn lists(&self) -> [(&'static str, &Vec<f64>); 4] {
        [
            ("p", &self.p),
            ("q", &self.q),
            ("s", &self.s),
            ("t", &self.t),
        ]
    }

    /// The harmonic truncation `I` (highest order in Eq. (2)).
    pub fn truncation(&self) -> usize {
        self.p.len().saturating_sub(1)
    }

    /// `(P_i, Q_i, S_i, T_i)`, zero for orders outside `0..=I` (so closed
    /// forms may name any order).
    pub fn coefficients(&self, i: i64) -> (f64, f64, f64, f64) {
        match usize::try_from(i) {
            Ok(i) if i <= self.truncation() => (self.p[i], self.q[i], self.s[i], self.t[i]),
            _ => (0.0, 0.0, 0.0, 0.0),
        }
    }

    /// The spacing angle `psi_k = 2 pi (k - 1) / N`, `k = 1..=N`.
    pub fn psi(&self, k: u32) -> f64 {
        TAU * f64::from(k - 1) / f64::from(self.n)
    }

    /// The common load history `f(phi) = (R_1, R_2)` of Eq. (2) at azimuth
    /// `phi` (substructure `k` sees `phi = Omega t + psi_k`).
    pub fn load(&self, phi: f64) -> (f64, f64) {
        let (mut r1, mut r2) = (self.p[0], self.s[0]);
        for i in 1..=self.truncation() {
            let (s, c) = ((i as f64) * phi).sin_cos();
            r1 += self.p[i] * c + self.q[i] * s;
            r2 += self.s[i] * c + self.t[i] * s;
        }
        (r1, r2)
    }

    /// `N sum_i (|P_i| + |Q_i| + |S_i| + |T_i|)`: the magnitude of a net
    /// force computation (its result may cancel to zero).
    pub fn force_scale(&self) -> f64 {
        let per: f64 = self
            .lists()
            .iter()
            .map(|(_, l)| l.iter().map(|v| v.abs()).sum::<f64>())
            .sum();
        f64::from(self.n) * per
    }

    /// The reaction of one substructure as a vector in the rotor-fixed basis
    /// `(e1, e2)`, from geometry: the local radial unit vector is `e1`
    /// rotated by `psi`; the tangential one is the direction in which the
    /// attachment point moves when the rotor turns forward (counter-
    /// clockwise), and `R_2` acts against it.
    pub fn reaction_vector(r1: f64, r2: f64, psi: f64) -> Vector2<f64> {
        let turn = Rotation2::new(psi);
        let e_radial = turn * Vector2::x();
        let e_forward = Rotation2::new(std::f64::consts::FRAC_PI_2) * e_radial;
        e_radial * r1 - e_forward * r2
    }

    /// Samples per revolution that resolve every order of the net loads
    /// (orders up to `I + 1`) without aliasing.
    pub fn samples_needed(&self) -> usize {
        2 * (self.truncation() + 1) + 3
    }

    /// The round-off bound of [`Substructures::net_loads`]' coefficients:
    /// one below it is zero as far as the computation can tell. Each sample
    /// sums `N` substructures of `I + 1` harmonics, then the projection sums
    /// the samples; the scale is the force scale times `1 + L` (forces and
    /// torques alike).
    pub fn roundoff(&self, loads: &NetLoads) -> f64 {
        let ops = loads.samples + (self.truncation() + 1) * 8;
        crate::numeric::Tolerance::roundoff(ops).bound(loads.force_scale * (1.0 + self.radius))
    }

    /// The net force and torque of all substructures, summed directly over
    /// `k` at `M` rotor angles `theta_0 + 2 pi m / M` and projected onto
    /// orders `0..=I+1`. Every angle `i (theta_m + psi_k)` is reduced in
    /// integers on the grid of `M N` points.
    ///
    /// Substructures with deviations are summed at their poses (the angles
    /// then off the grid, with floating-point sines and cosines).
    pub fn net_loads(&self, theta0: f64) -> Result<NetLoads, String> {
        if self.deviations.is_empty() {
            return self.net_loads_weighted(theta0, &vec![1.0; self.n as usize]);
        }
        self.validate().map_err(|e| e.to_string())?;
        let n = u64::from(self.n);
        let m = self.samples_needed();
        let table = AngleTable::new(m as u64 * n);
        let order = self.truncation();
        let poses: Vec<Pose> = (1..=self.n).map(|k| self.pose(k)).collect();
        let (mut fx, mut fy, mut tq) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        for sample in 0..m {
            let theta = theta0 + TAU * sample as f64 / m as f64;
            for pose in &poses {
                let (r1, r2) = self.load(theta + pose.azimuth);
                let force =
                    Self::reaction_vector(pose.amplitude * r1, pose.amplitude * r2, pose.place);
                let arm = Vector2::new(pose.place.cos(), pose.place.sin()) * self.radius;
                fx[sample] += force.x;
                fy[sample] += force.y;
                tq[sample] += arm.perp(&force);
            }
        }
        let force_scale =
            self.force_scale() * poses.iter().map(|p| p.amplitude).fold(1.0, f64::max);
        Ok(NetLoads {
            fx: Spectrum::project(&fx, theta0, order + 1, &table)?,
            fy: Spectrum::project(&fy, theta0, order + 1, &table)?,
            torque: Spectrum::project(&tq, theta0, order + 1, &table)?,
            force_scale,
            samples: m,
        })
    }

    /// [`Substructures::net_loads`] of a rotor whose substructures are not
    /// all alike in amplitude: substructure `k` carries `weights[k - 1]`
    /// times the common loads of Eq. (2) (one blade more heavily loaded
    /// than the others, `1 + delta`). The direct sum of Eq. (1), weighted;
    /// every weight finite, one per substructure.
    pub fn net_loads_weighted(&self, theta0: f64, weights: &[f64]) -> Result<NetLoads, String> {
        self.validate().map_err(|e| e.to_string())?;
        if weights.len() != self.n as usize {
            return Err(format!(
                "weights: {} given for N = {} substructures (one per substructure)",
                weights.len(),
                self.n
            ));
        }
        if let Some(k) = weights.iter().position(|w| !w.is_finite()) {
            return Err(format!(
                "weights[{k}] (substructure {}): must be a finite number, got {}",
                k + 1,
                weights[k]
            ));
        }
        let n = u64::from(self.n);
        let m = self.samples_needed() as u64;
        let table = AngleTable::new(m * n);
        let big = i128::from(m * n);
        let order = self.truncation();
        let harmonics: Vec<(f64, f64)> =
            (0..=order).map(|i| (i as f64 * theta0).sin_cos()).collect();
        let (mut fx, mut fy, mut tq) = (
            vec![0.0; m as usize],
            vec![0.0; m as usize],
            vec![0.0; m as usize],
        );
        for sample in 0..m {
            for k in 1..=self.n {
                let base = i128::from(sample * n + u64::from(k - 1) * m) % big;
                let (mut r1, mut r2) = (self.p[0], self.s[0]);
                let mut r = 0i128;
                for (i, &(si, ci)) in harmonics.iter().enumerate().skip(1) {
                    r = (r + base) % big;
                    let (cr, sr) = table.cos_sin(r);
                    let c = ci * cr - si * sr;
                    let s = si * cr + ci * sr;
                    r1 += self.p[i] * c + self.q[i] * s;
                    r2 += self.s[i] * c + self.t[i] * s;
                }
                let (cp, sp) = table.cos_sin(i128::from(u64::from(k - 1) * m));
                let psi = sp.atan2(cp);
                let w = weights[(k - 1) as usize];
                let force = Self::reaction_vector(w * r1, w * r2, psi);
                let arm = Vector2::new(cp, sp) * self.radius;
                let s = sample as usize;
                fx[s] += force.x;
                fy[s] += force.y;
                tq[s] += arm.perp(&force);
            }
        }
        Ok(NetLoads {
            fx: Spectrum::project(&fx, theta0, order + 1, &table)?,
            fy: Spectrum::project(&fy, theta0, order + 1, &table)?,
            torque: Spectrum::project(&tq, theta0, order + 1, &table)?,
            force_scale: self.force_scale(),
            samples: m as usize,
        })
    }
}
