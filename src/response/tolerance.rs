//! `cpva tolerance`: how a user's layout holds its cancellation when each
//! absorber is made a little off, the sampled form of claims x-mistuning
//! and x-imbalance on the user's own file.
//!
//! Each absorber's order (its arm `l + r` kept, so a spread of orders
//! alone keeps the rotor balanced, as x-mistuning does), mass (relative)
//! and angle (radians) gets an error drawn uniformly in `[-s, s]`,
//! independently, from a seeded generator: one kind at a time, then all
//! together. At every order the loads force to which a group or absorber
//! of the perfect layout is tuned (with its damping, if any), the residual
//! is the rotor's response, `sqrt(|x|^2 + |y|^2) + L |mu|` (`L` the
//! substructure radius), over the locked rotor's (the perfect layout's, by
//! the same measure). A mass or angle error unbalances the rotor, which
//! then responds about its relative equilibrium; with a damped bearing
//! there is no steady state for it ([`super::ResponseError::DampedImbalance`])
//! and that kind is reported as refused.
//!
//! **How it scales.** The same draws are solved at the spread `s`, at `s /
//! 100` and at `s / 1000`; the slope between the last two of the change
//! `d` of the rotor's response from the perfect layout's (over the locked
//! rotor's: the residual itself where the perfect layout cancels), `p` in
//! `d ~ s^p`, says whether the change is of first order (a group of three,
//! or any spread of orders to one side), of second order, or does not
//! vanish with the error (`p` near 0: an even group, claim x-imbalance),
//! and `d(s / 100) 100^p` is the law's value at `s`, beside the sampled
//! change: where they part, the error is past the first-order range.

use super::table::{Row, table};
use super::{Plant, ResponseError};
use crate::system::System;
use num_complex::Complex64 as C64;
use proptest::prelude::Rng;
use proptest::test_runner::{RngAlgorithm, TestRng};

/// The kinds of error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The tuning order, relative (the arm kept).
    Order,
    /// The mass, relative.
    Mass,
    /// The angle on the rotor, radians.
    Angle,
    /// All the kinds given, together.
    All,
}

impl Kind {
    /// Its name in the spread and in the output.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Order => "order",
            Kind::Mass => "mass",
            Kind::Angle => "angle",
            Kind::All => "all",
        }
    }
}

/// The spread of each kind (`None`: not drawn).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Spread {
    /// Relative error of the orders.
    pub order: Option<f64>,
    /// Relative error of the masses.
    pub mass: Option<f64>,
    /// Error of the angles, radians.
    pub angle: Option<f64>,
}

impl Spread {
    /// Read `order=0.5%,mass=1%,angle=0.2deg`: each kind at most once, a
    /// relative value as `%` or a plain number, an angle in `deg` or
    /// `rad`; every value positive and finite, a relative one below 50 %
    /// and an angle below 10 deg.
    pub fn parse(text: &str) -> Result<Spread, String> {
        let mut spread = Spread::default();
        for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (key, value) = part.split_once('=').ok_or_else(|| {
                format!("{part:?}: expected KIND=VALUE (order=0.5%, mass=1%, angle=0.2deg)")
            })?;
            let number = |v: &str| -> Result<f64, String> {
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("{part:?}: {v:?} is not a number"))
            };
            let (slot, v, limit, unit) = match key.trim() {
                "order" | "mass" => {
                    let v = value.trim();
                    let x = match v.strip_suffix('%') {
                        Some(p) => number(p)? / 100.0,
                        None => number(v)?,
                    };
                    let slot = if key.trim() == "order" {
                        &mut spread.order
                    } else {
                        &mut spread.mass
                    };
                    (slot, x, 0.5, "of itself")
                }
                "angle" => {
                    let v = value.trim();
                    let x = if let Some(d) = v.strip_suffix("deg") {
                        number(d)?.to_radians()
                    } else if let Some(r) = v.strip_suffix("rad") {
                        number(r)?
                    } else {
                        return Err(format!(
                            "{part:?}: give the angle with its unit, deg or rad (0.2deg)"
                        ));
                    };
                    (&mut spread.angle, x, 10f64.to_radians(), "rad (10 deg)")
                }
                other => {
                    return Err(format!(
                        "{part:?}: unknown kind {other:?} (the kinds are order, mass and angle)"
                    ));
                }
            };
            if slot.is_some() {
                return Err(format!("{part:?}: {} given twice", key.trim()));
            }
            if !(v.is_finite() && v > 0.0 && v < limit) {
                return Err(format!(
                    "{part:?}: the spread must be positive and below {limit} {unit}, got {v}"
                ));
            }
            *slot = Some(v);
        }
        if spread == Spread::default() {
            return Err("give at least one kind: order=0.5%, mass=1% or angle=0.2deg".into());
        }
        Ok(spread)
    }

    /// The kinds drawn, one at a time, then all together when more than
    /// one is given.
    pub fn kinds(&self) -> Vec<Kind> {
        let mut k: Vec<Kind> = [
            (Kind::Order, self.order),
            (Kind::Mass, self.mass),
            (Kind::Angle, self.angle),
        ]
        .into_iter()
        .filter_map(|(k, v)| v.map(|_| k))
        .collect();
        if k.len() > 1 {
            k.push(Kind::All);
        }
        k
    }
}

