//! Beyond the paper: the net loads of dissimilar substructures.
//!
//! The paper's substructures are identical and evenly spaced, and the
//! cyclic-sum rule keeps of each harmonic `i` of Eq. (2) only the rotor
//! orders `jN +- 1` (force) and `jN` (torque). A real rotor's substructure
//! `k` may carry `a_k` times the common loads, lag by `phi_k`, or sit
//! `delta_k` off its place (loads turning with it). Written as complex
//! force `F = F_x + i F_y` in the rotor's basis, harmonic `i` of `R_1 - i
//! R_2` is `c_i^+ e^{i i theta} + c_i^- e^{-i i theta}` with
//! `c_i^+ = (P_i - T_i - i (Q_i + S_i)) / 2`,
//! `c_i^- = (P_i + T_i + i (Q_i - S_i)) / 2`, and the net force is
//!
//! `F = sum_i c_i^+ W_i^+ e^{i i theta} + c_i^- W_i^- e^{-i i theta}`,
//!
//! `W_i^+ = N [N | i + 1] + sum_k d_k^+ e^{i (i + 1) psi_k}`,
//! `d_k^+ = a_k e^{i ((i + 1) delta_k - i phi_k)} - 1`,
//!
//! `W_i^- = N [N | i - 1] + sum_k d_k^- e^{-i (i - 1) psi_k}`,
//! `d_k^- = a_k e^{-i ((i - 1) delta_k - i phi_k)} - 1`:
//! the ideal rotor's cyclic sums plus the discrete Fourier transform of the
//! departures over `k`, at the order the ideal rule would test. The torque
//! likewise: `-L Re sum_i (S_i - i T_i) V_i e^{i i theta}` with
//! `V_i = N [N | i] + sum_k (a_k e^{i i (delta_k - phi_k)} - 1) e^{i i psi_k}`
//! (and `-L S_0 sum_k a_k` at order 0). So a deviation pattern lets through
//! every order its transform does not cancel: one heavier blade (a flat
//! transform) leaks every harmonic of the loads; departures that repeat
//! every `p` blades leak only the orders of an `N / p`-bladed rotor
//! (alternating blades: those of an `N / 2`-bladed rotor).
//!
//! Checked against Eq. (1) summed directly over the substructures at their
//! poses (the time histories the simulation drives with), sampled over a
//! revolution and projected on the orders. The cases draw, beside general
//! patterns, the ideal rotor (no deviation: the rule reduces to the lemma),
//! one heavier blade, a missing blade (`a_k = 0`), lags alone and offsets
//! alone, and `N = 1, 2`.

use crate::claim::*;
use crate::numeric::cyclic::reduced_cos_sin;
use crate::system::strategy::arb_substructures;
use crate::system::{Deviation, Substructures};
use num_complex::Complex64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        IdealOnly = "ideal-only": "the deviation pattern left out: the identical rotor's Eqs. (4), (5), (7)",
        OffsetNotFollowed = "offset-not-followed": "an offset substructure's loads do not turn with it (the offset moves the projection only)",
        LagSign = "lag-sign": "the lag entered as a lead",
        ConjugateTransform = "conjugate-transform": "the departures summed with e^{-i (i + 1) psi_k}: the transform's direction reversed",
    }
}

static META: Meta = Meta::beyond(
    "x-dissimilar-loads",
    "dissimilar substructures: the cyclic-sum rule with the deviations' transform",
    "extends Eqs. (4)-(7)",
    r"F = \sum_i c_i^+ W_i^+ e^{ii\theta} + c_i^- W_i^- e^{-ii\theta},\ W_i^\pm = N[N \mid i \pm 1] + \textstyle\sum_k d_k^\pm e^{\pm i(i\pm1)\psi_k}",
    "Eq. (1) summed directly over the substructures at their poses (amplitude, lag, offset), projected on the orders",
    "the ideal rotor's cyclic sums plus the discrete Fourier transform of the departures a_k e^{i(...)} - 1 over k",
    Mutant::LIST,
);

/// A rotor of dissimilar substructures at rotor angle `theta`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Case {
    /// The substructures, their loads and their deviations.
    pub loads: Substructures,
    /// Rotor angle `theta = Omega t`.
    pub theta: f64,
}

/// One substructure's deviation, by kind: the boundaries (the ideal one,
/// a missing blade, one field at a time) drawn beside general ones.
fn arb_deviation(k: u32, n: u32) -> impl Strategy<Value = Option<Deviation>> {
    let offset = 0.9 * 180.0 / f64::from(n);
    let dev = move |amplitude, lag_deg, offset_deg| {
        Some(Deviation {
            k,
            amplitude,
            lag_deg,
            offset_deg,
        })
    };
    prop_oneof![
        3 => Just(None),
        1 => (0.8..1.2f64).prop_map(move |a| dev(a, 0.0, 0.0)),
        1 => Just(dev(0.0, 0.0, 0.0)),
        1 => (-30.0..30.0f64).prop_map(move |l| dev(1.0, l, 0.0)),
        1 => (-offset..offset).prop_map(move |o| dev(1.0, 0.0, o)),
        2 => (0.8..1.2f64, -30.0..30.0f64, -offset..offset).prop_map(move |(a, l, o)| dev(a, l, o)),
    ]
}

fn cases() -> BoxedStrategy<Case> {
    (arb_substructures(), 0.0..std::f64::consts::TAU)
        .prop_flat_map(|(loads, theta)| {
            let n = loads.n;
            let pattern: Vec<_> = (1..=n).map(|k| arb_deviation(k, n)).collect();
            // a fifth of the cases: one heavier blade alone
            let heavy = (0.01..0.2f64).prop_map(|e| {
                vec![Some(Deviation {
                    k: 1,
                    amplitude: 1.0 + e,
                    lag_deg: 0.0,
                    offset_deg: 0.0,
                })]
            });
            (
                Just(loads),
                Just(theta),
                prop_oneof![4 => pattern, 1 => heavy],
            )
        })
        .prop_map(|(mut loads, theta, pattern)| {
            loads.deviations = pattern.into_iter().flatten().collect();
            Case { loads, theta }
        })
        .boxed()
}

