//! The rotor-absorber system: a rigid rotor on an isotropic bearing,
//! turning at a mean speed, carrying point-mass absorbers on circular paths
//! (in groups of identical, evenly spaced absorbers, or one by one for
//! mistuned and unevenly spaced layouts), and optionally the substructures
//! of §2.
//!
//! A system is built in Rust with [`SystemBuilder`] or read from a TOML
//! file with [`System::from_toml`]; both end in [`SystemBuilder::build`],
//! which validates every field and names the field and the rule it breaks.

use super::Substructures;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use std::fmt;

/// The rigid rotor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rotor {
    /// Mass `m_r` (absorbers excluded), kg.
    pub mass: f64,
    /// Polar moment of inertia `J_r` (absorbers excluded), kg m^2.
    pub inertia: f64,
    /// Isotropic bearing stiffness `k_r`, N/m.
    pub bearing_stiffness: f64,
    /// Mean speed `Omega`, rad/s.
    pub speed: f64,
    /// Viscous damping of the bearing, N s/m, acting on the centre's
    /// velocity in the fixed frame (zero in the paper).
    #[serde(default)]
    pub bearing_damping: f64,
}

/// A group of `count` identical absorbers, evenly spaced, the first at
/// `offset_deg` from `e1`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Group {
    /// Number of absorbers `N_g`.
    pub count: u32,
    /// Mass of each, `m_g`, kg.
    pub mass: f64,
    /// Distance `l_g` from the rotor centre to each pivot, m.
    pub pivot_radius: f64,
    /// Radius `r_g` of each path, m (give this or `tuning_order`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path_radius: Option<f64>,
    /// Tuning order `n_g = sqrt(l_g / r_g)` (give this or `path_radius`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tuning_order: Option<f64>,
    /// Angle of the first pivot from `e1`, degrees.
    #[serde(default)]
    pub offset_deg: f64,
    /// Viscous damping of each absorber along its path, N s/m (zero in the
    /// paper).
    #[serde(default)]
    pub damping: f64,
}

impl Group {
    /// An undamped group of `count` absorbers of mass `mass` with pivots at
    /// `pivot_radius`, tuned to `order` (the path radius follows), the
    /// first at `offset_deg` from `e1`.
    pub fn tuned(count: u32, mass: f64, pivot_radius: f64, order: f64, offset_deg: f64) -> Group {
        Group {
            count,
            mass,
            pivot_radius,
            path_radius: None,
            tuning_order: Some(order),
            offset_deg,
            damping: 0.0,
        }
    }
}

/// One absorber placed by hand.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Single {
    /// Mass, kg.
    pub mass: f64,
    /// Distance from the rotor centre to the pivot, m.
    pub pivot_radius: f64,
    /// Path radius, m (or `tuning_order`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path_radius: Option<f64>,
    /// Tuning order (or `path_radius`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tuning_order: Option<f64>,
    /// Angle of the pivot from `e1`, degrees.
    pub angle_deg: f64,
    /// Viscous damping along the path, N s/m.
    #[serde(default)]
    pub damping: f64,
}

/// The whole description, as written in a system file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SystemSpec {
    /// The rotor.
    pub rotor: Rotor,
    /// Absorber groups.
    #[serde(default)]
    pub groups: Vec<Group>,
    /// Absorbers placed one by one.
    #[serde(default)]
    pub absorbers: Vec<Single>,
    /// The substructures and their loads, if the system is forced.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub substructures: Option<Substructures>,
}

/// One absorber of the validated system.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Absorber {
    /// Where it came from: `groups[1][2]` or `absorbers[0]`.
    pub origin: String,
    /// The index of its group in the file's `groups`, or `None` for a
    /// single absorber (`origin` says the same in words).
    #[serde(skip)]
    pub group: Option<usize>,
    /// Mass `m`.
    pub mass: f64,
    /// Pivot distance `l`.
    pub pivot_radius: f64,
    /// Path radius `r`.
    pub path_radius: f64,
    /// Pivot angle `beta` from `e1`, radians in `[0, 2 pi)`.
    pub angle: f64,
    /// Viscous damping along the path.
    pub damping: f64,
}

/// Two tuning orders closer than this, relative to the larger, are one
/// order: absorbers written or drawn at one order get orders `sqrt(l / r)`
/// that differ by the round-off of the square root and the quotient.
pub const SAME_ORDER: f64 = 1e-9;

