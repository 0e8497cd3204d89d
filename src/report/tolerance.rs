//! `cpva tolerance` (table, JSON with schema `cpva-tolerance`, or an SVG
//! figure). Computed by [`crate::response::tolerance`]; written here.

use super::SCHEMA_VERSION;
use crate::claim::figure::{Figure, Frame, Layer, Mark, Scale};
use crate::response::tolerance::{Kind, Study, quantile};
use serde::Serialize;
use std::fmt::Write as _;

/// How a residual scales with the error, in words.
fn scaling(p: f64) -> &'static str {
    if !p.is_finite() {
        "-"
    } else if p < 0.3 {
        "does not vanish"
    } else if (0.7..1.3).contains(&p) {
        "first order"
    } else if (1.7..2.3).contains(&p) {
        "second order"
    } else {
        "other"
    }
}

fn spread_text(study: &Study) -> String {
    let mut parts = Vec::new();
    if let Some(o) = study.spread.order {
        parts.push(format!("order {} % (arm kept)", o * 100.0));
    }
    if let Some(m) = study.spread.mass {
        parts.push(format!("mass {} %", m * 100.0));
    }
    if let Some(a) = study.spread.angle {
        parts.push(format!("angle {:.4} deg", a.to_degrees()));
    }
    parts.join(", ")
}

/// The table of `cpva tolerance`.
pub fn text(study: &Study) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "tolerance: {} draws per kind (seed {}), each absorber's error uniform in [-s, s]: {}",
        study.samples,
        study.seed,
        spread_text(study)
    );
    let _ = writeln!(
        s,
        "residual: the rotor's response at a tuned order, sqrt(|x|^2 + |y|^2) + L |mu|, over the locked rotor's; the perfect layout leaves {}",
        study
            .perfect
            .iter()
            .map(|(o, r)| format!("{r:.3e} at order {o}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if study.undamped {
        let _ = writeln!(
            s,
            "the layout is undamped: its cancellation at exact tuning is a constraint, razor-edge, and any error brings a residual back (give the groups damping to see what a real layout keeps)"
        );
    }
    let _ = writeln!(
        s,
        "change: the rotor's response minus the perfect layout's, over the locked rotor's (the residual itself where the perfect layout cancels); scales as: the slope p of change ~ s^p between s / 100 and s / 1000 (median); law: change(s / 100) 100^p at s, beside the sampled change (medians over the draws)\n"
    );
    let _ = writeln!(
        s,
        "{:>6}  {:>6}  {:>10}  {:>10}  {:>10}  {:>10}  {:>22}  {:>10}",
        "kind", "order", "median", "90 %", "max", "change", "change scales as", "law"
    );
    let mut ranking: Vec<(Kind, f64)> = Vec::new();
    for outcome in &study.outcomes {
        match &outcome.found {
            Ok(found) => {
                let mut worst = 0.0f64;
                for f in found {
                    let median = f.quantile(0.5);
                    worst = worst.max(median);
                    let _ = writeln!(
                        s,
                        "{:>6}  {:>6}  {:>10.3e}  {:>10.3e}  {:>10.3e}  {:>10.3e}  {:>22}  {:>10.3e}",
                        outcome.kind.name(),
                        f.order,
                        median,
                        f.quantile(0.9),
                        f.quantile(1.0),
                        quantile(&f.changes, 0.5),
                        format!(
                            "{} ({:.2})",
                            scaling(f.exponent),
                            // no "-0.00"
                            if f.exponent.abs() < 0.005 {
                                0.0
                            } else {
                                f.exponent
                            }
                        ),
                        quantile(&f.law, 0.5)
                    );
                }
                if outcome.kind != Kind::All {
                    ranking.push((outcome.kind, worst));
                }
            }
            Err(e) => {
                let _ = writeln!(s, "{:>6}  refused: {e}", outcome.kind.name());
            }
        }
    }
    ranking.sort_by(|a, b| b.1.total_cmp(&a.1));
    if !ranking.is_empty() {
        let _ = writeln!(
            s,
            "\nranked by the largest median residual over the orders, at the spreads given: {}",
            ranking
                .iter()
                .map(|(k, r)| format!("{} ({r:.3e})", k.name()))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    s
}

#[derive(Serialize)]
struct Doc<'a> {
    schema: &'static str,
    version: u32,
    samples: usize,
    seed: u64,
    spread: SpreadDoc,
    perfect: Vec<OrderValue>,
    undamped: bool,
    kinds: Vec<KindDoc<'a>>,
}

#[derive(Serialize)]
struct SpreadDoc {
    order: Option<f64>,
    mass: Option<f64>,
    angle_rad: Option<f64>,
}

#[derive(Serialize)]
struct OrderValue {
    order: f64,
    residual: f64,
}

#[derive(Serialize)]
struct KindDoc<'a> {
    kind: &'static str,
    orders: Option<Vec<FoundDoc<'a>>>,
    error: Option<&'a str>,
}

#[derive(Serialize)]
struct FoundDoc<'a> {
    order: f64,
    median: f64,
    p90: f64,
    max: f64,
    exponent: f64,
    law_median: f64,
    change_median: f64,
    residuals: &'a [f64],
}