/// The net loads' coefficients, interleaved per order `0..=I + 1`: `F_x`
/// (cos, sin), then `F_y`, then the torque.
fn reference(case: &Case) -> Result<Reference, Undecided> {
    let net = case.loads.net_loads(case.theta)?;
    let mut values = net.fx.interleaved();
    values.extend(net.fy.interleaved());
    values.extend(net.torque.interleaved());
    Ok(Reference {
        values,
        scale: scale(&case.loads),
    })
}

fn scale(l: &Substructures) -> f64 {
    let largest = l.deviations.iter().map(|d| d.amplitude).fold(1.0, f64::max);
    l.force_scale() * largest * (1.0 + l.radius)
}

fn candidate(case: &Case, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let l = &case.loads;
    let n = l.n;
    let top = l.truncation() + 1;
    // substructure k's (amplitude, lag, offset) in radians, as declared
    let dev = |k: u32| {
        l.deviations
            .iter()
            .find(|d| d.k == k)
            .map_or((1.0, 0.0, 0.0), |d| {
                (
                    d.amplitude,
                    d.lag_deg.to_radians(),
                    d.offset_deg.to_radians(),
                )
            })
    };
    let lag = |phi: f64| {
        if form == Form::Mutant(Mutant::LagSign) {
            -phi
        } else {
            phi
        }
    };
    // e^{i m psi_k} on the cyclic grid
    let e = |m: i64, k: u32| {
        let (c, s) = reduced_cos_sin(i128::from(m) * i128::from(k - 1), u64::from(n));
        Complex64::new(c, s)
    };
    let ideal = |m: i64| {
        if m.rem_euclid(i64::from(n)) == 0 {
            f64::from(n)
        } else {
            0.0
        }
    };
    // the ideal cyclic sum at order m plus the transform of the departures
    // with the phase each departure takes: sum_k (a_k e^{i phase_k} - 1)
    // e^{i m psi_k}
    let weighted = |m: i64, phase: &dyn Fn(f64, f64) -> f64| {
        let mut w = Complex64::new(ideal(m), 0.0);
        if form == Form::Mutant(Mutant::IdealOnly) {
            return w;
        }
        let direction = if form == Form::Mutant(Mutant::ConjugateTransform) {
            -1
        } else {
            1
        };
        for k in 1..=n {
            let (a, phi, delta) = dev(k);
            let d = Complex64::from_polar(a, phase(lag(phi), delta)) - 1.0;
            w += d * e(direction * m, k);
        }
        w
    };
    let follows = form != Form::Mutant(Mutant::OffsetNotFollowed);
    let (mut fx, mut fy, mut torque) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..=top {
        let (p, q, s, t) = l.coefficients(i as i64);
        let fi = i as f64;
        let ii = i as i64;
        // the azimuth substructure k sees turns with its offset (or not,
        // under the slip)
        let seen = |delta: f64| if follows { delta } else { 0.0 };
        let wp = weighted(ii + 1, &|phi, delta| delta + fi * (seen(delta) - phi));
        let wm = weighted(1 - ii, &|phi, delta| delta - fi * (seen(delta) - phi));
        let wm = if i == 0 {
            // order 0 has one term, c_0 = P_0 - i S_0, carried by W^+
            Complex64::new(0.0, 0.0)
        } else {
            wm
        };
        let (cp, cm) = if i == 0 {
            (Complex64::new(p, -s), Complex64::new(0.0, 0.0))
        } else {
            (
                Complex64::new(p - t, -(q + s)) * 0.5,
                Complex64::new(p + t, q - s) * 0.5,
            )
        };
        let (a, b) = (cp * wp, cm * wm);
        fx.extend([a.re + b.re, if i == 0 { 0.0 } else { b.im - a.im }]);
        fy.extend([a.im + b.im, if i == 0 { 0.0 } else { a.re - b.re }]);
        let v = weighted(ii, &|phi, delta| fi * (seen(delta) - phi));
        let c = Complex64::new(s, -t) * v * (-l.radius);
        torque.extend([c.re, if i == 0 { 0.0 } else { -c.im }]);
    }
    let mut values = fx;
    values.extend(fy);
    values.extend(torque);
    Ok(Candidate::all(values, scale(l)))
}

/// Round-off of both sides, in units of the scale: the direct sum adds
/// `N` blades of `I + 1` harmonics at each of `M` samples and the
/// projection sums the samples, with sines and cosines of arguments up to
/// about `20 I` rad off the grid; the candidate adds `N` departures per
/// order.
fn tolerance(case: &Case) -> Tolerance {
    let l = &case.loads;
    Tolerance::roundoff(8 * (l.truncation() + 1) + 2 * l.samples_needed() + 4 * l.n as usize + 16)
}

fn component(case: &Case, index: usize) -> String {
    let per = 2 * (case.loads.truncation() + 2);
    let which = ["F_x", "F_y", "torque"][(index / per).min(2)];
    let within = index % per;
    let part = if within.is_multiple_of(2) {
        "cos"
    } else {
        "sin"
    };
    format!("{which}, order {}, {part}", within / 2)
}

/// The catalogue entry.
pub static CLAIM: Numeric<Case, Mutant> = Numeric {
    component: Some(component),
    ..Numeric::new(&META, cases, reference, candidate, tolerance)
};