/// Whether two tuning orders are one (see [`SAME_ORDER`]).
pub fn same_order(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME_ORDER * a.abs().max(b.abs())
}

impl Absorber {
    /// `l + r`: the distance of the mass from the centre at rest.
    pub fn arm(&self) -> f64 {
        self.pivot_radius + self.path_radius
    }

    /// Tuning order `sqrt(l / r)`.
    pub fn order(&self) -> f64 {
        (self.pivot_radius / self.path_radius).sqrt()
    }

    /// Retune to order `n` keeping the arm `rho = l + r`, so that a
    /// balanced layout stays balanced: `l = rho n^2 / (1 + n^2)`, `r = rho
    /// / (1 + n^2)`.
    pub fn retune_keeping_arm(&mut self, n: f64) {
        let rho = self.arm();
        self.pivot_radius = rho * n * n / (1.0 + n * n);
        self.path_radius = rho / (1.0 + n * n);
    }
}

/// A validated system: every absorber expanded, in the order of `q`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct System {
    /// The rotor.
    pub rotor: Rotor,
    /// The absorbers, groups first (in file order), then the single ones.
    pub absorbers: Vec<Absorber>,
    /// The substructures, if any.
    pub substructures: Option<Substructures>,
}

/// What is wrong with a system description: the field and the rule.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ModelError {
    /// A field breaks a rule.
    #[error("{field}: {rule}")]
    Field {
        /// The field, as a path into the file (`groups[0].mass`).
        field: String,
        /// The rule, with the offending value.
        rule: String,
    },
    /// The file is not valid TOML or does not have the expected shape.
    #[error("system file: {0}")]
    Syntax(String),
}

fn field(field: impl Into<String>, rule: impl Into<String>) -> ModelError {
    ModelError::Field {
        field: field.into(),
        rule: rule.into(),
    }
}

/// The most absorbers a system may have: the matrices of Eq. (8) are dense
/// (`(3 + n)^2` entries each), so 1000 absorbers take some 50 MB for all of
/// them and `cpva model` a few seconds; past it a description is refused.
pub const MAX_ABSORBERS: u64 = 1000;

/// The range of every positive physical value, in SI units: far wider than
/// any rotor (a milligram to a million tonnes, a micrometre to a
/// kilometre), narrow enough that the products in Eq. (8) stay finite.
pub const MAGNITUDE_RANGE: (f64, f64) = (1e-12, 1e12);

/// The range of a tuning order `n = sqrt(l / r)`: a path radius ten
/// thousand times the pivot distance, or a millionth of it, is no pendulum
/// that Eq. (8) describes (and at order 1e-3, a path a million times the
/// pivot distance, the solves lose the rotor's rigid rotation in
/// round-off).
pub const ORDER_RANGE: (f64, f64) = (1e-2, 1e3);

/// The range of a system file's speed over the bearing critical speed
/// `sqrt(k_r / m_tot)`: outside it the bearing's stiffness and the spin's
/// (`m_tot Omega^2`, the absorbers' `m l Omega^2 / r`) differ by more than
/// a million, and the mode census loses the smaller in round-off (at a
/// ten-thousandth of the critical speed it no longer resolves; at 1e-12
/// rad/s every order looks like a resonance).
pub const SPEED_RATIO_RANGE: (f64, f64) = (1e-3, 1e3);

/// The most substructures a system file may have (a bladed disk has tens
/// to hundreds).
pub const MAX_SUBSTRUCTURES: u32 = 1000;

/// The highest harmonic order `I` of the substructure loads in a system
/// file: the direct sums of `cpva model` cost `N (2 I + 5) I` terms.
pub const MAX_HARMONIC: usize = 200;

/// Two pivots closer than this angle (radians) and relative radius are
/// taken to be one place.
const SAME_PLACE: f64 = 1e-9;

