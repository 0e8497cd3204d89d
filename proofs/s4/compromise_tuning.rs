//! §4: "This restriction is a minor issue when the number of substructures
//! or the dominant excitation order defined by j are large because the
//! numerators in Eqs. (18a), (18b), (18c) and (23) can all be made
//! simultaneously small (even if not zero) while the denominators are all
//! large. To achieve this, a group of absorbers with a chosen tuning order
//! between jN ± 1 keeps the rotor translational and rotational amplitudes
//! at harmonic j in Eqs. (18a), (18b), (18c) and (23) small".
//!
//! Eqs. (18) and (23) give the rotor's amplitude at a given absorber
//! amplitude, and the absorbers' amplitude is not given: it is what the
//! rotor drives. On the model one group of `N_g` absorbers of mass `m_g`
//! tuned to `n = jN + delta`, `|delta| < 1`, leaves each of the three
//! amplitudes of harmonic `j` at `1 / (1 - t)` of the locked rotor's
//! (s4-detuning-amplitude), with, for large `jN` and the whirls at
//! `jN Omega` above the bearing critical speed (`Z = k_r - m_tot (jN)^2
//! Omega^2 < 0`),
//!
//! `t_A ~ -eps jN / (4 (1 + delta))`, `t_B ~ +eps jN / (4 (1 - delta))`,
//! `eps = N_g m_g / m_tot`,
//!
//! and for the rotation `t_E = -N_g m_g rho^2 (jN)^2 / ((n^2 - (jN)^2)
//! J_tot)`, of the sign of `-delta`. An amplitude is below the locked
//! rotor's exactly where its `t < 0` or `t > 2`. With `Z < 0`, `A_j` is
//! reduced, and `t_B > 0` for every `delta`: the backward whirl `B_j` is
//! raised above the locked level, passes a coupled resonance at `t_B = 1`
//! (`eps jN ~ 4 (1 - delta)`) and falls below the locked level once
//! `t_B > 2` (`eps jN > 8 (1 - delta)`). With `Z > 0` (the whirls below
//! the critical speed) the two whirls swap roles. The rotation is raised
//! for `delta < 0` until its term exceeds 2. So the compromise works for
//! large `jN` in the sense `jN > 8 (1 - delta) / eps`, a threshold set by
//! the absorbers' mass fraction, not by `N` or `j` alone: with absorbers
//! making up a few percent of the mass, several dozen to a few hundred.
//!
//! The check reads "small" in its weakest sense, below the locked rotor's
//! level. Reference: the full model's steady response ([`crate::response`])
//! at `jN - 1`, `jN`, `jN + 1` to a random forcing of the one component
//! measured there (as the substructure loads drive them): the forward
//! whirl at `jN - 1` (the paper's `A_j`), the rotation at `jN` (`E_j`), the
//! backward whirl at `jN + 1` (`B_j`), each over the locked rotor's; 1
//! where its modulus is below 1, 0 where not, and the modulus itself.
//! Printed: all three below (the sentence states no value). Corrected:
//! below exactly where the law's term is below 0 or above 2, and each
//! modulus at `|1 / (1 - t)|`: the law's value is compared, not only its
//! category, so that a slip in `t` that leaves every category as it was
//! (a factor of 0.4 to 1.8 did, on the drawn cases) still fails.
//! Cases: one group of three to six absorbers tuned between `jN - 1` and
//! `jN + 1`, `jN` from 16 to 120 (large by any reading of the sentence),
//! absorber masses from a thousandth to a tenth of the rotor's each, speeds
//! from 0.003 to five times the bearing critical speed (so that the whirls
//! at `jN Omega` fall on both sides of it); cases within `1e-6` of the
//! locked level or `1e-3` of a coupled resonance left out (a categorical
//! reading there would rest on round-off). The large-`jN` forms above are
//! held by a test (`tests/response.rs`), not by the claim, whose candidate
//! is the exact law.

