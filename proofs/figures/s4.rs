//! The figures of §4: the tuning sweep of one group and the compromise
//! tuning of a group near `jN`.

use super::four_bladed;
use crate::claim::figure::{Figure, Frame, Layer, Mark, Scale};

/// One group of four absorbers on the four-bladed rotor of
/// `examples/four-bladed-3-5.toml` (its first group alone), swept from
/// order 2 to 6: the rotor's `|A_1|` (translation at order 3), `|B_1|`
/// (at 5) and `|E_1|` (rotation at 4), each relative to the same rotor with
/// the absorbers locked, from the steady solver the tuning claims use.
pub(super) fn tuning_sweep() -> Result<Figure, String> {
    let mut loads = four_bladed();
    loads.radius = 1.2;
    let system = crate::system::SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(4, 0.5, 0.3, 3.0, 0.0)
        .substructures(loads)
        .build()
        .map_err(|e| e.to_string())?;
    let sweep = crate::response::table::sweep(&system, 0, (2.0, 6.0), 801, &mut |_| {})?;
    let index = |order: f64| {
        sweep
            .orders
            .iter()
            .position(|&o| o == order)
            .ok_or(format!("order {order} is not forced"))
    };
    let mut layers = Vec::new();
    for (label, order, rotation) in [
        ("|A_1|: translation at order 3 (jN - 1)", 3.0, false),
        ("|E_1|: rotation at order 4 (jN)", 4.0, true),
        ("|B_1|: translation at order 5 (jN + 1)", 5.0, false),
    ] {
        let k = index(order)?;
        let base = if rotation {
            sweep.locked[k].1
        } else {
            sweep.locked[k].0
        }
        .filter(|b| *b > 0.0)
        .ok_or(format!("no locked response at order {order}"))?;
        let points = sweep
            .points
            .iter()
            .filter_map(|p| {
                let v = if rotation {
                    p.rotation[k]
                } else {
                    p.translation[k]
                }?;
                // an exact zero stays (minus infinity: drawn on the floor)
                Some((p.tuning, (v / base).log10()))
            })
            .collect();
        layers.push(Layer {
            label: label.into(),
            mark: Mark::Line,
            points,
        });
    }
    Ok(Figure {
        name: "tuning-sweep",
        caption: "N = 4, one group of four absorbers: the rotor against its tuning order".into(),
        x_desc: "tuning order n_g of the group".into(),
        y_desc: "amplitude / absorbers locked".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}

/// One group of four tuned to `jN + 0.3` on a rotor at twice its bearing
/// critical speed, absorbers of 2 % of the rotor's mass each: `|A_j|`,
/// `|E_j|`, `|B_j|` over the locked rotor's against `jN` (`j = 1`), with
/// the large-`jN` law of `B_j`, `4 (1 - delta) / (eps jN)`, and the
/// threshold `eps jN = 8 (1 - delta)` past which `B_j` falls below the
/// locked level (s4-compromise-tuning).
pub(super) fn compromise() -> Result<Figure, String> {
    use crate::proofs::s4::compromise_tuning::CompromiseCase;
    let delta = 0.3;
    let mut curves: [Vec<(f64, f64)>; 3] = Default::default();
    let mut asymptote = Vec::new();
    let mut eps = 0.0;
    let mut jn = 8u32;
    while jn <= 500 {
        let case =
            CompromiseCase::example(jn, 1, delta, 0.02).ok_or(format!("no layout at jN = {jn}"))?;
        eps = case.mass_fraction();
        let x = f64::from(jn).log10();
        for (curve, r) in curves.iter_mut().zip(case.ratios()?) {
            if r > 0.0 {
                curve.push((x, r.log10()));
            }
        }
        asymptote.push((x, (4.0 * (1.0 - delta) / (eps * f64::from(jn))).log10()));
        jn += if jn < 100 { 1 } else { 10 };
    }
    let threshold = (8.0 * (1.0 - delta) / eps).log10();
    let [a, e, b] = curves;
    let line = |label: &str, points| Layer {
        label: label.into(),
        mark: Mark::Line,
        points,
    };
    Ok(Figure {
        name: "compromise",
        caption: "one group of four at jN + 0.3, absorbers of 2 % of the rotor mass each: harmonic j against jN".into(),
        x_desc: "jN".into(),
        y_desc: "amplitude / absorbers locked".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers: vec![
            line("|A_j|: forward whirl at jN - 1", a),
            line("|E_j|: rotation at jN", e),
            line("|B_j|: backward whirl at jN + 1", b),
            line("large jN law of |B_j|: 4 (1 - delta) / (eps jN)", asymptote),
            Layer {
                label: "eps jN = 8 (1 - delta): |B_j| at the locked level".into(),
                mark: Mark::Markers,
                points: vec![(threshold, 0.0)],
            },
        ],
            x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}
