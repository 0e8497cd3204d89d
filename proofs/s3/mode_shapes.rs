//! §3.1, the mode properties the paper takes from its references \[6,7\]:
//! rotational modes move a group's absorbers alike; in a translational
//! mode "the two rotor translational modal deflections x_i and y_i are
//! either 90 deg or -90 deg out-of-phase with equal amplitude", and the
//! absorbers follow with phases shifted by their pivot angles (the form of
//! Eq. (15)); absorber modes sit at the group's order.
//!
//! Reference: the modes of Eq. (11) ([`crate::modal`]), classified
//! ([`crate::modal::Modes::kinds`]), and measured on the unit shape: for a
//! translational mode, with `sigma` the sign for which `x = sigma i y`
//! fits best, the whirl defect `x - sigma i y` and the spread within each
//! group of
//! `s_i e^{sigma i beta_i}` (zero when `s_i` is proportional to
//! `e^{-sigma i beta_i}`, the phase of Eq. (15) read with the book's
//! convention); for a rotational mode the spread of `s_i` within each
//! group; for an absorber mode the distance of `|lambda| / Omega` from the
//! nearest group order. Candidate: the sentences: `x / y = sigma i`, no
//! spread, the group's order. With a pair of absorbers in the layout the
//! translational modes do not whirl circularly (the pair pushes the rotor
//! along one line): the printed sentence holds for layouts whose groups
//! all have three absorbers or more. Modes whose eigenvalue shares a
//! cluster with others (a group's absorber modes, and a weakly coupled
//! translational mode next to them) are vectors of a subspace, not measured
//! one by one; claim s3-mode-types counts them.

use crate::claim::*;
use crate::modal::classify::Kind;
use crate::modal::strategy::{arb_resolved_system, elliptical_layout, has_pair};
use crate::modal::{self, C64};
use crate::system::System;
use crate::system::linear::{S1, X, Y};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        PhaseSign = "phase-sign": "absorber phases e^{+sigma i beta} in place of e^{-sigma i beta} (Eq. (15)'s signs turned)",
        FixedFrameOrder = "fixed-frame-order": "absorber modes at (n_g + 1) Omega (the order seen from the fixed frame)",
        InPhase = "in-phase": "x and y in phase with equal amplitude (x / y = 1)",
    }
}

static META: Meta = Meta {
    id: "s3-mode-shapes",
    title: "whirl, phases and orders of the three mode types",
    source: Source {
        equation: "after Eq. (13)",
        section: "§3.1",
    },
    statement: r"\text{translational: } x = \pm i y \text{ and } s_i \propto e^{\mp i\beta_i} \text{ within a group; rotational: a group's absorbers alike; absorber modes at } n_g\Omega",
    printed: r"\text{For a given translational mode, the two rotor translational modal deflections } x_i \text{ and } y_i \text{ in Eq. (13) are either } 90^\circ \text{ or } -90^\circ \text{ out-of-phase with equal amplitude [6,7].}",
    correction: Some(Correction {
        latex: r"\text{the same, for layouts whose groups all have } N_g \ge 3 \text{ absorbers}",
        why: "A group of three or more evenly spaced absorbers is isotropic: sum cos^2 beta = sum sin^2 beta and sum sin beta cos beta = 0 over it, so its reaction on the rotor is the same in every direction and the translational modes whirl circularly. A pair is not: its two translational patterns are one, s_1 = -s_2, which pushes the rotor along the line of the pair, and every translational mode of a layout with a pair is elliptical (x / y is not +-i). The paper's setting, groups spaced evenly, does not exclude pairs.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed whirl fails exactly on layouts with a group of two absorbers}",
    }),
    reference: "the modes of Eq. (11), classified by kind; measured on the unit shape: the whirl defect x - sigma i y and the spread of s_i e^{sigma i beta_i} within each group for translational modes, the spread of s_i for rotational modes, the distance of |lambda| / Omega from the nearest group order for absorber modes",
    candidate: "the sentences: x = sigma i y with sigma = +-1, no spread, the group's order (corrected: nothing about the translational modes of a layout with a pair)",
    mutations: Mutant::LIST,
};

/// One measured quantity per mode, and which kind it belongs to.
struct Measured {
    values: Vec<f64>,
    kinds: Vec<Kind>,
    sigmas: Vec<f64>,
    /// Per mode: the group whose absorbers move most.
    own: Vec<usize>,
    /// Per mode and group: the mean modulus of its absorbers' motion,
    /// relative to the absorbers' norm.
    magnitudes: Vec<Vec<f64>>,
    orders: Vec<f64>,
    angles: Vec<Vec<f64>>,
    /// Per mode: whether its eigenvalue is alone in its cluster.
    isolated: Vec<bool>,
    /// Per mode: `y` of the unit shape.
    y: Vec<C64>,
    separation: f64,
}

