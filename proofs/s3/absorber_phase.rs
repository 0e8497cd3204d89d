//! §3.1, after Eq. (15): "The phase angles of the absorber coordinates of
//! all the translational modes that are excited by the forces with
//! frequency `(jN - 1) Omega` and `(jN + 1) Omega` are `beta_g^(i)` and
//! `-beta_g^(i)`, respectively."
//!
//! On a mode `e^{i omega t}` (`omega > 0`) whose rotor whirls forward in
//! the rotating frame (`x + i y` turning with `e^{+i omega t}`, `Y = -i X`,
//! the whirl the forces at `(jN - 1) Omega` drive) the rotor terms of the
//! absorber's row, Eq. (16), are `i X (omega + Omega)^2 e^{-i beta}`, and
//! backward (`Y = +i X`, the whirl at `(jN + 1) Omega`) `-i X (omega -
//! Omega)^2 e^{+i beta}`; the rotor does not turn in a translational mode.
//! So each absorber's amplitude is
//!
//! `s_i = -sigma i X (omega + sigma Omega)^2 e^{-sigma i beta_i} / (n_i^2
//! Omega^2 - omega^2)`, `sigma = +1` forward, `-1` backward:
//!
//! within a group (one order) `s_i = s_1 e^{-sigma i (beta_i - beta_1)}`,
//! the phase `-beta` for the `jN - 1` family and `+beta` for the `jN + 1`
//! one, as Eq. (15) writes them (`sin((jN - 1) Omega t - beta)`). Under the
//! one reading of the conventions (`s` has the phase `phi` when it is
//! `e^{i phi}` times the reference), the sentence's labels have the
//! opposite sign: the same convention slip as s2-force-phase's, an erratum
//! of convention with its difference declared.
//!
//! Reference: the modal solve's translational modes ([`crate::modal`]),
//! unit shapes, that stand apart (as x-mode-purity selects: single, well
//! separated, away from every absorber's own frequency), `Im lambda > 0`,
//! on the imaginary axis (a fluttering pair above the loss of
//! definiteness, `lambda = +-a + i omega`, is left out): each absorber's
//! entry. Printed: within each group, `s_1 e^{+sigma i
//! (beta_i - beta_1)}` (the phases as labelled). Corrected: the amplitude
//! above from the mode's own `X`, `omega` and whirl `sigma` (the larger of
//! `|X + i Y|` and `|X - i Y|`): its phase is the sentence's corrected, and
//! its size holds the absorber rows of the model to Eq. (16) in every such
//! mode (a Coriolis coupling of the wrong sign gives `(omega - sigma
//! Omega)^2`, the control `coriolis-sign`). Cases: resolved balanced
//! layouts with groups of three or more (a pair makes the translational
//! modes elliptical, s3-mode-shapes, so both whirls and both phases are
//! present), with such a mode. Tolerance: the round-off of unit
//! eigenvectors times the modes' separation (as the census's absent
//! parts), carried from `X` into the absorbers by the factor
//! `|(omega + sigma Omega)^2 / (n^2 Omega^2 - omega^2)|`. What it does not check: modes inside a
//! cluster of close eigenvalues.

use crate::claim::*;
use crate::modal::classify::{Kind, absent_amplitude};
use crate::modal::strategy::{arb_resolved_system, has_pair};
use crate::modal::{self, C64};
use crate::proofs::beyond::mode_purity::standing_apart;
use crate::system::System;
use crate::system::linear::S1;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        SameSign = "same-sign": "the phase -beta for both whirls (the backward family lagging as the forward one does)",
        InPhase = "in-phase": "every absorber of a group in phase, as in the rotational modes",
        CoriolisSign = "coriolis-sign": "the absorber row's Coriolis terms with the opposite sign: the factor (omega - sigma Omega)^2",
    }
}

