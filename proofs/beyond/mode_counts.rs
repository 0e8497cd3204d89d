//! How many modes of each type a layout of balanced groups has: a rule the
//! paper does not state (it counts only the rigid-body pair), derived here
//! and checked on the model.
//!
//! The derivation. At a frequency `omega`, an absorber at angle `beta`
//! with its rotor at rest pushes the rotor's forward whirl `f_+ = f_x + i
//! f_y` by `-i m s e^{i beta} (omega + Omega)^2` and its backward whirl
//! `f_- = f_x - i f_y` by `i m s e^{-i beta} (omega - Omega)^2` (the rows of
//! Eq. (16) through the symmetric `M`, `K` and the skew `G`), and turns it
//! by `m (l + r) omega^2 s`; nothing in these depends on the absorber's
//! `l` and `r` apart from its arm. An absorber mode (the rotor at rest) of
//! the absorbers tuned to an order `n` is a motion at `n Omega` of those
//! absorbers alone whose three reactions vanish. Take all the absorbers at
//! one order together, from however many groups: `K_n` of them, their
//! directions `(cos beta_i, sin beta_i)` spanning `r_n` dimensions (2, or
//! 1 when they all lie on one line, as a lone pair's do). The force rows
//! `m_i e^{+-i beta_i}` have rank `r_n`, except at `n = 1`, where the
//! backward row's factor `(n - 1)^2` vanishes and the rank is 1; the torque
//! row `m_i (l_i + r_i)` is independent of them (summed over any balanced
//! group the force rows give zero and the torque row does not). So the
//! order's absorber modes number `K_n - 1 - r_n`. The rest of its motions
//! reach the rotor: one rotational pattern (the torque row) and `r_n`
//! translational ones. With the rigid pair taken out, counting eigenvectors
//! (a mode and its conjugate) over the distinct orders `n`: rotational
//! `2 d` (`d` distinct orders), translational `2 (2 + sum_n r_n)`, absorber
//! `2 sum_n (K_n - 1 - r_n)`, mixed none.
//!
//! For groups at distinct orders other than 1 this is the familiar count:
//! a group of three or more brings two translational patterns and `N_g -
//! 3` absorber modes, a pair one and none; at order 1 a group of three or
//! more brings one translational pattern and `N_g - 2` absorber modes (the
//! rotor-at-rest whirl at order 1 counted as an absorber mode: the rotor
//! does not move in it). Two groups at one order (absorbers split
//! over two radii) bring one rotational mode, not two, and the combination
//! of their patterns that cancels its reactions is an absorber mode: on the
//! four-bladed rotor with both groups of four at order 3, 2 rotational, 8
//! translational and 10 absorber modes, where the per-group count says 4,
//! 12 and 4. A group of one is not balanced and not covered. (That the
//! translational modes of a layout with a pair do not whirl circularly is
//! claim s3-mode-shapes.)
//!
//! Reference: the census of the modes of Eq. (11) ([`census`]). Candidate:
//! the count above from the absorbers' orders and angles. The cases are
//! those of s3-mode-types, whose draws reach the values the rule treats
//! apart: groups at one order, order 1, pairs at angles along one line and
//! across.

use crate::claim::*;
use crate::modal::classify::{Kind, census};
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use crate::system::layout::same_order;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        OrdersApart = "orders-apart": "every group counted at an order of its own (2 rotational per group, N_g - 3 absorber modes per group of three or more), as if no two groups shared an order",
        PairsLikeTriples = "pairs-like-triples": "the directions' rank taken as 2 whatever they are (a pair, or pairs on one line, counted like a larger group)",
        OrderOneLikeOthers = "order-one-like-others": "order 1 treated like any other (its backward whirl's factor (n - 1)^2 forgotten)",
        NMinusTwo = "n-minus-two": "K_n - r_n absorber modes per order (the torque row forgotten)",
    }
}

static META: Meta = Meta {
    id: "x-mode-counts",
    title: "how many modes of each type",
    source: Source {
        equation: "extends Eq. (11)",
        section: "beyond",
    },
    statement: r"\text{rotational } 2d,\ \text{translational } 2\big(2 + \textstyle\sum_n r_n\big),\ \text{absorber } 2\textstyle\sum_n (K_n - 1 - r_n) \text{ over the } d \text{ distinct orders } n \text{, } K_n \text{ absorbers at } n \text{, } r_n = 1 \text{ at } n = 1 \text{ or when their directions lie on one line, else } 2",
    printed: r"\text{(not in the paper: it counts only the rigid-body pair)}",
    correction: None,
    reference: "the modes of Eq. (11), classified by their kinetic shares (as in s3-mode-types) and counted by kind",
    candidate: "the count from the absorbers at each distinct order: one rotational pattern, r_n translational ones (the rank of their directions; 1 at order 1), the rest absorber modes",
    mutations: Mutant::LIST,
};

/// Directions within this angle (radians) of one line lie on it.
pub const ON_A_LINE: f64 = 1e-9;

/// The absorbers of a layout of balanced groups gathered by order: for
/// each distinct order (under [`same_order`]) the order and the indices of
/// its absorbers, groups kept whole, in the order of first appearance.
/// With `apart`, each group stands alone.
pub fn by_order(system: &System, apart: bool) -> Vec<(f64, Vec<usize>)> {
    let mut out: Vec<(f64, Vec<usize>)> = Vec::new();
    for members in system.groups() {
        let Some(&first) = members.first() else {
            continue;
        };
        let n = system.absorbers[first].order();
        match out.iter_mut().find(|(m, _)| !apart && same_order(*m, n)) {
            Some((_, set)) => set.extend(members),
            None => out.push((n, members)),
        }
    }
    out
}

