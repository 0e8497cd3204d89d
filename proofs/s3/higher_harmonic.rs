//! §3.1: "In systems whose dominant vibration excitation order is for
//! j ≠ 1, absorbers tuned to the orders N ± 1 are ineffective because A_j
//! and B_j in Eqs. (18a), (18b) and (18c) do not vanish. Instead the tuning
//! would be to orders jN ± 1."
//!
//! On the model, groups tuned to `N - 1` and `N + 1` are off tuning at the
//! orders `jN -+ 1` of a harmonic `j >= 2`, and leave the forward whirl at
//! `jN - 1` (`A_j`) and the backward whirl at `jN + 1` (`B_j`) at
//! `1 / (1 - t)` of the locked rotor's, `t` the sum of the two groups'
//! coupling terms (s4-detuning-amplitude): not zero, and how much is left is
//! the law's. "Ineffective" is more than that: near the critical speed of
//! the whirls at `jN Omega` the terms grow and the groups can reduce
//! `A_j`, `B_j` strongly; the check shows "do not vanish", with the size. Reference: the full model's steady response
//! ([`crate::response`]) to a random forcing of the measured whirl at each
//! order (as the substructure loads drive them), over the locked rotor's.
//! Candidate: `|1 / (1 - t)|`. Cases: `N` from 3 to 8, `j` 2 or 3, groups
//! of three to six absorbers at `N - 1` and `N + 1`, random rotors at a
//! tenth to five times the bearing critical speed; cases within `1e-3` of
//! a coupled resonance left out.

use crate::claim::*;
use crate::proofs::s4::common::{gap_conditioning, law, law_conditioning, terms, whirl_row};
use crate::response::{Harmonic, Plant};
use crate::system::strategy::{arb_magnitude, rotor_at_ratio};
use crate::system::{Group, System};
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        Removed = "removed": "groups at N -+ 1 remove A_j and B_j for every j",
        Untouched = "untouched": "groups off tuning leave the locked rotor's A_j and B_j (t = 0)",
    }
}

static META: Meta = Meta {
    id: "s3-higher-harmonic",
    title: "groups at N -+ 1 leave A_j and B_j of a higher harmonic, by the law off tuning",
    source: Source {
        equation: "after Eq. (18)",
        section: "§3.1",
    },
    statement: r"\text{for } j \ge 2 \text{, groups of } N_g \ge 3 \text{ at } N \pm 1 \text{ leave } |A_j|, |B_j| \text{ at } |1/(1 - t)| \text{ of the locked rotor's, } t \text{ the two groups' coupling terms at } jN \mp 1",
    printed: PRINTED,
    correction: None,
    reference: "the full model's steady response with groups at N - 1 and N + 1 to a random forward forcing at jN - 1 and backward forcing at jN + 1: |A_j| and |B_j| over the locked rotor's",
    candidate: "|1 / (1 - t)| from the two groups' coupling terms (the law of s4-detuning-amplitude)",
    mutations: Mutant::LIST,
};

/// The printed sentences (§3.1, after the UH-60 paragraph).
const PRINTED: &str = r"\text{In systems whose dominant vibration excitation order is for } j \neq 1\text{, absorbers tuned to the orders } N \pm 1 \text{ are ineffective because } A_j \text{ and } B_j \text{ in Eqs. (18a), (18b) and (18c) do not vanish. Instead the tuning would be to orders } jN \pm 1\text{. The dominant excitation order of vibration in the system should be known to optimally choose the tuning orders.}";

/// Groups at `N -+ 1` forced at `jN -+ 1`.
#[derive(Clone, Debug, Serialize)]
pub struct HigherCase {
    /// The rotor with its two groups.
    pub system: System,
    /// `jN`.
    pub jn: u32,
    /// The forcing of the forward whirl at `jN - 1` and of the backward
    /// whirl at `jN + 1` (`F_x` of each), as `(re, im)`.
    pub forces: [(f64, f64); 2],
}

impl HigherCase {
    /// The law's `t` for `A_j` (forward at `jN - 1`) and `B_j` (backward at
    /// `jN + 1`).
    fn coupling(&self) -> [f64; 2] {
        let jn = f64::from(self.jn);
        let sum = |v: &Vec<f64>| v.iter().sum::<f64>();
        [
            sum(&terms(&self.system, jn - 1.0)[0]),
            sum(&terms(&self.system, jn + 1.0)[1]),
        ]
    }
}