/// A value as a reader would write it: `1e-200`, not two hundred zeros.
pub(crate) fn shown(v: f64) -> String {
    if v != 0.0 && v.is_finite() && (v.abs() < 1e-4 || v.abs() >= 1e16) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn positive(name: &str, v: f64) -> Result<(), ModelError> {
    if !v.is_finite() {
        return Err(field(name, format!("must be a finite number, got {v}")));
    }
    if v <= 0.0 {
        return Err(field(name, format!("must be positive, got {}", shown(v))));
    }
    let (lo, hi) = MAGNITUDE_RANGE;
    if !(lo..=hi).contains(&v) {
        return Err(field(
            name,
            format!(
                "must lie between {lo:e} and {hi:e} (SI units), got {}",
                shown(v)
            ),
        ));
    }
    Ok(())
}

fn non_negative(name: &str, v: f64) -> Result<(), ModelError> {
    if !v.is_finite() {
        return Err(field(name, format!("must be a finite number, got {v}")));
    }
    if v < 0.0 {
        return Err(field(
            name,
            format!("must not be negative, got {}", shown(v)),
        ));
    }
    if v > MAGNITUDE_RANGE.1 {
        return Err(field(
            name,
            format!(
                "must be at most {:e} (SI units), got {v}",
                MAGNITUDE_RANGE.1
            ),
        ));
    }
    Ok(())
}

/// The largest angle in degrees a file may give: far past any turn, and
/// small enough that reducing it to one turn keeps 1e-9 degree.
pub const MAX_ANGLE_DEG: f64 = 1e6;

fn angle(name: &str, v: f64) -> Result<(), ModelError> {
    finite(name, v)?;
    if v.abs() > MAX_ANGLE_DEG {
        return Err(field(
            name,
            format!(
                "must lie between -{MAX_ANGLE_DEG:e} and {MAX_ANGLE_DEG:e} degrees, got {}",
                shown(v)
            ),
        ));
    }
    Ok(())
}

fn order_in_range(name: &str, n: f64, derived: bool) -> Result<(), ModelError> {
    let (lo, hi) = ORDER_RANGE;
    if n.is_finite() && (lo..=hi).contains(&n) {
        return Ok(());
    }
    Err(field(
        name,
        if derived {
            format!(
                "gives the tuning order sqrt(pivot_radius / path_radius) = {n:e}, outside {lo:e} to {hi:e}"
            )
        } else {
            format!("must lie between {lo:e} and {hi:e}, got {}", shown(n))
        },
    ))
}

fn finite(name: &str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(field(name, format!("must be a finite number, got {v}")))
    }
}

/// `r` from exactly one of `path_radius` and `tuning_order`.
fn path_radius(
    at: &str,
    pivot_radius: f64,
    path_radius: Option<f64>,
    tuning_order: Option<f64>,
) -> Result<f64, ModelError> {
    match (path_radius, tuning_order) {
        (Some(_), Some(_)) => Err(field(
            at,
            "give either path_radius or tuning_order, not both (tuning_order = sqrt(pivot_radius / path_radius))",
        )),
        (None, None) => Err(field(at, "needs path_radius or tuning_order")),
        (Some(r), None) => {
            let name = format!("{at}.path_radius");
            positive(&name, r)?;
            order_in_range(&name, (pivot_radius / r).sqrt(), true)?;
            Ok(r)
        }
        (None, Some(n)) => {
            let name = format!("{at}.tuning_order");
            if !n.is_finite() || n <= 0.0 {
                return Err(field(
                    name,
                    format!("must be a positive finite number, got {}", shown(n)),
                ));
            }
            order_in_range(&name, n, false)?;
            Ok(pivot_radius / (n * n))
        }
    }
}

/// Two absorbers hanging at one place (the same angle and pivot distance,
/// within [`SAME_PLACE`]) are an error naming the later one; found by
/// sorting on the angle, so in `n log n`.
fn shared_pivot(absorbers: &[Absorber]) -> Result<(), ModelError> {
    let mut order: Vec<usize> = (0..absorbers.len()).collect();
    order.sort_by(|&i, &j| absorbers[i].angle.total_cmp(&absorbers[j].angle));
    let clash = |i: usize, j: usize| {
        let (a, b) = (&absorbers[i], &absorbers[j]);
        let d = (a.angle - b.angle).rem_euclid(TAU);
        let same_angle = d.min(TAU - d) < SAME_PLACE;
        let same_radius = (a.pivot_radius - b.pivot_radius).abs()
            <= SAME_PLACE * a.pivot_radius.max(b.pivot_radius);
        same_angle && same_radius
    };
    let n = order.len();
    let mut first: Option<(usize, usize)> = None;
    for s in 0..n {
        // the neighbours within the angle window, wrapping round 2 pi
        for step in 1..n {
            let t = (s + step) % n;
            let (i, j) = (order[s], order[t]);
            let gap = (absorbers[j].angle - absorbers[i].angle).rem_euclid(TAU);
            if gap >= SAME_PLACE && step > 0 {
                break;
            }
            if clash(i, j) {
                let pair = (i.max(j), i.min(j));
                if first.is_none_or(|f| pair < f) {
                    first = Some(pair);
                }
            }
        }
    }
    match first {
        None => Ok(()),
        Some((i, j)) => {
            let (a, b) = (&absorbers[i], &absorbers[j]);
            Err(field(
                a.origin.clone(),
                format!(
                    "shares its pivot with {} (angle {:.6} deg, pivot_radius {}): two absorbers cannot hang at the same place",
                    b.origin,
                    a.angle.to_degrees(),
                    a.pivot_radius
                ),
            ))
        }
    }
}

