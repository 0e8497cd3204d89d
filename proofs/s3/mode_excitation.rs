//! §3.1 and §3.2: which loads reach which mode type, and what the
//! absorbers push on the rotor with in each. "Translational modes are the
//! only modes relevant to translation of the rotor. They are also the only
//! mode type that is excited by the net forces F_x and F_y from the
//! substructures. In translational modes, the absorbers exert a net force
//! on the rotor but not a net torque \[6,7\]." (§3.1); "The net torque T from
//! the substructures excites only the rotational modes, and they are the
//! only modes relevant to rotor rotation. The absorbers exert a net torque
//! but no net force on the rotor for rotational modes \[6,7\]." (§3.2);
//! "Absorber modes are not excited by the substructure forces and do not
//! contribute to the steady state response, as seen in Eq. (13)." (§3.1).
//!
//! Reference, two computations: (1) the modes of Eq. (11)
//! ([`crate::modal`]), classified, and for each mode of unit kinetic norm
//! ([`crate::modal::excite`]) its modal forcing `conj(phi)^T F` by the two
//! unit circular in-plane forces and by the unit torque, and the net force
//! and torque the absorbers exert on the rotor in it, assembled from the
//! absorbers' own terms of the rotor rows of Eq. (8) (the layout's entries
//! less the rotor body's), each over the inertia force of the unit-kinetic
//! mode at its frequency; (2) without the modes, the direct steady solve of the forced
//! model ([`crate::response`]) at an order between the modes: the
//! rotation's share of the rotor's response to a unit `F_x` or `F_y`, and
//! the translation's share of its response to a unit torque. Candidate:
//! the sentences: zero in-plane forcing and zero net absorber force for
//! rotational and absorber modes, zero torque forcing and zero net absorber
//! torque for translational and absorber modes, and a forced response in
//! which the in-plane force does not turn the rotor nor the torque move it;
//! and the positive half, "excite", as a value: the two circular forces
//! together reach a translational mode by the square root of its
//! translation share, `hypot(plus, minus) = sqrt(share)` (at unit kinetic
//! norm they are an orthogonal basis of the plane), and the torque a
//! rotational mode by the square root of its rotation share, so that a
//! forcing that reached no mode at all would fail. The reactions' nonzero
//! parts are not stated as numbers (the controls show they are not zero). Modes of a cluster of close
//! eigenvalues are measured only where every vector of the cluster is an
//! absorber mode (then every vector of the subspace has no rotor part,
//! whatever the basis); a cluster holding a weakly coupled translational
//! mode is one subspace, its basis arbitrary.
//!
//! Part (1) is the mode types read through Eq. (13) and the rotor body's
//! law of motion: the torque's forcing of a mode is the square root of its
//! rotation share, and in a free mode the absorbers' push equals the rotor
//! body's own terms (its inertia and bearing), so no net torque means no
//! rotation and no net force means no translation. It is computed as the
//! paper states it, so a misplaced coupling term or a conjugate slip would
//! show, but it adds little to claim s3-mode-types for the modes
//! themselves. Part (2) is the evidence that does not lean on the modes.
//! That the absorber modes "do not contribute to the steady state
//! response" follows through Eq. (13) (claim eq13) and is not measured
//! apart.

use crate::claim::*;
use crate::modal::classify::Kind;
use crate::modal::excite::{Surveyed, order_between_modes, survey};
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::response::probe::{Probe, probe};
use crate::system::System;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        SwappedReactions = "swapped-reactions": "the reactions the other way round: no net absorber force in translational modes, no net absorber torque in rotational ones",
        RigidOnly = "rigid-only": "the torque reaches only the rigid-body rotation (as on a rotor without absorbers): zero torque forcing on the rotational modes",
    }
}

static META: Meta = Meta {
    id: "s3-mode-excitation",
    title: "the in-plane force reaches only translational modes, the torque only rotational ones",
    source: Source {
        equation: "after Eqs. (14), (18), (23)",
        section: "§3.1, §3.2",
    },
    statement: r"\text{translational: } \bar\phi^T (0, 0, T) = 0,\ \text{no net absorber torque; rotational: } \bar\phi^T (F_x, F_y, 0) = 0,\ \text{no net absorber force; absorber modes: neither load, neither reaction}",
    printed: r"\text{Translational modes are the only modes relevant to translation of the rotor. They are also the only mode type that is excited by the net forces } F_x \text{ and } F_y \text{ from the substructures. In translational modes, the absorbers exert a net force on the rotor but not a net torque [6,7].} \ldots \text{ The net torque T from the substructures excites only the rotational modes, and they are the only modes relevant to rotor rotation. The absorbers exert a net torque but no net force on the rotor for rotational modes [6,7].} \ldots \text{ Absorber modes are not excited by the substructure forces and do not contribute to the steady state response, as seen in Eq. (13).}",
    correction: None,
    reference: "the modes of Eq. (11), classified; per mode of unit kinetic norm, the moduli of its modal forcing conj(phi)^T F by the unit circular in-plane forces (F_x = +-i F_y) and the unit torque, and the absorbers' net force and torque on the rotor (their own terms of the rotor rows of Eq. (8) applied to the mode, over the mode's inertia force at its frequency), and the load of its kind's forcing over the square root of the mode's share of that kind (classify::content); and, without the modes, the direct steady response at an order between the modes: the rotation's share under a unit F_x or F_y, the translation's share under a unit torque",
    candidate: "the sentences: zero in-plane forcing and no net absorber force in rotational and absorber modes; zero torque forcing and no net absorber torque in translational and absorber modes; no rotation from the in-plane force and no translation from the torque in the forced response; and the excitation itself: the two circular forces reach a translational mode by sqrt of its translation share, the torque a rotational one by sqrt of its rotation share",
    mutations: Mutant::LIST,
};