use super::common::{arb_one_group_rotor, law_check_conditioning, terms};
use crate::claim::*;
use crate::response::{Harmonic, Plant};
use crate::system::strategy::rotor_at_ratio;
use crate::system::{Group, System};
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        WhirlSwapped = "whirl-swapped": "the forward whirl's coupling term for the backward whirl's and the reverse (the side raised taken as the lower one)",
        FirstOrder = "first-order": "below the locked level where the near-tuning law -1 / t is, |t| > 1",
        PastResonance = "past-resonance": "below the locked level as soon as the coupled resonance is passed, t < 0 or t > 1 (eps jN > 4 (1 - delta) for B_j)",
    }
}

static META: Meta = Meta {
    id: "s4-compromise-tuning",
    title: "one group between jN - 1 and jN + 1 keeps harmonic j small only above a mass threshold",
    source: Source {
        equation: "Eqs. (18), (23)",
        section: "§4",
    },
    statement: r"\text{one group at } jN + \delta,\ |\delta| < 1 \text{, leaves } A_j, E_j, B_j \text{ at } 1/(1 - t) \text{ of the locked rotor's, below it exactly where } t < 0 \text{ or } t > 2 \text{; for large } jN,\ t_B \approx \varepsilon jN / (4 (1 - \delta)),\ \varepsilon = N_g m_g / m_{tot}",
    printed: r"\text{To achieve this, a group of absorbers with a chosen tuning order between } jN \pm 1 \text{ keeps the rotor translational and rotational amplitudes at harmonic } j \text{ in Eqs. (18a), (18b), (18c) and (23) small, even though the vibration at the excitation order defined by } j \text{ is not fully eliminated.}",
    correction: Some(Correction {
        latex: r"\text{the same where each amplitude's coupling term } t \text{ is below 0 or above 2; for } B_j \text{ this needs } \varepsilon jN > 8 (1 - \delta) \text{ at large } jN",
        why: "Eqs. (18) and (23) relate the rotor's amplitude to the absorbers' at a given absorber amplitude; small numerators over large denominators make that ratio small, but the absorbers' amplitude is what the rotor drives. Eliminating it (s4-detuning-amplitude) leaves each amplitude at 1 / (1 - t) of the locked rotor's. With the whirls at jN Omega above the bearing critical speed the term of the whirl on the upper side, t_B ~ eps jN / (4 (1 - delta)), is positive: B_j is raised above the locked level, through a coupled resonance at t_B = 1, until t_B > 2, about eps jN > 8 (1 - delta) (below the critical speed the two whirls swap roles). Large means jN > 8 (1 - delta) / eps, set by the absorbers' mass fraction eps = N_g m_g / m_tot, not by N or j alone; the rotation is raised likewise for delta < 0 until its term passes 2.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed reduction fails exactly where some amplitude's coupling term lies between 0 and 2}",
    }),
    reference: "the full model's steady response to a random forcing of the measured component at jN - 1, jN, jN + 1: the forward whirl at jN - 1 (A_j), the rotation at jN (E_j), the backward whirl at jN + 1 (B_j), each over the same rotor's with its absorbers locked: 1 where its modulus is below 1, 0 where not, and the modulus itself",
    candidate: "all three below the locked level (corrected: below exactly where the law's coupling term is below 0 or above 2, and each at |1 / (1 - t)| of the locked level)",
    mutations: Mutant::LIST,
};

/// The largest relative tolerance the values are compared with.
const MAX_REL: f64 = 1e-3;

/// One group tuned between `jN - 1` and `jN + 1`.
#[derive(Clone, Debug, Serialize)]
pub struct CompromiseCase {
    /// The rotor with its one group (undamped, no substructures).
    pub system: System,
    /// `jN`.
    pub jn: u32,
    /// The group's order less `jN`.
    pub delta: f64,
    /// The forcing of the measured component at `jN - 1`, `jN`, `jN + 1`
    /// (`F_x` of a forward force, the torque, `F_x` of a backward force),
    /// each as `(re, im)`.
    pub forces: [(f64, f64); 3],
}

impl CompromiseCase {
    /// The three orders.
    pub fn orders(&self) -> [f64; 3] {
        let jn = f64::from(self.jn);
        [jn - 1.0, jn, jn + 1.0]
    }

