//! Unevenly spaced groups, for engineers: a group of identical absorbers
//! whose pivots are not evenly spaced, but still balanced, keeps the three
//! mode types of §3.1 exactly, with the counts of evenly spaced groups
//! (claim x-mode-counts), at any spacing error, not only a small one.
//!
//! Why: the rotor's rotation reaches a group's absorbers through the
//! uniform pattern (each absorber alike), its translation through the
//! patterns `cos beta_i` and `sin beta_i`, and the rotor's own rows couple
//! rotation and translation through `sum_i m_i rho_i e^{i beta_i}`. For
//! identical absorbers all of these couplings share one factor per
//! absorber, so after the absorbers are eliminated at any frequency the
//! rotation-translation coupling is that factor times `sum_i e^{i
//! beta_i}`: zero exactly when the group is balanced, whatever the angles.
//! And the patterns orthogonal to `1`, `cos beta`, `sin beta`, `N_g - 3` of
//! them, do not reach the rotor at all: absorber modes at the group's
//! order. What even spacing adds is only that the translation whirls on
//! circles (`sum_i e^{2 i beta_i} = 0`); an uneven group makes it whirl on
//! ellipses, which is not a change of type.
//!
//! This is unlike a spread of orders (claim x-mode-purity), which mixes the
//! types to first order in the spread. An unbalanced layout (uneven
//! spacing in general is unbalanced) has its modes about its relative
//! equilibrium ([`crate::modal::about_equilibrium`]), where the imbalance
//! couples rotation and translation directly: the claim speaks of
//! balanced uneven groups only. (At a group order of exactly one the
//! in-plane conditions on a pattern coincide and the count of rotor-free
//! patterns may differ; the drawn orders avoid it.)
//!
//! Reference: the modes of Eq. (11) ([`crate::modal`]) of a resolved
//! layout with one group of four to six absorbers moved to uneven angles
//! `beta_i + eps d_i` (`d` a drawn pattern without its mean and its first
//! Fourier component, `eps` from 0.02 to 0.25 rad, so that the pivots move
//! by up to about 0.3 rad, and a correction of
//! second order making the group balanced to round-off), classified by
//! their kinetic shares (as in s3-mode-types) and counted by kind as
//! subspaces; only layouts whose classification is resolved (every rotor
//! part a hundred times above or below its round-off bound) are drawn.
//! Candidate: the counts of x-mode-counts' rule from the groups' orders and angles.

use super::mode_counts::counted;
use crate::claim::*;
use crate::modal::classify::{Kind, census, resolved};
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self, C64};
use crate::system::System;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        MixedLikeMistuning = "mixed-like-mistuning": "uneven spacing mixes rotation and translation as an order spread does (x-mode-purity): every rotational and translational mode mixed",
        AbsorberModesNeedEvenSpacing = "absorber-modes-need-even-spacing": "the uneven group's N_g - 3 absorber patterns reach the rotor (counted mixed): Eq. (15)'s rotor-free patterns need even spacing",
    }
}

static META: Meta = Meta {
    id: "x-uneven-types",
    title: "unevenly spaced balanced groups keep the three mode types and their counts",
    source: Source {
        equation: "extends Eq. (11)",
        section: "beyond",
    },
    statement: r"\textstyle\sum_i e^{i\beta_i} = 0 \text{ over a group of identical absorbers at any angles } \beta_i \Rightarrow \text{rotational } 2p,\ \text{translational } 2\big(2 + \sum_g t_g\big),\ \text{absorber } 2\sum_g \max(N_g - 3, 0),\ \text{mixed } 0",
    printed: r"\text{(not in the paper: its groups are evenly spaced)}",
    correction: None,
    reference: "the modes of Eq. (11) of a layout with one group of four to six absorbers moved to uneven but balanced angles (beta_i + eps d_i, eps from 0.02 to 0.25 rad, pivots moved by up to about 0.3 rad), classified by their kinetic shares (as in s3-mode-types) and counted by kind; resolved layouts only",
    candidate: "the counts of x-mode-counts' rule from the groups' orders and angles, as for evenly spaced groups",
    mutations: Mutant::LIST,
};

/// A layout with one group unevenly spaced.
#[derive(Clone, Debug, serde::Serialize)]
pub struct UnevenCase {
    /// The layout, its group [`UnevenCase::group`] moved to uneven angles.
    pub system: System,
    /// The uneven group.
    pub group: usize,
    /// The largest move of a pivot from even spacing, rad.
    pub spacing_error: f64,
}