/// The measured modes (isolated ones, and those of clusters of absorber
/// modes only), and the largest separation of the layout's clusters.
fn measure(system: &System) -> Result<(Vec<Surveyed>, Probe, f64), Undecided> {
    let modes = modal::of(system)?;
    let separation = (0..modes.clusters.len())
        .map(|c| modes.separation(c))
        .fold(1.0, f64::max);
    let all = survey(system, &modes);
    let probe = probe(system, order_between_modes(&modes))?;
    let only_absorber = |cluster: usize| {
        all.iter()
            .filter(|m| m.cluster == cluster)
            .all(|m| m.kind == Kind::Absorber)
    };
    let measured = all
        .iter()
        .filter(|m| m.isolated || only_absorber(m.cluster))
        .cloned()
        .collect();
    Ok((measured, probe, separation))
}

/// Per mode: the forcings by the two circular forces and the torque, the
/// net absorber force and torque, and, sixth, how much of its own share
/// the load of its kind reaches: `hypot(plus, minus) / sqrt(translation
/// share)` for a translational mode, `torque / sqrt(rotation share)` for a
/// rotational one (0 for the others, not compared). At unit kinetic norm
/// the two circular forces are an orthogonal basis of the plane, so the
/// first is 1 whatever the whirl, and so is the second: the positive half
/// of the sentences ("excite"), so that a forcing that reached no mode at
/// all would fail.
fn values(m: &Surveyed) -> [f64; 6] {
    let reached = match m.kind {
        Kind::Translational => m.forcing.plus.hypot(m.forcing.minus) / m.content.translation.sqrt(),
        Kind::Rotational => m.forcing.torque / m.content.rotation.sqrt(),
        _ => 0.0,
    };
    [
        m.forcing.plus,
        m.forcing.minus,
        m.forcing.torque,
        m.reaction.force,
        m.reaction.torque,
        reached,
    ]
}

fn cases() -> BoxedStrategy<System> {
    arb_resolved_system().boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let (modes, probe, separation) = measure(system)?;
    let mut values: Vec<f64> = modes.iter().flat_map(values).collect();
    values.extend([probe.in_plane_rotation, probe.torque_translation]);
    Ok(Reference {
        values,
        scale: separation,
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (modes, _, _) = measure(system)?;
    let (zero, one) = (Some(0.0), Some(1.0));
    let mut values: Vec<Option<f64>> = modes
        .iter()
        .flat_map(|m| match (m.kind, form) {
            (Kind::Translational, Form::Mutant(Mutant::SwappedReactions)) => {
                [None, None, zero, zero, None, None]
            }
            (Kind::Translational, _) => [None, None, zero, None, zero, one],
            (Kind::Rotational, Form::Mutant(Mutant::SwappedReactions)) => {
                [zero, zero, None, None, zero, None]
            }
            (Kind::Rotational, Form::Mutant(Mutant::RigidOnly)) => {
                [zero, zero, zero, zero, None, None]
            }
            (Kind::Rotational, _) => [zero, zero, None, zero, None, one],
            (Kind::Absorber, _) => [zero, zero, zero, zero, zero, None],
            // no mixed mode occurs (claim s3-mode-types); the
            // sentences say nothing of one
            (Kind::Mixed, _) => [None; 6],
        })
        .collect();
    // the forced response: no rotation from the in-plane force, no
    // translation from the torque
    values.extend([zero, zero]);
    Ok(Candidate { values, scale: 1.0 })
}

fn tolerance(system: &System) -> Tolerance {
    // the round-off of a shape's absent parts (as claim s3-mode-shapes)
    Tolerance::roundoff(16 * system.dof() * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let measured = measure(system).map_or(0, |m| m.0.len());
    if index >= 6 * measured {
        return [
            "forced response: rotation's share under a unit F_x or F_y",
            "forced response: translation's share under a unit torque",
        ][(index - 6 * measured).min(1)]
        .into();
    }
    format!(
        "mode {}: {}",
        index / 6 + 1,
        [
            "forcing by F_x = i F_y",
            "forcing by F_x = -i F_y",
            "forcing by the torque",
            "net absorber force on the rotor",
            "net absorber torque on the rotor",
            "forcing by the load of its kind over the square root of its share (1: it is excited)"
        ][index % 6]
    )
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
