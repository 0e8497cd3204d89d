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
        let at: Vec<String> = names
            .iter()
            .zip(q0)
            .filter(|(_, v)| **v != 0.0)
            .map(|(n, v)| format!("{n} = {v:.6e}"))
            .collect();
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

/// The Campbell diagram as a figure: a cross per mode and speed, one layer
/// per kind, and the lines `n_g Omega` of the groups' orders.
pub fn campbell_figure(campbell: &Campbell, name: &'static str) -> Figure {
    let mut layers = Vec::new();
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
        if !points.is_empty() {
            layers.push(Layer {
                label: format!("{} modes", kind.name()),
                mark: Mark::Crosses,
                points,
            });
        }
    }
    let (first, last) = (
        campbell.speeds.first().copied().unwrap_or(0.0),
        campbell.speeds.last().copied().unwrap_or(1.0),
    );
    let mut orders = campbell.orders.clone();
    orders.sort_by(f64::total_cmp);
    orders.dedup();
    for n in orders {
        layers.push(Layer {
            label: format!("order {n:.4} (n Omega)"),
            mark: Mark::Line,
            points: vec![(first, n * first), (last, n * last)],
        });
    }
    Figure {
        name,
        caption: "Campbell diagram: the mode frequencies against the rotor speed, by type".into(),
        x_desc: "rotor speed Omega (rad/s)".into(),
        y_desc: "mode frequency |Im lambda| (rad/s)".into(),
        size: (760, 480),
        frame: Frame::Lines,
        layers,
    }
}
