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
//! layouts of groups of two to six absorbers, speeds on both sides of the
//! bearing critical speed. How many of each kind there are is claim
//! x-mode-counts. A layout with single absorbers, or groups of one, is not
//! balanced and is outside the paper's symmetric setting: not drawn; nor is
//! a layout whose modes the solve does not resolve
//! ([`crate::modal::classify::RESOLVED`]).

use crate::claim::*;
use crate::modal::classify::{Kind, census};
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use proptest::prelude::*;

static META: Meta = Meta {
    id: "s3-mode-types",
    title: "three mode types, and no mixed mode",
    source: Source {
        equation: "",
        section: "§3",
    },
    statement: r"\text{every mode of a layout of balanced groups is rotational (the rotor does not translate), translational (it does not turn) or an absorber mode (it is at rest)}",
    printed: r"\text{There are only three mode types for the rotor-absorber system [6,7]: rotational, translational, and absorber modes. The rotational modes contain pure rotation (no translation) of the rotor, and the translational modes contain pure translation (no rotation) of the rotor. No rotor motion exists in the absorber modes.}",
    correction: None,
    reference: "the modes of Eq. (11), classified by the shares of their kinetic norm (translation m_tot |x, y|^2, rotation J |mu|^2, absorbers sum m |s|^2; a part below the round-off of its eigenvector is absent), counted by kind, inside a cluster of close eigenvalues as ranks of subspaces",
    candidate: "the sentence: no mode both translates and turns the rotor (the counts of the three types are not stated)",
    mutations: &[
        Mutation {
            id: "two-types",
            description: "only rotational and translational modes (no absorber modes)",
        },
        Mutation {
            id: "rigid-rotation-only",
            description: "no rotational mode besides the rigid-body rotation",
        },
    ],
};

/// The claim.
pub struct ModeTypes;

/// The catalogue entry.
pub static CLAIM: ModeTypes = ModeTypes;

impl Check for ModeTypes {
    type Case = System;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<System> {
        arb_resolved_system().boxed()
    }

    fn reference(&self, system: &System) -> Result<Reference, Undecided> {
        let modes = modal::of(system).map_err(|e| Undecided(e.to_string()))?;
        Ok(Reference::counts(&census(system, &modes)))
    }

    fn candidate(&self, _system: &System, form: Form) -> Result<Candidate, Undecided> {
        let mixed = Some(0);
        Ok(Candidate::counts(&match form {
            Form::Mutant("two-types") => [None, None, Some(0), mixed],
            Form::Mutant("rigid-rotation-only") => [Some(0), None, None, mixed],
            _ => [None, None, None, mixed],
        }))
    }

    fn tolerance(&self, _system: &System) -> Tolerance {
        Tolerance::exact()
    }

    fn component(&self, _system: &System, index: usize) -> String {
        format!("number of {} modes", Kind::ALL[index].name())
    }
}