/// The rank `r_n` of the force rows of these absorbers at order `n`: 1 at
/// order 1 or when their directions lie on one line, else 2 (see the
/// module's derivation), under this claim's form.
pub fn force_rank(system: &System, order: f64, members: &[usize], form: Form<Mutant>) -> usize {
    let order_one = same_order(order, 1.0) && form != Form::Mutant(Mutant::OrderOneLikeOthers);
    let beta0 = system.absorbers[members[0]].angle;
    let on_a_line = members
        .iter()
        .all(|&i| (system.absorbers[i].angle - beta0).sin().abs() <= ON_A_LINE);
    if order_one || (on_a_line && form != Form::Mutant(Mutant::PairsLikeTriples)) {
        1
    } else {
        2
    }
}

/// The counts of rotational, translational, absorber and mixed modes
/// (eigenvectors, conjugates counted) that the rule gives for a layout of
/// balanced groups, under this claim's form (shared with x-uneven-types,
/// which passes [`Form::Printed`]).
pub fn counted(system: &System, form: Form<Mutant>) -> [usize; 4] {
    let sets = by_order(system, form == Form::Mutant(Mutant::OrdersApart));
    let mut rotational = 0;
    let mut translational = 4;
    let mut absorber = 0;
    for (order, members) in &sets {
        let r = force_rank(system, *order, members, form);
        let torque = usize::from(form != Form::Mutant(Mutant::NMinusTwo));
        rotational += 2;
        translational += 2 * r;
        absorber += 2 * members.len().saturating_sub(r + torque);
    }
    [rotational, translational, absorber, 0]
}

fn cases() -> BoxedStrategy<System> {
    arb_resolved_system().boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let modes = modal::of(system)?;
    Ok(Reference::counts(&census(system, &modes)))
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    Ok(Candidate::counts(&counted(system, form).map(Some)))
}

fn tolerance(_system: &System) -> Tolerance {
    Tolerance::exact()
}

fn component(_system: &System, index: usize) -> String {
    format!("number of {} modes", Kind::ALL[index].name())
}

/// The catalogue entry.
pub static CLAIM: Numeric<System, Mutant> = Numeric {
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
    use crate::system::SystemBuilder;

    /// The rotor of `examples/four-bladed-3-5.toml` (50 kg, 2 kg m^2,
    /// 1e6 N/m, 30 rad/s) with two groups `(count, mass, pivot, order,
    /// offset_deg)`.
    fn two_groups(a: (u32, f64, f64, f64, f64), b: (u32, f64, f64, f64, f64)) -> System {
        SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
            .group(a.0, a.1, a.2, a.3, a.4)
            .group(b.0, b.1, b.2, b.3, b.4)
            .build()
            .expect("valid")
    }

    fn counts(system: &System) -> [usize; 4] {
        let modes = modal::of(system).expect("balanced");
        assert!(crate::modal::classify::resolved(system, &modes));
        census(system, &modes)
    }

    /// The four-bladed rotor of `examples/four-bladed-3-5.toml` with both
    /// groups at order 3 (the case that found the per-group rule false): 2
    /// rotational, 8 translational, 10 absorber modes; the per-group rule
    /// (now the control `orders-apart`) says 4, 12, 4.
    #[test]
    fn two_groups_at_one_order_share_their_patterns() {
        let system = two_groups((4, 0.5, 0.3, 3.0, 0.0), (4, 0.4, 0.25, 3.0, 45.0));
        assert_eq!(counts(&system), [2, 8, 10, 0]);
        assert_eq!(counted(&system, Form::Printed), [2, 8, 10, 0]);
        assert_eq!(
            counted(&system, Form::Mutant(Mutant::OrdersApart)),
            [4, 12, 4, 0]
        );
        // at distinct orders the two counts agree
        let apart = two_groups((4, 0.5, 0.3, 3.0, 0.0), (4, 0.4, 0.25, 5.0, 45.0));
        assert_eq!(counts(&apart), [4, 12, 4, 0]);
        assert_eq!(counted(&apart, Form::Printed), [4, 12, 4, 0]);
    }

    /// Two pairs at one order: on one line their directions have rank 1
    /// and one combination is an absorber mode pair more; across (45
    /// degrees apart) rank 2.
    #[test]
    fn pairs_at_one_order_count_by_their_directions() {
        let on_a_line = two_groups((2, 0.5, 0.3, 3.0, 0.0), (2, 0.4, 0.25, 3.0, 180.0));
        assert_eq!(counts(&on_a_line), [2, 6, 4, 0]);
        assert_eq!(counted(&on_a_line, Form::Printed), [2, 6, 4, 0]);
        let across = two_groups((2, 0.5, 0.3, 3.0, 0.0), (2, 0.4, 0.25, 3.0, 45.0));
        assert_eq!(counts(&across), [2, 8, 2, 0]);
        assert_eq!(counted(&across, Form::Printed), [2, 8, 2, 0]);
        assert_ne!(
            counted(&on_a_line, Form::Mutant(Mutant::PairsLikeTriples)),
            [2, 6, 4, 0]
        );
    }

    /// A group of three or more at order 1: the backward whirl's coupling
    /// vanishes there, so one of its whirl patterns is an absorber mode.
    #[test]
    fn order_one_frees_a_whirl_pattern() {
        let system = SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
            .group(5, 0.5, 0.3, 1.0, 0.0)
            .build()
            .expect("valid");
        assert_eq!(counted(&system, Form::Printed), [2, 6, 6, 0]);
        assert_eq!(counts(&system), [2, 6, 6, 0]);
        assert_eq!(
            counted(&system, Form::Mutant(Mutant::OrderOneLikeOthers)),
            [2, 8, 4, 0]
        );
    }
}