fn spread(v: &[C64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let mean = v.iter().sum::<C64>() / v.len() as f64;
    v.iter().map(|z| (z - mean).norm()).fold(0.0, f64::max)
}

fn measure(system: &System) -> Result<Measured, Undecided> {
    let modes = modal::of(system)?;
    let kinds = modes.kinds(system);
    let groups = system.groups();
    let omega = system.rotor.speed;
    let orders: Vec<f64> = groups
        .iter()
        .map(|g| system.absorbers[g[0]].order())
        .collect();
    let mut values = Vec::new();
    let mut sigmas = Vec::new();
    let mut own = Vec::new();
    let mut magnitudes = Vec::new();
    let mut separation: f64 = 1.0;
    for (m, kind) in modes.modes.iter().zip(&kinds) {
        separation = separation.max(modes.separation(m.cluster));
        let phi = &m.shape;
        let s_norm: f64 = (S1..phi.len())
            .map(|i| phi[i].norm_sqr())
            .sum::<f64>()
            .sqrt();
        let i = C64::new(0.0, 1.0);
        let sigma = crate::modal::excite::whirl_sign(phi);
        sigmas.push(sigma);
        let mags: Vec<f64> = groups
            .iter()
            .map(|g| {
                g.iter().map(|&k| phi[S1 + k].norm()).sum::<f64>()
                    / (g.len() as f64 * s_norm.max(f64::MIN_POSITIVE))
            })
            .collect();
        own.push(
            (0..groups.len())
                .max_by(|&a, &b| mags[a].total_cmp(&mags[b]))
                .unwrap_or(0),
        );
        magnitudes.push(mags);
        match kind {
            Kind::Translational => {
                // the whirl defect x - sigma i y, over the unit shape (not
                // over y: a weakly coupled mode's rotor part is small)
                let defect = phi[X] - i * phi[Y] * sigma;
                values.push(defect.re);
                values.push(defect.im);
                let mut worst: f64 = 0.0;
                for g in &groups {
                    let turned: Vec<C64> = g
                        .iter()
                        .map(|&k| {
                            let beta = system.absorbers[k].angle;
                            phi[S1 + k] * C64::from_polar(1.0, sigma * beta)
                        })
                        .collect();
                    worst = worst.max(spread(&turned) / s_norm.max(f64::MIN_POSITIVE));
                }
                values.push(worst);
            }
            Kind::Rotational => {
                let mut worst: f64 = 0.0;
                for g in &groups {
                    let s: Vec<C64> = g.iter().map(|&k| phi[S1 + k]).collect();
                    worst = worst.max(spread(&s) / s_norm.max(f64::MIN_POSITIVE));
                }
                values.extend([0.0, 0.0, worst]);
            }
            _ => {
                let w = m.lambda.im.abs() / omega;
                let nearest = orders
                    .iter()
                    .map(|n| (w - n).abs() / n)
                    .fold(f64::INFINITY, f64::min);
                values.extend([0.0, 0.0, nearest]);
            }
        }
    }
    let angles = groups
        .iter()
        .map(|g| g.iter().map(|&k| system.absorbers[k].angle).collect())
        .collect();
    let isolated = modes
        .modes
        .iter()
        .map(|m| modes.clusters[m.cluster].len() == 1)
        .collect();
    let y = modes.modes.iter().map(|m| m.shape[Y]).collect();
    Ok(Measured {
        values,
        kinds,
        sigmas,
        own,
        magnitudes,
        orders,
        angles,
        isolated,
        y,
        separation,
    })
}

fn cases() -> BoxedStrategy<System> {
    arb_resolved_system().boxed()
}

fn counterexample() -> Option<System> {
    elliptical_layout()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let m = measure(system)?;
    Ok(Reference {
        values: m.values,
        scale: m.separation,
    })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let m = measure(system)?;
    let silent = form == Form::Corrected && has_pair(system);
    let mut values = Vec::new();
    for (k, (kind, sigma)) in m.kinds.iter().zip(&m.sigmas).enumerate() {
        match kind {
            // a mode of a cluster of close eigenvalues is one vector of
            // a subspace (s3-mode-types counts those): not measured alone
            _ if !m.isolated[k] => values.extend([None, None, None]),
            Kind::Translational if silent => values.extend([None, None, None]),
            Kind::Translational => {
                // in phase, x = y: the defect is y (1 - sigma i)
                let (re, im) = if form == Form::Mutant(Mutant::InPhase) {
                    let d = m.y[k] * C64::new(1.0, -sigma);
                    (d.re, d.im)
                } else {
                    (0.0, 0.0)
                };
                // with s_i = c e^{+sigma i beta_i} (the mutant) the
                // measured s_i e^{sigma i beta_i} = c e^{2 sigma i beta_i}
                // spreads by |c| times the spread of e^{2 sigma i beta_i}
                let spread_predicted = if form == Form::Mutant(Mutant::PhaseSign) {
                    m.angles
                        .iter()
                        .zip(&m.magnitudes[k])
                        .map(|(betas, c)| {
                            let turned: Vec<C64> = betas
                                .iter()
                                .map(|b| C64::from_polar(*c, 2.0 * sigma * b))
                                .collect();
                            spread(&turned)
                        })
                        .fold(0.0, f64::max)
                } else {
                    0.0
                };
                values.extend([Some(re), Some(im), Some(spread_predicted)]);
            }
            Kind::Absorber if form == Form::Mutant(Mutant::FixedFrameOrder) => {
                // at (n + 1) Omega for its own group's order n
                let w = m.orders[m.own[k]] + 1.0;
                let distance = m
                    .orders
                    .iter()
                    .map(|n| (w - n).abs() / n)
                    .fold(f64::INFINITY, f64::min);
                values.extend([Some(0.0), Some(0.0), Some(distance)]);
            }
            _ => values.extend([Some(0.0), Some(0.0), Some(0.0)]),
        }
    }
    Ok(Candidate { values, scale: 1.0 })
}

fn declared(system: &System) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(has_pair(system)))
}

fn tolerance(system: &System) -> Tolerance {
    Tolerance::roundoff(16 * system.dof() * system.dof())
}

fn component(_system: &System, index: usize) -> String {
    let (mode, part) = (index / 3, index % 3);
    format!(
        "mode {}: {}",
        mode + 1,
        [
            "Re(x - sigma i y) (translational)",
            "Im(x - sigma i y) (translational)",
            "spread within a group (absorber phase, or equal motion, or distance to the order)"
        ][part]
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<System, Mutant> = Numeric {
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
