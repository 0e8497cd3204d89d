//! Unbalanced layouts' modes, for engineers: move one absorber of a
//! balanced layout off its place and the layout is unbalanced; its modes,
//! about the relative equilibrium, depart from the three types of §3.1 to
//! first order in the displacement.
//!
//! A balanced but unevenly spaced group keeps the types exactly (claim
//! x-uneven-types): the rotation-translation coupling carries the factor
//! `sum_i e^{i beta_i}`. Move one pivot by `eps` and that sum is `i eps
//! e^{i beta_k}`: the rotor's own rows couple rotation and translation
//! through `m rho` times it, and the rotor's centre settles off the bearing
//! centre by an amount of the same order, where the rigid rotation turns
//! the whole offset configuration. Every mode then gains, to first order
//! in `eps`, the part its type lacks: the impurity
//! ([`crate::modal::classify::impurity`]) grows linearly.
//!
//! Reference: the modes of Eq. (11) about the relative equilibrium
//! ([`crate::modal::about_equilibrium`]) of a resolved layout with one
//! absorber of a group of three or more turned by `eps` and by `2 eps` about
//! the rotor's axis (`eps = 1e-6` rad, or less where that leaves an impurity
//! above `1e-4`, so that the second order stays small; two close modes of
//! the two types mix by their coupling over their gap), the largest
//! impurity over the modes
//! that stand apart (as in x-mode-purity: a single eigenvalue, apart from
//! every other and from every absorber's own frequency by a thousandth of
//! the largest), and their ratio. Candidate: 2, the first-order law.
//! Tolerance: a hundredth, for the neglected second order. Layouts whose
//! impurity at both displacements does not stand ten thousand times above
//! the eigenvectors' round-off, or with no such mode, are not drawn.

use super::mode_purity::{doubling_candidate, doubling_ratio, largest_impurity};
use crate::claim::*;
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        ShareLinear = "share-linear": "the missing kinetic share (not its amplitude) first order in the displacement: ratio sqrt 2",
        SecondOrder = "second-order": "the modes stay pure to first order, as for a balanced uneven group (x-uneven-types): ratio 4",
    }
}

static META: Meta = Meta {
    id: "x-offset-modes",
    title: "an absorber off its place: the modes about the equilibrium depart from the three types linearly",
    source: Source {
        equation: "extends Eq. (11)",
        section: "beyond",
    },
    statement: r"\max_{i \text{ well separated}} \min\left(\sqrt{t_i}, \sqrt{r_i}\right) = c\,\varepsilon + O(\varepsilon^2) \text{ about the relative equilibrium, one pivot at } \beta_k + \varepsilon",
    printed: r"\text{(not in the paper: its layouts are balanced, claim s3-mode-types)}",
    correction: None,
    reference: "the modes of Eq. (11) about the relative equilibrium of a layout with one absorber of a group of three or more turned by eps and 2 eps (eps = 1e-6 rad, less where the impurity would pass 1e-4): the largest impurity over the modes apart from every other mode and from every absorber's frequency by a thousandth of the largest eigenvalue, at each displacement, and their ratio",
    candidate: "2: the impurity is first order in the displacement",
    mutations: Mutant::LIST,
};

/// A balanced layout and the absorber that is moved.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OffsetCase {
    /// The layout (balanced, modes resolved).
    pub system: System,
    /// The absorber turned off its place (index into the absorbers).
    pub absorber: usize,
}

/// The largest displacement, rad, and the largest impurity it may cause:
/// a mode close to another of the other type mixes with it by its
/// coupling over their gap, so the displacement is sized per layout, from
/// a pilot at [`PILOT`], for the impurity to stay below this (its second
/// order then moves the ratio by about a thousandth).
pub const PILOT: f64 = 1e-6;

/// See [`PILOT`].
pub const LARGEST_IMPURITY: f64 = 1e-4;

/// The displacement `eps` of a layout (the check compares `eps` with `2
/// eps`): [`PILOT`], or less where the pilot's impurity exceeds
/// [`LARGEST_IMPURITY`].
pub fn displacement(case: &OffsetCase) -> Result<f64, Undecided> {
    let (pilot, _, _) = impurity_at(case, PILOT)?;
    Ok(if pilot > LARGEST_IMPURITY {
        PILOT * LARGEST_IMPURITY / pilot
    } else {
        PILOT
    })
}

/// The largest impurity of the modes that stand apart, about the
/// equilibrium of the layout with the absorber turned by `eps`, their
/// number, and the largest round-off of their parts.
pub fn impurity_at(case: &OffsetCase, eps: f64) -> Result<(f64, usize, f64), Undecided> {
    let mut system = case.system.clone();
    system.absorbers[case.absorber].angle += eps;
    let modes = modal::about_equilibrium(&system, false)?;
    Ok(largest_impurity(&system, &modes))
}

/// The ratio of the largest impurities at the two displacements, or why it
/// is not measured.
fn ratio(case: &OffsetCase) -> Result<f64, Undecided> {
    let eps = displacement(case)?;
    doubling_ratio(
        impurity_at(case, eps)?,
        impurity_at(case, 2.0 * eps)?,
        "displacement",
    )
}

/// Resolved layouts, one absorber of a group of three or more.
pub fn arb_offset_case() -> impl Strategy<Value = OffsetCase> {
    (arb_resolved_system(), any::<prop::sample::Index>())
        .prop_filter_map("a group of three or more", |(system, pick)| {
            let candidates: Vec<usize> = system
                .groups()
                .iter()
                .filter(|g| g.len() >= 3)
                .flatten()
                .copied()
                .collect();
            if candidates.is_empty() {
                return None;
            }
            Some(OffsetCase {
                absorber: candidates[pick.index(candidates.len())],
                system,
            })
        })
        .prop_filter("the impurity stands above round-off", |case| {
            ratio(case).is_ok()
        })
}

fn cases() -> BoxedStrategy<OffsetCase> {
    arb_offset_case().boxed()
}

fn reference(case: &OffsetCase) -> Result<Reference, Undecided> {
    Ok(Reference {
        values: vec![ratio(case)?],
        scale: 2.0,
    })
}

fn candidate(_case: &OffsetCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    // the same two slips as x-mode-purity's, by name
    Ok(doubling_candidate(form.map(|m| match m {
        Mutant::ShareLinear => super::mode_purity::Mutant::ShareLinear,
        Mutant::SecondOrder => super::mode_purity::Mutant::SecondOrder,
    })))
}

fn tolerance(_case: &OffsetCase) -> Tolerance {
    // the second order is the impurity (at most 1e-4) over the gaps:
    // within 1.2e-3 of 2 for seeds 1-20 at 128 cases each; a hundredth
    // of the value leaves a margin
    Tolerance::truncation(1e-2)
}

fn component(_case: &OffsetCase, _index: usize) -> String {
    "largest impurity at displacement 2 eps over that at eps".into()
}

/// The catalogue entry.
pub static CLAIM: Numeric<OffsetCase, Mutant> = Numeric {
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
