//! Figures drawn as SVG strings (plotters, SVG backend only). The figures
//! arrive as data ([`crate::claim::figure`]); this module knows axes,
//! marks and colours, nothing of what the points mean.
//!
//! One style for the book and every `--plot`: tick labels chosen from the
//! ticks themselves (never two equal, a common power of ten moved to the
//! axis title), logarithmic axes in whole decades labelled `10^k`, exact
//! zeros of a logarithmic axis drawn on its floor with their own marker,
//! a colour-blind-safe palette (Okabe and Ito) with a line style and a
//! marker shape per layer, every layer named in a legend below the data,
//! and a caption wrapped to the width.

use crate::claim::figure::{Figure, Frame, Layer, Mark, Scale};
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::ops::Range;

/// What a drawing holds, read back by the tests: per panel, the tick
/// labels of each axis as drawn, and per layer its legend text and how many
/// of its points were drawn.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawn {
    /// The panels, top to bottom.
    pub panels: Vec<DrawnPanel>,
}

/// One panel of a [`Drawn`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawnPanel {
    /// The x axis's tick labels, left to right.
    pub x_ticks: Vec<String>,
    /// The y axis's tick labels, bottom to top.
    pub y_ticks: Vec<String>,
    /// The axis titles as drawn (with a moved power of ten).
    pub titles: (String, String),
    /// Per layer: the legend's text and the number of points drawn.
    pub legend: Vec<(String, usize)>,
}

fn err(e: impl std::fmt::Display) -> String {
    format!("plot: {e}")
}

/// The Okabe-Ito palette without its yellow (too pale on white).
const COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
];

/// Dash and gap lengths of the line styles (0: solid), in turn.
const DASHES: [(u32, u32); 4] = [(0, 0), (9, 5), (2, 4), (16, 5)];

/// The style of layer `i`: its colour and its dash.
fn colour(i: usize) -> RGBColor {
    COLOURS[i % COLOURS.len()]
}

fn dash(i: usize) -> (u32, u32) {
    // seven colours and four dashes: no two of the first 28 layers alike
    DASHES[i % DASHES.len()]
}

/// Superscript digits for `10^k`.
fn superscript(k: i64) -> String {
    k.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// The power of ten `10^k` as an axis label.
fn decade(k: i64) -> String {
    format!("10{}", superscript(k))
}

/// An axis: its range, its ticks and their labels, and a power of ten
/// moved from the labels to the title.
#[derive(Clone, Debug)]
struct Axis {
    lo: f64,
    hi: f64,
    ticks: Vec<f64>,
    labels: Vec<String>,
    factor: Option<String>,
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;
    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        RangedCoordf64::from(self.lo..self.hi).map(value, limit)
    }
    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.max_num_points() == 0 {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }
    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

impl plotters::coord::ranged1d::ValueFormatter<f64> for Axis {
    // only reached without a label formatter, which every mesh here has
    fn format(value: &f64) -> String {
        format!("{value}")
    }
}

impl Axis {
    /// The label of a tick (what plotters asks for by value).
    fn label(&self, v: f64) -> String {
        let tol = (self.hi - self.lo).abs() * 1e-9;
        self.ticks
            .iter()
            .position(|t| (t - v).abs() <= tol)
            .map(|k| self.labels[k].clone())
            .unwrap_or_default()
    }

    fn title(&self, desc: &str) -> String {
        match &self.factor {
            Some(f) if desc.is_empty() => f.clone(),
            Some(f) => format!("{desc}, {f}"),
            None => desc.to_string(),
        }
    }
}

/// The step of about `target` ticks over `span`: 1, 2, 2.5 or 5 times a
/// power of ten.
fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    let magnitude = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw * (1.0 - 1e-12))
        .unwrap_or(10.0 * magnitude)
}

/// The fewest decimals that write `x` exactly to one part in a million of
/// itself (at most 12).
fn decimals(x: f64) -> usize {
    (0..12)
        .find(|&d| {
            let scaled = x * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() <= 1e-6 * scaled.abs()
        })
        .unwrap_or(12)
}