static META: Meta = Meta {
    id: "s3-absorber-phase",
    title: "in translational modes each absorber is phased by its pivot angle",
    source: Source {
        equation: "after Eq. (15)",
        section: "§3.1",
    },
    statement: r"s_i = -\sigma i X \frac{(\omega + \sigma\Omega)^2}{n_i^2\Omega^2 - \omega^2} e^{-\sigma i \beta_i} \text{ in every translational mode } \lambda = i\omega \text{ that stands apart, } \sigma = 1 \text{ forward } ((jN - 1)\Omega)\text{, } -1 \text{ backward: within a group } s_i = s_1 e^{-\sigma i (\beta_i - \beta_1)}",
    printed: r"\text{The phase angles of the absorber coordinates of all the translational modes that are excited by the forces with frequency } (jN-1)\Omega \text{ and } (jN+1)\Omega \text{ are } \beta_g^{(i)} \text{ and } -\beta_g^{(i)} \text{, respectively.}",
    correction: Some(Correction {
        latex: r"\text{the phase angles are } -\beta_g^{(i)} \text{ and } +\beta_g^{(i)} \text{, as Eq. (15) writes them: } s_i = -\sigma i X \frac{(\omega + \sigma\Omega)^2}{n_i^2\Omega^2 - \omega^2} e^{-\sigma i \beta_i}",
        why: "Eq. (16)'s rotor terms on a forward whirl (the modes the forces at (jN - 1) Omega drive) are i X (omega + Omega)^2 e^{-i beta}, on a backward one -i X (omega - Omega)^2 e^{+i beta}: an absorber lags by its pivot angle on the forward whirl and leads by it on the backward one, as Eq. (15) has sin((jN - 1) Omega t - beta) and sin((jN + 1) Omega t + beta). Under the one reading of the conventions (a phase phi is a factor e^{i phi}) the sentence's labels have the opposite sign; they hold as lags, the reading under which s2-force-phase's labels hold too.",
        kind: ErratumKind::Convention,
        difference: r"s_1 (e^{-\sigma i (\beta_i - \beta_1)} - e^{+\sigma i (\beta_i - \beta_1)}) = -2 i s_1 \sin(\sigma(\beta_i - \beta_1)) \text{ on each absorber after its group's first; the first, which the sentence does not relate, nothing}",
    }),
    reference: "the modal solve's translational modes that stand apart (Im lambda > 0, on the imaginary axis, unit shapes): each absorber's entry",
    candidate: "printed: within each group s_1 e^{+sigma i (beta_i - beta_1)}, the phases as labelled; corrected: -sigma i X (omega + sigma Omega)^2 e^{-sigma i beta_i} / (n_i^2 Omega^2 - omega^2) from the mode's rotor part, sigma = +1 where it whirls forward, -1 backward",
    mutations: Mutant::LIST,
};

/// Unit shapes with their whirl `sigma` and frequency `omega`, and the
/// largest separation.
type Chosen = (Vec<(nalgebra::DVector<C64>, f64, f64)>, f64);

/// The translational modes that stand apart with `Im lambda > 0`: unit
/// shapes, their whirl `sigma`, and the largest separation among them.
fn chosen(system: &System) -> Result<Chosen, Undecided> {
    let modes = modal::of(system)?;
    let kinds = modes.kinds(system);
    let largest = modes
        .modes
        .iter()
        .map(|m| m.lambda.norm())
        .fold(0.0, f64::max);
    let mut separation: f64 = 1.0;
    let mut out = Vec::new();
    for m in standing_apart(system, &modes) {
        let index = modes
            .modes
            .iter()
            .position(|o| std::ptr::eq(o, m))
            .ok_or_else(|| Undecided("a mode not in its list".into()))?;
        // on the imaginary axis to round-off (the rule of `cpva modes`'s
        // growth): a fluttering pair, lambda = +-a + i omega, is not a mode
        // e^{i omega t} and is left out
        let on_axis = m.lambda.re.abs()
            <= crate::numeric::Tolerance::roundoff(system.dof())
                .bound(modes.separation(m.cluster) * largest);
        if kinds[index] != Kind::Translational || m.lambda.im <= 0.0 || !on_axis {
            continue;
        }
        let phi = &m.shape / C64::new(m.shape.norm(), 0.0);
        let i = C64::i();
        let forward = (phi[0] + i * phi[1]).norm();
        let backward = (phi[0] - i * phi[1]).norm();
        let sigma = if forward > backward { 1.0 } else { -1.0 };
        out.push((phi, sigma, m.lambda.im));
        separation = separation.max(modes.separation(m.cluster));
    }
    Ok((out, separation))
}

fn cases() -> BoxedStrategy<System> {
    arb_resolved_system()
        .prop_filter("a pair, or no translational mode that stands apart", |s| {
            !has_pair(s) && chosen(s).is_ok_and(|(c, _)| !c.is_empty())
        })
        .boxed()
}

