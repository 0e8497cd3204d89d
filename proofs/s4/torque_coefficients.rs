//! §4, the last sentence of the discussion: the harmonic `j` with the
//! largest torque excitation at order `jN` is described by "large `P_jN`,
//! `Q_jN`, `S_jN` and `T_jN`".
//!
//! By Eq. (7) the torque at order `jN` involves only the tangential
//! coefficients `S_jN` and `T_jN`: the radial loads pass through the rotor's
//! centre and exert no torque. Exact: the net torque derived from Eqs.
//! (1)-(2) (the torque `L e_r x F_k` of every substructure, summed by the
//! cyclic-sum rule, as in claim eq07) is differentiated with respect to each
//! of the four coefficients at order `jN`; a coefficient takes part when
//! its derivative is not zero. The sentence names all four; the derivation
//! shows two.

use crate::algebra::derivation::{Certificate, Derivation, Operation};
use crate::algebra::{Poly, Sym, Trig};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::loads::{Net, net};

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        RadialForTangential = "radial-for-tangential": "P_jN and Q_jN in place of S_jN and T_jN",
        SineOnly = "sine-only": "T_jN alone",
    }
}

static META: Meta = Meta {
    id: "s4-torque-coefficients",
    title: "the coefficients of the torque excitation at order jN",
    source: Source {
        equation: "Eq. (7)",
        section: "§4",
    },
    statement: r"\text{the net torque at order } jN \text{ depends on } S_{jN}, T_{jN} \text{ and not on } P_{jN}, Q_{jN}",
    printed: r"\text{... is the same } j \text{ having maximum torque excitation at frequency } jN \text{ in Eq. (7) (large } P_{jN}, Q_{jN}, S_{jN}, \text{ and } T_{jN}\text{).}",
    correction: Some(Correction {
        latex: r"\text{(large } S_{jN} \text{ and } T_{jN}\text{): by Eq. (7) only the tangential coefficients excite the torque at order } jN",
        why: "Eq. (7) is -N L sum_j (S_jN cos jN Omega t + T_jN sin jN Omega t): the radial reactions R_1k act along the line through the rotor's centre and exert no torque, so P_jN and Q_jN do not enter. A slip of the text; the argument of §4 is unaffected when the largest torque excitation is read off S_jN and T_jN.",
        kind: ErratumKind::Typo,
        difference: r"P_{jN}, Q_{jN} \text{ are named but do not take part; } S_{jN}, T_{jN} \text{ as printed}",
    }),
    reference: "the net torque derived from Eqs. (1)-(2) with the cyclic-sum rule, differentiated with respect to P_jN, Q_jN, S_jN, T_jN: 1 where the derivative is not zero, else 0",
    candidate: "the coefficients the sentence names (1 each); corrected: S_jN and T_jN",
    mutations: Mutant::LIST,
};

const NAMES: [&str; 4] = ["P", "Q", "S", "T"];

fn one(v: bool) -> Trig {
    if v {
        Trig::constant(Poly::int(1))
    } else {
        Trig::zero()
    }
}

/// Which of `P, Q, S, T` at order `jN`, `j = 1, 2`, a form says take part.
fn stated(form: Form<Mutant>) -> Vec<Option<Trig>> {
    let part = |name: &str| match form {
        Form::Printed => true,
        Form::Corrected => name == "S" || name == "T",
        Form::Mutant(Mutant::RadialForTangential) => name == "P" || name == "Q",
        Form::Mutant(_sine_only) => name == "T",
    };
    (1..=2)
        .flat_map(|_| NAMES.map(|name| Some(one(part(name)))))
        .collect()
}

fn check() -> ExactReport {
    let instances: Vec<u64> = (1..=8).collect();
    exact::judge(
        &META,
        "the net torque of Eqs. (1)-(2) summed by the cyclic-sum rule (I = 3N + 2), differentiated with respect to the coefficients at orders N and 2N; N = 1..=8",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            // the net torque's own derivation comes first, certified
            let (torque, net_steps) = net(Net::Torque, n, 3 * n as i64 + 2, record);
            let mut derivation = Derivation {
                claim: "s4-torque-coefficients".to_string(),
                ..net_steps
            };
            let mut parts = Vec::new();
            for j in 1..=2i64 {
                for name in NAMES {
                    let by = Sym::indexed(name, j * n as i64);
                    let d = torque.coefficient_derivative(by);
                    if record {
                        derivation.certified(
                            format!("d(torque)/d {name}_{{{}}}, N = {n}", j * n as i64),
                            if d.is_zero() {
                                "0".to_string()
                            } else {
                                d.latex()
                            },
                            vec![Certificate::Apply {
                                name: format!("derivative with respect to {}", by.name()),
                                operation: Operation::new(move |t| t[0].coefficient_derivative(by)),
                                took: vec![torque.clone()],
                                gave: d.clone(),
                            }],
                        );
                    }
                    parts.push(one(!d.is_zero()));
                }
            }
            Ok(Derived { parts, derivation })
        },
        |_, form| Ok(stated(form)),
        |_| {
            // named but not taking part: P and Q, at both orders
            Ok(Declared::Difference(
                (1..=2)
                    .flat_map(|_| {
                        NAMES.map(|name| {
                            if name == "P" || name == "Q" {
                                Trig::constant(Poly::int(-1))
                            } else {
                                Trig::zero()
                            }
                        })
                    })
                    .collect(),
            ))
        },
    )
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::new(&META, check);