/// Ticks at a nice step over `lo..hi`, labelled with as many decimals as
/// the step needs, a power of ten in thousands moved to the title when the
/// values are very small or very large.
fn linear_axis(lo: f64, hi: f64, target: usize) -> Axis {
    let step = nice_step(hi - lo, target);
    let first = (lo / step).ceil();
    let ticks: Vec<f64> = (0..)
        .map(|k| (first + f64::from(k)) * step)
        .take_while(|t| *t <= hi + 1e-9 * step)
        .take(64)
        .collect();
    let big = lo.abs().max(hi.abs());
    let mut exponent = if big >= 1e4 || (big < 1e-2 && big > 0.0) {
        3 * (big.log10() / 3.0).floor() as i32
    } else {
        0
    };
    // a large value that moves by little (1e6 to 1e6 + 3) keeps its digits
    if exponent > 0 && decimals(step / 10f64.powi(exponent)) > 3 {
        exponent = 0;
    }
    let scale = 10f64.powi(exponent);
    let d = decimals(step / scale);
    let labels = ticks
        .iter()
        .map(|t| {
            let v = t / scale;
            let s = format!("{v:.d$}");
            // no "-0" or "-0.00", and a minus sign, not a hyphen
            if s.trim_start_matches('-')
                .chars()
                .all(|c| c == '0' || c == '.')
            {
                s.trim_start_matches('-').to_string()
            } else {
                s.replace('-', "−")
            }
        })
        .collect();
    Axis {
        lo,
        hi,
        ticks,
        labels,
        factor: (exponent != 0).then(|| format!("×{}", decade(i64::from(exponent)))),
    }
}

/// A value written with one significant digit as a label of a logarithmic
/// axis (`m·10^k`, plain between 0.01 and 1000).
fn log_label(m: f64, k: i64) -> String {
    if (-2..=3).contains(&k) {
        let v = m * 10f64.powi(k as i32);
        let d = decimals(v);
        format!("{v:.d$}")
    } else if m == 1.0 {
        decade(k)
    } else {
        format!("{m}·{}", decade(k))
    }
}

/// Ticks of an axis whose values are base-10 logarithms: whole decades
/// where the range spans two or more, else the 1-2-5 (or 1 to 9) values
/// of each decade, else linear ticks of the quantity itself.
fn log_axis(lo: f64, hi: f64) -> Axis {
    let span = hi - lo;
    let decades = || (lo.ceil() as i64..=hi.floor() as i64).filter(|k| (*k as f64) >= lo);
    if span >= 2.0 {
        let per = [1, 2, 3, 4, 5, 10, 20, 50, 100]
            .into_iter()
            .find(|s| span / f64::from(*s) <= 8.0)
            .unwrap_or(100);
        let ks: Vec<i64> = decades().filter(|k| k % i64::from(per) == 0).collect();
        if ks.len() >= 3 {
            return Axis {
                lo,
                hi,
                ticks: ks.iter().map(|&k| k as f64).collect(),
                labels: ks.iter().map(|&k| decade(k)).collect(),
                factor: None,
            };
        }
    }
    for mantissas in [
        &[1.0f64, 2.0, 5.0][..],
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    ] {
        let mut ticks = Vec::new();
        let mut labels = Vec::new();
        for k in (lo.floor() as i64)..=(hi.ceil() as i64) {
            for &m in mantissas {
                let v = m.log10() + k as f64;
                if v >= lo - 1e-12 && v <= hi + 1e-12 {
                    ticks.push(v);
                    labels.push(log_label(m, k));
                }
            }
        }
        if ticks.len() >= 3 {
            return Axis {
                lo,
                hi,
                ticks,
                labels,
                factor: None,
            };
        }
    }
    // less than a factor of two: linear ticks of the quantity itself
    let plain = linear_axis(10f64.powf(lo), 10f64.powf(hi), 5);
    Axis {
        lo,
        hi,
        ticks: plain.ticks.iter().map(|t| t.log10()).collect(),
        labels: plain.labels,
        factor: plain.factor,
    }
}

