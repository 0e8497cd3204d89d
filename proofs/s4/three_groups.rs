//! §4: "Three groups of absorbers that are tuned to orders jN ± 1 and jN
//! are needed to eliminate the rotor translational and rotational
//! vibrations at harmonic j as derived previously." §5 says the same in
//! parts: "two groups of absorbers are required" for the translation, "one
//! group suffices" for the rotation.
//!
//! "Needed" is the half the tuning claims leave open: they show that a
//! tuned group removes its amplitude and say nothing where no group is
//! tuned. Here every one of the three amplitudes of harmonic `j` (`A_j`,
//! the forward whirl at `jN - 1`; `E_j`, the rotation at `jN`; `B_j`, the
//! backward whirl at `jN + 1`) is decided, removed or not, on every case,
//! so that a group at another order that removed one of them would be
//! caught: removing all three takes a group at each of the three orders.
//!
//! Reference: the full linear model's steady response ([`crate::response`],
//! exact at exact tuning) to the substructure loads of §2, at the three
//! orders, relative to the same rotor with its absorbers locked; an
//! amplitude is removed where this ratio is at most the round-off the
//! tuning claims allow (the solver's zero at exact tuning is exact up to
//! round-off; off tuning the ratio is `1 / (1 - sum of coupling terms)`,
//! which reaches round-off only for a group within round-off of the
//! order). Candidate: removed exactly where a group is tuned to the order.
//! Cases: those of the tuning claims
//! ([`crate::response::strategy::arb_tuning_case`]): `N` from 1 to 8, each
//! of the three groups present one time in two, up to two more at order 1,
//! `N -+ 1` or a random order, groups of two to six absorbers.
//!
//! A tuned pair removes the rotation but not the translation, but at
//! `jN - 1 = 1` (s3-translation-tuning;
//! [`crate::response::strategy::Amplitude::removed_by`]). The printed count
//! holds for groups of three or more at `jN -+ 1`, and for a pair at `jN - 1
//! = 1`: a limit of validity, its failure set declared.

use crate::claim::*;
use crate::response::strategy::{Amplitude, Role, TuningCase, arb_tuning_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        OneGroupBoth = "one-group-both": "one group at jN - 1 or jN + 1 removes the translation at both orders (two groups for harmonic j)",
        TranslationRemovesRotation = "translation-removes-rotation": "a group at jN - 1 or jN + 1 removes the rotation at jN too",
        RotationRemovesTranslation = "rotation-removes-translation": "a group at jN removes the translation at jN -+ 1 too",
    }
}

static META: Meta = Meta {
    id: "s4-three-groups",
    title: "three groups, at jN - 1, jN and jN + 1, are needed to remove harmonic j",
    source: Source {
        equation: "after Eq. (23)",
        section: "§4",
    },
    statement: r"\text{on the full model, of } A_j,\ B_j \text{ (the translation's whirls at } jN \mp 1\text{) and } E_j \text{ (the rotation at } jN\text{), each is removed exactly when a group is tuned to its order, and by no group at another order: removing all three takes three groups}",
    printed: r"\text{Three groups of absorbers that are tuned to orders } jN \pm 1 \text{ and } jN \text{ are needed to eliminate the rotor translational and rotational vibrations at harmonic } j \text{ as derived previously.}",
    correction: Some(Correction {
        latex: r"\text{the same, with the groups at } jN \pm 1 \text{ of } N_g \ge 3 \text{ absorbers (a pair only at } jN - 1 = 1\text{; a tuned pair removes the rotation at } jN \text{ but not the translation at } jN \pm 1\text{)}",
        why: "A tuned group's rows are constraints on the rotor at its order; a group of three or more evenly spaced absorbers gives three independent ones (both whirls and mu vanish), a pair two: the rotation and one line of the two whirls, which is the forward whirl alone only at order 1 (s3-translation-tuning). A pair at jN - 1 or jN + 1 leaves translation there whatever the other groups (but at jN - 1 = 1), so three groups remove harmonic j only when the two at jN -+ 1 have three absorbers or more. Off its order a group does not remove any amplitude: its coupling term is finite and the rotor keeps 1 / (1 - sum) of the locked rotor's vibration (s4-detuning-amplitude).",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed count fails exactly where the group tuned to } jN \pm 1 \text{ is a pair, but at } jN - 1 = 1",
    }),
    reference: "the full model's steady response to the substructure loads of §2 at orders jN - 1, jN, jN + 1 (exact at exact tuning), each amplitude (the forward whirl at jN - 1, A_j; the rotation at jN, E_j; the backward whirl at jN + 1, B_j) relative to the same rotor with its absorbers locked: 1 where it is removed (at most the round-off the tuning claims allow), 0 where not; the verdict rests on the tuned groups' own rows of Eq. (8) (the rank of their constraints at each order), and does not test the rest of the model: its terms are claims eq08 and eq16",
    candidate: "removed exactly where a group is tuned to the order (corrected: for A_j and B_j a group of three or more, or a pair at jN - 1 = 1)",
    mutations: Mutant::LIST,
};

