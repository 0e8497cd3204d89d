//! §2, the sentence after Eq. (2): "when the rotor rotates an angle
//! `psi_k`, the `k`th substructure advances to the position previously
//! occupied by the `(k + 1)`st substructure".
//!
//! Reference: the geometry. Substructure `k` sits at `psi_k = 2 pi (k - 1) /
//! N`; after the rotor turns by an angle `a` it sits at `psi_k + a`, and the
//! substructure whose old place that is is found by comparing positions on
//! the unit circle. Two turns are judged: `psi_k` (as printed) and the
//! spacing `2 pi / N`. The printed sentence speaks of the first; turned by
//! `psi_k`, substructure `k` reaches the place of substructure `2k - 1`
//! (mod `N`), which is `k + 1` only for `k = 2` (mod `N`). The turn that
//! carries every substructure to its neighbour's place is the spacing.

use crate::claim::*;
use crate::system::strategy::arb_n_blades;
use nalgebra::{Rotation2, Vector2};
use proptest::prelude::*;
use serde::Serialize;
use std::f64::consts::TAU;

/// A substructure of a rotor with `n` of them.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SpacingCase {
    /// Number of substructures.
    pub n: u32,
    /// Which substructure (1-based).
    pub k: u32,
}

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TurnedBackwards = "turned-backwards": "k - 1 (the turn taken against the rotation)",
        TwoPlaces = "two-places": "k + 2 (the spacing counted twice)",
    }
}

static META: Meta = Meta {
    id: "s2-spacing-sentence",
    title: "which turn brings substructure k to the place of k + 1",
    source: Source {
        equation: "after Eq. (2)",
        section: "§2",
    },
    statement: r"\text{turned by } 2\pi/N\text{, substructure } k \text{ reaches the place of substructure } k + 1 \text{ (mod } N\text{)}",
    printed: r"\text{This is because when the rotor rotates an angle } \psi_k\text{, the } k\text{th substructure advances to the position previously occupied by the } (k+1)\text{st substructure.}",
    correction: Some(Correction {
        latex: r"\text{when the rotor rotates the spacing angle } 2\pi/N \ (= \psi_2)\text{, the } k\text{th substructure advances to the position previously occupied by the } (k+1)\text{st}",
        why: "psi_k = 2 pi (k - 1) / N is the place of substructure k, not the spacing; turned by psi_k, substructure k reaches psi_{2k-1}, the place of substructure 2k - 1 (mod N). The turn that brings every substructure to its neighbour's place is 2 pi / N, which is psi_2: the sentence holds as printed only for k = 2.",
        kind: ErratumKind::Typo,
        difference: r"\text{the printed turn } \psi_k \text{ brings substructure } k \text{ to the place of } k + 1 \text{ exactly when } k \equiv 2 \pmod N \text{ (every } k \text{ for } N = 1\text{); the failure set checked}",
    }),
    reference: "the substructure whose place k reaches, from positions on the unit circle, after turns of psi_k and of 2 pi / N",
    candidate: "k + 1 (mod N) after the turn the form names (psi_k as printed, 2 pi / N corrected)",
    mutations: Mutant::LIST,
};

/// The substructure (1-based) whose place substructure `k` reaches after
/// the rotor turns by `turn`.
fn reached(case: &SpacingCase, turn: f64) -> f64 {
    let place = |j: u32| Rotation2::new(TAU * f64::from(j - 1) / f64::from(case.n)) * Vector2::x();
    let at = Rotation2::new(turn) * place(case.k);
    (1..=case.n)
        .min_by(|a, b| (place(*a) - at).norm().total_cmp(&(place(*b) - at).norm()))
        .map_or(f64::NAN, f64::from)
}

fn cases() -> BoxedStrategy<SpacingCase> {
    arb_n_blades()
        .prop_flat_map(|n| (Just(n), 1..=n))
        .prop_map(|(n, k)| SpacingCase { n, k })
        .boxed()
}

fn counterexample() -> Option<SpacingCase> {
    Some(SpacingCase { n: 4, k: 3 })
}

fn reference(case: &SpacingCase) -> Result<Reference, Undecided> {
    let psi_k = TAU * f64::from(case.k - 1) / f64::from(case.n);
    let spacing = TAU / f64::from(case.n);
    Ok(Reference {
        values: vec![reached(case, psi_k), reached(case, spacing)],
        scale: f64::from(case.n),
    })
}

fn candidate(case: &SpacingCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let n = i64::from(case.n);
    let next = |step: i64| ((i64::from(case.k) - 1 + step).rem_euclid(n) + 1) as f64;
    let values = match form {
        // about the turn psi_k; nothing about the spacing
        Form::Printed => vec![Some(next(1)), None],
        Form::Corrected => vec![None, Some(next(1))],
        Form::Mutant(Mutant::TurnedBackwards) => vec![None, Some(next(-1))],
        Form::Mutant(_two_places) => vec![None, Some(next(2))],
    };
    Ok(Candidate {
        values,
        scale: f64::from(case.n),
    })
}

fn declared(case: &SpacingCase) -> Result<Declared<f64>, Undecided> {
    let k_is_2 = (i64::from(case.k) - 2).rem_euclid(i64::from(case.n)) == 0;
    Ok(Declared::Fails(!k_is_2))
}

fn tolerance(case: &SpacingCase) -> Tolerance {
    Tolerance::roundoff(case.n as usize)
}

fn component(case: &SpacingCase, index: usize) -> String {
    let turn = if index == 0 { "psi_k" } else { "2 pi / N" };
    format!(
        "the place substructure {} of {} reaches, turned by {turn}",
        case.k, case.n
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<SpacingCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
