//! `cpva modes`: the modes of a layout (table or JSON, schema
//! `cpva-modes`) and its Campbell diagram (an SVG figure, and in the
//! JSON). Computed by [`crate::modal::table`]; written here.

use super::SCHEMA_VERSION;
use crate::claim::figure::{Figure, Frame, Layer, Mark};
use crate::modal::classify::{Content, Kind};
use crate::modal::excite::{Forcing, Reaction};
use crate::modal::table::{Campbell, Listed, Table};
use crate::system::System;
use serde::Serialize;
use std::fmt::Write as _;

/// A share of the kinetic norm, `0` where its amplitude is round-off.
fn share(v: f64, absent: f64) -> String {
    if v.sqrt() <= absent {
        "0".into()
    } else {
        format!("{v:.4}")
    }
}

/// The loads whose modal forcing is above round-off.
fn reached_by(m: &Listed) -> String {
    let f = m.mode.forcing;
    let absent = m.mode.absent;
    let mut loads = Vec::new();
    for (name, v) in [("F+", f.plus), ("F-", f.minus), ("T", f.torque)] {
        if v > absent {
            loads.push(name);
        }
    }
    if loads.is_empty() {
        "none".into()
    } else {
        loads.join(" ")
    }
}

fn whirl(m: &Listed) -> &'static str {
    match m.mode.kind {
        Kind::Translational if m.mode.sigma > 0.0 => "+i",
        Kind::Translational => "-i",
        _ => "",
    }
}

/// The table of `cpva modes`.
pub fn text(system: &System, table: &Table) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} at Omega = {} rad/s: {} absorbers in {} group(s), {} coordinates; the rigid-body rotation (a double zero eigenvalue) is not listed",
        if table.damped {
            "modes of the damped model (beyond the paper: Eq. (11) with the file's dampers, lambda^2 M + lambda (Omega G + D) + K + Omega H)"
        } else {
            "modes of Eq. (11)"
        },
        table.omega,
        system.absorbers.len(),
        system.groups().len(),
        system.dof()
    );
    if let Some(q0) = &table.equilibrium {
        let names = system.coordinates();
        let mut at: Vec<String> = names
            .iter()
            .zip(q0)
            .filter(|(_, v)| **v != 0.0)
            .map(|(n, v)| format!("{n} = {v:.6e}"))
            .collect();
        // past a dozen coordinates, the rotor's and the arcs' range (every
        // value is in --json)
        if at.len() > 12 {
            let arcs = &q0[3.min(q0.len())..];
            let (low, high) = arcs
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    (l.min(*v), h.max(*v))
                });
            at = names
                .iter()
                .zip(q0)
                .take(3)
                .filter(|(_, v)| **v != 0.0)
                .map(|(n, v)| format!("{n} = {v:.6e}"))
                .collect();
            at.push(format!(
                "the {} arcs from {low:.6e} to {high:.6e} m, each in --json",
                arcs.len()
            ));
        }
        if at.is_empty() {
            at.push("every coordinate 0".into());
        }
        let _ = writeln!(
            s,
            "the layout is unbalanced: linearized about its relative equilibrium q0 ({}), where the rigid-body rotation turns the offset configuration, (z x c0, 1, 0) (beyond the paper)",
            at.join(", ")
        );
    }
    let _ = writeln!(
        s,
        "each row stands for a mode and its conjugate; order = frequency / Omega; x/y of a translational mode: x = +i y or x = -i y (the nearer); shares of the kinetic norm (0: round-off); reached by: the unit loads with modal forcing above round-off (F+: F_x = i F_y, F-: F_x = -i F_y, T: torque)\n"
    );
    let _ = writeln!(
        s,
        "{:>4}  {:>11}  {:>9}  {:<13}  {:>3}  {:>11}  {:>8}  {:>9}  {:<10}  {:>7}  note",
        "#",
        "freq rad/s",
        "order",
        "kind",
        "x/y",
        "translation",
        "rotation",
        "absorbers",
        "reached by",
        "cluster"
    );
    for (k, m) in table.modes.iter().enumerate() {
        let c = m.mode.content;
        let a = m.mode.absent;
        // undamped, a quartet that left the imaginary axis lists both its
        // growing and its decaying member as flutter; damped, a negative
        // real part is the mode's decay
        let note = if m.growth > 0.0 || (m.growth != 0.0 && !table.damped) {
            format!("flutter: Re lambda = {:.3e} 1/s", m.growth)
        } else if m.growth < 0.0 {
            format!(
                "decays: -Re lambda = {:.3e} 1/s, damping ratio {:.3e}",
                -m.growth,
                -m.growth / m.mode.lambda.norm()
            )
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "{:>4}  {:>11.4}  {:>9.5}  {:<13}  {:>3}  {:>11}  {:>8}  {:>9}  {:<10}  {:>7}  {}",
            k + 1,
            m.frequency(),
            m.frequency() / table.omega,
            m.mode.kind.name(),
            whirl(m),
            share(c.translation, a),
            share(c.rotation, a),
            share(c.absorbers, a),
            reached_by(m),
            m.cluster_size,
            note
        );
    }
    let [r, t, ab, mixed] = table.counts;
    let _ = writeln!(
        s,
        "\ncounts (conjugates included, as subspaces inside clusters): {r} rotational, {t} translational, {ab} absorber, {mixed} mixed{}",
        if table.resolved {
            ""
        } else {
            " (not resolved: a mode's rotor part lies near the round-off of the solve)"
        }
    );
    s
}

