//! `cpva response` (table or JSON, schema `cpva-response`) and `cpva
//! sweep` (CSV, JSON with schema `cpva-sweep`, or an SVG figure). Computed
//! by [`crate::response::table`]; written here.

use super::SCHEMA_VERSION;
use crate::claim::figure::{Figure, Frame, Layer, Mark};
use crate::response::table::{Mean, Row, Sweep, Swing};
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
        if !x.is_finite() {
            "-".to_string()
        } else if noise(x) {
            "0".to_string()
        } else {
            format!("{x:.4e}")
        }
    };
    let ratio = if !(locked.is_finite() && value.is_finite()) || noise(locked) {
        "-".to_string()
    } else if noise(value) {
        "0".to_string()
    } else {
        format!("{:.3e}", value / locked)
    };
    (v(value), v(locked), ratio)
}

/// What `cpva response` shows beside its table, computed by the caller.
#[derive(Clone, Debug)]
pub struct Extras {
    /// The relative equilibrium an unbalanced layout responds about
    /// ([`crate::response::table::equilibrium`]).
    pub equilibrium: Option<Vec<f64>>,
    /// The response at order 0, or why there is none.
    pub mean: Result<Mean, String>,
    /// The swings of each group and single absorber.
    pub swings: Vec<Swing>,
    /// Per row of the table: how far the circular paths' softening moves
    /// the rotor, over the locked rotor's response (`None` where the row
    /// has no steady state), or why it could not be followed.
    pub departures: Vec<Option<Result<f64, String>>>,
}

/// The departure above which `cpva response` warns that the linear answer
/// no longer holds (5 % of the locked rotor's response).
pub const DEPARTURE_WARNING: f64 = 0.05;

/// The largest swing, rad, that the catalogue checks the circular paths'
/// softening at (claim x-large-amplitude): beyond it `cpva response` says
/// the linear answer is not vouched for.
pub const CHECKED_SWING: f64 = 0.2;

/// The orders in the fixed (ground) frame of a row's forcing: a forward
/// whirl at rotating-frame order `n` is a forward whirl at `n + 1`, a
/// backward one a backward whirl at `n - 1` (a constant force at `n = 1`),
/// a torque stays at `n`.
pub fn fixed_frame(order: f64, forward: bool, backward: bool, torque: bool) -> String {
    let mut parts = Vec::new();
    if forward {
        parts.push(format!("{}F", order + 1.0));
    }
    if backward {
        parts.push(if order == 1.0 {
            "0".to_string()
        } else {
            format!("{}B", order - 1.0)
        });
    }
    if torque {
        parts.push(format!("{order}T"));
    }
    parts.join(",")
}

