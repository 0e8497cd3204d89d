//! Mistuned modes, for engineers: how far the modes of a mistuned layout
//! depart from the three types of §3.1. To first order the departure is
//! proportional to the mistuning.
//!
//! The three types are exact for groups of identical, evenly spaced
//! absorbers (claims s3-mode-types, s3-mode-shapes). Spread one group's
//! orders, `n_i = n (1 + eps delta_i)` with each absorber's arm `l + r`
//! kept so the layout stays balanced, and the group is no longer symmetric.
//! The perturbation of its diagonal couples its pattern `k` to its pattern
//! `k'` through the Fourier component `k - k'` of `delta`: the uniform
//! pattern (which the rotation sees) to the cosine and sine patterns (which
//! the translation sees) through `delta_hat_1 = sum_i delta_i e^{i
//! beta_i} / N_g`. The stiffness perturbation is `eps` times a fixed
//! matrix, so where `delta_hat_1 != 0` the rotational and translational
//! modes gain, to first order in `eps`, a part their type lacks: the
//! impurity, the amplitude of that part
//! ([`crate::modal::classify::impurity`]), grows linearly. Where
//! `delta_hat_1 = 0` (for instance `delta = (1, -1, 1, -1)` on four
//! absorbers) the coupling is of second order: on the four-bladed example
//! at `eps = 1e-6` that pattern leaves the impurity at round-off (6e-14
//! against a round-off bound of 2e-11). Such patterns are outside the
//! claim.
//!
//! Reference: the modes of Eq. (11) ([`crate::modal`]) of the layout with
//! one group's orders spread by `eps` and by `2 eps` in a drawn pattern,
//! the largest impurity over the well-separated modes at each spread (each
//! apart from every other mode and from every absorber's own frequency by
//! a thousandth of the largest eigenvalue),
//! and their ratio. `eps = 1e-6`, so that the second order (the mistuning
//! over the gap to the nearest mode) stays small. The modes left out are a
//! group's absorber modes, which the mistuning splits by about `eps`, and
//! the translational modes weakly coupled next to them: there the gap is
//! itself of the order of the mistuning and no first-order law holds.
//! Candidate: 2, the first-order law. Tolerance: the neglected second
//! order with a margin, a stated hundredth of the value. The claim speaks
//! of patterns with `|delta_hat_1| >= 0.1` and of layouts with such modes
//! whose impurity at both spreads stands ten thousand times above the
//! eigenvectors' round-off (so that round-off moves the ratio by less than
//! a ten-thousandth); the strategy draws only those. Layouts it leaves
//! out: a solve that fails, no well-separated mode, or an impurity too
//! close to round-off.

use crate::claim::*;
use crate::modal::classify::{absent_amplitude, content, impurity};
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        ShareLinear = "share-linear": "the missing kinetic share (not its amplitude) first order in the mistuning: ratio sqrt 2",
        SecondOrder = "second-order": "the modes stay pure to first order, the impurity growing as eps^2 (ratio 4)",
    }
}

static META: Meta = Meta {
    id: "x-mode-purity",
    title: "mistuned modes: the departure from the three types grows linearly",
    source: Source {
        equation: "extends Eq. (11)",
        section: "beyond",
    },
    statement: r"\max_{i \text{ well separated}} \min\left(\sqrt{t_i}, \sqrt{r_i}\right) = c\,\varepsilon + O(\varepsilon^2) \text{ for orders } n_i = n(1 + \varepsilon\delta_i) \text{ in one group, } \textstyle\sum_i \delta_i e^{i\beta_i} \ne 0",
    printed: r"\text{(not in the paper: its symmetric setting has pure modes, claim s3-mode-types)}",
    correction: None,
    reference: "the modes of Eq. (11) of the layout with one group's orders spread by eps and 2 eps in a drawn pattern (arms kept, so the layout stays balanced), eps = 1e-6: the largest impurity (the amplitude of the kinetic share the nearest type lacks) over the modes apart from every other mode and from every absorber's frequency by a thousandth of the largest eigenvalue, at each spread, and their ratio",
    candidate: "2: the impurity is first order in the mistuning",
    mutations: Mutant::LIST,
};

/// A layout, the group whose orders spread, and the pattern `delta`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PurityCase {
    /// The layout (balanced, modes resolved).
    pub system: System,
    /// The group that is mistuned.
    pub group: usize,
    /// Its spread pattern, one entry per absorber, in `[-1, 1]`.
    pub pattern: Vec<f64>,
}

/// The spreads.
const SPREADS: [f64; 2] = [1e-6, 2e-6];

/// The modes measured stand apart from every other mode, and from every
/// absorber's own frequency `n_i Omega`, by at least the inverse of this
/// times the largest eigenvalue: the first order dominates while the
/// mistuning is small against the gap, and a group's absorber modes, which
/// the mistuning splits by about `eps`, and the modes weakly coupled next
/// to an absorber's frequency (which the mistuning rearranges) are left
/// out.
pub const SEPARATED: f64 = 1e3;

/// The largest impurity of the measured modes (see the module header) with the
/// group's orders spread by `eps`, their number, and the largest round-off
/// of their parts.
pub fn impurity_at(case: &PurityCase, eps: f64) -> Result<(f64, usize, f64), Undecided> {
    let mut system = case.system.clone();
    let members = system.groups()[case.group].clone();
    for (k, &i) in members.iter().enumerate() {
        let a = &mut system.absorbers[i];
        let n = a.order();
        a.retune_keeping_arm(n * (1.0 + eps * case.pattern[k]));
    }
    let modes = modal::of(&system)?;
    Ok(largest_impurity(&system, &modes))
}