#[derive(Serialize)]
struct Document<'a> {
    schema: &'static str,
    version: u32,
    speed: f64,
    coordinates: Vec<String>,
    damped: bool,
    equilibrium: Option<&'a [f64]>,
    modes: Vec<ModeDoc>,
    counts: Counts,
    resolved: bool,
    campbell: Option<CampbellDoc<'a>>,
}

#[derive(Serialize)]
struct Counts {
    rotational: usize,
    translational: usize,
    absorber: usize,
    mixed: usize,
}

#[derive(Serialize)]
struct ModeDoc {
    lambda: [f64; 2],
    frequency: f64,
    order: f64,
    kind: Kind,
    sigma: Option<f64>,
    content: Content,
    forcing: Forcing,
    reaction: Reaction,
    roundoff: f64,
    cluster_size: usize,
    growth: f64,
    shape: Vec<[f64; 2]>,
}

#[derive(Serialize)]
struct CampbellDoc<'a> {
    speeds: &'a [f64],
    orders: &'a [f64],
    points: Vec<SpeedDoc>,
}

#[derive(Serialize)]
struct SpeedDoc {
    speed: f64,
    modes: Vec<(f64, Kind)>,
    error: Option<String>,
}

/// The JSON of `cpva modes`.
pub fn json(
    system: &System,
    table: &Table,
    campbell: Option<&Campbell>,
) -> Result<String, serde_json::Error> {
    let [rotational, translational, absorber, mixed] = table.counts;
    let doc = Document {
        schema: "cpva-modes",
        version: SCHEMA_VERSION,
        speed: table.omega,
        coordinates: system.coordinates(),
        damped: table.damped,
        equilibrium: table.equilibrium.as_deref(),
        modes: table
            .modes
            .iter()
            .map(|m| ModeDoc {
                lambda: [m.mode.lambda.re, m.mode.lambda.im],
                frequency: m.frequency(),
                order: m.frequency() / table.omega,
                kind: m.mode.kind,
                sigma: (m.mode.kind == Kind::Translational).then_some(m.mode.sigma),
                content: m.mode.content,
                forcing: m.mode.forcing,
                reaction: m.mode.reaction,
                roundoff: m.mode.absent,
                cluster_size: m.cluster_size,
                growth: m.growth,
                shape: m.shape.iter().map(|c| [c.re, c.im]).collect(),
            })
            .collect(),
        counts: Counts {
            rotational,
            translational,
            absorber,
            mixed,
        },
        resolved: table.resolved,
        campbell: campbell.map(|c| CampbellDoc {
            speeds: &c.speeds,
            orders: &c.orders,
            points: c
                .speeds
                .iter()
                .zip(&c.modes)
                .map(|(&speed, modes)| SpeedDoc {
                    speed,
                    modes: modes.as_ref().cloned().unwrap_or_default(),
                    error: modes.as_ref().err().cloned(),
                })
                .collect(),
        }),
    };
    serde_json::to_string_pretty(&doc).map(|s| s + "\n")
}