/// The table of `cpva response`.
pub fn text(system: &System, rows: &[Row], extras: &Extras) -> String {
    let mut s = String::new();
    let n = system.substructures.as_ref().map_or(0, |s| s.n);
    let _ = writeln!(
        s,
        "steady response to the substructure loads (N = {n}), Omega = {} rad/s, {} absorbers in {} group(s); against the same rotor with its absorbers locked",
        system.rotor.speed,
        system.absorbers.len(),
        system.groups().len()
    );
    if let Some(q0) = &extras.equilibrium {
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
        "order: in the rotating frame (frequency n Omega); fixed: the same forcing in the fixed frame (F a forward whirl at n + 1, B a backward whirl at n - 1, 0 a constant force, T a torque at n)\ntranslation sqrt(|x|^2 + |y|^2) in m, rotation |mu| in rad (0: zero to round-off; a ratio only where both sides are above it); forward/backward: the force's whirls |Phi_f|, |Phi_b| in N, torque |T| in N m\n"
    );
    match &extras.mean {
        Ok(m) => {
            let _ = writeln!(
                s,
                "order 0, the loads' mean (F_x, F_y) = ({:.4e}, {:.4e}) N, T = {:.4e} N m: the rotor centre sits at (x, y) = ({:.4e}, {:.4e}) m;\n  undriven, the mean torque turns the rotor at mu'' = {:.4e} rad/s^2, each absorber offset on its path by up to {:.4e} m (Eq. (21b), with the sign of erratum eq21); a drive that holds the speed takes the torque and leaves no offset\n",
                m.force[0],
                m.force[1],
                m.force[2],
                m.deflection[0],
                m.deflection[1],
                m.acceleration,
                m.offsets.iter().fold(0.0f64, |a, v| a.max(v.abs()))
            );
        }
        Err(e) => {
            let _ = writeln!(s, "{e}\n");
        }
    }
    let _ = writeln!(
        s,
        "{:>6}  {:>7}  {:>10}  {:>10}  {:>10}  {:>11}  {:>11}  {:>10}  {:>11}  {:>11}  {:>10}  note",
        "order",
        "fixed",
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
        let fixed = fixed_frame(
            h.order,
            f.norm() > 0.0,
            b.norm() > 0.0,
            h.torque.norm() > 0.0,
        );
        let _ = write!(
            s,
            "{:>6}  {fixed:>7}  {:>10.3e}  {:>10.3e}  {:>10.3e}",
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
                let mut notes = Vec::new();
                if !st.tuned.is_empty() {
                    let mut note = format!("{} absorber(s) at exact tuning", st.tuned.len());
                    if st.free > 0 {
                        let _ = write!(
                            note,
                            ", {} absorber mode(s) at this order left free (minimum-norm absorber amplitudes shown in --json)",
                            st.free
                        );
                    }
                    notes.push(note);
                }
                if let Err(e) = locked {
                    notes.push(format!("locked rotor: {e}"));
                }
                let (t, tl, tr) = shown(st.translation(), lt, |x| row.is_noise_translation(x));
                let (r, rl, rr) = shown(st.rotation(), lr, |x| row.is_noise_rotation(x));
                let _ = writeln!(
                    s,
                    "  {t:>11}  {tl:>11}  {tr:>10}  {r:>11}  {rl:>11}  {rr:>10}  {}",
                    notes.join("; ")
                );
            }
            (Err(e), _) => {
                let _ = writeln!(s, "  {e}");
            }
        }
    }
    swings_text(&mut s, rows, extras);
    s
}

/// The swings' table and the warnings of `cpva response`.
fn swings_text(s: &mut String, rows: &[Row], extras: &Extras) {
    if extras.swings.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        "\nabsorber swings on their circular paths, the largest in each group: the arc |s| in m and the swing |s| / r in rad and deg; sum: over the orders (a bound on the peak)"
    );
    let _ = writeln!(
        s,
        "{:>14}  {:>6}  {:>11}  {:>11}  {:>11}",
        "absorbers", "order", "arc (m)", "swing (rad)", "swing (deg)"
    );
    let mut warnings = Vec::new();
    for set in &extras.swings {
        // the orders that make at least a hundredth of the sum
        for &(order, arc, swing) in &set.per_order {
            if arc > 0.0 && swing >= 0.01 * set.swing_sum {
                let _ = writeln!(
                    s,
                    "{:>14}  {order:>6}  {arc:>11.4e}  {swing:>11.4e}  {:>11.4}",
                    set.name,
                    swing.to_degrees()
                );
            }
        }
        let _ = writeln!(
            s,
            "{:>14}  {:>6}  {:>11.4e}  {:>11.4e}  {:>11.4}",
            set.name,
            "sum",
            set.arc_sum,
            set.swing_sum,
            set.swing_sum.to_degrees()
        );
        if set.swing_sum >= std::f64::consts::PI {
            warnings.push(format!(
                "{} swings up to {:.3} rad: past the half-turn of its circular path (pi rad), where the absorber would run round the far side; no steady state of this size exists on the path",
                set.name, set.swing_sum
            ));
        } else if set.swing_sum > CHECKED_SWING {
            warnings.push(format!(
                "{} swings up to {:.3} rad ({:.1} deg): beyond {CHECKED_SWING} rad, the largest swing at which the catalogue checks the paths' softening (claim x-large-amplitude); the linear answer is not vouched for there",
                set.name,
                set.swing_sum,
                set.swing_sum.to_degrees()
            ));
        }
    }
    // the orders whose softening could not be followed, by reason
    let mut unfollowed: Vec<(String, Vec<f64>)> = Vec::new();
    for (row, departure) in rows.iter().zip(&extras.departures) {
        match departure {
            Some(Ok(d)) if *d > DEPARTURE_WARNING => warnings.push(format!(
                "order {}: at these swings the circular paths soften (order n (1 - theta^2 / 16)) and move the rotor by {:.1} % of the locked rotor's response (the detuned steady state at held speed): beyond the linear range",
                row.harmonic.order,
                100.0 * d
            )),
            Some(Err(e)) => match unfollowed.iter_mut().find(|(why, _)| why == e) {
                Some((_, orders)) => orders.push(row.harmonic.order),
                None => unfollowed.push((e.clone(), vec![row.harmonic.order])),
            },
            _ => {}
        }
    }
    for (why, orders) in unfollowed {
        let list: Vec<String> = orders.iter().map(|o| o.to_string()).collect();
        let s = if orders.len() > 1 { "s" } else { "" };
        warnings.push(format!(
            "order{s} {}: the paths' softening could not be followed ({why}); the linear answer is not checked against it there",
            list.join(", ")
        ));
    }
    for w in warnings {
        let _ = writeln!(s, "warning: {w}");
    }
}

