//! Plots for the book, as SVG strings (plotters, SVG backend only).
//!
//! Each plot is computed when the book is built, from the same code the
//! claims check: the directly summed loads of [`crate::system`] against the
//! printed closed forms.

use crate::claim::strategy::LoadCase;
use crate::system::{NetLoads, Substructures};
use plotters::prelude::*;
use std::f64::consts::TAU;

/// The plots the book can ask for.
pub const PLOTS: &[&str] = &["force-spectrum", "force-orbits"];

/// Draw the named plot.
pub fn render(name: &str) -> Result<String, String> {
    match name {
        "force-spectrum" => force_spectrum(),
        "force-orbits" => force_orbits(),
        other => Err(format!(
            "unknown plot '{other}' (known: {})",
            PLOTS.join(", ")
        )),
    }
}

fn err(e: impl std::fmt::Display) -> String {
    format!("plot: {e}")
}

/// Loads of a four-bladed rotor with every harmonic up to 14 present:
/// `P_i = 1/i`, `T_i = 1/(2i)`, `Q_i = S_i = 0`.
fn four_bladed() -> Substructures {
    let len = 15;
    let mut l = LoadCase::sparse(4, &[]).loads;
    l.p = (0..len)
        .map(|i| if i == 0 { 0.0 } else { 1.0 / i as f64 })
        .collect();
    l.q = vec![0.0; len];
    l.s = vec![0.0; len];
    l.t = (0..len)
        .map(|i| if i == 0 { 0.0 } else { 0.5 / i as f64 })
        .collect();
    l
}

fn net(l: &Substructures) -> Result<NetLoads, String> {
    l.net_loads(0.0)
}

/// |F_x| per order for N = 4: the direct sum against Eq. (4) as printed.
fn force_spectrum() -> Result<String, String> {
    let loads = four_bladed();
    let direct = net(&loads)?;
    let printed = crate::proofs::s2_common::closed_form_spectrum(
        &loads,
        crate::proofs::s2_common::ForceForm::printed(loads.n),
        |(p, q, s, t)| (p - t, q + s),
        |(p, q, s, t)| (p + t, q - s),
    );
    let max = direct.fx.max_order();
    let top = (0..=max)
        .map(|n| direct.fx.amplitude(n))
        .fold(0.0, f64::max)
        * 1.15;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption("N = 4: harmonic content of F_x", ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(-0.5f64..(max as f64 + 0.5), 0f64..top)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("order n (multiples of the rotor speed)")
            .y_desc("amplitude")
            .x_labels(max + 1)
            .x_label_formatter(&|x| format!("{x:.0}"))
            .disable_x_mesh()
            .draw()
            .map_err(err)?;
        chart
            .draw_series((0..=max).map(|n| {
                let x = n as f64;
                Rectangle::new(
                    [(x - 0.3, 0.0), (x + 0.3, direct.fx.amplitude(n))],
                    BLUE.mix(0.6).filled(),
                )
            }))
            .map_err(err)?
            .label("direct sum over the substructures")
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], BLUE.mix(0.6).filled()));
        chart
            .draw_series(
                (0..=max)
                    .filter(|&n| printed.amplitude(n) > 0.0)
                    .map(|n| Cross::new((n as f64, printed.amplitude(n)), 6, RED.stroke_width(2))),
            )
            .map_err(err)?
            .label("Eq. (4) as printed")
            .legend(|(x, y)| Cross::new((x + 6, y), 5, RED.stroke_width(2)));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The tip of the force vector over one revolution for single orders: a
/// forward circle (N = 4, order 3), a backward circle (N = 4, order 5), and
/// an ellipse where both whirls share the order (N = 2, order 3).
fn force_orbits() -> Result<String, String> {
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
    let curves = [
        (
            orbit(&four, 3),
            "N = 4, order 3 = N - 1: forward whirl",
            BLUE,
        ),
        (
            orbit(&four, 5),
            "N = 4, order 5 = N + 1: backward whirl",
            RED,
        ),
        (
            orbit(&two, 3),
            "N = 2, order 3 = 2N - 1 = N + 1: both",
            GREEN,
        ),
    ];
    let r = curves
        .iter()
        .flat_map(|(c, _, _)| c.iter().map(|(x, y)| x.abs().max(y.abs())))
        .fold(0.0, f64::max)
        * 1.6;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (520, 460)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "force orbits in the rotor frame (one period)",
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(-r..r, -r..r)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("F_x")
            .y_desc("F_y")
            .x_label_formatter(&|v| format!("{:.1}", v + 0.0))
            .y_label_formatter(&|v| format!("{:.1}", v + 0.0))
            .draw()
            .map_err(err)?;
        for (points, label, color) in curves {
            let start = points[0];
            let later = points[6];
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(2)))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                });
            // where the orbit starts (dot) and where it goes next (triangle)
            chart
                .draw_series([Circle::new(start, 4, color.filled())])
                .map_err(err)?;
            chart
                .draw_series([TriangleMarker::new(later, 6, color.filled())])
                .map_err(err)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_plot_draws_and_unknown_ones_are_refused() {
        for name in super::PLOTS {
            let svg = super::render(name).unwrap();
            assert!(svg.starts_with("<svg"), "{name}");
        }
        assert!(super::render("nope").is_err());
    }
}