/// Builds a [`System`] in Rust.
#[derive(Clone, Debug, PartialEq)]
pub struct SystemBuilder {
    spec: SystemSpec,
}

impl SystemBuilder {
    /// A rotor without absorbers.
    pub fn new(mass: f64, inertia: f64, bearing_stiffness: f64, speed: f64) -> Self {
        SystemBuilder {
            spec: SystemSpec {
                rotor: Rotor {
                    mass,
                    inertia,
                    bearing_stiffness,
                    speed,
                    bearing_damping: 0.0,
                },
                groups: Vec::new(),
                absorbers: Vec::new(),
                substructures: None,
            },
        }
    }

    /// Add a group tuned to `order`.
    pub fn group(
        mut self,
        count: u32,
        mass: f64,
        pivot_radius: f64,
        order: f64,
        offset_deg: f64,
    ) -> Self {
        self.spec
            .groups
            .push(Group::tuned(count, mass, pivot_radius, order, offset_deg));
        self
    }

    /// Add one absorber with its own parameters.
    pub fn absorber(
        mut self,
        mass: f64,
        pivot_radius: f64,
        path_radius: f64,
        angle_deg: f64,
    ) -> Self {
        self.spec.absorbers.push(Single {
            mass,
            pivot_radius,
            path_radius: Some(path_radius),
            tuning_order: None,
            angle_deg,
            damping: 0.0,
        });
        self
    }

    /// Viscous damping: `bearing` on the rotor centre (fixed frame), and
    /// `absorbers` along every absorber's path added so far.
    pub fn damping(mut self, bearing: f64, absorbers: f64) -> Self {
        self.spec.rotor.bearing_damping = bearing;
        for g in &mut self.spec.groups {
            g.damping = absorbers;
        }
        for a in &mut self.spec.absorbers {
            a.damping = absorbers;
        }
        self
    }

    /// Attach substructures.
    pub fn substructures(mut self, s: Substructures) -> Self {
        self.spec.substructures = Some(s);
        self
    }

    /// The description so far.
    pub fn spec(&self) -> &SystemSpec {
        &self.spec
    }

    /// Validate and expand.
    pub fn build(self) -> Result<System, ModelError> {
        System::from_spec(self.spec)
    }
}

impl System {
    /// Read a system file (TOML). Unknown keys, missing fields and values
    /// of the wrong type are errors that name the key.
    /// A file's speed must lie within [`SPEED_RATIO_RANGE`] of the
    /// bearing critical speed (a built system may go further, at its own
    /// risk).
    pub fn from_toml(text: &str) -> Result<System, ModelError> {
        let spec: SystemSpec =
            toml::from_str(text).map_err(|e| ModelError::Syntax(e.to_string()))?;
        let system = System::from_spec(spec)?;
        let critical = (system.rotor.bearing_stiffness / system.total_mass()).sqrt();
        let (lo, hi) = SPEED_RATIO_RANGE;
        let ratio = system.rotor.speed / critical;
        if !(lo..=hi).contains(&ratio) {
            return Err(field(
                "rotor.speed",
                format!(
                    "must lie between {lo:e} and {hi:e} times the bearing critical speed sqrt(k_r / m_tot) = {critical:.6e} rad/s, that is {:.6e} to {:.6e} rad/s, got {} ({ratio:.3e} times it): beyond, the bearing's stiffness and the spin's differ by more than a million and the solves lose the smaller in round-off",
                    lo * critical,
                    hi * critical,
                    system.rotor.speed
                ),
            ));
        }
        Ok(system)
    }