/// The three orders of harmonic `j`: `jN - 1`, `jN`, `jN + 1`.
fn orders(case: &TuningCase) -> [f64; 3] {
    let jn = f64::from(case.j * case.n());
    [jn - 1.0, jn, jn + 1.0]
}

/// Below this ratio to the locked rotor an amplitude is removed: the
/// round-off the tuning claims allow.
fn removed(case: &TuningCase) -> f64 {
    Tolerance::roundoff(16 * case.system.dof()).bound(1.0)
}

fn cases() -> BoxedStrategy<TuningCase> {
    arb_tuning_case().boxed()
}

fn counterexample() -> Option<TuningCase> {
    // the three groups, the one at jN - 1 a pair
    TuningCase::example(
        4,
        1,
        &[(Role::Minus, 2), (Role::Rotation, 3), (Role::Plus, 4)],
    )
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    let loads = case.loads()?;
    let floor = removed(case);
    let mut flags = Vec::new();
    for which in Amplitude::ALL {
        let order = which.order(case.n(), case.j);
        let against = case.at(&loads, order as usize)?;
        let ratio = against.amplitude(which);
        if !ratio.is_finite() {
            return Err(Undecided(format!(
                "no locked-rotor amplitude at order {order} to compare with"
            )));
        }
        flags.push(usize::from(ratio <= floor));
    }
    Ok(Reference::counts(&flags))
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let [minus, jn, plus] = orders(case);
    // the controls vary the corrected statement, so that a case with a
    // pair does not reject them for the erratum's sake
    let removed = |which: Amplitude| {
        if form == Form::Printed {
            case.tuned_to(which.order(case.n(), case.j))
        } else {
            case.removes(which)
        }
    };
    let (t_minus, t_plus) = match form {
        Form::Mutant(Mutant::OneGroupBoth) => {
            let either = removed(Amplitude::A) || removed(Amplitude::B);
            (either, either)
        }
        Form::Mutant(Mutant::RotationRemovesTranslation) => (
            removed(Amplitude::A) || case.tuned_to(jn),
            removed(Amplitude::B) || case.tuned_to(jn),
        ),
        _ => (removed(Amplitude::A), removed(Amplitude::B)),
    };
    let rotation = match form {
        Form::Mutant(Mutant::TranslationRemovesRotation) => {
            removed(Amplitude::E) || case.tuned_to(minus) || case.tuned_to(plus)
        }
        _ => removed(Amplitude::E),
    };
    Ok(Candidate::counts(&[
        Some(usize::from(t_minus)),
        Some(usize::from(rotation)),
        Some(usize::from(t_plus)),
    ]))
}

fn declared(case: &TuningCase) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(Amplitude::ALL.iter().any(|&which| {
        case.tuned_to(which.order(case.n(), case.j)) && !case.removes(which)
    })))
}

fn tolerance(_case: &TuningCase) -> Tolerance {
    Tolerance::exact()
}

fn component(case: &TuningCase, index: usize) -> String {
    let [minus, jn, plus] = orders(case);
    match index {
        0 => format!("A_j (forward whirl) at order jN - 1 = {minus} removed (1) or not (0)"),
        1 => format!("E_j (rotation) at order jN = {jn} removed (1) or not (0)"),
        _ => format!("B_j (backward whirl) at order jN + 1 = {plus} removed (1) or not (0)"),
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
