//! The figures of §2: the net loads of the substructures, directly summed,
//! against the printed closed forms (Eqs. (4)-(7)).

use super::four_bladed;
use crate::claim::Form;
use crate::claim::figure::{Figure, Frame, Layer, Mark};
use crate::system::{NetLoads, Substructures};
use std::f64::consts::TAU;

fn net(l: &Substructures) -> Result<NetLoads, String> {
    l.net_loads(0.0)
}

/// |F_x| per order for N = 4: the direct sum against Eq. (4) as printed.
pub(super) fn force_spectrum() -> Result<Figure, String> {
    let loads = four_bladed();
    let direct = net(&loads)?;
    let printed = crate::proofs::s2::eq04::spectrum(&loads, Form::Printed);
    let max = direct.fx.max_order();
    Ok(Figure {
        name: "force-spectrum",
        caption: "N = 4: harmonic content of F_x".into(),
        x_desc: "order n (multiples of the rotor speed)".into(),
        y_desc: "amplitude".into(),
        size: (640, 320),
        frame: Frame::Spectrum,
        layers: vec![
            Layer {
                label: "direct sum over the substructures".into(),
                mark: Mark::Bars,
                points: (0..=max)
                    .map(|n| (n as f64, direct.fx.amplitude(n)))
                    .collect(),
            },
            Layer {
                label: "Eq. (4) as printed".into(),
                mark: Mark::Markers,
                points: (0..=max)
                    .filter(|&n| printed.amplitude(n) > 0.0)
                    .map(|n| (n as f64, printed.amplitude(n)))
                    .collect(),
            },
        ],
        ..Figure::default()
    })
}

/// The tip of the force vector over one revolution for single orders: a
/// forward circle (N = 4, order 3), a backward circle (N = 4, order 5), and
/// an ellipse where both whirls share the order (N = 2, order 3).
pub(super) fn force_orbits() -> Result<Figure, String> {
    let four = net(&four_bladed())?;
    let mut two = four_bladed();
    two.n = 2;
    let two = net(&two)?;
    let orbit = |n: &NetLoads, order: usize| -> Vec<(f64, f64)> {
        (0..=120)
            .map(|k| {
                let theta = TAU * k as f64 / 120.0 / order as f64;
                let at = |s: &crate::numeric::Spectrum| {
                    let (sn, cs) = (order as f64 * theta).sin_cos();
                    s.cos[order] * cs + s.sin[order] * sn
                };
                (at(&n.fx), at(&n.fy))
            })
            .collect()
    };
    let path = |points, label: &str| Layer {
        label: label.into(),
        mark: Mark::Path,
        points,
    };
    Ok(Figure {
        name: "force-orbits",
        caption: "force orbits in the rotor frame (one period)".into(),
        x_desc: "F_x".into(),
        y_desc: "F_y".into(),
        size: (520, 460),
        frame: Frame::Square,
        layers: vec![
            path(orbit(&four, 3), "N = 4, order 3 = N - 1: forward whirl"),
            path(orbit(&four, 5), "N = 4, order 5 = N + 1: backward whirl"),
            path(orbit(&two, 3), "N = 2, order 3 = 2N - 1 = N + 1: both"),
        ],
        ..Figure::default()
    })
}