/// Integer ticks, one per order where they fit (a spectrum's x axis).
fn integer_axis(max: f64) -> Axis {
    let top = max.max(0.0).round() as i64;
    let every = (top / 24 + 1).max(1);
    let ks: Vec<i64> = (0..=top).filter(|k| k % every == 0).collect();
    Axis {
        lo: -0.5,
        hi: top as f64 + 0.5,
        ticks: ks.iter().map(|&k| k as f64).collect(),
        labels: ks.iter().map(|k| k.to_string()).collect(),
        factor: None,
    }
}

/// The smallest and largest of finite values, or `None`.
fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    lo.is_finite().then_some((lo, hi))
}

/// A range with room around its data (a unit range about a single value,
/// `0..1` without data).
fn padded(range: Option<(f64, f64)>, pad: f64) -> (f64, f64) {
    match range {
        Some((lo, hi)) if hi > lo => {
            let p = (hi - lo) * pad;
            (lo - p, hi + p)
        }
        Some((lo, _)) => (lo - 0.5, lo + 0.5),
        None => (0.0, 1.0),
    }
}

/// Whether a layer has an exact zero to mark (minus infinity on a
/// logarithmic y axis).
fn zeros(layer: &Layer, scale: Scale) -> usize {
    if scale != Scale::Log10 {
        return 0;
    }
    layer
        .points
        .iter()
        .filter(|p| p.0.is_finite() && p.1 == f64::NEG_INFINITY)
        .count()
}

/// The legend text of a layer: its label, and what its marks mean where
/// they are not plain.
fn legend_text(layer: &Layer, scale: Scale) -> String {
    let finite = layer
        .points
        .iter()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .count();
    let zero = zeros(layer, scale);
    if finite == 0 && zero > 0 {
        format!("{} (exactly 0 everywhere: ▼ on the floor)", layer.label)
    } else if zero > 0 {
        format!("{} (▼ on the floor: exactly 0)", layer.label)
    } else if finite == 0 {
        format!("{} (no value in this range)", layer.label)
    } else {
        layer.label.clone()
    }
}

/// The axes of a panel.
fn axes(panel: &Figure) -> (Axis, Axis) {
    let points = || panel.layers.iter().flat_map(|l| l.points.iter());
    match panel.frame {
        Frame::Spectrum => {
            let max = points()
                .map(|p| p.0)
                .filter(|v| v.is_finite())
                .fold(0.0, f64::max);
            let top = points()
                .map(|p| p.1)
                .filter(|v| v.is_finite())
                .fold(0.0, f64::max);
            let top = if top > 0.0 { top * 1.15 } else { 1.0 };
            (integer_axis(max), linear_axis(0.0, top, 6))
        }
        Frame::Square => {
            let r = points()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|p| p.0.abs().max(p.1.abs()))
                .fold(0.0, f64::max);
            let r = if r > 0.0 { r * 1.15 } else { 1.0 };
            (linear_axis(-r, r, 6), linear_axis(-r, r, 6))
        }
        Frame::Lines => {
            let (x0, x1) = padded(extent(points().map(|p| p.0)), 0.0);
            let (mut y0, y1) = padded(extent(points().map(|p| p.1)), 0.05);
            let has_zero = panel.layers.iter().any(|l| zeros(l, panel.y_scale) > 0);
            if has_zero {
                // the floor, where exact zeros sit, below every value
                y0 -= ((y1 - y0) * 0.08).max(0.3);
            }
            let x = match panel.x_scale {
                Scale::Linear => linear_axis(x0, x1, 8),
                Scale::Log10 => log_axis(x0, x1),
            };
            let y = match panel.y_scale {
                Scale::Linear => linear_axis(y0, y1, 6),
                Scale::Log10 => log_axis(y0, y1),
            };
            (x, y)
        }
    }
}

/// Approximate width in pixels of a text at a font size.
fn text_width(text: &str, size: f64) -> f64 {
    text.chars().count() as f64 * size * 0.5
}

