//! What `cpva response` and `cpva sweep` show: the steady response to the
//! substructure loads order by order against the locked-absorber baseline,
//! and the rotor's response against the tuning order of one group.
//! Computed here; the report only writes it.

use super::{Harmonic, Plant, ResponseError, Steady};
use crate::system::System;
use crate::system::layout::ORDER_RANGE;
use num_complex::Complex64 as C64;

/// The most points a sweep takes.
pub const MAX_POINTS: usize = 1_000_000;

/// One order of the forcing with its responses.
#[derive(Clone, Debug)]
pub struct Row {
    /// The forcing (whirls and torque below the round-off of the direct
    /// sums set to zero).
    pub harmonic: Harmonic,
    /// With the absorbers free.
    pub steady: Result<Steady, ResponseError>,
    /// With the absorbers locked: `x, y, mu`.
    pub locked: Result<[C64; 3], ResponseError>,
    /// Round-off of this row's translations (m): a translation below it,
    /// or a rotation below it divided by the substructure radius, is zero
    /// as far as the solve can tell (what couples into it is the round-off
    /// of sums that vanish exactly).
    pub noise: f64,
    /// The substructure radius `L` (m), the arm that turns a rotation into
    /// a length for that comparison.
    pub arm: f64,
}

impl Row {
    /// Whether a translation is at round-off.
    pub fn is_noise_translation(&self, t: f64) -> bool {
        t <= self.noise
    }

    /// Whether a rotation is at round-off.
    pub fn is_noise_rotation(&self, r: f64) -> bool {
        r * self.arm <= self.noise
    }
}

/// Every positive order of the substructure loads' spectra, `1..=I+1`
/// (element `n - 1` is order `n`), cleaned: a whirl or torque below the
/// round-off of the direct sums is zero.
pub fn harmonics(system: &System) -> Result<Vec<Harmonic>, String> {
    let s = system.substructures.as_ref().ok_or(
        "the file has no [substructures]: nothing forces the rotor (the response is driven by the substructure loads of §2)",
    )?;
    let loads = s.net_loads(0.0)?;
    let floor = s.roundoff(&loads);
    Ok((1..=loads.fx.max_order())
        .map(|n| Harmonic::of_loads(&loads, n).cleaned(floor))
        .collect())
}

/// The orders of the substructure loads that force the rotor (positive
/// orders whose force or torque is above round-off), cleaned.
pub fn forcing(system: &System) -> Result<Vec<Harmonic>, String> {
    Ok(harmonics(system)?
        .into_iter()
        .filter(|h| h.fx.norm() + h.fy.norm() + h.torque.norm() > 0.0)
        .collect())
}

/// The translation and rotation of a rotor response, each set to zero where
/// it is at round-off of the two together (the rotation measured as a
/// length at the arm `arm`), as in the table of `cpva response`.
fn sizes(rotor: &[C64; 3], arm: f64, tolerance: crate::numeric::Tolerance) -> (f64, f64) {
    let t = super::translation(rotor);
    let r = rotor[2].norm();
    let noise = tolerance.bound(t + r * arm);
    (
        if t <= noise { 0.0 } else { t },
        if r * arm <= noise { 0.0 } else { r },
    )
}

/// The response at every forced order.
pub fn table(system: &System) -> Result<Vec<Row>, String> {
    let plant = Plant::of(system).map_err(|e| e.to_string())?;
    let arm = system.substructures.as_ref().map_or(1.0, |s| s.radius);
    let tolerance = crate::numeric::Tolerance::roundoff(64 * system.dof());
    Ok(forcing(system)?
        .into_iter()
        .map(|harmonic| {
            let steady = plant.steady(&harmonic);
            let locked = plant.locked(&harmonic);
            let size = |r: &[C64; 3]| super::translation(r) + r[2].norm() * arm;
            let scale =
                steady.as_ref().map_or(0.0, |s| size(&s.rotor)) + locked.as_ref().map_or(0.0, size);
            Row {
                steady,
                locked,
                harmonic,
                noise: tolerance.bound(scale),
                arm,
            }
        })
        .collect())
}

/// The relative equilibrium an unbalanced layout responds about (`None`
/// for a balanced one, or where there is none: the rows then carry the
/// error).
pub fn equilibrium(system: &System) -> Option<Vec<f64>> {
    if system.is_balanced() {
        return None;
    }
    crate::system::lagrangian::relative_equilibrium(system)
        .ok()
        .map(|(q0, _)| q0)
}

/// How far a set of absorbers (a group, or one absorber) swings on its
/// paths in the steady response: per order, and summed over the orders
/// (a bound on the peak swing: the orders' phases can line up), each the
/// largest over its members.
#[derive(Clone, Debug, PartialEq)]
pub struct Swing {
    /// The file's name for it: `groups[0]` or `absorbers[2]`.
    pub name: String,
    /// Its absorbers (indices into the system's absorbers).
    pub members: Vec<usize>,
    /// Per order with a steady state: `(order, arc |s| in m, swing |s| / r
    /// in rad)`.
    pub per_order: Vec<(f64, f64, f64)>,
    /// The arc summed over the orders, m.
    pub arc_sum: f64,
    /// The swing summed over the orders, rad.
    pub swing_sum: f64,
}