/// The most samples `cpva tolerance` draws.
pub const MAX_SAMPLES: usize = 100_000;

/// What was found for one kind at one order.
#[derive(Clone, Debug, PartialEq)]
pub struct Found {
    /// The order.
    pub order: f64,
    /// The sampled residuals at the spread, sorted.
    pub residuals: Vec<f64>,
    /// The slope `p` of `d ~ s^p` between `s / 100` and `s / 1000`
    /// (median over the draws), `d` the change of the rotor's response
    /// from the perfect layout's over the locked rotor's.
    pub exponent: f64,
    /// The law's change at `s` per draw, `d(s / 100) 100^p`, sorted.
    pub law: Vec<f64>,
    /// The sampled changes at `s`, sorted.
    pub changes: Vec<f64>,
}

impl Found {
    /// The `q`-quantile of the sampled residuals (`q` in `[0, 1]`).
    pub fn quantile(&self, q: f64) -> f64 {
        quantile(&self.residuals, q)
    }
}

/// The `q`-quantile of sorted values (nearest rank).
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let k = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[k.min(sorted.len() - 1)]
}

/// One kind's outcome: per tuned order, or why the kind cannot be solved.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The kind.
    pub kind: Kind,
    /// The findings, per tuned order, or the reason it was refused.
    pub found: Result<Vec<Found>, String>,
}

/// The study.
#[derive(Clone, Debug, PartialEq)]
pub struct Study {
    /// The spread.
    pub spread: Spread,
    /// Samples per kind.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// The tuned orders studied, with the perfect layout's residual there.
    pub perfect: Vec<(f64, f64)>,
    /// Whether the layout is undamped (absorbers and bearing).
    pub undamped: bool,
    /// Per kind.
    pub outcomes: Vec<Outcome>,
}

/// The rotor's size by the measure of the study.
fn size(r: &[C64; 3], arm: f64) -> f64 {
    super::translation(r) + arm * r[2].norm()
}

/// The layout with one draw of errors of the kind at spread `s` (the unit
/// draws `u` in `[-1, 1]`, three per absorber: order, mass, angle).
fn perturbed(system: &System, kind: Kind, spread: &Spread, s: f64, u: &[[f64; 3]]) -> System {
    let mut out = system.clone();
    let scale = |v: Option<f64>| v.map_or(0.0, |v| v * s);
    for (a, d) in out.absorbers.iter_mut().zip(u) {
        let on = |k: Kind| kind == k || kind == Kind::All;
        if on(Kind::Order) {
            let n = a.order();
            a.retune_keeping_arm(n * (1.0 + scale(spread.order) * d[0]));
        }
        if on(Kind::Mass) {
            a.mass *= 1.0 + scale(spread.mass) * d[1];
        }
        if on(Kind::Angle) {
            a.angle += scale(spread.angle) * d[2];
        }
    }
    out
}

/// The rotor's response of a layout at the studied orders.
fn responses(system: &System, rows: &[&Row]) -> Result<Vec<[C64; 3]>, ResponseError> {
    let plant = Plant::of(system)?;
    rows.iter()
        .map(|row| Ok(plant.steady(&row.harmonic)?.rotor))
        .collect()
}