/// A caption broken into lines that fit the width.
fn wrap(text: &str, width: f64, size: f64) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split_whitespace() {
        let last = lines.last_mut().expect("one line");
        let candidate = if last.is_empty() {
            word.to_string()
        } else {
            format!("{last} {word}")
        };
        if text_width(&candidate, size) > width && !last.is_empty() {
            lines.push(word.to_string());
        } else {
            *last = candidate;
        }
    }
    lines
}

const LEGEND_FONT: f64 = 12.0;
const LEGEND_ROW: i32 = 18;
const LEGEND_SAMPLE: i32 = 30;

/// The legend entries laid out in rows: per entry, its row and its x.
fn legend_layout(texts: &[String], width: f64) -> (Vec<(i32, i32)>, i32) {
    let mut at = Vec::new();
    let (mut row, mut x) = (0, 12.0);
    for t in texts {
        let w = f64::from(LEGEND_SAMPLE) + 8.0 + text_width(t, LEGEND_FONT) + 18.0;
        if x + w > width && x > 12.0 {
            row += 1;
            x = 12.0;
        }
        at.push((row, x as i32));
        x += w;
    }
    let rows = if texts.is_empty() { 0 } else { row + 1 };
    (at, rows)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<Axis, Axis>>;

/// Markers of shape `i` at data points.
fn draw_markers(
    chart: &mut Chart,
    i: usize,
    points: &[(f64, f64)],
    size: i32,
    c: RGBColor,
) -> Result<(), String> {
    let stroke = c.stroke_width(if size > 2 { 2 } else { 1 });
    let at = points.iter().copied();
    match i % 4 {
        0 => chart
            .draw_series(at.map(|p| EmptyElement::at(p) + Cross::new((0, 0), size, stroke)))
            .map(|_| ()),
        1 => chart
            .draw_series(at.map(|p| EmptyElement::at(p) + Circle::new((0, 0), size, stroke)))
            .map(|_| ()),
        2 => chart
            .draw_series(
                at.map(|p| EmptyElement::at(p) + TriangleMarker::new((0, 0), size + 1, c.filled())),
            )
            .map(|_| ()),
        _ => chart
            .draw_series(at.map(|p| {
                EmptyElement::at(p) + Rectangle::new([(-size, -size), (size, size)], stroke)
            }))
            .map(|_| ()),
    }
    .map_err(err)
}

/// A marker of shape `i` at a backend point.
fn marker(area: &Area, i: usize, at: (i32, i32), size: i32, c: RGBColor) -> Result<(), String> {
    let stroke = c.stroke_width(2);
    match i % 4 {
        0 => area.draw(&Cross::new(at, size, stroke)),
        1 => area.draw(&Circle::new(at, size, stroke)),
        2 => area.draw(&TriangleMarker::new(at, size + 1, c.filled())),
        _ => area.draw(&Rectangle::new(
            [(at.0 - size, at.1 - size), (at.0 + size, at.1 + size)],
            stroke,
        )),
    }
    .map_err(err)
}

/// The sample of a layer's style in the legend.
fn legend_sample(area: &Area, layer: &Layer, i: usize, at: (i32, i32)) -> Result<(), String> {
    let c = colour(i);
    let (x, y) = at;
    match layer.mark {
        Mark::Bars => area
            .draw(&Rectangle::new(
                [(x + 8, y - 5), (x + 22, y + 5)],
                c.mix(0.6).filled(),
            ))
            .map_err(err),
        Mark::Markers => marker(area, i, (x + 15, y), 4, c),
        Mark::Line | Mark::Path => {
            let (d, g) = dash(i);
            let points = vec![(x, y), (x + LEGEND_SAMPLE, y)];
            if d == 0 {
                area.draw(&PathElement::new(points, c.stroke_width(2)))
                    .map_err(err)
            } else {
                area.draw(&plotters::element::DashedPathElement::new(
                    points,
                    d as i32,
                    g as i32,
                    c.stroke_width(2),
                ))
                .map_err(err)
            }
        }
    }
}

/// The pieces of a layer's line between gaps, exact zeros put on `floor`.
fn segments(layer: &Layer, floor: Option<f64>) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for &(x, y) in &layer.points {
        let y = match (y, floor) {
            (y, Some(f)) if y == f64::NEG_INFINITY => f,
            (y, _) => y,
        };
        if x.is_finite() && y.is_finite() {
            out.last_mut().expect("one segment").push((x, y));
        } else if !out.last().expect("one segment").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

/// Draw one panel into its area (plot above, legend below).
fn panel(
    area: &Area,
    figure: &Figure,
    legend_rows: i32,
    index_base: usize,
) -> Result<DrawnPanel, String> {
    let (w, h) = area.dim_in_pixel();
    let legend_h = legend_rows * LEGEND_ROW + if legend_rows > 0 { 8 } else { 0 };
    let (plot, legend) = area.split_vertically(h as i32 - legend_h);
    let (x_axis, y_axis) = axes(figure);
    let y_label_width = y_axis
        .labels
        .iter()
        .map(|l| text_width(l, 13.0))
        .fold(0.0, f64::max);
    let titles = (x_axis.title(&figure.x_desc), y_axis.title(&figure.y_desc));
    let floor = (figure.y_scale == Scale::Log10).then_some(y_axis.lo);
    let mut chart = ChartBuilder::on(&plot)
        .margin(8)
        .margin_right(18)
        .x_label_area_size(42)
        .y_label_area_size((y_label_width + 34.0) as u32)
        .build_cartesian_2d(x_axis.clone(), y_axis.clone())
        .map_err(err)?;
    {
        let fx = |v: &f64| x_axis.label(*v);
        let fy = |v: &f64| y_axis.label(*v);
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(&titles.0)
            .y_desc(&titles.1)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .bold_line_style(BLACK.mix(0.12))
            .light_line_style(TRANSPARENT)
            .x_labels(x_axis.ticks.len())
            .y_labels(y_axis.ticks.len());
        if figure.frame == Frame::Spectrum {
            mesh.disable_x_mesh();
        }
        mesh.draw().map_err(err)?;
    }
    let mut legend_entries = Vec::new();
    for (k, layer) in figure.layers.iter().enumerate() {
        let i = index_base + k;
        let c = colour(i);
        let mut drawn = 0;
        match layer.mark {
            Mark::Bars => {
                let bars: Vec<_> = layer
                    .points
                    .iter()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .map(|&(x, y)| {
                        Rectangle::new([(x - 0.3, 0.0), (x + 0.3, y)], c.mix(0.6).filled())
                    })
                    .collect();
                drawn += bars.len();
                chart.draw_series(bars).map_err(err)?;
            }
            Mark::Markers => {
                let size = if layer.points.len() > 400 { 2 } else { 4 };
                let points: Vec<(f64, f64)> = layer
                    .points
                    .iter()
                    .map(|&(x, y)| match floor {
                        Some(f) if y == f64::NEG_INFINITY => (x, f),
                        _ => (x, y),
                    })
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .collect();
                drawn += points.len();
                draw_markers(&mut chart, i, &points, size, c)?;
            }
            Mark::Line | Mark::Path => {
                let (d, g) = dash(i);
                for segment in segments(layer, floor) {
                    drawn += segment.len();
                    if d == 0 || segment.len() < 2 {
                        chart
                            .draw_series(LineSeries::new(segment, c.stroke_width(2)))
                            .map_err(err)?;
                    } else {
                        chart
                            .draw_series(DashedLineSeries::new(
                                segment,
                                d as i32,
                                g as i32,
                                c.stroke_width(2),
                            ))
                            .map_err(err)?;
                    }
                }
                // where the path starts (dot) and where it goes next (triangle)
                if layer.mark == Mark::Path
                    && let (Some(&start), Some(&later)) =
                        (layer.points.first(), layer.points.get(6))
                {
                    chart
                        .draw_series([Circle::new(start, 4, c.filled())])
                        .map_err(err)?;
                    chart
                        .draw_series([TriangleMarker::new(later, 6, c.filled())])
                        .map_err(err)?;
                }
            }
        }
        // exact zeros: a downward triangle on the floor (at most about 16
        // of them along a run of zeros, which the line already follows)
        if let Some(f) = floor {
            let on_floor: Vec<(f64, f64)> = layer
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1 == f64::NEG_INFINITY)
                .map(|p| (p.0, f))
                .collect();
            let every = on_floor.len().div_ceil(16).max(1);
            let on_floor: Vec<(f64, f64)> = on_floor.into_iter().step_by(every).collect();
            chart
                .draw_series(on_floor.iter().map(|&p| {
                    EmptyElement::at(p)
                        + Polygon::new(vec![(-6, -11), (6, -11), (0, -1)], c.filled())
                }))
                .map_err(err)?;
        }
        legend_entries.push((legend_text(layer, figure.y_scale), drawn));
    }
    // the legend, below the data
    let texts: Vec<String> = legend_entries.iter().map(|e| e.0.clone()).collect();
    let (at, _) = legend_layout(&texts, f64::from(w));
    for (k, ((row, x), text)) in at.iter().zip(&texts).enumerate() {
        let y = 6 + row * LEGEND_ROW + LEGEND_ROW / 2;
        legend_sample(&legend, &figure.layers[k], index_base + k, (*x, y))?;
        legend
            .draw(&Text::new(
                text.clone(),
                (x + LEGEND_SAMPLE + 8, y - 7),
                ("sans-serif", LEGEND_FONT).into_font().color(&BLACK),
            ))
            .map_err(err)?;
    }
    Ok(DrawnPanel {
        x_ticks: x_axis.labels.clone(),
        y_ticks: y_axis.labels.clone(),
        titles,
        legend: legend_entries,
    })
}

/// Draw a figure.
pub fn render(figure: &Figure) -> Result<String, String> {
    render_drawn(figure).map(|(svg, _)| svg)
}

/// Draw a figure, and say what was drawn (for the tests of the style).
pub fn render_drawn(figure: &Figure) -> Result<(String, Drawn), String> {
    let panels: Vec<&Figure> = std::iter::once(figure).chain(&figure.panels).collect();
    let width = f64::from(figure.size.0);
    let caption_size = 16.0;
    let caption = wrap(&figure.caption, width - 24.0, caption_size);
    let caption_h = if figure.caption.is_empty() {
        4
    } else {
        caption.len() as i32 * 20 + 10
    };
    let rows: Vec<i32> = panels
        .iter()
        .map(|p| {
            let texts: Vec<String> = p.layers.iter().map(|l| legend_text(l, p.y_scale)).collect();
            legend_layout(&texts, width).1
        })
        .collect();
    let legends: i32 = rows.iter().map(|r| r * LEGEND_ROW + 8).sum();
    let n = panels.len() as i32;
    let height = (figure.size.1 as i32).max(caption_h + legends + n * 170);
    let mut svg = String::new();
    let mut drawn = Drawn::default();
    {
        let root =
            SVGBackend::with_string(&mut svg, (figure.size.0, height as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        for (k, line) in caption.iter().enumerate() {
            root.draw(&Text::new(
                line.clone(),
                (
                    ((width - text_width(line, caption_size)) / 2.0).max(4.0) as i32,
                    6 + 20 * k as i32,
                ),
                ("sans-serif", caption_size).into_font().color(&BLACK),
            ))
            .map_err(err)?;
        }
        let (_, mut rest) = root.split_vertically(caption_h);
        let plots = (height - caption_h - legends) / n;
        for (k, p) in panels.iter().enumerate() {
            let own = plots + rows[k] * LEGEND_ROW + 8;
            let (this, below) = rest.split_vertically(own);
            // each panel has its own legend: its styles start again
            drawn.panels.push(panel(&this, p, rows[k], 0)?);
            rest = below;
        }
        root.present().map_err(err)?;
    }
    Ok((svg, drawn))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distinct(labels: &[String]) -> bool {
        let mut seen = std::collections::BTreeSet::new();
        labels.iter().all(|l| seen.insert(l.clone()))
    }

    #[test]
    fn linear_ticks_are_distinct_on_narrow_and_tiny_ranges() {
        for (lo, hi) in [
            (4.8, 5.2),
            (4.99, 5.01),
            (-1.2e-5, 1.3e-5),
            (0.0, 1.0),
            (1e6, 1e6 + 3.0),
            (-3.0, 250.0),
            (2.0, 6.0),
        ] {
            let a = linear_axis(lo, hi, 8);
            assert!(a.ticks.len() >= 3, "{lo}..{hi}: {:?}", a.ticks);
            assert!(distinct(&a.labels), "{lo}..{hi}: {:?}", a.labels);
            assert!(a.ticks.iter().all(|t| *t >= lo && *t <= hi));
        }
        // values of 1e-5 read as 1.0 to 1.3 with the power in the title
        let a = linear_axis(-1.2e-5, 1.3e-5, 6);
        assert_eq!(a.factor.as_deref(), Some("×10⁻⁶"));
        assert!(a.labels.contains(&"10".to_string()), "{:?}", a.labels);
        // 4.99..5.01 in steps of 0.0025 needs four decimals
        let a = linear_axis(4.99, 5.01, 8);
        assert!(a.labels.iter().any(|l| l == "5.0000"), "{:?}", a.labels);
        // no negative zero
        let a = linear_axis(-1.0, 1.0, 4);
        assert!(a.labels.contains(&"0.0".to_string()), "{:?}", a.labels);
        assert!(a.labels.contains(&"−1.0".to_string()), "{:?}", a.labels);
    }

    #[test]
    fn log_ticks_are_decades_where_the_range_spans_them() {
        let a = log_axis(-12.3, 0.4);
        assert!(a.labels.contains(&"10⁻¹²".to_string()), "{:?}", a.labels);
        assert!(a.ticks.iter().all(|t| t.fract() == 0.0));
        assert!(distinct(&a.labels));
        // less than two decades: 1-2-5 values
        let a = log_axis(-3.1, -2.2);
        assert!(a.labels.contains(&"2·10⁻³".to_string()), "{:?}", a.labels);
        assert!(distinct(&a.labels));
        // less than a factor of two
        let a = log_axis(0.0, 0.2);
        assert!(a.ticks.len() >= 2 && distinct(&a.labels), "{:?}", a.labels);
    }

    #[test]
    fn a_zero_everywhere_is_said_in_the_legend_and_drawn_on_the_floor() {
        let figure = Figure {
            caption: "a check".into(),
            y_scale: Scale::Log10,
            layers: vec![
                Layer {
                    label: "dips to zero".into(),
                    mark: Mark::Line,
                    points: vec![(0.0, -1.0), (1.0, f64::NEG_INFINITY), (2.0, -1.5)],
                },
                Layer {
                    label: "nothing".into(),
                    mark: Mark::Line,
                    points: vec![(0.0, f64::NEG_INFINITY), (2.0, f64::NEG_INFINITY)],
                },
                Layer {
                    label: "a gap".into(),
                    mark: Mark::Line,
                    points: vec![(0.0, -0.5), (1.0, f64::NAN), (2.0, -0.7)],
                },
            ],
            ..Figure::default()
        };
        let (svg, drawn) = render_drawn(&figure).unwrap();
        let legend = &drawn.panels[0].legend;
        assert_eq!(legend[0].0, "dips to zero (▼ on the floor: exactly 0)");
        assert_eq!(
            legend[1].0,
            "nothing (exactly 0 everywhere: ▼ on the floor)"
        );
        assert_eq!(legend[2].0, "a gap");
        assert_eq!(legend[2].1, 2);
        for (text, _) in legend {
            assert!(svg.contains(text.as_str()), "{text}");
        }
        // the gap splits the line in two
        assert_eq!(segments(&figure.layers[2], None).len(), 2);
        // the zero is on the floor, below every value
        let seg = segments(&figure.layers[0], Some(-9.0));
        assert_eq!(seg[0][1], (1.0, -9.0));
    }

    #[test]
    fn layers_differ_in_colour_or_dash() {
        let styles: Vec<_> = (0..28).map(|i| (colour(i), dash(i))).collect();
        for a in 0..styles.len() {
            for b in 0..a {
                assert_ne!(styles[a], styles[b], "layers {a} and {b}");
            }
        }
    }
}
