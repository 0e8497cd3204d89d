//! §3.1, after Eq. (18): "A_j vanishes if one group of absorbers is tuned
//! to order jN - 1 ... the elimination of B_j requires another group to be
//! tuned to order jN + 1 ... With two groups of absorbers tuned this way,
//! the rotor translational motion vanishes for the excitation order defined
//! by j. This is independent of the magnitude of substructure forces".
//!
//! Reference: the full linear model's steady response ([`crate::response`],
//! exact at exact tuning) to the substructure loads of §2 (summed directly
//! over the substructures): the rotor's forward whirl `|W_f|` at order `jN -
//! 1` (the paper's `A_j`) and its backward whirl `|W_b|` at `jN + 1`
//! (`B_j`), each relative to the same rotor's translation at that order with
//! its absorbers locked. Candidate: the sentences: zero where a group is
//! tuned to the order, nothing where none is. Cases: `N` from 1 to 8, `j`
//! from 1 to 3, groups of two to six absorbers at `jN - 1`, `jN + 1`, `jN`,
//! order 1, `N -+ 1` and random orders, at speeds on both sides of the
//! bearing critical speed, forces over six decades
//! ([`crate::response::strategy::arb_tuning_case`]).
//!
//! The whirls, not the whole translation at the order: where the orders of
//! two harmonics meet, the other whirl is another harmonic's (at `N = 2`
//! order 1's backward whirl is the `j = 0` term the printed Eqs. (4)-(5)
//! omit, which no absorber reaches: s4-unity-tuning).
//!
//! A group of three or more evenly spaced absorbers tuned to order `n`
//! puts three independent constraints on the rotor at `n Omega` (its rows
//! read `e^{i beta} (n - 1)^2 W_b + e^{-i beta} (n + 1)^2 W_f - 2 n^2 (l +
//! r) mu = 0` for each of its angles), so the rotor is still there. A
//! tuned pair gives two (its angles differ by pi): the rotation and one
//! line of the two whirls, which is `W_f = 0` only at order 1, where the
//! backward whirl's factor vanishes (`jN - 1 = 1`: `N = 2`, or `N = 1` at
//! `j = 2`). The printed sentence holds for
//! tuned groups of three or more, and for a pair at `jN - 1 = 1`: a limit
//! of validity with its failure set declared
//! ([`crate::response::strategy::Amplitude::removed_by`]).

use crate::claim::*;
use crate::response::strategy::{Amplitude, Role, TuningCase, arb_tuning_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        RotationGroup = "rotation-group": "a group tuned to jN (the rotation's order) removes the translation at jN - 1 and jN + 1 too",
        OneGroupBoth = "one-group-both": "one group tuned to jN - 1 removes both A_j and B_j",
        FirstHarmonic = "first-harmonic": "groups tuned to N - 1 and N + 1 remove A_j and B_j for every j",
    }
}