/// What an order is to the loads of N substructures: `jN`, `jN - 1` or
/// `jN + 1` (several at N = 1 and 2).
fn load_order_name(n: f64, blades: u32) -> String {
    let (n, b) = (n.round() as i64, i64::from(blades));
    let mut names = Vec::new();
    for (offset, sign) in [(0, ""), (1, " − 1"), (-1, " + 1")] {
        let m = n + offset;
        if m == 0 && offset == -1 {
            names.push("0N + 1".to_string());
        } else if m > 0 && m % b == 0 {
            let j = m / b;
            let jn = if j == 1 {
                "N".to_string()
            } else {
                format!("{j}N")
            };
            names.push(format!("{jn}{sign}"));
        }
    }
    names.join(" = ")
}

/// The speeds at which a line `n Omega` meets a mode branch (the k-th
/// lowest listed frequency at each speed), by linear interpolation between
/// neighbouring speeds with the same number of modes; modes that sit on
/// the line itself (a tuned absorber mode) do not count.
fn crossings(campbell: &Campbell, n: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for (k, pair) in campbell.modes.windows(2).enumerate() {
        let (Ok(a), Ok(b)) = (&pair[0], &pair[1]) else {
            continue;
        };
        if a.len() != b.len() {
            continue;
        }
        let (sa, sb) = (campbell.speeds[k], campbell.speeds[k + 1]);
        for (ma, mb) in a.iter().zip(b) {
            let (da, db) = (ma.0 - n * sa, mb.0 - n * sb);
            let off = |d: f64, w: f64| d.abs() > 1e-6 * w.max(1.0);
            if off(da, ma.0) && off(db, mb.0) && (da < 0.0) != (db < 0.0) {
                let t = da / (da - db);
                let s = sa + t * (sb - sa);
                out.push((s, n * s));
            }
        }
    }
    out
}