/// The swings of every group and single absorber over the rows of
/// [`table`] (rows without a steady state are left out; a free absorber
/// mode at exact tuning swings by the minimum-norm amount the table shows).
pub fn swings(system: &System, rows: &[Row]) -> Vec<Swing> {
    let mut sets: Vec<(String, Vec<usize>)> = system
        .groups()
        .into_iter()
        .enumerate()
        .filter(|(_, m)| !m.is_empty())
        .map(|(g, m)| (format!("groups[{g}]"), m))
        .collect();
    for (k, a) in system.absorbers.iter().enumerate() {
        if a.group.is_none() {
            sets.push((a.origin.clone(), vec![k]));
        }
    }
    sets.into_iter()
        .map(|(name, members)| {
            let mut per_order = Vec::new();
            let mut sums = vec![(0.0, 0.0); members.len()];
            for row in rows {
                let Ok(st) = &row.steady else { continue };
                let (mut arc, mut swing) = (0.0f64, 0.0f64);
                for (k, &i) in members.iter().enumerate() {
                    let s = st.absorbers[i].norm();
                    let theta = s / system.absorbers[i].path_radius;
                    arc = arc.max(s);
                    swing = swing.max(theta);
                    sums[k].0 += s;
                    sums[k].1 += theta;
                }
                per_order.push((row.harmonic.order, arc, swing));
            }
            Swing {
                name,
                members,
                per_order,
                arc_sum: sums.iter().map(|s| s.0).fold(0.0, f64::max),
                swing_sum: sums.iter().map(|s| s.1).fold(0.0, f64::max),
            }
        })
        .collect()
}

/// The response at order 0, to the loads' mean: the paper's Eq. (21) for
/// any layout. The rotation has no stiffness, so a mean torque `T_0` that
/// no drive balances turns the rotor at a constant acceleration `mu'' =
/// alpha`, and every other coordinate sits still: `K_rr q_r + M_r,mu alpha
/// = F_0,r` over the rows other than `mu`, `K_mu,r q_r + M_mu,mu alpha =
/// T_0` on its row (the linear model about the relative equilibrium). For a
/// group that gives `alpha = T_0 / J_tot` and the offset
/// `s_g = -r_g (l_g + r_g) T_0 / (l_g Omega^2 J_tot)`, which with `T_0 = -N L S_0` is `+G_1`
/// of Eq. (21c) (the paper prints `-G_1`: erratum eq21). A drive that
/// holds the speed takes `T_0` and leaves only the deflection by the mean
/// force.
#[derive(Clone, Debug, PartialEq)]
pub struct Mean {
    /// The loads' mean: `F_x`, `F_y` (N) and `T` (N m) at order 0.
    pub force: [f64; 3],
    /// The rotor centre's static deflection `(x, y)`, m.
    pub deflection: [f64; 2],
    /// The rotor's acceleration `mu''` under the undriven mean torque,
    /// rad/s^2.
    pub acceleration: f64,
    /// Each absorber's offset on its path under it, m of arc.
    pub offsets: Vec<f64>,
}

/// The response at order 0 ([`Mean`]).
pub fn mean(system: &System) -> Result<Mean, String> {
    use crate::system::linear::{Linear, MU, S1};
    let s = system
        .substructures
        .as_ref()
        .ok_or("the file has no [substructures]")?;
    let loads = s.net_loads(0.0)?;
    let floor = s.roundoff(&loads);
    let clean = |v: f64| if v.abs() <= floor { 0.0 } else { v };
    let force = [
        clean(loads.fx.cos[0]),
        clean(loads.fy.cos[0]),
        clean(loads.torque.cos[0]),
    ];
    let linear = if system.is_balanced() {
        Linear::of(system)
    } else {
        let (q0, _) = crate::system::lagrangian::relative_equilibrium(system)?;
        Linear::at(system, &q0)
    };
    let omega = system.rotor.speed;
    let n = system.dof();
    let k = linear.stiffness(omega) + &linear.H * omega;
    let c = &linear.G * omega + &linear.D;
    // a steady acceleration needs the rotation free of stiffness and of
    // velocity coupling (mu' = alpha t grows)
    let scale = k.amax().max(c.amax() * omega).max(f64::MIN_POSITIVE);
    let coupled = (0..n)
        .map(|i| k[(i, MU)].abs().max(c[(i, MU)].abs() * omega))
        .fold(0.0, f64::max);
    if coupled > 1e-12 * scale {
        return Err(format!(
            "order 0: the rotation is coupled to the other coordinates by stiffness or velocity ({coupled:e} against {scale:e}), so the mean torque has no steady solution"
        ));
    }
    let mut a = k.clone();
    for i in 0..n {
        a[(i, MU)] = linear.M[(i, MU)];
    }
    let mut f = nalgebra::DVector::zeros(n);
    f[0] = force[0];
    f[1] = force[1];
    f[MU] = force[2];
    let q = a
        .lu()
        .solve(&f)
        .ok_or("order 0: the static stiffness is singular (a free mode at zero frequency)")?;
    if q.iter().any(|v| !v.is_finite()) {
        return Err("order 0: the static response is not finite".into());
    }
    // lengths at round-off of the largest set to zero
    let size = (0..n)
        .filter(|&i| i != MU)
        .map(|i| q[i].abs())
        .fold(0.0, f64::max);
    let noise = crate::numeric::Tolerance::roundoff(64 * n).bound(size);
    let clean = |v: f64| if v.abs() <= noise { 0.0 } else { v };
    Ok(Mean {
        force,
        deflection: [clean(q[0]), clean(q[1])],
        acceleration: q[MU],
        offsets: (S1..n).map(|i| clean(q[i])).collect(),
    })
}