#[derive(Serialize)]
struct Document<'a> {
    schema: &'static str,
    version: u32,
    speed: f64,
    coordinates: Vec<String>,
    equilibrium: Option<Vec<f64>>,
    mean: Option<MeanDoc<'a>>,
    mean_error: Option<&'a str>,
    swings: Vec<SwingDoc<'a>>,
    orders: Vec<OrderDoc<'a>>,
}

#[derive(Serialize)]
struct MeanDoc<'a> {
    force: [f64; 3],
    deflection: [f64; 2],
    acceleration: f64,
    offsets: &'a [f64],
}

#[derive(Serialize)]
struct SwingDoc<'a> {
    name: &'a str,
    members: &'a [usize],
    orders: Vec<SwingOrderDoc>,
    arc_sum: f64,
    swing_sum: f64,
}

#[derive(Serialize)]
struct SwingOrderDoc {
    order: f64,
    arc: f64,
    swing: f64,
}

#[derive(Serialize)]
struct OrderDoc<'a> {
    order: f64,
    fixed_frame: String,
    departure: Option<f64>,
    departure_error: Option<&'a str>,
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
pub fn json(system: &System, rows: &[Row], extras: &Extras) -> Result<String, serde_json::Error> {
    let doc = Document {
        schema: "cpva-response",
        version: SCHEMA_VERSION,
        speed: system.rotor.speed,
        coordinates: system.coordinates(),
        equilibrium: extras.equilibrium.clone(),
        mean: extras.mean.as_ref().ok().map(|m| MeanDoc {
            force: m.force,
            deflection: m.deflection,
            acceleration: m.acceleration,
            offsets: &m.offsets,
        }),
        mean_error: extras.mean.as_ref().err().map(String::as_str),
        swings: extras
            .swings
            .iter()
            .map(|w| SwingDoc {
                name: &w.name,
                members: &w.members,
                orders: w
                    .per_order
                    .iter()
                    .map(|&(order, arc, swing)| SwingOrderDoc { order, arc, swing })
                    .collect(),
                arc_sum: w.arc_sum,
                swing_sum: w.swing_sum,
            })
            .collect(),
        orders: rows
            .iter()
            .zip(&extras.departures)
            .map(|(row, departure)| {
                let h = &row.harmonic;
                let (f, b) = h.whirls();
                OrderDoc {
                    order: h.order,
                    fixed_frame: fixed_frame(
                        h.order,
                        f.norm() > 0.0,
                        b.norm() > 0.0,
                        h.torque.norm() > 0.0,
                    ),
                    departure: departure.as_ref().and_then(|d| d.as_ref().ok().copied()),
                    departure_error: departure
                        .as_ref()
                        .and_then(|d| d.as_ref().err().map(String::as_str)),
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

/// The CSV of `cpva sweep`: one row per tuning, columns the translation
/// (m) and rotation (rad) at each forced order, the unit in the column's
/// name (empty where there is no steady state), numbers in the shortest
/// form that reads back to the same value.
pub fn sweep_csv(sweep: &Sweep) -> String {
    let mut s = String::from("tuning_order");
    for o in &sweep.orders {
        let _ = write!(s, ",translation_{o}_m,rotation_{o}_rad");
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