static META: Meta = Meta {
    id: "s3-translation-tuning",
    title: "groups at jN - 1 and jN + 1 remove the translation at harmonic j",
    source: Source {
        equation: "after Eq. (18)",
        section: "§3.1",
    },
    statement: r"\text{on the full model, a group tuned to } jN-1 \text{ makes } A_j = 0 \text{ and one tuned to } jN+1 \text{ makes } B_j = 0 \text{, at any speed and for any forces}",
    printed: r"\text{For a chosen frequency component (or excitation order) defined by } j \text{ in Eqs. (4) and (5), } A_j \text{ vanishes if one group of absorbers is tuned to order } jN-1 \ (n_g = jN-1)\text{. Similarly, the elimination of } B_j \text{ requires another group to be tuned to order } jN+1\text{. Thus, two groups of absorbers are needed for optimal translational vibration reduction. With two groups of absorbers tuned this way, the rotor translational motion vanishes for the excitation order defined by } j\text{. This is independent of the magnitude of substructure forces (although physical constraints on the absorber size and number limit how much vibration they can absorb in practical systems).}",
    correction: Some(Correction {
        latex: r"\text{the same, for tuned groups of } N_g \ge 3 \text{ absorbers, and for a pair at } jN - 1 = 1",
        why: "A tuned absorber's row of Eq. (8) is a constraint on the rotor at its order n: e^{i beta} (n-1)^2 W_b + e^{-i beta} (n+1)^2 W_f - 2 n^2 (l+r) mu = 0, with W_f, W_b the forward and backward whirls of the translation (A_j is the forward whirl at jN - 1, B_j the backward one at jN + 1). Three or more evenly spaced angles make the three vectors (e^{i beta}), (e^{-i beta}), (1) independent, so both whirls and mu vanish at that order. A pair's angles differ by pi: the constraints are mu = 0 and one line of (W_b, W_f), and the rotor still translates at the order, except at order 1, where the backward whirl's factor (n - 1)^2 vanishes and the line is W_f = 0 (jN - 1 = 1 at N = 2, or N = 1 and j = 2). The paper's groups are evenly spaced but may be pairs.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed removal fails exactly where the group tuned to the order is a pair, but at } jN - 1 = 1",
    }),
    reference: "the full model's steady whirls at the two orders (exact at exact tuning): the forward whirl |(x + i y)/2| at jN - 1 (A_j) and the backward whirl |(x - i y)/2| at jN + 1 (B_j), each relative to the same rotor's translation sqrt(|x|^2 + |y|^2) at the order with its absorbers locked, driven by the substructure loads of §2 summed directly over the substructures (where two harmonics meet at an order, N = 1, 2, the other whirl is the other harmonic's); the verdict rests on the tuned groups' own rows of Eq. (8) (at exact tuning they constrain the rotor's whirls at the order, so the amplitude vanishes whatever the rest of the model), and does not test the rest: the model's terms are claims eq08 and eq16",
    candidate: "the sentences: A_j zero where a group is tuned to jN - 1, B_j zero where one is tuned to jN + 1, nothing where none is (corrected: nothing where the tuned group is a pair, but at jN - 1 = 1)",
    mutations: Mutant::LIST,
};

/// The two orders of harmonic `j`.
fn orders(case: &TuningCase) -> [f64; 2] {
    let jn = f64::from(case.j * case.n());
    [jn - 1.0, jn + 1.0]
}

fn cases() -> BoxedStrategy<TuningCase> {
    arb_tuning_case().boxed()
}

fn counterexample() -> Option<TuningCase> {
    // a pair at jN - 1, a group of four at jN + 1
    TuningCase::example(4, 1, &[(Role::Minus, 2), (Role::Plus, 4)])
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    let loads = case.loads()?;
    let mut values = Vec::new();
    for which in [Amplitude::A, Amplitude::B] {
        let order = which.order(case.n(), case.j);
        let at = case.at(&loads, order as usize)?;
        values.push(at.amplitude(which));
    }
    Ok(Reference { values, scale: 1.0 })
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let [minus, plus] = orders(case);
    let jn = f64::from(case.j * case.n());
    let n = f64::from(case.n());
    let tuned = |which: Amplitude, o: f64| match form {
        Form::Corrected => case.removes(which),
        Form::Mutant(Mutant::FirstHarmonic) => {
            case.tuned_to(o) || case.tuned_to(if o < jn { n - 1.0 } else { n + 1.0 })
        }
        Form::Mutant(Mutant::RotationGroup) => case.tuned_to(o) || case.tuned_to(jn),
        Form::Mutant(Mutant::OneGroupBoth) => case.tuned_to(o) || case.tuned_to(minus),
        _ => case.tuned_to(o),
    };
    Ok(Candidate {
        values: [(Amplitude::A, minus), (Amplitude::B, plus)]
            .iter()
            .map(|&(which, o)| tuned(which, o).then_some(0.0))
            .collect(),
        scale: 1.0,
    })
}

fn declared(case: &TuningCase) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails([Amplitude::A, Amplitude::B].iter().any(
        |&which| case.tuned_to(which.order(case.n(), case.j)) && !case.removes(which),
    )))
}

fn tolerance(case: &TuningCase) -> Tolerance {
    Tolerance::roundoff(16 * case.system.dof())
}

fn component(case: &TuningCase, index: usize) -> String {
    let [minus, plus] = orders(case);
    match index {
        0 => {
            format!("forward whirl at order jN - 1 = {minus} (A_j), relative to locked absorbers")
        }
        _ => {
            format!("backward whirl at order jN + 1 = {plus} (B_j), relative to locked absorbers")
        }
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<TuningCase, Mutant> = Numeric {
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
