//! The rotational modes sit at fixed orders of the speed, for engineers
//! reading a Campbell diagram: their frequencies are straight lines through
//! the origin, while the translational modes bend.
//!
//! The rotor has no torsional stiffness. In a rotational mode the rotor
//! does not translate (claim s3-mode-types), so the bearing does no work,
//! and every remaining term of the rotational equations (Eqs. (20a)-(20b):
//! the inertias and the centrifugal restoring force `Omega^2 m l / r`)
//! scales with `Omega^2` against the inertia: `|lambda| / Omega` does not
//! depend on the speed. The translational modes carry the bearing
//! stiffness `k_r`, which does not scale, and their orders move.
//!
//! Reference: the modes of Eq. (11) ([`crate::modal`]) of the same layout
//! at its speed `Omega` and at `2.5 Omega`, classified; the orders
//! `|Im lambda| / Omega` of the isolated rotational modes (and of the
//! isolated translational ones) at `2.5 Omega`. Candidate: the same orders
//! at `Omega` for the rotational modes; nothing about the translational
//! ones (their control says they stay too, and is rejected). Layouts whose
//! isolated modes of a kind are not as many at both speeds leave that
//! kind's comparison out.

use crate::claim::*;
use crate::modal::classify::Kind;
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::system::System;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        FixedFrequency = "fixed-frequency": "the rotational frequencies fixed in rad/s (like a rotor on a torsional spring): orders scaled by 1 / 2.5",
        TranslationalToo = "translational-too": "the translational modes at fixed orders too",
    }
}

static META: Meta = Meta {
    id: "x-rotational-orders",
    title: "rotational modes at fixed orders of the speed",
    source: Source {
        equation: "extends Eq. (20)",
        section: "beyond",
    },
    statement: r"|\lambda_{\text{rot}}| / \Omega \text{ does not depend on } \Omega \text{ (no torsional stiffness)}",
    printed: r"\text{(not in the paper as a sentence: it follows from Eqs. (20a)-(20b), whose terms all scale with } \Omega^2\text{)}",
    correction: None,
    reference: "the modes of Eq. (11) of the layout at its speed Omega and at 2.5 Omega, classified: the orders |Im lambda| / Omega of the isolated rotational (and translational) modes at 2.5 Omega",
    candidate: "the rotational modes' orders at Omega; nothing about the translational ones",
    mutations: Mutant::LIST,
};

/// The second speed, as a multiple of the layout's.
const FACTOR: f64 = 2.5;

/// The sorted orders of the isolated modes of a kind, with `Im lambda >
/// 0`, and the largest separation.
fn orders(system: &System, kind: Kind) -> Result<(Vec<f64>, f64), Undecided> {
    let modes = modal::of(system)?;
    let kinds = modes.kinds(system);
    let mut out: Vec<f64> = modes
        .modes
        .iter()
        .zip(kinds)
        .filter(|(m, k)| *k == kind && m.lambda.im > 0.0 && modes.clusters[m.cluster].len() == 1)
        .map(|(m, _)| m.lambda.im / system.rotor.speed)
        .collect();
    out.sort_by(f64::total_cmp);
    let separation = (0..modes.clusters.len())
        .map(|c| modes.separation(c))
        .fold(1.0, f64::max);
    Ok((out, separation))
}

fn faster(system: &System) -> System {
    let mut s = system.clone();
    s.rotor.speed *= FACTOR;
    s
}

/// Per kind (rotational, translational): the orders at the two speeds.
type Measured = [(Vec<f64>, Vec<f64>); 2];

fn measure(system: &System) -> Result<(Measured, f64), Undecided> {
    let fast = faster(system);
    let mut separation: f64 = 1.0;
    let mut out: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
    for kind in [Kind::Rotational, Kind::Translational] {
        let (slow, s1) = orders(system, kind)?;
        let (quick, s2) = orders(&fast, kind)?;
        separation = separation.max(s1).max(s2);
        out.push((slow, quick));
    }
    let [rot, trans]: Measured = out.try_into().expect("two kinds");
    Ok(([rot, trans], separation))
}

fn cases() -> BoxedStrategy<System> {
    arb_resolved_system()
        .prop_filter("modes at 2.5 times the speed", |s| {
            modal::of(&faster(s)).is_ok()
        })
        .boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let (measured, separation) = measure(system)?;
    let values: Vec<f64> = measured.iter().flat_map(|(_, fast)| fast.clone()).collect();
    let largest = values.iter().copied().fold(1.0, f64::max);
    Ok(Reference {
        values,
        scale: separation * largest,
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let ([rot, trans], _) = measure(system)?;
    let mut values: Vec<Option<f64>> = Vec::new();
    let same = rot.0.len() == rot.1.len();
    for k in 0..rot.1.len() {
        values.push(match form {
            _ if !same => None,
            Form::Mutant(Mutant::FixedFrequency) => Some(rot.0[k] / FACTOR),
            _ => Some(rot.0[k]),
        });
    }
    let same = trans.0.len() == trans.1.len();
    for k in 0..trans.1.len() {
        values.push(match form {
            Form::Mutant(Mutant::TranslationalToo) if same => Some(trans.0[k]),
            _ => None,
        });
    }
    Ok(Candidate { values, scale: 1.0 })
}

fn tolerance(system: &System) -> Tolerance {
    // an eigenvalue's round-off relative to the largest, amplified by
    // the separation (the reference's scale: separation times the
    // largest order compared)
    Tolerance::roundoff(16 * system.dof() * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let rotational = measure(system).map_or(0, |m| m.0[0].1.len());
    if index < rotational {
        format!("rotational mode {}: order at 2.5 Omega", index + 1)
    } else {
        format!(
            "translational mode {}: order at 2.5 Omega",
            index - rotational + 1
        )
    }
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
