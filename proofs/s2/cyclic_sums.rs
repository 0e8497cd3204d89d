//! §2, the cyclic-sum lemma behind Eqs. (3)-(7).
//!
//! Over the spacing angles `psi_k = 2 pi (k - 1) / N`, the sum of
//! `cos(i psi_k)` is `N` when `N` divides `i` and `0` otherwise, and the sum
//! of `sin(i psi_k)` is always `0`: the `N`-th roots of unity sum to zero
//! unless they are all one. Checked against the direct sum of the `N` terms
//! for integer `i` of any sign (zero and orders next to multiples of `N`
//! included) and `N` up to a million.
//!
//! The printed sentences say three things: the sums of `cos psi_k` and
//! `sin psi_k` vanish (with no condition on `N`); for `i` not a multiple of
//! `N` both sums vanish; the cosine sum is `N` for `i = jN`. The printed
//! form encodes exactly these (at `i = 1` the first statement, which says
//! nothing of `N`; at a multiple of `N` only the cosine, of which alone the
//! sentence speaks). The first fails for `N = 1`, where `psi_1 = 0` and the
//! cosine sum is 1: the general lemma is the corrected form, and the stored
//! counterexample is `N = 1, i = 1`.

use crate::claim::*;
use crate::numeric::direct_cyclic_sums;
use crate::system::strategy::{arb_n_cyclic, arb_order_near_multiple};
use proptest::prelude::*;
use serde::Serialize;

/// A cyclic-sum case.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CyclicCase {
    /// Number of substructures.
    pub n: u64,
    /// The integer multiplier of `psi_k`.
    pub i: i64,
}

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        OffByOne = "off-by-one": "cos sum is N when N divides i + 1 instead of i",
        SinForCos = "sin-for-cos": "the sine sum is N and the cosine sum 0 when N divides i",
        OnlyAtZero = "only-at-zero": "cos sum is N only for i = 0, forgetting the other multiples",
    }
}

static META: Meta = Meta {
    id: "s2-cyclic-sums",
    title: "sums of cos(i psi_k) and sin(i psi_k)",
    source: Source {
        equation: "Eqs. (3), (6)",
        section: "§2",
    },
    statement: r"\sum_{k=1}^N \cos(i\psi_k) = N \text{ if } N \mid i \text{, else } 0;\quad \sum_{k=1}^N \sin(i\psi_k) = 0 \quad (i \in \mathbb{Z})",
    printed: r"$\sum_{k=1}^N \cos\psi_k = \sum_{k=1}^N \sin\psi_k = 0$; for $i$ not an integer multiple of $N$, $\sum_{k=1}^N \cos(i\psi_k) = \sum_{k=1}^N \sin(i\psi_k) = 0$; $\sum_{k=1}^N \cos(i\psi_k) = N$ for $i = jN$",
    correction: Some(Correction {
        latex: r"\sum_{k=1}^N \cos\psi_k = \sum_{k=1}^N \sin\psi_k = 0 \text{ only for } N \ge 2 \text{ (for } N = 1\text{, } \sum_k \cos\psi_k = 1\text{)}; \text{ in general } \sum_{k=1}^N \cos(i\psi_k) = N \text{ if } N \mid i \text{, else } 0,\ \sum_{k=1}^N \sin(i\psi_k) = 0",
        why: "The sums of cos psi_k and sin psi_k vanish only when N does not divide 1, that is for N >= 2: a single substructure has psi_1 = 0 and the cosine sum is 1. This is why the steady P_0 and S_0 survive at N = 1 (claims eq03, eq04, eq05). The other two statements hold for every N.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\sum_k \cos\psi_k - 0 = 1 \text{ for } N = 1 \text{ (the first sentence, } i = 1\text{), and no other difference: every other case and the sine sums as printed}",
    }),
    reference: "direct sum of the N terms, i (k-1) reduced mod N in integers",
    candidate: "the printed sentences at (N, i); corrected: the lemma (N if N | i else 0, 0)",
    mutations: Mutant::LIST,
};

fn cases() -> BoxedStrategy<CyclicCase> {
    arb_n_cyclic()
        .prop_flat_map(|n| (Just(n), arb_order_near_multiple(n)))
        .prop_map(|(n, i)| CyclicCase { n, i })
        .boxed()
}

fn counterexample() -> Option<CyclicCase> {
    Some(CyclicCase { n: 1, i: 1 })
}

fn reference(case: &CyclicCase) -> Result<Reference, Undecided> {
    let (c, s) = direct_cyclic_sums(case.n, case.i);
    Ok(Reference {
        values: vec![c, s],
        scale: case.n as f64,
    })
}

fn candidate(case: &CyclicCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let n = case.n as i64;
    let big = case.n as f64;
    let divides = |m: i64| m.rem_euclid(n) == 0;
    let (c, s) = match form {
        // as printed: the first sentence at i = 1, the second where N
        // does not divide i, the third (the cosine only) where it does
        Form::Printed if case.i == 1 => (Some(0.0), Some(0.0)),
        Form::Printed if divides(case.i) => (Some(big), None),
        Form::Printed => (Some(0.0), Some(0.0)),
        Form::Corrected => (Some(if divides(case.i) { big } else { 0.0 }), Some(0.0)),
        Form::Mutant(Mutant::OffByOne) => {
            (Some(if divides(case.i + 1) { big } else { 0.0 }), Some(0.0))
        }
        Form::Mutant(Mutant::SinForCos) => {
            (Some(0.0), Some(if divides(case.i) { big } else { 0.0 }))
        }
        Form::Mutant(_) => (Some(if case.i == 0 { big } else { 0.0 }), Some(0.0)),
    };
    Ok(Candidate {
        values: vec![c, s],
        scale: big,
    })
}

fn declared(case: &CyclicCase) -> Result<Declared<f64>, Undecided> {
    let first_sentence_at_one = case.n == 1 && case.i == 1;
    Ok(Declared::Difference(vec![
        if first_sentence_at_one { 1.0 } else { 0.0 },
        0.0,
    ]))
}

fn tolerance(case: &CyclicCase) -> Tolerance {
    Tolerance::roundoff(case.n as usize)
}

fn component(case: &CyclicCase, index: usize) -> String {
    let f = if index == 0 { "cos" } else { "sin" };
    format!("sum_k {f}({} psi_k), N = {}", case.i, case.n)
}

/// The catalogue entry.
pub static CLAIM: Numeric<CyclicCase, Mutant> = Numeric {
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