fn arb_case() -> impl Strategy<Value = HigherCase> {
    let group = || {
        (
            3u32..=6,
            arb_magnitude(-3.0, -1.0),
            0.1f64..1.0,
            0.0f64..360.0,
        )
    };
    (
        (3u32..=8, 2u32..=3),
        (group(), group()),
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(-1.0, 0.7),
        ),
        prop::array::uniform2((-1.0f64..1.0, -1.0f64..1.0))
            .prop_filter("a forcing", |f| f.iter().all(|(a, b)| a.hypot(*b) > 0.1)),
    )
        .prop_filter_map(
            "pivots apart, away from a coupled resonance",
            |((n, j), (g1, g2), rotor, forces)| {
                let (mass, inertia, bearing_stiffness, ratio) = rotor;
                let make = |(count, m, pivot_radius, offset_deg): (u32, f64, f64, f64),
                            order: f64| {
                    Group::tuned(count, m * mass, pivot_radius, order, offset_deg)
                };
                let nf = f64::from(n);
                let groups = vec![make(g1, nf - 1.0), make(g2, nf + 1.0)];
                let system = rotor_at_ratio(mass, inertia, bearing_stiffness, ratio, groups, None)?;
                let case = HigherCase {
                    system,
                    jn: j * n,
                    forces,
                };
                case.coupling()
                    .iter()
                    .all(|t| (1.0 - t).abs() > 1e-3)
                    .then_some(case)
            },
        )
}

fn cases() -> BoxedStrategy<HigherCase> {
    arb_case().boxed()
}

fn reference(case: &HigherCase) -> Result<Reference, Undecided> {
    let plant = Plant::of(&case.system)?;
    let i = C64::i();
    let jn = f64::from(case.jn);
    let mut values = Vec::new();
    for (slot, (order, sigma)) in [(jn - 1.0, 1.0), (jn + 1.0, -1.0)].into_iter().enumerate() {
        let (re, im) = case.forces[slot];
        let f = C64::new(re, im);
        // a forward force has F_x = i F_y, a backward one F_x = -i F_y
        let h = Harmonic {
            order,
            fx: f,
            fy: -sigma * i * f,
            torque: C64::new(0.0, 0.0),
        };
        let free = plant.steady(&h)?;
        let locked = plant.locked(&h)?;
        let whirl = |q: &[C64; 3]| q[0] + sigma * i * q[1];
        values.push((whirl(&free.rotor) / whirl(&locked)).norm());
    }
    let scale = values.iter().fold(1.0f64, |a, v| a.max(*v));
    Ok(Reference { values, scale })
}

fn candidate(case: &HigherCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let values: Vec<f64> = case
        .coupling()
        .iter()
        .map(|&t| match form {
            Form::Mutant(Mutant::Removed) => 0.0,
            Form::Mutant(Mutant::Untouched) => 1.0,
            _ => law(&[t]).abs(),
        })
        .collect();
    let scale = values.iter().fold(1.0f64, |a, v| a.max(*v));
    Ok(Candidate::all(values, scale))
}

fn tolerance(case: &HigherCase) -> Tolerance {
    // round-off of the solves and the law, amplified by the law's
    // denominator (terms over value), the locked whirl row at jN Omega
    // and the gaps n_g^2 - k^2
    let jn = f64::from(case.jn);
    let (mut laws, mut gaps): (f64, f64) = (1.0, 1.0);
    for (slot, k) in [(0usize, jn - 1.0), (1, jn + 1.0)] {
        laws = laws.max(law_conditioning(&terms(&case.system, k)[slot]));
        gaps = gaps.max(gap_conditioning(&case.system, k));
    }
    let factor = laws * gaps;
    let row = whirl_row(&case.system, jn);
    Tolerance::roundoff(64 * case.system.dof()).scaled(factor * row)
}

fn component(case: &HigherCase, index: usize) -> String {
    let jn = case.jn;
    match index {
        0 => format!(
            "|A_j|: forward whirl at jN - 1 = {} over the locked rotor's",
            jn - 1
        ),
        _ => format!(
            "|B_j|: backward whirl at jN + 1 = {} over the locked rotor's",
            jn + 1
        ),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<HigherCase, Mutant> = Numeric {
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