/// The Campbell diagram as a figure: a marker per mode and speed, one layer
/// (and shape) per kind; the lines `n Omega` of the groups' tuning orders
/// and of the orders the loads force (named `jN`, `jN - 1`, `jN + 1`); the
/// operating speed; and the speeds where a load order meets a mode.
pub fn campbell_figure(campbell: &Campbell, name: &'static str) -> Figure {
    let mut layers = Vec::new();
    let mut top: f64 = 0.0;
    for kind in Kind::ALL {
        let points: Vec<(f64, f64)> = campbell
            .speeds
            .iter()
            .zip(&campbell.modes)
            .filter_map(|(s, m)| m.as_ref().ok().map(|m| (s, m)))
            .flat_map(|(&s, m)| {
                m.iter()
                    .filter(move |(_, k)| *k == kind)
                    .map(move |&(w, _)| (s, w))
            })
            .collect();
        top = points.iter().map(|p| p.1).fold(top, f64::max);
        if !points.is_empty() {
            layers.push(Layer {
                label: format!("{} modes", kind.name()),
                mark: Mark::Markers,
                points,
            });
        }
    }
    let top = if top > 0.0 { top * 1.05 } else { 1.0 };
    let (first, last) = (
        campbell.speeds.first().copied().unwrap_or(0.0),
        campbell.speeds.last().copied().unwrap_or(1.0),
    );
    // the load orders of the first two harmonic families (j <= 2), beside
    // the tuning orders: higher ones leave the frame and crowd it
    let highest = campbell.blades.map_or(0.0, |b| f64::from(2 * b + 1));
    let excitation: Vec<f64> = campbell
        .excitation
        .iter()
        .copied()
        .filter(|&n| n <= highest)
        .collect();
    let left_out = campbell.excitation.len() - excitation.len();
    let mut orders: Vec<f64> = campbell.orders.iter().chain(&excitation).copied().collect();
    orders.sort_by(f64::total_cmp);
    orders.dedup();
    let mut meets = Vec::new();
    let mut lines = Vec::new();
    for n in orders {
        let mut what = Vec::new();
        let groups: Vec<String> = campbell
            .orders
            .iter()
            .enumerate()
            .filter(|(_, o)| **o == n)
            .map(|(g, _)| (g + 1).to_string())
            .collect();
        if !groups.is_empty() {
            let s = if groups.len() > 1 { "s" } else { "" };
            what.push(format!("tuning of group{s} {}", groups.join(", ")));
        }
        if excitation.contains(&n) {
            match campbell.blades.map(|b| load_order_name(n, b)) {
                Some(name) if !name.is_empty() => what.push(format!("loads at {name}")),
                _ => what.push("loads".into()),
            }
            meets.extend(crossings(campbell, n));
        }
        // the line stops at the top of the modes
        let end = if n * last > top { top / n } else { last };
        lines.push(Layer {
            label: format!("{n} Ω: {}", what.join("; ")),
            mark: Mark::Line,
            points: vec![(first, n * first), (end, n * end)],
        });
    }
    if !meets.is_empty() {
        layers.push(Layer {
            label: "a load order meets a mode (resonance speed)".into(),
            mark: Mark::Markers,
            points: meets,
        });
    }
    layers.extend(lines);
    if (first..=last).contains(&campbell.operating) {
        layers.push(Layer {
            label: format!("operating speed Ω = {} rad/s", campbell.operating),
            mark: Mark::Line,
            points: vec![(campbell.operating, 0.0), (campbell.operating, top)],
        });
    }
    let caption = if left_out > 0 {
        format!(
            "Campbell diagram: the mode frequencies against the rotor speed, by type ({left_out} load orders above 2N + 1 not drawn)"
        )
    } else {
        "Campbell diagram: the mode frequencies against the rotor speed, by type".into()
    };
    Figure {
        name,
        caption,
        x_desc: "rotor speed Ω (rad/s)".into(),
        y_desc: "mode frequency |Im λ| in the rotating frame (rad/s)".into(),
        size: (760, 520),
        frame: Frame::Lines,
        layers,
        ..Figure::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn load_orders_are_named_by_their_family() {
        assert_eq!(load_order_name(3.0, 4), "N − 1");
        assert_eq!(load_order_name(4.0, 4), "N");
        assert_eq!(load_order_name(9.0, 4), "2N + 1");
        assert_eq!(load_order_name(1.0, 4), "0N + 1");
        // where the families meet, every name
        assert_eq!(load_order_name(3.0, 2), "2N − 1 = N + 1");
        assert_eq!(load_order_name(1.0, 2), "N − 1 = 0N + 1");
    }

    #[test]
    fn a_mode_branch_crossing_an_order_line_is_found_between_the_speeds() {
        let campbell = Campbell {
            speeds: vec![1.0, 2.0, 3.0],
            modes: vec![
                Ok(vec![(3.0, Kind::Translational), (6.0, Kind::Absorber)]),
                Ok(vec![(1.0, Kind::Translational), (12.0, Kind::Absorber)]),
                Ok(vec![(1.0, Kind::Translational), (18.0, Kind::Absorber)]),
            ],
            orders: vec![6.0],
            excitation: vec![2.0, 6.0],
            blades: Some(4),
            operating: 2.5,
        };
        // 3 - 2 = 1 at speed 1, 1 - 4 = -3 at speed 2: a quarter of the way
        assert_eq!(crossings(&campbell, 2.0), vec![(1.25, 2.5)]);
        // a mode on the line itself (a tuned absorber) is not a crossing
        assert!(crossings(&campbell, 6.0).is_empty());
        let figure = campbell_figure(&campbell, "c");
        let labels: Vec<&str> = figure.layers.iter().map(|l| l.label.as_str()).collect();
        // an order outside the families (dissimilar substructures) is named
        // as loads only
        assert!(
            labels.contains(&"6 Ω: tuning of group 1; loads"),
            "{labels:?}"
        );
        assert!(labels.contains(&"2 Ω: loads"), "{labels:?}");
        assert!(
            labels.contains(&"operating speed Ω = 2.5 rad/s"),
            "{labels:?}"
        );
        assert!(
            labels.contains(&"a load order meets a mode (resonance speed)"),
            "{labels:?}"
        );
    }
}