/// The largest impurity of the modes that stand apart ([`standing_apart`]),
/// their number, and the largest round-off of their parts (shared with
/// x-offset-modes).
pub fn largest_impurity(system: &System, modes: &modal::Modes) -> (f64, usize, f64) {
    let n = system.dof();
    let mut worst: f64 = 0.0;
    let mut count = 0;
    let mut roundoff: f64 = 0.0;
    for m in standing_apart(system, modes) {
        count += 1;
        worst = worst.max(impurity(content(system, &m.shape)));
        roundoff = roundoff.max(absent_amplitude(n, modes.separation(m.cluster)));
    }
    (worst, count, roundoff)
}

/// The ratio of two measurements of [`largest_impurity`], at a perturbation
/// and at twice it (`what` names the perturbation), or why it is not
/// measured: the modes counted differ, or the smaller impurity lies within
/// ten thousand times the round-off (shared with x-offset-modes).
pub fn doubling_ratio(
    small: (f64, usize, f64),
    large: (f64, usize, f64),
    what: &str,
) -> Result<f64, Undecided> {
    let ((small, n_small, roundoff_small), (large, n_large, roundoff_large)) = (small, large);
    let roundoff = roundoff_small.max(roundoff_large);
    if n_small != n_large || n_small == 0 {
        return Err(Undecided(format!(
            "{n_small} measured modes at the smaller {what}, {n_large} at the larger"
        )));
    }
    if small <= 1e4 * roundoff {
        return Err(Undecided(format!(
            "impurity {small:e} within ten thousand times the round-off {roundoff:e}"
        )));
    }
    Ok(large / small)
}

/// The candidate ratio for a perturbation doubled: 2 for the first-order
/// law, and the controls' `sqrt 2` (`share-linear`) and 4
/// (`second-order`) (shared with x-offset-modes).
pub fn doubling_candidate(form: Form<Mutant>) -> Candidate {
    let ratio: f64 = 2.0;
    let value = match form {
        Form::Mutant(Mutant::ShareLinear) => ratio.sqrt(),
        Form::Mutant(Mutant::SecondOrder) => ratio * ratio,
        _ => ratio,
    };
    Candidate::all(vec![value], value)
}

/// The modes that stand apart (shared with x-damped-modes): a single
/// eigenvalue, well separated ([`modal::Modes::separation`] at most
/// [`SEPARATED`]), and away from every absorber's own frequency by the
/// largest eigenvalue over [`SEPARATED`].
pub fn standing_apart<'a>(
    system: &'a System,
    modes: &'a modal::Modes,
) -> impl Iterator<Item = &'a modal::Mode> + 'a {
    let largest = modes
        .modes
        .iter()
        .map(|m| m.lambda.norm())
        .fold(0.0, f64::max);
    let speed = system.rotor.speed;
    let near_an_order = move |w: f64| {
        system
            .absorbers
            .iter()
            .any(|a| (w - a.order() * speed).abs() * SEPARATED < largest)
    };
    modes.modes.iter().filter(move |m| {
        modes.clusters[m.cluster].len() == 1
            && modes.separation(m.cluster) <= SEPARATED
            && !near_an_order(m.lambda.im.abs())
    })
}

/// Resolved layouts, one group (of two or more) and a pattern whose first
/// Fourier component over the group's pivots is at least 0.1 (the mean
/// removed: a uniform spread retunes the group and keeps it symmetric).
pub fn arb_purity_case() -> impl Strategy<Value = PurityCase> {
    (
        arb_resolved_system(),
        any::<prop::sample::Index>(),
        prop::collection::vec(-1.0f64..1.0, 6),
    )
        .prop_filter_map("a first Fourier component", |(system, pick, pattern)| {
            let groups = system.groups();
            let group = pick.index(groups.len());
            let pattern: Vec<f64> = pattern.get(..groups[group].len())?.to_vec();
            let mean = pattern.iter().sum::<f64>() / pattern.len() as f64;
            let first = pattern
                .iter()
                .zip(&groups[group])
                .map(|(d, &k)| crate::modal::C64::from_polar(d - mean, system.absorbers[k].angle))
                .sum::<crate::modal::C64>()
                .norm()
                / pattern.len() as f64;
            (first >= 0.1).then_some(PurityCase {
                system,
                group,
                pattern,
            })
        })
        .prop_filter("the impurity stands above round-off", |case| {
            ratio(case).is_ok()
        })
}

/// The ratio of the largest impurities at the two spreads, or why it is
/// not measured.
fn ratio(case: &PurityCase) -> Result<f64, Undecided> {
    doubling_ratio(
        impurity_at(case, SPREADS[0])?,
        impurity_at(case, SPREADS[1])?,
        "spread",
    )
}

fn cases() -> BoxedStrategy<PurityCase> {
    arb_purity_case().boxed()
}

fn reference(case: &PurityCase) -> Result<Reference, Undecided> {
    Ok(Reference {
        values: vec![ratio(case)?],
        scale: 2.0,
    })
}

fn candidate(_case: &PurityCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    Ok(doubling_candidate(form))
}

fn tolerance(_case: &PurityCase) -> Tolerance {
    // the second order is the mistuning over the gaps between modes:
    // within 6e-3 of 2 for seeds 1-6 at 300 cases each (eps = 1e-6,
    // gaps of a thousandth); a hundredth leaves a margin
    Tolerance::truncation(1e-2)
}

fn component(_case: &PurityCase, _index: usize) -> String {
    "largest impurity at spread 2 eps over that at eps".into()
}

/// The catalogue entry.
pub static CLAIM: Numeric<PurityCase, Mutant> = Numeric {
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
