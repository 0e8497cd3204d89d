//! `cpva simulate`: the time history of a forced simulation as CSV, JSON
//! (schema `cpva-simulate`) or an SVG figure. Computed by
//! [`crate::simulate`]; written here.

use super::SCHEMA_VERSION;
use crate::claim::figure::{Figure, Frame, Layer, Mark};
use crate::simulate::{History, Settings};
use crate::system::System;
use serde::Serialize;
use std::f64::consts::TAU;
use std::fmt::Write as _;

/// The CSV of `cpva simulate`: a header `t_s,x_m,y_m,mu_rad,s1_m,...`
/// (each coordinate with its unit: seconds, metres, radians, metres of
/// arc), then one row per sample, in the shortest form that reads back to
/// the same value.
pub fn csv(system: &System, history: &History) -> String {
    let mut out = String::new();
    let header: Vec<String> = system
        .coordinates()
        .into_iter()
        .map(|c| {
            let unit = if c == "mu" { "rad" } else { "m" };
            format!("{c}_{unit}")
        })
        .collect();
    let _ = writeln!(out, "t_s,{}", header.join(","));
    for (t, q) in history.t.iter().zip(&history.q) {
        let _ = write!(out, "{t:e}");
        for v in q {
            let _ = write!(out, ",{v:e}");
        }
        out.push('\n');
    }
    out
}

#[derive(Serialize)]
struct GovernorDoc {
    rate: f64,
    damping_ratio: f64,
}

#[derive(Serialize)]
struct Doc<'a> {
    schema: &'static str,
    version: u32,
    speed: f64,
    revolutions: f64,
    samples_per_revolution: usize,
    rtol: f64,
    drive_torque: f64,
    drive: &'static str,
    governor: Option<GovernorDoc>,
    coordinates: Vec<String>,
    accepted_steps: usize,
    t: &'a [f64],
    q: &'a [Vec<f64>],
    qd: &'a [Vec<f64>],
}

/// The JSON of `cpva simulate` (schema `cpva-simulate`): the speed, the
/// run's settings, the drive torque that balances the loads' mean torque,
/// the coordinate names, the number of accepted steps, and the samples:
/// times `t`, coordinates `q` and velocities `qd`, one row per sample.
pub fn json(
    system: &System,
    history: &History,
    settings: &Settings,
) -> Result<String, serde_json::Error> {
    let doc = Doc {
        schema: "cpva-simulate",
        version: SCHEMA_VERSION,
        speed: history.omega,
        revolutions: settings.revolutions,
        samples_per_revolution: history.per_revolution,
        rtol: settings.rtol,
        drive_torque: history.drive,
        drive: if history.governor.is_some() {
            "speed"
        } else {
            "torque"
        },
        governor: history.governor.map(|g| GovernorDoc {
            rate: g.rate,
            damping_ratio: g.damping_ratio,
        }),
        coordinates: system.coordinates(),
        accepted_steps: history.steps,
        t: &history.t,
        q: &history.q,
        qd: &history.qd,
    };
    serde_json::to_string_pretty(&doc).map(|s| s + "\n")
}

/// The rotor's translation `sqrt(x^2 + y^2)` (m) and its rotation `mu`
/// (rad) against revolutions, in two panels (one quantity per axis): the
/// figure of `cpva simulate --plot`.
pub fn history_figure(history: &History) -> Figure {
    let revs = |t: f64| t * history.omega / TAU;
    let translation = history
        .t
        .iter()
        .zip(&history.q)
        .map(|(&t, q)| (revs(t), q[0].hypot(q[1])))
        .collect();
    let rotation = history
        .t
        .iter()
        .zip(&history.q)
        .map(|(&t, q)| (revs(t), q[2]))
        .collect();
    Figure {
        name: "simulate",
        caption: "the rotor in time, on the nonlinear model".into(),
        x_desc: "revolutions".into(),
        y_desc: "translation |x + i y| (m)".into(),
        size: (760, 560),
        frame: Frame::Lines,
        layers: vec![Layer {
            label: "translation sqrt(x^2 + y^2)".into(),
            mark: Mark::Line,
            points: translation,
        }],
        panels: vec![Figure {
            x_desc: "revolutions".into(),
            y_desc: "rotation μ (rad)".into(),
            layers: vec![Layer {
                label: "rotation μ".into(),
                mark: Mark::Line,
                points: rotation,
            }],
            ..Figure::default()
        }],
        ..Figure::default()
    }
}