/// The layout with one group's pivots moved by `eps d_i`, with `d` the
/// pattern without its mean (a rotation of the whole group) and its first
/// Fourier component (which would unbalance it to first order), and then
/// rebalanced exactly by a correction of second order in `eps`: Newton
/// steps on `sum_i e^{i beta_i} = 0` along `a_i = Re(conj(w) i e^{i
/// beta_i})`. The group must be one of identical absorbers evenly spaced to
/// start with (the projection assumes it); `None` if it has fewer than
/// three or the correction does not converge.
pub fn respaced(system: &System, group: usize, pattern: &[f64], eps: f64) -> Option<System> {
    let members = system.groups().get(group)?.clone();
    let n = members.len();
    if pattern.len() != n || n < 3 {
        return None;
    }
    let beta: Vec<f64> = members.iter().map(|&i| system.absorbers[i].angle).collect();
    // the mean and the first Fourier component out (1, cos, sin are
    // orthogonal over an evenly spaced group, of norms n, n/2, n/2)
    let mean = pattern.iter().sum::<f64>() / n as f64;
    let first: C64 = pattern
        .iter()
        .zip(&beta)
        .map(|(d, b)| C64::from_polar(*d, *b))
        .sum::<C64>()
        * (2.0 / n as f64);
    let d: Vec<f64> = pattern
        .iter()
        .zip(&beta)
        .map(|(p, b)| p - mean - (first * C64::from_polar(1.0, -*b)).re)
        .collect();
    let mut angles: Vec<f64> = beta.iter().zip(&d).map(|(b, d)| b + eps * d).collect();
    let i = C64::new(0.0, 1.0);
    for _ in 0..20 {
        let imbalance: C64 = angles.iter().map(|a| C64::from_polar(1.0, *a)).sum();
        if imbalance.norm() <= 4.0 * f64::EPSILON * n as f64 {
            let mut out = system.clone();
            for (&k, a) in members.iter().zip(&angles) {
                out.absorbers[k].angle = *a;
            }
            return Some(out);
        }
        // (n w - conj(w) S2) / 2 = -imbalance, S2 = sum e^{2 i a}
        let s2: C64 = angles.iter().map(|a| C64::from_polar(1.0, 2.0 * a)).sum();
        let nf = n as f64;
        let (m11, m12, m21, m22) = (nf - s2.re, -s2.im, -s2.im, nf + s2.re);
        let (r1, r2) = (-2.0 * imbalance.re, -2.0 * imbalance.im);
        let det = m11 * m22 - m12 * m21;
        let w = C64::new((r1 * m22 - m12 * r2) / det, (m11 * r2 - m21 * r1) / det);
        for a in &mut angles {
            *a += (w.conj() * i * C64::from_polar(1.0, *a)).re;
        }
    }
    None
}

/// Resolved layouts with a group of four or more, one such group moved to
/// uneven balanced angles; the moved layout's classification resolved too.
pub fn arb_uneven_case() -> impl Strategy<Value = UnevenCase> {
    (
        arb_resolved_system(),
        any::<prop::sample::Index>(),
        prop::collection::vec(-1.0f64..1.0, 6),
        0.02f64..0.25,
    )
        .prop_filter_map(
            "a group of four or more, unevenly spaced, modes resolved",
            |(system, pick, pattern, eps)| {
                let large: Vec<usize> = (0..system.groups().len())
                    .filter(|&g| system.groups()[g].len() >= 4)
                    .collect();
                if large.is_empty() {
                    return None;
                }
                let group = large[pick.index(large.len())];
                let size = system.groups()[group].len();
                let moved = respaced(&system, group, &pattern[..size], eps)?;
                let members = &system.groups()[group];
                let spacing_error = members
                    .iter()
                    .map(|&k| (moved.absorbers[k].angle - system.absorbers[k].angle).abs())
                    .fold(0.0, f64::max);
                // a pattern that is all but its mean and first component
                // leaves the group evenly spaced
                if spacing_error < 0.25 * eps {
                    return None;
                }
                let modes = modal::of(&moved).ok()?;
                resolved(&moved, &modes).then_some(UnevenCase {
                    system: moved,
                    group,
                    spacing_error,
                })
            },
        )
}