/// The rotor's response at each forced order for one tuning of the swept
/// group: `None` where it has no steady state (a resonance) or it is not
/// unique; zero where it is zero to round-off.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// The group's tuning order.
    pub tuning: f64,
    /// `sqrt(|x|^2 + |y|^2)` per forced order.
    pub translation: Vec<Option<f64>>,
    /// `|mu|` per forced order.
    pub rotation: Vec<Option<f64>>,
}

/// A sweep of one group's tuning order.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// The group (index into the file's `groups`).
    pub group: usize,
    /// The forced orders, in the order of each point's lists.
    pub orders: Vec<f64>,
    /// The locked rotor's translation and rotation per forced order (the
    /// baseline: it does not depend on the tuning).
    pub locked: Vec<(Option<f64>, Option<f64>)>,
    /// The points, tuning orders evenly spaced from the first to the last.
    pub points: Vec<Point>,
}

/// Sweep group `group`'s tuning order from `from` to `to` in `points`
/// evenly spaced steps (the path radius changes, `r = l / n^2`, the pivot
/// stays); `progress(k)` is called after each point.
pub fn sweep(
    system: &System,
    group: usize,
    (from, to): (f64, f64),
    points: usize,
    progress: &mut dyn FnMut(usize),
) -> Result<Sweep, String> {
    let groups = system.groups();
    if group >= groups.len() {
        return Err(format!(
            "--group {group}: the file has {} group(s), numbered from 0 in the order of its [[groups]]",
            groups.len()
        ));
    }
    let (lo, hi) = ORDER_RANGE;
    for (name, v) in [("from", from), ("to", to)] {
        if !(v.is_finite() && (lo..=hi).contains(&v)) {
            return Err(format!(
                "--orders: the {name} order must be a number in [{lo}, {hi}], got {v}"
            ));
        }
    }
    if from >= to {
        return Err(format!(
            "--orders {from}..{to}: the first order must be below the last"
        ));
    }
    if !(2..=MAX_POINTS).contains(&points) {
        return Err(format!(
            "--points: between 2 and {MAX_POINTS}, got {points}"
        ));
    }
    let forcing = forcing(system)?;
    let base = Plant::of(system).map_err(|e| e.to_string())?;
    let arm = system.substructures.as_ref().map_or(1.0, |s| s.radius);
    let tolerance = crate::numeric::Tolerance::roundoff(64 * system.dof());
    let locked = forcing
        .iter()
        .map(|h| match base.locked(h) {
            Ok(r) => {
                let (t, r) = sizes(&r, arm, tolerance);
                (Some(t), Some(r))
            }
            Err(_) => (None, None),
        })
        .collect();
    let mut out = Vec::with_capacity(points);
    let mut retuned = system.clone();
    for k in 0..points {
        // to twelve significant digits, so that the orders are the short
        // decimals a reader expects (4.991, not 4.9910000000000005) and a
        // sweep through an exact tuning reaches it exactly
        let raw = from + (to - from) * k as f64 / (points - 1) as f64;
        let tuning: f64 = format!("{raw:.11e}").parse().unwrap_or(raw);
        for &i in &groups[group] {
            let a = &mut retuned.absorbers[i];
            a.path_radius = a.pivot_radius / (tuning * tuning);
        }
        let plant = Plant::of(&retuned).map_err(|e| e.to_string())?;
        let (mut translation, mut rotation) = (Vec::new(), Vec::new());
        for h in &forcing {
            let s = plant.steady(h).ok();
            let (t, r) = s.map_or((None, None), |s| {
                let (t, r) = sizes(&s.rotor, arm, tolerance);
                (Some(t), Some(r))
            });
            translation.push(t);
            rotation.push(r);
        }
        out.push(Point {
            tuning,
            translation,
            rotation,
        });
        progress(k + 1);
    }
    Ok(Sweep {
        group,
        orders: forcing.iter().map(|h| h.order).collect(),
        locked,
        points: out,
    })
}