fn counterexample() -> Option<System> {
    // a group of four below the bearing critical speed (about 14 rad/s
    // here): its translational modes stand apart, and the printed
    // labels give each absorber after the first the opposite phase
    crate::system::SystemBuilder::new(2.0, 0.5, 400.0, 3.0)
        .group(4, 0.05, 0.3, 4.0, 10.0)
        .build()
        .ok()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let (modes, _) = chosen(system)?;
    let mut values = Vec::new();
    for (phi, _, _) in &modes {
        for k in 0..system.absorbers.len() {
            let s = phi[S1 + k];
            values.extend([s.re, s.im]);
        }
    }
    Ok(Reference { values, scale: 1.0 })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (modes, _) = chosen(system)?;
    let omega_r = system.rotor.speed;
    let mut values = vec![None; 2 * modes.len() * system.absorbers.len()];
    let i = C64::i();
    for (m, (phi, sigma, w)) in modes.iter().enumerate() {
        let slot = |k: usize| 2 * (m * system.absorbers.len() + k);
        if form == Form::Printed {
            // within each group the phases as the sentence labels them
            for group in system.groups() {
                let first = group[0];
                let s1 = phi[S1 + first];
                for &k in &group[1..] {
                    let turn = system.absorbers[k].angle - system.absorbers[first].angle;
                    let s = s1 * C64::from_polar(1.0, sigma * turn);
                    values[slot(k)] = Some(s.re);
                    values[slot(k) + 1] = Some(s.im);
                }
            }
            continue;
        }
        let x = phi[0];
        let phase_sigma = if form == Form::Mutant(Mutant::SameSign) {
            1.0
        } else {
            *sigma
        };
        let coriolis = if form == Form::Mutant(Mutant::CoriolisSign) {
            -sigma
        } else {
            *sigma
        };
        for (k, a) in system.absorbers.iter().enumerate() {
            let n = a.order();
            let phase = if form == Form::Mutant(Mutant::InPhase) {
                C64::new(1.0, 0.0)
            } else {
                C64::from_polar(1.0, -phase_sigma * a.angle)
            };
            let s = -i * sigma * x * (w + coriolis * omega_r).powi(2) * phase
                / (n * n * omega_r * omega_r - w * w);
            values[slot(k)] = Some(s.re);
            values[slot(k) + 1] = Some(s.im);
        }
    }
    Ok(Candidate { values, scale: 1.0 })
}

fn declared(system: &System) -> Result<Declared<f64>, Undecided> {
    let (modes, _) = chosen(system)?;
    let mut values = vec![0.0; 2 * modes.len() * system.absorbers.len()];
    for (m, (phi, sigma, _)) in modes.iter().enumerate() {
        for group in system.groups() {
            let first = group[0];
            let s1 = phi[S1 + first];
            for &k in &group[1..] {
                let turn = system.absorbers[k].angle - system.absorbers[first].angle;
                let d = s1 * C64::new(0.0, -2.0 * (sigma * turn).sin());
                let slot = 2 * (m * system.absorbers.len() + k);
                values[slot] = d.re;
                values[slot + 1] = d.im;
            }
        }
    }
    Ok(Declared::Difference(values))
}

fn tolerance(system: &System) -> Tolerance {
    // the round-off of unit eigenvectors, amplified by the modes'
    // separation (as the census's absent parts), and carried from the
    // rotor's X into each absorber by the corrected form's factor
    // |(omega + sigma Omega)^2 / (n^2 Omega^2 - omega^2)|
    let Ok((modes, separation)) = chosen(system) else {
        return Tolerance::exact();
    };
    let o = system.rotor.speed;
    let gain = modes
        .iter()
        .flat_map(|(_, sigma, w)| {
            system.absorbers.iter().map(move |a| {
                let n = a.order();
                ((w + sigma * o).powi(2) / (n * n * o * o - w * w)).abs()
            })
        })
        .fold(0.0, f64::max);
    Tolerance::absolute(absent_amplitude(system.dof(), separation) * (1.0 + gain))
}

fn component(system: &System, index: usize) -> String {
    let per_mode = 2 * system.absorbers.len().max(1);
    let (mode, k) = (index / per_mode, index % per_mode);
    format!(
        "{} of absorber {} in translational mode {mode} (standing apart, Im lambda > 0)",
        ["Re", "Im"][k % 2],
        k / 2 + 1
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