    /// The law's coupling term of each amplitude: the forward whirl at
    /// `jN - 1`, the rotation at `jN`, the backward whirl at `jN + 1`.
    pub fn coupling(&self, form: Form<Mutant>) -> [f64; 3] {
        let [minus, jn, plus] = self.orders();
        let sum = |v: &Vec<f64>| v.iter().sum::<f64>();
        let (forward, backward) = (
            sum(&terms(&self.system, minus)[0]),
            sum(&terms(&self.system, plus)[1]),
        );
        let rotation = sum(&terms(&self.system, jn)[2]);
        match form {
            Form::Mutant(Mutant::WhirlSwapped) => [
                sum(&terms(&self.system, plus)[1]),
                rotation,
                sum(&terms(&self.system, minus)[0]),
            ],
            _ => [forward, rotation, backward],
        }
    }

    /// The three amplitudes over the locked rotor's, from the model's
    /// steady solve: `|A_j|` (forward whirl at `jN - 1`), `|E_j|`
    /// (rotation at `jN`), `|B_j|` (backward whirl at `jN + 1`).
    pub fn ratios(&self) -> Result<[f64; 3], String> {
        let plant = Plant::of(&self.system).map_err(|e| e.to_string())?;
        let c = |(re, im): (f64, f64)| C64::new(re, im);
        let i = C64::i();
        let mut out = [0.0; 3];
        for (slot, order) in self.orders().into_iter().enumerate() {
            // only the measured component is driven: a forward force at
            // jN - 1 (F_x = i F_y), the torque at jN, a backward force at
            // jN + 1 (F_x = -i F_y), as the substructure loads do
            let f = c(self.forces[slot]);
            let zero = C64::new(0.0, 0.0);
            let h = match slot {
                0 => Harmonic {
                    order,
                    fx: f,
                    fy: -i * f,
                    torque: zero,
                },
                1 => Harmonic {
                    order,
                    fx: zero,
                    fy: zero,
                    torque: f,
                },
                _ => Harmonic {
                    order,
                    fx: f,
                    fy: i * f,
                    torque: zero,
                },
            };
            let free = plant.steady(&h).map_err(|e| e.to_string())?;
            let locked = plant.locked(&h).map_err(|e| e.to_string())?;
            let pick = |q: &[C64; 3]| match slot {
                0 => q[0] + i * q[1],
                1 => q[2],
                _ => q[0] - i * q[1],
            };
            let ratio = (pick(&free.rotor) / pick(&locked)).norm();
            if !ratio.is_finite() {
                return Err(format!("no locked amplitude at order {order}"));
            }
            out[slot] = ratio;
        }
        Ok(out)
    }

    /// The absorbers' mass fraction `eps = N_g m_g / m_tot`.
    pub fn mass_fraction(&self) -> f64 {
        let absorbers: f64 = self.system.absorbers.iter().map(|a| a.mass).sum();
        absorbers / self.system.total_mass()
    }

    /// An example: `N` substructures, harmonic `j`, a group of four at
    /// `jN + delta` with absorbers of `fraction` of the rotor's mass
    /// each, at twice the bearing critical speed.
    pub fn example(n: u32, j: u32, delta: f64, fraction: f64) -> Option<CompromiseCase> {
        let jn = n * j;
        let group = Group::tuned(4, fraction * 2.0, 0.3, f64::from(jn) + delta, 10.0);
        let system = rotor_at_ratio(2.0, 0.7, 900.0, 2.0, vec![group], None)?;
        Some(CompromiseCase {
            system,
            jn,
            delta,
            forces: [(1.0, 0.2), (0.9, 0.3), (-0.4, 0.5)],
        })
    }
}

/// The candidate from the three coupling terms `t` under a form: for each
/// amplitude whether it is below the locked rotor's, and (where the form
/// states a value: every form but the printed, which says only "small")
/// its value `|1 / (1 - t)|`, so that the law is compared and not only its
/// category.
pub fn law_candidate(t: [f64; 3], form: Form<Mutant>) -> Candidate {
    let below = |t: f64| match form {
        Form::Printed => true,
        Form::Mutant(Mutant::FirstOrder) => t.abs() > 1.0,
        Form::Mutant(Mutant::PastResonance) => !(0.0..=1.0).contains(&t),
        _ => !(0.0..=2.0).contains(&t),
    };
    let mut values: Vec<Option<f64>> = t
        .iter()
        .map(|&t| Some(f64::from(u8::from(below(t)))))
        .collect();
    let law = |t: f64| match form {
        Form::Mutant(Mutant::FirstOrder) => (1.0 / t).abs(),
        _ => (1.0 / (1.0 - t)).abs(),
    };
    values.extend(t.iter().map(|&t| (form != Form::Printed).then(|| law(t))));
    let scale = values.iter().flatten().fold(1.0f64, |m, v| m.max(v.abs()));
    Candidate { values, scale }
}

