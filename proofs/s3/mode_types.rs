//! §3, before Eq. (12): "There are only three mode types for the
//! rotor-absorber system \[6,7\]: rotational, translational, and absorber
//! modes."
//!
//! Reference: the modes of Eq. (11) ([`crate::modal`]) classified by what
//! they carry ([`crate::modal::classify`]): a part of a mode is absent when
//! its amplitude is below the round-off of the eigenvector (inside a cluster
//! of close eigenvalues, counted as ranks of subspaces); a mode is
//! rotational (no translation), translational (no rotation), an absorber
//! mode (no rotor motion), or mixed (both). Counted, conjugates included.
//! Candidate: the sentence, which says that no mode is mixed. Balanced
//! layouts of groups of two to six absorbers (`N_g >= 2`: a group of one
//! is not balanced and is outside the paper's symmetric setting; nor are
//! single absorbers), speeds on both sides of the bearing critical speed
//! and at it, groups sharing an order, order 1 among the orders. How many
//! of each kind there are is claim x-mode-counts. A layout whose modes the
//! solve does not resolve ([`crate::modal::classify::RESOLVED`]) is not
//! drawn.
//!
//! "No mixed mode" is a category, and a detector that never sees a mixed
//! mode would confirm it on every layout. So each case carries a twin on
//! which the category must come out the other way: the same layout with
//! one absorber of its first group retuned by a part in [`TWIN_SPREAD`]
//! (its arm kept, so the twin stays balanced). The group is then not
//! symmetric, its uniform and whirl patterns couple through that absorber,
//! and the twin must have mixed modes, though their other part is small
//! (first order in the mistuning, x-mode-purity): the claim holds only when the layout
//! has no mixed mode and its twin has some. (A twin whose census is not
//! resolved is not drawn.) The census's decisions are data
//! ([`crate::modal::classify::Detector`]), and the tests plant slips in
//! them (the joint rank replaced by the sum of the separate ranks, the
//! absent threshold raised a millionfold) and show the claim fails.

use crate::claim::*;
use crate::modal::classify::{Detector, Kind, census_by, resolved};
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TwoTypes = "two-types": "only rotational and translational modes (no absorber modes)",
        RigidRotationOnly = "rigid-rotation-only": "no rotational mode besides the rigid-body rotation",
        NeverMixed = "never-mixed": "no mode mixed even with one absorber retuned (the twin pure as well)",
    }
}

static META: Meta = Meta {
    id: "s3-mode-types",
    title: "three mode types, and no mixed mode",
    source: Source {
        equation: "after Eq. (11)",
        section: "§3",
    },
    statement: r"\text{every mode of a layout of balanced groups } (N_g \ge 2) \text{ is rotational (the rotor does not translate), translational (it does not turn) or an absorber mode (it is at rest); one absorber retuned, some mode is mixed}",
    printed: r"\text{There are only three mode types for the rotor-absorber system [6,7]: rotational, translational, and absorber modes. The rotational modes contain pure rotation (no translation) of the rotor, and the translational modes contain pure translation (no rotation) of the rotor. No rotor motion exists in the absorber modes.}",
    correction: None,
    reference: "the modes of Eq. (11), classified by the shares of their kinetic norm (translation m_tot |x, y|^2, rotation J |mu|^2, absorbers sum m |s|^2; a part below the round-off of its eigenvector is absent), counted by kind, inside a cluster of close eigenvalues as ranks of subspaces; and whether the twin (one absorber of the first group retuned by a part in TWIN_SPREAD, its arm kept) has a mixed mode",
    candidate: "the sentence: no mode both translates and turns the rotor (the counts of the three types are not stated); and the twin with one absorber retuned has a mixed mode",
    mutations: Mutant::LIST,
};

/// How far the twin's absorber is retuned: `n (1 + TWIN_SPREAD)`.
pub const TWIN_SPREAD: f64 = 1e-4;

/// The twin of a layout: the first absorber of its first group retuned by
/// [`TWIN_SPREAD`], its arm kept.
pub fn twin(system: &System) -> System {
    let mut out = system.clone();
    if let Some(&first) = system.groups().first().and_then(|g| g.first()) {
        let n = out.absorbers[first].order();
        out.absorbers[first].retune_keeping_arm(n * (1.0 + TWIN_SPREAD));
    }
    out
}

/// Resolved layouts whose twin is resolved too.
pub fn arb_twinned_system() -> impl Strategy<Value = System> {
    arb_resolved_system().prop_filter("the twin's census is not resolved", |s| {
        let t = twin(s);
        modal::of(&t).is_ok_and(|m| resolved(&t, &m))
    })
}

/// The claim, with the census's decisions it is judged by.
pub struct ModeTypes {
    detector: Detector,
}

impl ModeTypes {
    /// The claim judged by `detector` (the catalogue's uses
    /// [`Detector::STANDARD`]; the tests plant slips).
    pub const fn with_detector(detector: Detector) -> Self {
        ModeTypes { detector }
    }
}

/// The catalogue entry.
pub static CLAIM: ModeTypes = ModeTypes::with_detector(Detector::STANDARD);

impl Check for ModeTypes {
    type Mutant = Mutant;
    type Case = System;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<System> {
        arb_twinned_system().boxed()
    }

    fn reference(&self, system: &System) -> Result<Reference, Undecided> {
        let modes = modal::of(system).map_err(|e| Undecided(e.to_string()))?;
        let twin = twin(system);
        let twin_modes = modal::of(&twin).map_err(|e| Undecided(format!("the twin: {e}")))?;
        let [r, t, a, m] = census_by(system, &modes, self.detector);
        let twin_mixed = census_by(&twin, &twin_modes, self.detector)[3];
        Ok(Reference::counts(&[
            r,
            t,
            a,
            m,
            usize::from(twin_mixed > 0),
        ]))
    }

    fn candidate(&self, _system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
        let mixed = Some(0);
        let twin_mixed = Some(1);
        Ok(Candidate::counts(&match form {
            Form::Mutant(Mutant::TwoTypes) => [None, None, Some(0), mixed, twin_mixed],
            Form::Mutant(Mutant::RigidRotationOnly) => [Some(0), None, None, mixed, twin_mixed],
            Form::Mutant(Mutant::NeverMixed) => [None, None, None, mixed, Some(0)],
            _ => [None, None, None, mixed, twin_mixed],
        }))
    }

    fn tolerance(&self, _system: &System) -> Tolerance {
        Tolerance::exact()
    }

    fn component(&self, _system: &System, index: usize) -> String {
        match Kind::ALL.get(index) {
            Some(kind) => format!("number of {} modes", kind.name()),
            None => "the twin (one absorber retuned) has a mixed mode".into(),
        }
    }
}