    /// Validate a description and expand its groups.
    pub fn from_spec(spec: SystemSpec) -> Result<System, ModelError> {
        let r = &spec.rotor;
        positive("rotor.mass", r.mass)?;
        positive("rotor.inertia", r.inertia)?;
        positive("rotor.bearing_stiffness", r.bearing_stiffness)?;
        positive("rotor.speed", r.speed)?;
        non_negative("rotor.bearing_damping", r.bearing_damping)?;
        // the count first, before anything is expanded
        let mut total: u64 = 0;
        for (g, group) in spec.groups.iter().enumerate() {
            total += u64::from(group.count);
            if total > MAX_ABSORBERS {
                return Err(field(
                    format!("groups[{g}].count"),
                    format!(
                        "brings the system to {total} absorbers, more than the limit of {MAX_ABSORBERS} (the matrices of Eq. (8) are dense)"
                    ),
                ));
            }
        }
        if total + spec.absorbers.len() as u64 > MAX_ABSORBERS {
            return Err(field(
                "absorbers",
                format!(
                    "{} single absorbers bring the system to {} absorbers, more than the limit of {MAX_ABSORBERS} (the matrices of Eq. (8) are dense)",
                    spec.absorbers.len(),
                    total + spec.absorbers.len() as u64
                ),
            ));
        }
        let mut absorbers = Vec::with_capacity(total as usize + spec.absorbers.len());
        for (g, group) in spec.groups.iter().enumerate() {
            let at = format!("groups[{g}]");
            if group.count == 0 {
                return Err(field(
                    format!("{at}.count"),
                    "a group needs at least one absorber, got 0",
                ));
            }
            positive(&format!("{at}.mass"), group.mass)?;
            positive(&format!("{at}.pivot_radius"), group.pivot_radius)?;
            angle(&format!("{at}.offset_deg"), group.offset_deg)?;
            non_negative(&format!("{at}.damping"), group.damping)?;
            let path = path_radius(
                &at,
                group.pivot_radius,
                group.path_radius,
                group.tuning_order,
            )?;
            for i in 0..group.count {
                // the degrees reduced to one turn first (exactly: a
                // floating-point remainder is exact), so that an offset of
                // a million degrees keeps the even spacing to round-off
                let angle = (group.offset_deg.rem_euclid(360.0).to_radians()
                    + TAU * f64::from(i) / f64::from(group.count))
                .rem_euclid(TAU);
                absorbers.push(Absorber {
                    origin: format!("{at}[{i}]"),
                    group: Some(g),
                    mass: group.mass,
                    pivot_radius: group.pivot_radius,
                    path_radius: path,
                    angle,
                    damping: group.damping,
                });
            }
        }
        for (k, a) in spec.absorbers.iter().enumerate() {
            let at = format!("absorbers[{k}]");
            positive(&format!("{at}.mass"), a.mass)?;
            positive(&format!("{at}.pivot_radius"), a.pivot_radius)?;
            angle(&format!("{at}.angle_deg"), a.angle_deg)?;
            non_negative(&format!("{at}.damping"), a.damping)?;
            let path = path_radius(&at, a.pivot_radius, a.path_radius, a.tuning_order)?;
            absorbers.push(Absorber {
                origin: at,
                group: None,
                mass: a.mass,
                pivot_radius: a.pivot_radius,
                path_radius: path,
                angle: a.angle_deg.rem_euclid(360.0).to_radians().rem_euclid(TAU),
                damping: a.damping,
            });
        }
        shared_pivot(&absorbers)?;
        // what the matrices of Eq. (8) are built from must stay finite
        let m_tot = r.mass + absorbers.iter().map(|a| a.mass).sum::<f64>();
        let j_tot = r.inertia
            + absorbers
                .iter()
                .map(|a| a.mass * a.arm() * a.arm())
                .sum::<f64>();
        let centrifugal = absorbers
            .iter()
            .map(|a| r.speed * r.speed * a.mass * a.pivot_radius / a.path_radius)
            .fold(r.speed * r.speed * m_tot, f64::max);
        for (name, v) in [
            ("total mass m_r + sum m", m_tot),
            ("total inertia J_r + sum m (l + r)^2", j_tot),
            ("largest centrifugal stiffness Omega^2 m l / r", centrifugal),
        ] {
            if !v.is_finite() {
                return Err(field(
                    "system",
                    format!("the {name} is {v:e}: too large to compute with"),
                ));
            }
        }
        if let Some(s) = &spec.substructures {
            s.validate().map_err(|e| {
                let text = e.to_string();
                match text.split_once(": ") {
                    Some((f, rule)) => field(f.to_string(), rule.to_string()),
                    None => field("substructures", text),
                }
            })?;
            if s.n > MAX_SUBSTRUCTURES {
                return Err(field(
                    "substructures.n",
                    format!("must be at most {MAX_SUBSTRUCTURES}, got {}", s.n),
                ));
            }
            if s.truncation() > MAX_HARMONIC {
                return Err(field(
                    "substructures.p",
                    format!(
                        "holds orders 0 to {}, more than the highest order {MAX_HARMONIC} a system file may give",
                        s.truncation()
                    ),
                ));
            }
            positive("substructures.radius", s.radius)?;
            let bound = MAGNITUDE_RANGE.1;
            for (name, list) in [("p", &s.p), ("q", &s.q), ("s", &s.s), ("t", &s.t)] {
                if let Some((i, v)) = list.iter().enumerate().find(|(_, v)| v.abs() > bound) {
                    return Err(field(
                        format!("substructures.{name}[{i}]"),
                        format!(
                            "must lie between -{bound:e} and {bound:e} (SI units), got {}",
                            shown(*v)
                        ),
                    ));
                }
            }
        }
        Ok(System {
            rotor: spec.rotor,
            absorbers,
            substructures: spec.substructures,
        })
    }

