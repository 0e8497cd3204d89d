//! `cpva response` (table or JSON, schema `cpva-response`) and `cpva
//! sweep` (CSV, JSON with schema `cpva-sweep`, or an SVG figure). Computed
//! by [`crate::response::table`]; written here.

use super::SCHEMA_VERSION;
use crate::claim::figure::{Figure, Frame, Layer, Mark};
use crate::response::table::{Row, Sweep};
use crate::system::System;
use num_complex::Complex64 as C64;
use serde::Serialize;
use std::fmt::Write as _;

fn pair(c: C64) -> [f64; 2] {
    [c.re, c.im]
}

/// A value and its ratio to the locked one, `0` and `-` where round-off.
fn shown(value: f64, locked: f64, noise: impl Fn(f64) -> bool) -> (String, String, String) {
    let v = |x: f64| {
        if noise(x) {
            "0".to_string()
        } else {
            format!("{x:.4e}")
        }
    };
    let ratio = if noise(locked) || locked.is_nan() {
        "-".to_string()
    } else if noise(value) {
        "0".to_string()
    } else {
        format!("{:.3e}", value / locked)
    };
    (v(value), v(locked), ratio)
}

/// The table of `cpva response`.
pub fn text(system: &System, rows: &[Row]) -> String {
    let mut s = String::new();
    let n = system.substructures.as_ref().map_or(0, |s| s.n);
    let _ = writeln!(
        s,
        "steady response to the substructure loads (N = {n}), Omega = {} rad/s, {} absorbers in {} group(s); against the same rotor with its absorbers locked",
        system.rotor.speed,
        system.absorbers.len(),
        system.groups().len()
    );
    if let Some(q0) = equilibrium(system) {
        let _ = writeln!(
            s,
            "not balanced: the response is about the relative equilibrium q0 = ({}) (undamped, mu = 0), and x, y, mu, s are deviations from it",
            q0.iter()
                .map(|v| format!("{v:.5e}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let _ = writeln!(
        s,
        "translation sqrt(|x|^2 + |y|^2) in m, rotation |mu| in rad (0: zero to round-off); forward/backward: the force's whirls |Phi_f|, |Phi_b| in N, torque |T| in N m\n"
    );
    let _ = writeln!(
        s,
        "{:>6}  {:>10}  {:>10}  {:>10}  {:>11}  {:>11}  {:>10}  {:>11}  {:>11}  {:>10}  note",
        "order",
        "forward",
        "backward",
        "torque",
        "translation",
        "locked",
        "ratio",
        "rotation",
        "locked",
        "ratio"
    );
    for row in rows {
        let h = &row.harmonic;
        let (f, b) = h.whirls();
        let _ = write!(
            s,
            "{:>6}  {:>10.3e}  {:>10.3e}  {:>10.3e}",
            h.order,
            f.norm(),
            b.norm(),
            h.torque.norm()
        );
        match (&row.steady, &row.locked) {
            (Ok(st), locked) => {
                let (lt, lr) = match locked {
                    Ok(l) => (crate::response::translation(l), l[2].norm()),
                    Err(_) => (f64::NAN, f64::NAN),
                };
                let mut note = String::new();
                if !st.tuned.is_empty() {
                    let _ = write!(note, "{} absorber(s) at exact tuning", st.tuned.len());
                    if st.free > 0 {
                        let _ = write!(
                            note,
                            "; {} absorber mode(s) at this order left free (minimum-norm absorber amplitudes shown in --json)",
                            st.free
                        );
                    }
                }
                if let Err(e) = locked {
                    let _ = write!(note, "locked rotor: {e}");
                }
                let (t, tl, tr) = shown(st.translation(), lt, |x| row.is_noise_translation(x));
                let (r, rl, rr) = shown(st.rotation(), lr, |x| row.is_noise_rotation(x));
                let _ = writeln!(
                    s,
                    "  {t:>11}  {tl:>11}  {tr:>10}  {r:>11}  {rl:>11}  {rr:>10}  {}",
                    note.trim_end()
                );
            }
            (Err(e), _) => {
                let _ = writeln!(s, "  {e}");
            }
        }
    }
    s
}

/// The relative equilibrium an unbalanced layout responds about (`None`
/// for a balanced one, or where there is none: the rows then carry the
/// error).
fn equilibrium(system: &System) -> Option<Vec<f64>> {
    if system.is_balanced() {
        return None;
    }
    crate::system::lagrangian::relative_equilibrium(system)
        .ok()
        .map(|(q0, _)| q0)
}

#[derive(Serialize)]
struct Document<'a> {
    schema: &'static str,
    version: u32,
    speed: f64,
    coordinates: Vec<String>,
    equilibrium: Option<Vec<f64>>,
    orders: Vec<OrderDoc<'a>>,
}

#[derive(Serialize)]
struct OrderDoc<'a> {
    order: f64,
    force: ForceDoc,
    response: Option<ResponseDoc<'a>>,
    locked: Option<RotorDoc>,
    error: Option<String>,
    locked_error: Option<String>,
}

#[derive(Serialize)]
struct ForceDoc {
    fx: [f64; 2],
    fy: [f64; 2],
    torque: [f64; 2],
    forward: [f64; 2],
    backward: [f64; 2],
}

#[derive(Serialize)]
struct RotorDoc {
    x: [f64; 2],
    y: [f64; 2],
    mu: [f64; 2],
    translation: f64,
    rotation: f64,
}

#[derive(Serialize)]
struct ResponseDoc<'a> {
    rotor: RotorDoc,
    forward: [f64; 2],
    backward: [f64; 2],
    absorbers: Vec<[f64; 2]>,
    tuned: &'a [usize],
    near: &'a [usize],
    free: usize,
}

