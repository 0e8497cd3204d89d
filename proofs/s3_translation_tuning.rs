//! §3.1, after Eq. (18): "A_j vanishes if one group of absorbers is tuned
//! to order jN - 1 ... the elimination of B_j requires another group to be
//! tuned to order jN + 1 ... With two groups of absorbers tuned this way,
//! the rotor translational motion vanishes for the excitation order defined
//! by j. This is independent of the magnitude of substructure forces".
//!
//! Reference: the full linear model's steady response ([`crate::response`],
//! exact at exact tuning) to the substructure loads of §2 (summed directly
//! over the substructures), at orders `jN - 1` and `jN + 1`: the rotor's
//! translation `sqrt(|x|^2 + |y|^2)` at each order, relative to the same
//! rotor with its absorbers locked. Candidate: the sentences: zero at an
//! order where a group is tuned, nothing about an order where none is.
//! Cases: `N` from 3 to 8, `j` from 1 to 3, groups at `jN - 1`, `jN + 1`,
//! `jN`, order 1, `N -+ 1` and random orders, at speeds on both sides of
//! the bearing critical speed, forces over six decades
//! ([`crate::response::strategy::arb_tuning_case`]).
//!
//! A group of three or more evenly spaced absorbers tuned to order `n`
//! puts three independent constraints on the rotor at `n Omega` (its rows
//! read `e^{i beta} (n - 1)^2 w_- + e^{-i beta} (n + 1)^2 w_+ - 2 n^2 (l +
//! r) mu = 0` for each of its angles, `w_-+` the two whirls), so the rotor
//! is still there. A tuned pair gives two (its angles differ by pi): the
//! rotation and one line of the translation; the rotor still translates at
//! that order. The printed sentence holds for tuned groups of three or
//! more: a limit of validity with its failure set declared.

use crate::claim::*;
use crate::response::strategy::{Role, TuningCase, arb_tuning_case};
use proptest::prelude::*;

static META: Meta = Meta {
    id: "s3-translation-tuning",
    title: "groups at jN - 1 and jN + 1 remove the translation at harmonic j",
    source: Source {
        equation: "",
        section: "§3.1",
    },
    statement: r"\text{on the full model, a group tuned to } jN-1 \text{ makes } A_j = 0 \text{ and one tuned to } jN+1 \text{ makes } B_j = 0 \text{, at any speed and for any forces}",
    printed: r"\text{For a chosen frequency component (or excitation order) defined by } j \text{ in Eqs. (4) and (5), } A_j \text{ vanishes if one group of absorbers is tuned to order } jN-1 \ (n_g = jN-1)\text{. Similarly, the elimination of } B_j \text{ requires another group to be tuned to order } jN+1\text{. Thus, two groups of absorbers are needed for optimal translational vibration reduction. With two groups of absorbers tuned this way, the rotor translational motion vanishes for the excitation order defined by } j\text{. This is independent of the magnitude of substructure forces (although physical constraints on the absorber size and number limit how much vibration they can absorb in practical systems).}",
    correction: Some(Correction {
        latex: r"\text{the same, for tuned groups of } N_g \ge 3 \text{ absorbers}",
        why: "A tuned absorber's row of Eq. (8) is a constraint on the rotor at its order n: e^{i beta} (n-1)^2 w_- + e^{-i beta} (n+1)^2 w_+ - 2 n^2 (l+r) mu = 0, with w_-+ the two whirl components of the translation. Three or more evenly spaced angles make the three vectors (e^{i beta}), (e^{-i beta}), (1) independent, so x = y = mu = 0 at that order. A pair's angles differ by pi: the constraints are mu = 0 and one line of (w_-, w_+), and the rotor still translates at the order. The paper's groups are evenly spaced but may be pairs.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed removal fails exactly where the group tuned to the order is a pair}",
    }),
    reference: "the full model's steady rotor translation sqrt(|x|^2 + |y|^2) at orders jN - 1 and jN + 1 (exact at exact tuning), each relative to the same rotor with its absorbers locked, driven by the substructure loads of §2 summed directly over the substructures; the verdict rests on the tuned groups' own rows of Eq. (8) (at exact tuning they constrain the rotor's two whirls at the order, so the amplitude vanishes whatever the rest of the model), and does not test the rest: the model's terms are claims eq08 and eq16",
    candidate: "the sentences: zero at jN - 1 where a group is tuned there, zero at jN + 1 where one is tuned there, nothing where none is (corrected: nothing where the tuned group is a pair)",
    mutations: &[
        Mutation {
            id: "rotation-group",
            description: "a group tuned to jN (the rotation's order) removes the translation at jN - 1 and jN + 1 too",
        },
        Mutation {
            id: "one-group-both",
            description: "one group tuned to jN - 1 removes both A_j and B_j",
        },
        Mutation {
            id: "first-harmonic",
            description: "groups tuned to N - 1 and N + 1 remove A_j and B_j for every j",
        },
    ],
};

/// The claim.
pub struct TranslationTuning;

/// The catalogue entry.
pub static CLAIM: TranslationTuning = TranslationTuning;

/// The two orders of harmonic `j`.
fn orders(case: &TuningCase) -> [f64; 2] {
    let jn = f64::from(case.j * case.n());
    [jn - 1.0, jn + 1.0]
}

impl Check for TranslationTuning {
    type Case = TuningCase;

    fn meta(&self) -> &Meta {
        &META
    }

    fn cases(&self) -> BoxedStrategy<TuningCase> {
        arb_tuning_case().boxed()
    }

    fn counterexample(&self) -> Option<TuningCase> {
        // a pair at jN - 1, a group of four at jN + 1
        TuningCase::example(4, 1, &[(Role::Minus, 2), (Role::Plus, 4)])
    }

    fn reference(&self, case: &TuningCase) -> Result<Reference, Undecided> {
        let values = case
            .measure(&orders(case), |a| a.translation())
            .map_err(Undecided)?;
        Ok(Reference { values, scale: 1.0 })
    }

    fn candidate(&self, case: &TuningCase, form: Form) -> Result<Candidate, Undecided> {
        let [minus, plus] = orders(case);
        let jn = f64::from(case.j * case.n());
        let n = f64::from(case.n());
        let tuned = |o: f64| match form {
            Form::Corrected => case.isotropic_at(o),
            Form::Mutant("first-harmonic") => {
                case.tuned_to(o) || case.tuned_to(if o < jn { n - 1.0 } else { n + 1.0 })
            }
            Form::Mutant("rotation-group") => case.tuned_to(o) || case.tuned_to(jn),
            Form::Mutant("one-group-both") => case.tuned_to(o) || case.tuned_to(minus),
            _ => case.tuned_to(o),
        };
        Ok(Candidate {
            values: [minus, plus]
                .iter()
                .map(|&o| tuned(o).then_some(0.0))
                .collect(),
            scale: 1.0,
        })
    }

    fn declared(&self, case: &TuningCase) -> Result<Declared<f64>, Undecided> {
        Ok(Declared::Fails(
            orders(case)
                .iter()
                .any(|&o| case.tuned_to(o) && !case.isotropic_at(o)),
        ))
    }

    fn tolerance(&self, case: &TuningCase) -> Tolerance {
        Tolerance::roundoff(16 * case.system.dof())
    }

    fn component(&self, case: &TuningCase, index: usize) -> String {
        let [minus, plus] = orders(case);
        match index {
            0 => {
                format!("translation at order jN - 1 = {minus} (A_j), relative to locked absorbers")
            }
            _ => {
                format!("translation at order jN + 1 = {plus} (B_j), relative to locked absorbers")
            }
        }
    }
}
