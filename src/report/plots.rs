//! Figures drawn as SVG strings (plotters, SVG backend only). The figures
//! arrive as data ([`crate::claim::figure`]); this module knows axes,
//! marks and colours, nothing of what the points mean.

use crate::claim::figure::{Figure, Frame, Mark};
use plotters::prelude::*;

/// The smallest and largest of finite values (a unit range when they
/// coincide or there are none).
fn extent(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo.is_finite() && hi > lo {
        (lo, hi)
    } else if lo.is_finite() {
        (lo - 0.5, lo + 0.5)
    } else {
        (0.0, 1.0)
    }
}

fn err(e: impl std::fmt::Display) -> String {
    format!("plot: {e}")
}

/// The colours of the layers, in order.
const COLOURS: [RGBColor; 6] = [BLUE, RED, GREEN, MAGENTA, RGBColor(255, 140, 0), BLACK];

/// Draw a figure.
pub fn render(figure: &Figure) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, figure.size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let points = || figure.layers.iter().flat_map(|l| l.points.iter());
        let (x_range, y_range, x_labels) = match figure.frame {
            Frame::Spectrum => {
                let max = points().map(|p| p.0).fold(0.0, f64::max);
                let top = points().map(|p| p.1).fold(0.0, f64::max) * 1.15;
                (-0.5..max + 0.5, 0.0..top, max as usize + 1)
            }
            Frame::Square => {
                let r = points()
                    .map(|p| p.0.abs().max(p.1.abs()))
                    .fold(0.0, f64::max)
                    * 1.6;
                (-r..r, -r..r, 10)
            }
            Frame::Lines => {
                let (x0, x1) = extent(points().map(|p| p.0));
                let (y0, y1) = extent(points().map(|p| p.1));
                let pad = (y1 - y0) * 0.05;
                (x0..x1, y0 - pad..y1 + pad, 10)
            }
        };
        let mut chart = ChartBuilder::on(&root)
            .caption(&figure.caption, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(x_range, y_range)
            .map_err(err)?;
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(&figure.x_desc).y_desc(&figure.y_desc);
        match figure.frame {
            Frame::Spectrum => {
                mesh.x_labels(x_labels)
                    .x_label_formatter(&|x| format!("{x:.0}"))
                    .disable_x_mesh();
            }
            Frame::Square | Frame::Lines => {
                mesh.x_label_formatter(&|v| format!("{:.1}", v + 0.0))
                    .y_label_formatter(&|v| format!("{:.1}", v + 0.0));
            }
        }
        mesh.draw().map_err(err)?;
        for (layer, colour) in figure.layers.iter().zip(COLOURS.iter().cycle()) {
            let colour = *colour;
            match layer.mark {
                Mark::Bars => {
                    chart
                        .draw_series(layer.points.iter().map(|&(x, y)| {
                            Rectangle::new([(x - 0.3, 0.0), (x + 0.3, y)], colour.mix(0.6).filled())
                        }))
                        .map_err(err)?
                        .label(&layer.label)
                        .legend(move |(x, y)| {
                            Rectangle::new([(x, y - 5), (x + 12, y + 5)], colour.mix(0.6).filled())
                        });
                }
                Mark::Crosses => {
                    chart
                        .draw_series(
                            layer
                                .points
                                .iter()
                                .map(|&p| Cross::new(p, 6, colour.stroke_width(2))),
                        )
                        .map_err(err)?
                        .label(&layer.label)
                        .legend(move |(x, y)| Cross::new((x + 6, y), 5, colour.stroke_width(2)));
                }
                Mark::Line | Mark::Path => {
                    chart
                        .draw_series(LineSeries::new(
                            layer.points.iter().copied(),
                            colour.stroke_width(2),
                        ))
                        .map_err(err)?
                        .label(&layer.label)
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
                        });
                    // where the path starts (dot) and where it goes next (triangle)
                    if layer.mark == Mark::Path
                        && let (Some(&start), Some(&later)) =
                            (layer.points.first(), layer.points.get(6))
                    {
                        chart
                            .draw_series([Circle::new(start, 4, colour.filled())])
                            .map_err(err)?;
                        chart
                            .draw_series([TriangleMarker::new(later, 6, colour.filled())])
                            .map_err(err)?;
                    }
                }
            }
        }
        let mut labels = chart.configure_series_labels();
        match figure.frame {
            Frame::Square => {
                labels.position(SeriesLabelPosition::LowerRight);
            }
            Frame::Lines => {
                labels.position(SeriesLabelPosition::UpperRight);
            }
            Frame::Spectrum => {}
        }
        labels
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}