fn rotor(r: &[C64; 3]) -> RotorDoc {
    RotorDoc {
        x: pair(r[0]),
        y: pair(r[1]),
        mu: pair(r[2]),
        translation: crate::response::translation(r),
        rotation: r[2].norm(),
    }
}

/// The JSON of `cpva response`.
pub fn json(system: &System, rows: &[Row]) -> Result<String, serde_json::Error> {
    let doc = Document {
        schema: "cpva-response",
        version: SCHEMA_VERSION,
        speed: system.rotor.speed,
        coordinates: system.coordinates(),
        equilibrium: equilibrium(system),
        orders: rows
            .iter()
            .map(|row| {
                let h = &row.harmonic;
                let (f, b) = h.whirls();
                OrderDoc {
                    order: h.order,
                    force: ForceDoc {
                        fx: pair(h.fx),
                        fy: pair(h.fy),
                        torque: pair(h.torque),
                        forward: pair(f),
                        backward: pair(b),
                    },
                    response: row.steady.as_ref().ok().map(|s| ResponseDoc {
                        rotor: rotor(&s.rotor),
                        forward: pair(s.forward()),
                        backward: pair(s.backward()),
                        absorbers: s.absorbers.iter().copied().map(pair).collect(),
                        tuned: &s.tuned,
                        near: &s.near,
                        free: s.free,
                    }),
                    locked: row.locked.as_ref().ok().map(rotor),
                    error: row.steady.as_ref().err().map(|e| e.to_string()),
                    locked_error: row.locked.as_ref().err().map(|e| e.to_string()),
                }
            })
            .collect(),
    };
    serde_json::to_string_pretty(&doc).map(|s| s + "\n")
}

fn cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |v| format!("{v:e}"))
}

/// The CSV of `cpva sweep`: one row per tuning, columns the translation and
/// rotation at each forced order (empty where there is no steady state).
pub fn sweep_csv(sweep: &Sweep) -> String {
    let mut s = String::from("tuning_order");
    for o in &sweep.orders {
        let _ = write!(s, ",translation_{o},rotation_{o}");
    }
    s.push('\n');
    for p in &sweep.points {
        let _ = write!(s, "{}", p.tuning);
        for (t, r) in p.translation.iter().zip(&p.rotation) {
            let _ = write!(s, ",{},{}", cell(*t), cell(*r));
        }
        s.push('\n');
    }
    s
}

#[derive(Serialize)]
struct SweepDoc<'a> {
    schema: &'static str,
    version: u32,
    group: usize,
    orders: &'a [f64],
    locked_translation: Vec<Option<f64>>,
    locked_rotation: Vec<Option<f64>>,
    points: Vec<PointDoc<'a>>,
}

#[derive(Serialize)]
struct PointDoc<'a> {
    tuning_order: f64,
    translation: &'a [Option<f64>],
    rotation: &'a [Option<f64>],
}

/// The JSON of `cpva sweep`.
pub fn sweep_json(sweep: &Sweep) -> Result<String, serde_json::Error> {
    let doc = SweepDoc {
        schema: "cpva-sweep",
        version: SCHEMA_VERSION,
        group: sweep.group,
        orders: &sweep.orders,
        locked_translation: sweep.locked.iter().map(|l| l.0).collect(),
        locked_rotation: sweep.locked.iter().map(|l| l.1).collect(),
        points: sweep
            .points
            .iter()
            .map(|p| PointDoc {
                tuning_order: p.tuning,
                translation: &p.translation,
                rotation: &p.rotation,
            })
            .collect(),
    };
    serde_json::to_string_pretty(&doc).map(|s| s + "\n")
}

/// The figure of `cpva sweep --plot`: the rotor's translation (and
/// rotation, where forced) relative to the locked rotor, per forced order,
/// against the group's tuning order, on a logarithmic axis: an exact zero
/// (exact tuning) sits on the floor with its own marker, a resonance is a
/// gap in its curve, and a curve that is zero everywhere says so in the
/// legend. At most `max_layers` curves; the caption says when some are
/// left out.
pub fn sweep_figure(sweep: &Sweep, max_layers: usize) -> Figure {
    let mut layers = Vec::new();
    for (k, &o) in sweep.orders.iter().enumerate() {
        for (what, locked, pick) in [
            (
                "translation",
                sweep.locked[k].0,
                (|p: &crate::response::table::Point, k: usize| p.translation[k]) as fn(_, _) -> _,
            ),
            ("rotation", sweep.locked[k].1, |p, k| p.rotation[k]),
        ] {
            let Some(base) = locked.filter(|b| *b > 0.0) else {
                continue;
            };
            // log10 of the ratio: minus infinity at an exact zero, NaN (a
            // gap) where there is no steady state
            let points: Vec<(f64, f64)> = sweep
                .points
                .iter()
                .map(|p| {
                    (
                        p.tuning,
                        pick(p, k).map_or(f64::NAN, |v| (v / base).log10()),
                    )
                })
                .collect();
            if points.iter().any(|p| !p.1.is_nan()) {
                layers.push(Layer {
                    label: format!("{what} at order {o}"),
                    mark: Mark::Line,
                    points,
                });
            }
        }
    }
    let all = layers.len();
    layers.truncate(max_layers);
    let left_out = if all > layers.len() {
        format!(" (the first {} of {all} curves)", layers.len())
    } else {
        String::new()
    };
    Figure {
        name: "sweep",
        caption: format!(
            "rotor response against the tuning order of group {}{left_out}",
            sweep.group
        ),
        x_desc: format!("tuning order of group {}", sweep.group),
        y_desc: "response / absorbers locked".into(),
        size: (760, 440),
        frame: Frame::Lines,
        y_scale: crate::claim::figure::Scale::Log10,
        layers,
        ..Figure::default()
    }
}
