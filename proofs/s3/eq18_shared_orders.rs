//! §3.1, Eq. (18) for `N <= 2`: where the two families of Eq. (17) share
//! an order, when do (18a) and (18b) still follow?
//!
//! For `N = 2` the order `2(j+1) - 1` of the first family (amplitudes
//! `A_{j+1}, C_{j+1}`) is the order `2j + 1` of the second (`B_j, D_j`); for
//! `N = 1` the order `f` is reached by `A_{f+1}` and `B_{f-1}`. At such an
//! order the balance of the absorber's equation over time is one complex
//! equation, `X = 0`, that is two real ones (its `sin` and `cos` parts), in
//! the two braces of (18a) and (18b). They force both braces to vanish, so
//! that Eq. (18) holds, exactly when their determinant is not zero.
//!
//! Exact: with the responses of Eqs. (14)-(15) substituted into Eq. (16)
//! (corrected, claim eq16), the determinant of the real equations in the
//! amplitudes `A_{j'}` and `B_j`, `Im(conj(X_A) X_B)`, computed from the
//! substituted equation alone, must be `-(1/4) Omega^4 (jN)^2 (j'N)^2 sin
//! 2 beta`, worked out by hand from the families' factors and phases. So
//! Eq. (18) follows at a shared order from the equation of every absorber
//! whose pivot angle has `sin 2 beta != 0`, and does not follow from the
//! equation of one at `beta = 0, pi/2, pi, 3 pi/2`, where the balance gives
//! one relation between the two braces (`tests/catalogue.rs` evaluates the
//! determinant on both sides of the condition). Not checked here: for
//! `N = 1` the order 0 (`j = 1` of the first family) is reached by one
//! family only, and its balance reads `Omega^2 sin(beta) {A_1-brace} = 0`,
//! so (18a) at `j = 1` needs `sin beta != 0` there.

use crate::algebra::derivation::{Certificate, Derivation, Operation};
use crate::algebra::{Freq, Poly, Sym, Trig, q};
use crate::claim::exact::{self, Derived, ExactOnly, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{
    balance_determinant, beta, int, omega2, record_translational, response_orders, substituted_with,
};

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        PrintedRelativeSign = "printed-relative-sign": "+(1/4) Omega^4 (jN)^2 (j'N)^2 sin 2 beta: the sign the printed relative sign of Eq. (17) would give",
        Cos2beta = "cos-2beta": "cos 2 beta in place of sin 2 beta: the families would separate except at beta = 45 degrees",
        SameIndex = "same-index": "(jN)^4 in place of (jN)^2 (j'N)^2: the two families' indices confused",
    }
}

static META: Meta = Meta {
    id: "eq18-shared-orders",
    title: "Eq. (18) at the orders both families share (N <= 2)",
    source: Source {
        equation: "Eq. (18)",
        section: "§3.1",
    },
    statement: r"N \le 2,\ f = j'N - 1 = jN + 1: \text{ the balance of Eq. (16) at } f\,\Omega t \text{ has determinant } -\tfrac14\,\Omega^4 (jN)^2 (j'N)^2 \sin 2\beta_g^{(i)} \text{ in } A_{j'}, B_j\text{: (18a), (18b) follow exactly where } \sin 2\beta_g^{(i)} \ne 0",
    printed: r"\text{(not in the paper: Eq. (18) is printed for } i = 1, \dots, N_g,\ g = 1, \dots, p,\ j = 1, 2, \dots \text{ and every } N\text{; this claim states where it holds for } N \le 2\text{)}",
    correction: None,
    reference: "Eq. (16) with Eqs. (14)-(15) substituted (j = 1..4): at each shared order, the complex coefficients X_A, X_B of A_j' and B_j in the balance, and Im(conj(X_A) X_B)",
    candidate: "-(1/4) Omega^4 (jN)^2 (j'N)^2 sin 2 beta, from the factors -Omega^2, +Omega^2 and the phases -beta, +beta of the two families",
    mutations: Mutant::LIST,
};

const HARMONICS: i64 = 4;

/// The shared orders of `N` within the harmonics: `(f, j', j)` with
/// `f = j'N - 1 = jN + 1`.
pub fn shared_orders(n: i64) -> Vec<(i64, i64, i64)> {
    response_orders(n, HARMONICS)
        .into_iter()
        .filter_map(|f| {
            let j_first = (1..=HARMONICS).find(|j| j * n - 1 == f)?;
            let j_second = (1..=HARMONICS).find(|j| j * n + 1 == f)?;
            Some((f, j_first, j_second))
        })
        .collect()
}

/// The determinant of the balance at every shared order of `N`, from the
/// substituted equation alone.
pub fn determinants(n: i64) -> Vec<Trig> {
    let whole = substituted_with(n, HARMONICS);
    shared_orders(n)
        .into_iter()
        .map(|(f, j_first, j_second)| {
            balance_determinant(
                &whole,
                f,
                Sym::indexed("A", j_first),
                Sym::indexed("B", j_second),
            )
        })
        .collect()
}

/// The determinant as stated (or mutated), order by order.
fn stated(n: i64, form: Form<Mutant>) -> Vec<Option<Trig>> {
    shared_orders(n)
        .into_iter()
        .map(|(_, j_first, j_second)| {
            let (a, b) = (j_first * n, j_second * n);
            let squares = if form == Form::Mutant(Mutant::SameIndex) {
                int(b * b * b * b)
            } else {
                int(a * a * b * b)
            };
            let sign = if form == Form::Mutant(Mutant::PrintedRelativeSign) {
                1
            } else {
                -1
            };
            let factor = &(&Poly::rational(q(sign, 4)) * &squares) * &(&omega2() * &omega2());
            let two_beta = Freq::of(beta(), 2);
            let angle = if form == Form::Mutant(Mutant::Cos2beta) {
                Trig::cos(two_beta)
            } else {
                Trig::sin(two_beta)
            };
            Some(angle.scale(&factor))
        })
        .collect()
}

fn check() -> ExactReport {
    let instances: Vec<i64> = vec![1, 2];
    exact::judge(
        &META,
        "Eq. (16) with Eqs. (14)-(15) substituted (j = 1..4), the two real equations of the balance at each order both families reach, their determinant in A_j' and B_j; N = 1, 2",
        &instances,
        |n| format!("N = {n}"),
        |&n, record| {
            let parts = determinants(n);
            let mut derivation = Derivation::new("eq18-shared-orders");
            if record {
                let whole = record_translational(&mut derivation, n, HARMONICS);
                for (&(f, j_first, j_second), d) in shared_orders(n).iter().zip(&parts) {
                    let (u, v) = (Sym::indexed("A", j_first), Sym::indexed("B", j_second));
                    derivation.certified(
                        format!(
                            "order {f} = {j_first} N - 1 = {j_second} N + 1, N = {n}: Im(conj(X_A) X_B) in A_{{{j_first}}}, B_{{{j_second}}}"
                        ),
                        d.latex(),
                        vec![Certificate::Apply {
                            name: format!("determinant of the balance at order {f}"),
                            operation: Operation::new(move |t| balance_determinant(&t[0], f, u, v)),
                            took: vec![whole.clone()],
                            gave: d.clone(),
                        }],
                    );
                }
            }
            Ok(Derived { parts, derivation })
        },
        |&n, form| Ok(stated(n, form)),
        exact::undeclared,
    )
}

/// The catalogue entry.
pub static CLAIM: ExactOnly = ExactOnly::new(&META, check);