/// The difference of two rotor responses.
fn minus(a: &[C64; 3], b: &[C64; 3]) -> [C64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Per order, per draw: the residual, the slope, the law's change and the
/// change.
type Samples = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

/// Run the study: `samples` draws per kind from `seed`; `progress` hears
/// the draws done (over all kinds).
pub fn study(
    system: &System,
    spread: Spread,
    samples: usize,
    seed: u64,
    progress: &mut dyn FnMut(usize),
) -> Result<Study, String> {
    if !(1..=MAX_SAMPLES).contains(&samples) {
        return Err(format!(
            "--samples: between 1 and {MAX_SAMPLES}, got {samples}"
        ));
    }
    let arm = system.substructures.as_ref().map_or(1.0, |s| s.radius);
    let rows = table(system)?;
    // the orders the loads force where some absorber of the perfect layout
    // is tuned (damped or not)
    let tuned: Vec<&Row> = rows
        .iter()
        .filter(|r| {
            let n = r.harmonic.order;
            system
                .absorbers
                .iter()
                .any(|a| (a.order() - n).abs() <= 1e-9 * n)
        })
        .collect();
    if tuned.is_empty() {
        return Err(
            "no absorber of the file is tuned to an order the loads force: there is no cancellation to hold (cpva response shows the forced orders)"
                .into(),
        );
    }
    let mut locked = Vec::new();
    let mut perfect = Vec::new();
    let mut base = Vec::new();
    for row in &tuned {
        let l = match &row.locked {
            Ok(l) => size(l, arm),
            Err(e) => {
                return Err(format!(
                    "order {}: the locked rotor: {e}",
                    row.harmonic.order
                ));
            }
        };
        let st = row.steady.as_ref().map_err(|e| e.to_string())?;
        let own = size(&st.rotor, arm);
        let own = if own <= row.noise { 0.0 } else { own };
        base.push(st.rotor);
        locked.push(l);
        perfect.push((row.harmonic.order, own / l));
    }
    let mut seed_bytes = [0u8; 32];
    seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
    let mut rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed_bytes);
    // in [-1, 1), from the top 53 bits
    let mut uniform = move || 2.0 * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 1.0;
    let draws: Vec<Vec<[f64; 3]>> = (0..samples)
        .map(|_| {
            system
                .absorbers
                .iter()
                .map(|_| [uniform(), uniform(), uniform()])
                .collect()
        })
        .collect();
    let mut done = 0;
    let mut outcomes = Vec::new();
    for kind in spread.kinds() {
        let mut per_order: Vec<Samples> =
            vec![(Vec::new(), Vec::new(), Vec::new(), Vec::new()); tuned.len()];
        let mut refused = None;
        for u in &draws {
            let at = |s: f64| responses(&perturbed(system, kind, &spread, s, u), &tuned);
            match (at(1.0), at(1e-2), at(1e-3)) {
                (Ok(r), Ok(r2), Ok(r3)) => {
                    for k in 0..tuned.len() {
                        // the change from the perfect layout, over the
                        // locked rotor, at s / 100 and s / 1000
                        let d2 = size(&minus(&r2[k], &base[k]), arm) / locked[k];
                        let d3 = size(&minus(&r3[k], &base[k]), arm) / locked[k];
                        let p = if d2 > 0.0 && d3 > 0.0 {
                            (d2 / d3).log10()
                        } else {
                            f64::NAN
                        };
                        per_order[k].0.push(size(&r[k], arm) / locked[k]);
                        per_order[k].1.push(p);
                        per_order[k]
                            .2
                            .push(d2 * 100f64.powf(if p.is_finite() { p } else { 0.0 }));
                        per_order[k]
                            .3
                            .push(size(&minus(&r[k], &base[k]), arm) / locked[k]);
                    }
                }
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => {
                    refused = Some(e.to_string());
                    break;
                }
            }
            done += 1;
            progress(done);
        }
        let found = match refused {
            Some(e) => Err(e),
            None => Ok(tuned
                .iter()
                .zip(per_order)
                .map(|(row, (mut r, mut p, mut law, mut change))| {
                    let sort = |v: &mut Vec<f64>| v.sort_by(f64::total_cmp);
                    sort(&mut r);
                    p.retain(|v| v.is_finite());
                    sort(&mut p);
                    sort(&mut law);
                    sort(&mut change);
                    Found {
                        order: row.harmonic.order,
                        residuals: r,
                        exponent: quantile(&p, 0.5),
                        law,
                        changes: change,
                    }
                })
                .collect()),
        };
        outcomes.push(Outcome { kind, found });
    }
    let undamped =
        system.rotor.bearing_damping == 0.0 && system.absorbers.iter().all(|a| a.damping == 0.0);
    Ok(Study {
        spread,
        samples,
        seed,
        perfect,
        undamped,
        outcomes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spread_is_read_with_its_units_and_refused_by_its_rule() {
        let s = Spread::parse("order=0.5%,mass=0.01,angle=0.2deg").unwrap();
        assert_eq!(s.order, Some(0.005));
        assert_eq!(s.mass, Some(0.01));
        assert!((s.angle.unwrap() - 0.2f64.to_radians()).abs() < 1e-15);
        assert_eq!(
            s.kinds(),
            vec![Kind::Order, Kind::Mass, Kind::Angle, Kind::All]
        );
        assert_eq!(
            Spread::parse("angle=0.001rad").unwrap().kinds(),
            vec![Kind::Angle]
        );
        for (bad, needle) in [
            ("", "at least one kind"),
            ("order", "KIND=VALUE"),
            ("pivot=1%", "unknown kind"),
            ("order=1%,order=2%", "given twice"),
            ("mass=-1%", "positive"),
            ("mass=60%", "below 0.5"),
            ("angle=0.2", "with its unit"),
            ("angle=20deg", "below"),
            ("order=x%", "not a number"),
            ("order=NaN", "positive"),
        ] {
            let e = Spread::parse(bad).unwrap_err();
            assert!(e.contains(needle), "{bad}: {e}");
        }
    }
}
