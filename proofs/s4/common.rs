//! What the §4 claims share (and the §3.1 claims that read the same law):
//! the law of the rotor's amplitudes off tuning (s4-detuning-amplitude),
//! each whirl and the rotation over the locked rotor's as
//! `1 / (1 - sum_g t_g)`, with its coupling terms `t_g` in closed form from
//! the layout's parameters, and the round-off amplifications a check of it
//! carries.

use crate::system::strategy::{arb_magnitude, rotor_at_ratio};
use crate::system::{Group, System};
use proptest::prelude::*;

/// The groups' `(N_g, m_g, rho_g, n_g)`.
pub fn groups(system: &System) -> Vec<(f64, f64, f64, f64)> {
    system
        .groups()
        .iter()
        .map(|members| {
            let a = &system.absorbers[members[0]];
            (members.len() as f64, a.mass, a.arm(), a.order())
        })
        .collect()
}

/// A slip in the law's terms: the mutations of s4-detuning-amplitude, as
/// a value that claim maps its own mutations onto (the claims that read the
/// law take it as stated, [`terms`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TermSlip {
    /// The rotation law over the rotor's own inertia `J_r`.
    RotorInertia,
    /// The whirl's coupling without its `1/2`.
    WithoutHalf,
    /// `(n_g - k) 2k` for `n_g^2 - k^2`.
    OrdersNotSquares,
    /// The forward whirl's factor for the backward whirl too.
    SameWhirlFactor,
}

/// The terms of the three laws' denominators, per group: forward whirl,
/// backward whirl, rotation (each law is `1 / (1 - sum)`).
pub fn terms(system: &System, k: f64) -> [Vec<f64>; 3] {
    slipped_terms(system, k, None)
}

/// The terms of [`terms`] with a slip, if any.
pub fn slipped_terms(system: &System, k: f64, slip: Option<TermSlip>) -> [Vec<f64>; 3] {
    let r = &system.rotor;
    let o2 = r.speed * r.speed;
    let m_tot = system.total_mass();
    let inertia = match slip {
        Some(TermSlip::RotorInertia) => r.inertia,
        _ => system.total_inertia(),
    };
    let half = match slip {
        Some(TermSlip::WithoutHalf) => 1.0,
        _ => 0.5,
    };
    let mut out = [Vec::new(), Vec::new(), Vec::new()];
    for (count, m, rho, n) in groups(system) {
        let gap = match slip {
            Some(TermSlip::OrdersNotSquares) => (n - k) * 2.0 * k,
            _ => n * n - k * k,
        };
        for (slot, sigma) in [(0usize, 1.0), (1, -1.0)] {
            let sigma = if slip == Some(TermSlip::SameWhirlFactor) {
                1.0
            } else {
                sigma
            };
            let whirl = k + sigma;
            let z = r.bearing_stiffness - m_tot * whirl * whirl * o2;
            out[slot].push(half * count * m * whirl.powi(4) * o2 / (gap * z));
        }
        out[2].push(-count * m * rho * rho * k * k / (gap * inertia));
    }
    out
}

/// The law `1 / (1 - sum)` of one set of terms.
pub fn law(terms: &[f64]) -> f64 {
    1.0 / (1.0 - terms.iter().sum::<f64>())
}

/// A law's denominator `1 - sum t`: its terms over its value, the
/// round-off amplification of the law.
pub fn law_conditioning(terms: &[f64]) -> f64 {
    (1.0 + terms.iter().map(|v| v.abs()).sum::<f64>()) / (1.0 - terms.iter().sum::<f64>()).abs()
}

/// The locked rotor's whirl row at `w Omega` in the fixed frame,
/// `k_r - m_tot w^2 Omega^2`: its terms over its value.
pub fn whirl_row(system: &System, w: f64) -> f64 {
    let r = &system.rotor;
    let inertial = system.total_mass() * w * w * r.speed * r.speed;
    (r.bearing_stiffness + inertial) / (r.bearing_stiffness - inertial).abs()
}

/// The largest of the groups' `n_g^2 - k^2` (terms over value), groups
/// tuned to `k` left out.
pub fn gap_conditioning(system: &System, k: f64) -> f64 {
    groups(system)
        .iter()
        .filter(|g| g.3 != k)
        .map(|g| (g.3 * g.3 + k * k) / (g.3 * g.3 - k * k).abs())
        .fold(1.0f64, f64::max)
}

/// The round-off amplification of a check of the three laws at order `k`:
/// the largest law's denominator, the locked whirl rows at `(k +- 1)
/// Omega` and the gaps.
pub fn law_check_conditioning(system: &System, k: f64) -> f64 {
    let laws = terms(system, k)
        .iter()
        .map(|g| law_conditioning(g))
        .fold(1.0f64, f64::max);
    let rows = whirl_row(system, k + 1.0)
        .max(whirl_row(system, k - 1.0))
        .max(1.0);
    laws * rows * gap_conditioning(system, k)
}

/// One group drawn for the one-group claims (s3-near-tuning,
/// s4-compromise-tuning): its count, each absorber's mass relative to the
/// rotor's, pivot radius and offset; and the rotor's mass, inertia,
/// bearing stiffness and speed ratio to its bearing critical speed.
#[derive(Clone, Debug)]
pub struct OneGroupRotor {
    group: (u32, f64, f64, f64),
    rotor: (f64, f64, f64, f64),
}

impl OneGroupRotor {
    /// The undamped layout with the group tuned to `order`; `None` where the
    /// file's rules refuse it.
    pub fn at(&self, order: f64) -> Option<System> {
        let (count, m, pivot_radius, offset_deg) = self.group;
        let (mass, inertia, bearing_stiffness, ratio) = self.rotor;
        let group = Group::tuned(count, m * mass, pivot_radius, order, offset_deg);
        rotor_at_ratio(mass, inertia, bearing_stiffness, ratio, vec![group], None)
    }
}

/// [`OneGroupRotor`]s: groups of `counts` absorbers of a thousandth to a
/// tenth of the rotor's mass each, pivots from 0.1 to 1, any offset; rotor
/// parameters over decades and the speed `10^ratio_decades` times the
/// bearing critical speed.
pub fn arb_one_group_rotor(
    counts: std::ops::RangeInclusive<u32>,
    ratio_decades: std::ops::Range<f64>,
) -> impl Strategy<Value = OneGroupRotor> {
    (
        (
            counts,
            arb_magnitude(-3.0, -1.0),
            0.1f64..1.0,
            0.0f64..360.0,
        ),
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(ratio_decades.start, ratio_decades.end),
        ),
    )
        .prop_map(|(group, rotor)| OneGroupRotor { group, rotor })
}