    /// Number of coordinates: `x, y, mu` and one arc per absorber.
    pub fn dof(&self) -> usize {
        3 + self.absorbers.len()
    }

    /// Total mass (rotor and absorbers).
    pub fn total_mass(&self) -> f64 {
        self.rotor.mass + self.absorbers.iter().map(|a| a.mass).sum::<f64>()
    }

    /// The rotational inertia about the rotor's centre with the absorbers
    /// at rest: `J_r + sum m (l + r)^2`.
    pub fn total_inertia(&self) -> f64 {
        self.rotor.inertia
            + self
                .absorbers
                .iter()
                .map(|a| a.mass * a.arm() * a.arm())
                .sum::<f64>()
    }

    /// The absorbers of each group of the file, by index into
    /// [`System::absorbers`] (groups in file order; single absorbers in
    /// none).
    pub fn groups(&self) -> Vec<Vec<usize>> {
        let count = self
            .absorbers
            .iter()
            .filter_map(|a| a.group)
            .max()
            .map_or(0, |g| g + 1);
        let mut out = vec![Vec::new(); count];
        for (k, a) in self.absorbers.iter().enumerate() {
            if let Some(g) = a.group {
                out[g].push(k);
            }
        }
        out
    }

    /// The names of the coordinates, in order.
    pub fn coordinates(&self) -> Vec<String> {
        let mut v = vec!["x".to_string(), "y".to_string(), "mu".to_string()];
        v.extend((1..=self.absorbers.len()).map(|k| format!("s{k}")));
        v
    }

    /// Whether the imbalance vanishes up to round-off: of the angles
    /// (each a few operations from its input, reduced to one turn), their
    /// sines and cosines, and the sum, against the sum of the terms'
    /// magnitudes `sum m (l + r)`.
    pub fn is_balanced(&self) -> bool {
        let (ix, iy) = self.imbalance();
        let scale: f64 = self.absorbers.iter().map(|a| a.mass * a.arm()).sum();
        let tolerance = crate::numeric::Tolerance::roundoff(4 * self.absorbers.len() + 8);
        ix.hypot(iy) <= tolerance.bound(scale)
    }

    /// `sum m (l + r) (cos beta, sin beta)`: zero for a balanced layout.
    pub fn imbalance(&self) -> (f64, f64) {
        self.absorbers.iter().fold((0.0, 0.0), |(x, y), a| {
            let (s, c) = a.angle.sin_cos();
            (x + a.mass * a.arm() * c, y + a.mass * a.arm() * s)
        })
    }
}

impl fmt::Display for System {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "rotor: m_r = {}, J_r = {}, k_r = {}, Omega = {}",
            self.rotor.mass, self.rotor.inertia, self.rotor.bearing_stiffness, self.rotor.speed
        )?;
        for (k, a) in self.absorbers.iter().enumerate() {
            writeln!(
                f,
                "s{} = absorber {}: m = {}, l = {}, r = {}, beta = {:.4} deg, order {:.6}",
                k + 1,
                a.origin,
                a.mass,
                a.pivot_radius,
                a.path_radius,
                a.angle.to_degrees(),
                a.order()
            )?;
        }
        Ok(())
    }
}