fn cases() -> BoxedStrategy<UnevenCase> {
    arb_uneven_case().boxed()
}

fn reference(case: &UnevenCase) -> Result<Reference, Undecided> {
    let modes = modal::of(&case.system)?;
    Ok(Reference::counts(&census(&case.system, &modes)))
}

fn candidate(case: &UnevenCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let [rotational, translational, absorber, mixed] = counted(&case.system, Form::Printed);
    let counts = match form {
        Form::Mutant(Mutant::MixedLikeMistuning) => {
            [0, 0, absorber, mixed + rotational + translational]
        }
        Form::Mutant(Mutant::AbsorberModesNeedEvenSpacing) => {
            let own = 2 * case.system.groups()[case.group].len().saturating_sub(3);
            [rotational, translational, absorber - own, mixed + own]
        }
        _ => [rotational, translational, absorber, mixed],
    };
    Ok(Candidate::counts(&counts.map(Some)))
}

fn tolerance(_case: &UnevenCase) -> Tolerance {
    Tolerance::exact()
}

fn component(_case: &UnevenCase, index: usize) -> String {
    format!("number of {} modes", Kind::ALL[index].name())
}

/// The catalogue entry.
pub static CLAIM: Numeric<UnevenCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample: || None,
    reference,
    candidate,
    declared: None,
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};

#[cfg(test)]
mod tests {
    use super::*;

    /// The respacing keeps the group balanced to round-off and moves it by
    /// about `eps` times the pattern's size.
    #[test]
    fn respacing_balances_and_moves() {
        let system = crate::system::SystemBuilder::new(2.0, 0.5, 400.0, 3.0)
            .group(5, 0.05, 0.3, 4.0, 10.0)
            .build()
            .expect("valid");
        let moved = respaced(&system, 0, &[0.3, -1.0, 0.8, 0.1, -0.5], 0.2).expect("converges");
        assert!(moved.is_balanced());
        let imbalance: C64 = moved
            .absorbers
            .iter()
            .map(|a| C64::from_polar(1.0, a.angle))
            .sum();
        assert!(imbalance.norm() < 1e-14, "{imbalance}");
        let largest = moved
            .absorbers
            .iter()
            .zip(&system.absorbers)
            .map(|(a, b)| (a.angle - b.angle).abs())
            .fold(0.0, f64::max);
        assert!(largest > 0.05 && largest < 0.5, "{largest}");
    }

    /// The census can tell: the same group respaced keeps every mode pure,
    /// while its orders spread by a few per cent (claim x-mode-purity's
    /// perturbation), or its pivots moved without the rebalancing, leave
    /// mixed modes.
    #[test]
    fn the_census_separates_spacing_from_order_spread() {
        let system = crate::system::SystemBuilder::new(2.0, 0.5, 400.0, 3.0)
            .group(5, 0.05, 0.3, 4.0, 10.0)
            .group(3, 0.04, 0.25, 2.5, 0.0)
            .build()
            .expect("valid");
        let pattern = [0.3, -1.0, 0.8, 0.1, -0.5];
        let moved = respaced(&system, 0, &pattern, 0.2).expect("converges");
        let modes = modal::of(&moved).expect("balanced");
        assert!(resolved(&moved, &modes));
        assert_eq!(census(&moved, &modes), counted(&moved, Form::Printed));
        let mut spread = system.clone();
        for (k, &i) in system.groups()[0].iter().enumerate() {
            let n = spread.absorbers[i].order();
            spread.absorbers[i].retune_keeping_arm(n * (1.0 + 0.03 * pattern[k]));
        }
        let modes = modal::of(&spread).expect("balanced");
        let mixed = census(&spread, &modes)[3];
        assert!(mixed > 0, "an order spread mixes the types");
        // and the same move without the rebalancing: unbalanced, its modes
        // about the relative equilibrium mixed
        let mut unbalanced = system.clone();
        for (k, &i) in system.groups()[0].iter().enumerate() {
            unbalanced.absorbers[i].angle += 0.2 * pattern[k];
        }
        assert!(!unbalanced.is_balanced());
        let modes = modal::about_equilibrium(&unbalanced, false).expect("an equilibrium");
        assert!(
            census(&unbalanced, &modes)[3] > 0,
            "the imbalance mixes the types"
        );
    }
}
