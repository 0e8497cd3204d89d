//! §3.2, after Eq. (23): "When the absorbers are tuned to the jN th order
//! (n_g = jN), E_j vanishes, and hence the rotor rotational vibration is
//! eliminated at this excitation order. Unlike rotor translation, rotor
//! rotation can be eliminated with a single group of absorbers."
//!
//! Reference: the full linear model's steady response ([`crate::response`],
//! exact at exact tuning, the rotor free to translate) to the substructure
//! loads of §2, at orders `jN` and `(j + 1) N`: `|mu|` relative to the same
//! rotor with its absorbers locked. Candidate: the sentence: zero at an
//! order `kN` where a group is tuned to it, nothing where none is. The
//! cases are those of s3-translation-tuning (`N = 1` and `2` included, and
//! pairs: a tuned pair's
//! two rows sum to `-2 n^2 (l + r) mu = 0`, so a pair removes the rotation
//! too, though not the translation).

use crate::claim::*;
use crate::response::strategy::{Amplitude, TuningCase, arb_tuning_case};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TranslationOrders = "translation-orders": "a group tuned to jN - 1 or jN + 1 removes E_j",
        EveryHarmonic = "every-harmonic": "a group tuned to jN removes the rotation at (j + 1) N as well",
    }
}

static META: Meta = Meta {
    id: "s3-rotation-tuning",
    title: "one group at jN removes the rotation at harmonic j",
    source: Source {
        equation: "after Eq. (23)",
        section: "§3.2",
    },
    statement: r"\text{on the full model, with the rotor free to translate, one group tuned to } jN \text{ makes } E_j = 0 \text{, at any speed and for any forces}",
    printed: r"\text{When the absorbers are tuned to the } jN \text{ th order } (n_g = jN)\text{, } E_j \text{ vanishes, and hence the rotor rotational vibration is eliminated at this excitation order. Unlike rotor translation, rotor rotation can be eliminated with a single group of absorbers.}",
    correction: None,
    reference: "the full model's steady rotor rotation |mu| at orders jN and (j + 1) N (exact at exact tuning, the rotor free to translate), each relative to the same rotor with its absorbers locked, driven by the substructure loads of §2 summed directly; the verdict rests on the tuned group's own rows of Eq. (8) (at exact tuning their sum constrains the rotation at the order to zero whatever the rest of the model), and does not test the rest: the model's terms are claims eq08 and eq16",
    candidate: "the sentence: zero at an order kN where a group is tuned to it, nothing where none is",
    mutations: Mutant::LIST,
};

fn orders(case: &TuningCase) -> [f64; 2] {
    let n = f64::from(case.n());
    let j = f64::from(case.j);
    [j * n, (j + 1.0) * n]
}

fn cases() -> BoxedStrategy<TuningCase> {
    arb_tuning_case().boxed()
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    // the round-off of the rotation is relative to the rotor's whole
    // response at the order (at N = 1 the order is a translation order
    // too)
    let arm = case.longest_arm();
    let values = case.measure(&orders(case), |a| a.rotation())?;
    let scale = case
        .measure(&orders(case), |a| a.size_over(Amplitude::E, arm))?
        .into_iter()
        .fold(1.0f64, f64::max);
    Ok(Reference { values, scale })
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let [jn, next] = orders(case);
    let tuned = |o: f64| match form {
        Form::Mutant(Mutant::TranslationOrders) if o == jn => {
            case.tuned_to(o) || case.tuned_to(o - 1.0) || case.tuned_to(o + 1.0)
        }
        Form::Mutant(Mutant::EveryHarmonic) => case.tuned_to(o) || case.tuned_to(jn),
        _ => case.tuned_to(o),
    };
    Ok(Candidate {
        values: [jn, next]
            .iter()
            .map(|&o| tuned(o).then_some(0.0))
            .collect(),
        scale: 1.0,
    })
}

fn tolerance(case: &TuningCase) -> Tolerance {
    Tolerance::roundoff(16 * case.system.dof())
}

fn component(case: &TuningCase, index: usize) -> String {
    let [jn, next] = orders(case);
    match index {
        0 => format!("rotation at order jN = {jn} (E_j), relative to locked absorbers"),
        _ => format!("rotation at order (j + 1) N = {next}, relative to locked absorbers"),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<TuningCase, Mutant> = Numeric {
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