fn arb_case() -> impl Strategy<Value = CompromiseCase> {
    let forces = prop::array::uniform3((-1.0f64..1.0, -1.0f64..1.0))
        .prop_filter("a forcing at each order", |f| {
            f.iter().all(|(re, im)| re.hypot(*im) > 0.1)
        });
    (
        (4u32..=40, 1u32..=3),
        -0.95f64..0.95,
        arb_one_group_rotor(3..=6, -2.5..0.7),
        forces,
    )
        .prop_filter_map(
            "jN from 16 to 120, away from the locked level and from a coupled resonance",
            |((n, j), delta, drawn, forces)| {
                let jn = n * j;
                if !(16..=120).contains(&jn) {
                    return None;
                }
                let system = drawn.at(f64::from(jn) + delta)?;
                let case = CompromiseCase {
                    system,
                    jn,
                    delta,
                    forces,
                };
                let far = case.coupling(Form::Printed).iter().all(|&t| {
                    let law = 1.0 / (1.0 - t);
                    (law.abs() - 1.0).abs() > 1e-6 && (1.0 - t).abs() > 1e-3
                });
                far.then_some(case)
            },
        )
}

fn cases() -> BoxedStrategy<CompromiseCase> {
    arb_case().boxed()
}

fn counterexample() -> Option<CompromiseCase> {
    // N = 12, j = 2: four absorbers of 1 % of the rotor's mass each,
    // eps jN about 0.04 x 24, far below 8 (1 - delta): B_j is raised
    CompromiseCase::example(12, 2, 0.3, 0.01)
}

fn reference(case: &CompromiseCase) -> Result<Reference, Undecided> {
    let ratios = case.ratios()?;
    let mut values: Vec<f64> = ratios
        .iter()
        .map(|&r| f64::from(u8::from(r < 1.0)))
        .collect();
    values.extend(ratios);
    let scale = ratios.iter().fold(1.0f64, |m, r| m.max(*r));
    Ok(Reference { values, scale })
}

fn candidate(case: &CompromiseCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    Ok(law_candidate(case.coupling(form), form))
}

fn declared(case: &CompromiseCase) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(
        case.coupling(Form::Printed)
            .iter()
            .any(|t| (0.0..=2.0).contains(t)),
    ))
}

fn tolerance(case: &CompromiseCase) -> Tolerance {
    // the values: round-off of the solves and of the law, amplified by
    // the cancellations they carry at each of the three orders (as in
    // s4-detuning-amplitude); the categories differ by 1, far above it
    let factor = case
        .orders()
        .iter()
        .map(|&k| law_check_conditioning(&case.system, k))
        .fold(1.0f64, f64::max);
    // at most MAX_REL of the values' scale, so that the categories
    // (which differ by 1) are never admitted by the conditioning: a
    // case past it fails visibly rather than passing anything
    let t = Tolerance::roundoff(64 * case.system.dof()).scaled(factor);
    Tolerance::truncation(t.rel.min(MAX_REL))
}

fn component(case: &CompromiseCase, index: usize) -> String {
    let [minus, jn, plus] = case.orders();
    match index {
        0 => format!(
            "forward whirl at jN - 1 = {minus} (A_j) below the locked rotor's (1) or not (0)"
        ),
        1 => format!("rotation at jN = {jn} (E_j) below the locked rotor's (1) or not (0)"),
        2 => format!(
            "backward whirl at jN + 1 = {plus} (B_j) below the locked rotor's (1) or not (0)"
        ),
        3 => format!("|A_j| over the locked rotor's at jN - 1 = {minus}"),
        4 => format!("|E_j| over the locked rotor's at jN = {jn}"),
        _ => format!("|B_j| over the locked rotor's at jN + 1 = {plus}"),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<CompromiseCase, Mutant> = Numeric {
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