/// The JSON of `cpva tolerance`.
pub fn json(study: &Study) -> Result<String, serde_json::Error> {
    let doc = Doc {
        schema: "cpva-tolerance",
        version: SCHEMA_VERSION,
        samples: study.samples,
        seed: study.seed,
        spread: SpreadDoc {
            order: study.spread.order,
            mass: study.spread.mass,
            angle_rad: study.spread.angle,
        },
        perfect: study
            .perfect
            .iter()
            .map(|&(order, residual)| OrderValue { order, residual })
            .collect(),
        undamped: study.undamped,
        kinds: study
            .outcomes
            .iter()
            .map(|o| KindDoc {
                kind: o.kind.name(),
                orders: o.found.as_ref().ok().map(|found| {
                    found
                        .iter()
                        .map(|f| FoundDoc {
                            order: f.order,
                            median: f.quantile(0.5),
                            p90: f.quantile(0.9),
                            max: f.quantile(1.0),
                            exponent: f.exponent,
                            law_median: quantile(&f.law, 0.5),
                            change_median: quantile(&f.changes, 0.5),
                            residuals: &f.residuals,
                        })
                        .collect()
                }),
                error: o.found.as_ref().err().map(String::as_str),
            })
            .collect(),
    };
    serde_json::to_string_pretty(&doc).map(|s| s + "\n")
}

/// The figure of `cpva tolerance --plot`: per kind and tuned order the
/// sampled residuals as a cumulative distribution (the share of draws at
/// or below a residual), on a logarithmic residual axis.
pub fn figure(study: &Study) -> Figure {
    let mut layers = Vec::new();
    for outcome in &study.outcomes {
        let Ok(found) = &outcome.found else { continue };
        for f in found {
            let n = f.residuals.len() as f64;
            let points: Vec<(f64, f64)> = f
                .residuals
                .iter()
                .enumerate()
                .filter(|(_, r)| **r > 0.0)
                .map(|(k, r)| (r.log10(), (k + 1) as f64 / n))
                .collect();
            if !points.is_empty() {
                layers.push(Layer {
                    label: format!("{} errors, order {}", outcome.kind.name(), f.order),
                    mark: Mark::Line,
                    points,
                });
            }
        }
    }
    Figure {
        name: "tolerance",
        caption: format!(
            "sampled imperfections ({} draws per kind: {}): the residual at each tuned order",
            study.samples,
            spread_text(study)
        ),
        x_desc: "residual / absorbers locked".into(),
        y_desc: "share of draws at or below".into(),
        size: (760, 460),
        frame: Frame::Lines,
        x_scale: Scale::Log10,
        layers,
        ..Figure::default()
    }
}
