//! How many modes of each type a layout of balanced groups has: a rule the
//! paper does not state (it counts only the rigid-body pair), derived here
//! and checked on the model.
//!
//! A group of `N_g` evenly spaced absorbers moves in patterns over its
//! absorbers: the uniform one (all alike) couples to the rotor's rotation;
//! `cos beta_i` and `sin beta_i` couple to its translation; the other
//! `N_g - 3` patterns reach the rotor not at all (their sums against `1`,
//! `cos beta`, `sin beta` vanish), so they are absorber modes at the
//! group's order, `n_g Omega`. That needs `N_g >= 3`: for a pair the
//! patterns `cos beta_i` and `sin beta_i` are one pattern (`s_1 = -s_2`), so
//! a pair brings one translational pattern and no absorber mode. With `p`
//! groups, counting eigenvectors (a mode and its conjugate): rotational
//! `2p`, translational `2 (2 + sum_g t_g)` with `t_g = 2` for `N_g >= 3` and
//! `1` for a pair, absorber `2 sum_g max(N_g - 3, 0)`, mixed none. A group
//! of one is not balanced and not covered. (That the translational modes
//! of a layout with a pair do not whirl circularly is claim
//! s3-mode-shapes.)

use crate::claim::*;
use crate::modal::classify::{Kind, census};
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use proptest::prelude::*;

static META: Meta = Meta {
    id: "x-mode-counts",
    title: "how many modes of each type",
    source: Source {
        equation: "",
        section: "beyond",
    },
    statement: r"\text{rotational } 2p,\ \text{translational } 2\big(2 + \textstyle\sum_g t_g\big),\ \text{absorber } 2\textstyle\sum_g \max(N_g - 3, 0),\ t_g = 2 \text{ for } N_g \ge 3,\ 1 \text{ for } N_g = 2",
    printed: r"\text{(not in the paper: it counts only the rigid-body pair)}",
    correction: None,
    reference: "the modes of Eq. (11), classified by their kinetic shares (as in s3-mode-types) and counted by kind",
    candidate: "the count from the group sizes: patterns uniform, cos beta, sin beta and the rest, a pair's two patterns one",
    mutations: &[
        Mutation {
            id: "pairs-like-triples",
            description: "a pair counted like a larger group (two translational patterns)",
        },
        Mutation {
            id: "n-minus-two",
            description: "N_g - 2 absorber modes per group (the rotor's two translations counted once)",
        },
    ],
};

/// The counts of rotational, translational, absorber and mixed modes
/// (eigenvectors, conjugates counted) that the rule gives for groups of
/// these sizes, under this claim's form (shared with x-uneven-types, which
/// passes [`Form::Printed`]).
pub fn counted(sizes: &[usize], form: Form) -> [usize; 4] {
    let p = sizes.len();
    let translational: usize = sizes
        .iter()
        .map(|&n| {
            if n >= 3 || form == Form::Mutant("pairs-like-triples") {
                2
            } else {
                1
            }
        })
        .sum();
    let absorber: usize = sizes
        .iter()
        .map(|&n| {
            if form == Form::Mutant("n-minus-two") {
                n.saturating_sub(2)
            } else {
                n.saturating_sub(3)
            }
        })
        .sum();
    [2 * p, 2 * (2 + translational), 2 * absorber, 0]
}

/// The claim.
pub struct ModeCounts;

/// The catalogue entry.
pub static CLAIM: ModeCounts = ModeCounts;

impl Check for ModeCounts {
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

    fn candidate(&self, system: &System, form: Form) -> Result<Candidate, Undecided> {
        let sizes: Vec<usize> = system.groups().iter().map(Vec::len).collect();
        Ok(Candidate::counts(&counted(&sizes, form).map(Some)))
    }

    fn tolerance(&self, _system: &System) -> Tolerance {
        Tolerance::exact()
    }

    fn component(&self, _system: &System, index: usize) -> String {
        format!("number of {} modes", Kind::ALL[index].name())
    }
}
