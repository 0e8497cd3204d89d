//! §3.1, before Eq. (15): in the translational modes each absorber's
//! motion is phased by its pivot angle, with opposite signs for the two
//! whirls, "which justifies" the form of Eq. (15) (`s_g^(i) = C sin((jN -
//! 1) theta - beta_g^(i)) + D sin((jN + 1) theta + beta_g^(i))`).
//!
//! On a mode `e^{i omega t}` (`omega > 0`) whose rotor whirls forward in
//! the rotating frame (`x + i y` turning with `e^{+i omega t}`, `Y = -i X`)
//! the rotor rows of Eq. (16) give an absorber at angle `beta` the forcing
//! `i X (omega + Omega)^2 e^{-i beta}`, and backward (`Y = +i X`) `-i X
//! (omega - Omega)^2 e^{+i beta}`; an absorber's amplitude is that over
//! `n^2 Omega^2 - omega^2`. So within a group (one order) `s_i = s_1
//! e^{-sigma i (beta_i - beta_1)}`, `sigma = +1` forward, `-1` backward:
//! the `jN - 1` family (forward) lags by `beta`, the `jN + 1` family
//! (backward) leads by it, as Eq. (15) has it.
//!
//! Reference: the modal solve's translational modes ([`crate::modal`]),
//! unit shapes, that stand apart (as x-mode-purity selects: single, well
//! separated, away from every absorber's own frequency), `Im lambda > 0`:
//! each absorber's entry. Candidate: the first absorber of its group times
//! `e^{-sigma i (beta_i - beta_1)}`, `sigma` the whirl of the mode's rotor
//! part (the larger of `|X + i Y|` and `|X - i Y|`). Cases: resolved
//! balanced layouts with groups of three or more (a pair makes the
//! translational modes elliptical, s3-mode-shapes, so both whirls and both
//! phases are present), with such a mode.

use super::beyond::mode_purity::standing_apart;
use crate::claim::*;
use crate::modal::classify::{Kind, absent_amplitude};
use crate::modal::strategy::{arb_resolved_system, has_pair};
use crate::modal::{self, C64};
use crate::system::System;
use proptest::prelude::*;

static META: Meta = Meta {
    id: "s3-absorber-phase",
    title: "in translational modes each absorber is phased by its pivot angle",
    source: Source {
        equation: "before Eq. (15)",
        section: "§3.1",
    },
    statement: r"s_i = s_1\,e^{-\sigma i(\beta_i - \beta_1)} \text{ within each group, in every translational mode whose rotor whirls forward } (\sigma = 1) \text{ or backward } (\sigma = -1)",
    printed: r"\text{Based on the properties of the translational modes as derived in [6,7], the absorber responses in the translational modes are } \hat s_g^{(i)}(t) = \sum_j \left[C_{g,j} \sin((jN - 1)\Omega t - \beta_g^{(i)}) + D_{g,j} \sin((jN + 1)\Omega t + \beta_g^{(i)})\right]",
    correction: None,
    reference: "the modal solve's translational modes that stand apart (Im lambda > 0, unit shapes): each absorber's entry",
    candidate: "the first absorber of its group times e^{-sigma i (beta_i - beta_1)}, sigma = +1 where the mode's rotor whirls forward, -1 backward",
    mutations: &[
        Mutation {
            id: "same-sign",
            description: "the phase -beta for both whirls (the backward family lagging as the forward one does)",
        },
        Mutation {
            id: "in-phase",
            description: "every absorber of a group in phase, as in the rotational modes",
        },
    ],
};

/// The claim.
pub struct AbsorberPhase;

/// The catalogue entry.
pub static CLAIM: AbsorberPhase = AbsorberPhase;

/// Unit shapes with their whirl `sigma`, and the largest separation.
type Chosen = (Vec<(nalgebra::DVector<C64>, f64)>, f64);

/// The translational modes that stand apart with `Im lambda > 0`: unit
/// shapes, their whirl `sigma`, and the largest separation among them.
fn chosen(system: &System) -> Result<Chosen, Undecided> {
    let modes = modal::of(system).map_err(|e| Undecided(e.to_string()))?;
    let kinds = modes.kinds(system);
    let mut separation: f64 = 1.0;
    let mut out = Vec::new();
    for m in standing_apart(system, &modes) {
        let index = modes
            .modes
            .iter()
            .position(|o| std::ptr::eq(o, m))
            .ok_or_else(|| Undecided("a mode not in its list".into()))?;
        if kinds[index] != Kind::Translational || m.lambda.im <= 0.0 {
            continue;
        }
        let phi = &m.shape / C64::new(m.shape.norm(), 0.0);
        let i = C64::i();
        let forward = (phi[0] + i * phi[1]).norm();
        let backward = (phi[0] - i * phi[1]).norm();
        out.push((phi, if forward > backward { 1.0 } else { -1.0 }));
        separation = separation.max(modes.separation(m.cluster));
    }
    Ok((out, separation))
}

impl Check for AbsorberPhase {
    type Case = System;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<System> {
        arb_resolved_system()
            .prop_filter("a pair, or no translational mode that stands apart", |s| {
                !has_pair(s) && chosen(s).is_ok_and(|(c, _)| !c.is_empty())
            })
            .boxed()
    }

    fn reference(&self, system: &System) -> Result<Reference, Undecided> {
        let (modes, _) = chosen(system)?;
        let mut values = Vec::new();
        for (phi, _) in &modes {
            for group in system.groups() {
                for &k in &group[1..] {
                    let s = phi[crate::system::linear::S1 + k];
                    values.extend([s.re, s.im]);
                }
            }
        }
        Ok(Reference { values, scale: 1.0 })
    }

    fn candidate(&self, system: &System, form: Form) -> Result<Candidate, Undecided> {
        let (modes, _) = chosen(system)?;
        let mut values = Vec::new();
        for (phi, sigma) in &modes {
            let sigma = if form == Form::Mutant("same-sign") {
                1.0
            } else {
                *sigma
            };
            for group in system.groups() {
                let first = group[0];
                let s1 = phi[crate::system::linear::S1 + first];
                for &k in &group[1..] {
                    let turn = system.absorbers[k].angle - system.absorbers[first].angle;
                    let s = if form == Form::Mutant("in-phase") {
                        s1
                    } else {
                        s1 * C64::from_polar(1.0, -sigma * turn)
                    };
                    values.extend([Some(s.re), Some(s.im)]);
                }
            }
        }
        Ok(Candidate { values, scale: 1.0 })
    }

    fn tolerance(&self, system: &System) -> Tolerance {
        // the round-off of unit eigenvectors, amplified by the modes'
        // separation (as the census's absent parts)
        let separation = chosen(system).map_or(1.0, |(_, s)| s);
        Tolerance::absolute(absent_amplitude(system.dof(), separation))
    }

    fn component(&self, system: &System, index: usize) -> String {
        let per_mode: usize = system.groups().iter().map(|g| g.len() - 1).sum::<usize>() * 2;
        let (mode, k) = (index / per_mode.max(1), index % per_mode.max(1));
        format!(
            "{} of absorber entry {} (after each group's first) of translational mode {mode}",
            ["Re", "Im"][k % 2],
            k / 2
        )
    }
}
