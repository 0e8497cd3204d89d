//! Eqs. (14), (15), (18a), (18b) and (23) read off the forced model: the
//! amplitudes the paper's argument names, `A_j`, `B_j`, `C_{g,j}^{(i)}`,
//! `D_{g,j}^{(i)}`, `E_j`, `H_{g,j}`, extracted from the full model's steady
//! response to the substructure loads, and the printed relations between
//! them checked off tuning too (at exact tuning they read `0 = 0 x
//! something`).
//!
//! With `theta = n Omega t` and `q(t) = Re(q e^{i theta})` at order `n`:
//! The paper's amplitudes are real; a forcing phase `phi` common to one
//! order turns each into `|A| e^{i phi}`, and the relations hold for these
//! complex amplitudes (the phase cancels). Eq. (14) at `jN - 1`, `x = |A|
//! cos(theta + phi)`, `y = |A| sin(theta + phi)`, gives `A = (x + i y) / 2`
//! and `x - i y = 0`, `mu = 0`; at `jN + 1`, `x = |B| cos`, `y = -|B| sin`,
//! gives `B = (x - i y) / 2` and `x + i y = 0`. Eq. (15), `s_i = |C|
//! sin(theta + phi - beta_i)`, gives `C_i = i s_i e^{i beta_i}`, and at
//! order `jN + 1` it gives `D_i = i s_i e^{-i beta_i}`. Eq. (21) at `jN`:
//! `mu = |E| sin`, `s = |H| sin`, so `E = i mu`, `H = i s_i`.
//!
//! Reference: the left-hand sides (`A_j`, `B_j`, `E_j`, and the whirl and
//! rotation Eq. (14) says are absent) from the rotor's amplitudes.
//! Candidate: the printed right-hand sides from each absorber's amplitude.
//! All relative to the locked rotor's amplitude at the order. A pair of
//! absorbers anywhere in the layout makes the translation elliptical (claim
//! s3-mode-shapes), so the second whirl is not zero and Eq. (18) does not
//! hold for the pair's neighbours either; at `N <= 2` the orders of two
//! harmonics meet (`jN + 1 = (j + 1) N - 1`), each absorber's two terms of
//! Eq. (17) are one frequency, and the orthogonality that splits it into
//! (18a) and (18b) is lost; each fails except at an order where a tuned
//! group of three or more holds the rotor still. At `N = 1` every order is
//! a rotation order and a translation order, and Eq. (23) fails too (the
//! rotation also reaches `jN -+ 1`). Limits of validity, declared by their
//! failure set; Eq. (23) holds with pairs, and at `N = 2`.

use crate::claim::*;
use crate::response::strategy::{Role, TuningCase, arb_tuning_case};
use num_complex::Complex64 as C64;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        PhaseTurned = "phase-turned": "Eq. (15) with the phases turned: C_i from sin(theta + beta_i), D_i from sin(theta - beta_i)",
        PlainDenominator = "plain-denominator": "Eq. (23) without the arm: E_j = (n_g^2 - (jN)^2) / (jN)^2 H_{g,j}",
        Sign18b = "sign-18b": "(18b) with the sign of (18a): B_j = +(n_g^2 - (jN+1)^2) / (jN)^2 D",
        Sign18a = "sign-18a": "(18a) with the sign of (18b): A_j = -(n_g^2 - (jN-1)^2) / (jN)^2 C",
    }
}

static META: Meta = Meta {
    id: "s3-amplitudes-on-model",
    title: "Eqs. (14), (15), (18), (23) on the forced model",
    source: Source {
        equation: "(14), (15), (18), (23)",
        section: "§3",
    },
    statement: r"\text{the forced model's amplitudes at } jN \mp 1 \text{ and } jN \text{ have the forms of Eqs. (14), (15), (21) and satisfy (18a), (18b), (23) for every absorber, tuned or not}",
    printed: r"x(t) = \sum_{j=1}^{\infty} \{A_j \cos[(jN-1)\Omega t] + B_j \cos[(jN+1)\Omega t]\}, \quad y(t) = \sum_{j=1}^{\infty} \{A_j \sin[(jN-1)\Omega t] - B_j \sin[(jN+1)\Omega t]\}, \quad \hat{s}_g^{(i)}(t) = \sum_{j=1}^{\infty} \left\{ C_{g,j}^{(i)} \sin[(jN-1)\Omega t - \beta_g^{(i)}] + D_{g,j}^{(i)} \sin[(jN+1)\Omega t + \beta_g^{(i)}] \right\}, \quad A_j = \frac{n_g^2 - (jN-1)^2}{(jN)^2} C_{g,j}^{(i)}, \quad B_j = -\frac{n_g^2 - (jN+1)^2}{(jN)^2} D_{g,j}^{(i)}, \quad E_j = \frac{n_g^2 - (jN)^2}{(l_g + r_g) (jN)^2} H_{g,j}",
    correction: Some(Correction {
        latex: r"\text{the same at an order } jN \mp 1 \text{ where } N \ge 3 \text{ and every group has } N_g \ge 3 \text{ absorbers, or a group of three or more tuned to it holds the rotor still; (23) and } \mu = 0 \text{ at } jN \mp 1 \text{ where } N \ge 2",
        why: "Eq. (14) takes the translation at jN - 1 and jN + 1 to be circular whirls of one harmonic each, which needs every group to be isotropic (three or more evenly spaced absorbers) and the orders of the harmonics apart (N >= 3). A pair pushes along its line: the translation at the order is elliptical, the other whirl is not zero, and the absorber row is no longer Eq. (17)'s, so (18a) or (18b) fails for every absorber. At N <= 2, jN + 1 = (j + 1) N - 1: an absorber's terms sin[(jN+1) Omega t + beta] and sin[((j+1)N-1) Omega t - beta] are one frequency, the integration that splits Eq. (17) into (18a) and (18b) no longer separates them, and the other whirl at the order is the other harmonic's. Either holds only where a group of three or more tuned to the order holds the rotor still (not at order 1, where no row holds the backward whirl). A pair's net torque comes only from the rotation, and Eq. (23) holds; at N = 1 every order carries translation and rotation, so (23) fails there.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed (14), (18a), (18b) fail exactly at an order } jN \mp 1 \text{ of a layout with a pair, or at } N \le 2\text{, and (23) and } \mu = 0 \text{ at } N = 1\text{, unless a group of three or more tuned to the order holds the rotor still}",
    }),
    reference: "from the full model's steady response to the substructure loads (exact at exact tuning): A_j = (x + i y)/2 at jN - 1, B_j = (x - i y)/2 at jN + 1, E_j = i mu at jN, and the other whirl and mu at jN -+ 1, each relative to the locked rotor's amplitude at its order",
    candidate: "the printed right-hand sides of (18a), (18b), (23) with C_i = i s_i e^{i beta_i} and D_i = i s_i e^{-i beta_i} (Eq. (15)), H = i s_i (Eq. (21)), from each absorber's own amplitude; zero for the whirl and the rotation Eq. (14) leaves out (corrected: nothing where the failure set says the printed forms are out of reach)",
    mutations: Mutant::LIST,
};

/// The amplitudes of one case, relative to the locked rotor at each order.
struct Read {
    /// `A_j`, `B_j`, `E_j`.
    left: [C64; 3],
    /// The whirl absent at `jN - 1`, the one absent at `jN + 1`, `mu` at
    /// both.
    absent: [C64; 4],
    /// Per absorber: `(n_g^2, l + r, beta, s at jN - 1, s at jN + 1, s at
    /// jN)`, the amplitudes relative as above.
    absorbers: Vec<(f64, f64, f64, [C64; 3])>,
    jn: f64,
}

fn read(case: &TuningCase) -> Result<Read, Undecided> {
    let loads = case.loads()?;
    let jn = case.j * case.n();
    let mut at = Vec::new();
    for order in [jn - 1, jn + 1, jn] {
        let a = case.at(&loads, order as usize)?;
        let locked = a.locked;
        let size = if order == jn {
            locked[2].norm()
        } else {
            crate::response::translation(&locked)
        };
        if size == 0.0 {
            return Err(Undecided(format!("no forcing at order {order}")));
        }
        at.push((a.steady, size));
    }
    let rel = |k: usize, v: C64| v / at[k].1;
    let (minus, plus, rot) = (&at[0].0, &at[1].0, &at[2].0);
    let absorbers = case
        .system
        .absorbers
        .iter()
        .enumerate()
        .map(|(i, a)| {
            (
                a.pivot_radius / a.path_radius,
                a.arm(),
                a.angle,
                [
                    rel(0, minus.absorbers[i]),
                    rel(1, plus.absorbers[i]),
                    rel(2, rot.absorbers[i]),
                ],
            )
        })
        .collect();
    Ok(Read {
        left: [
            rel(0, minus.forward()),
            rel(1, plus.backward().conj()),
            rel(2, C64::i() * rot.rotor[2]),
        ],
        absent: [
            rel(0, minus.backward()),
            rel(1, plus.forward()),
            rel(0, minus.rotor[2]),
            rel(1, plus.rotor[2]),
        ],
        absorbers,
        jn: f64::from(jn),
    })
}

fn parts(values: &[C64]) -> Vec<f64> {
    values.iter().flat_map(|v| [v.re, v.im]).collect()
}

/// Whether a tuned group holds the rotor still at `order` (`x = y = mu =
/// 0`): three or more absorbers, at an order other than 1 (where no row
/// holds the backward whirl).
fn still(case: &TuningCase, order: f64) -> bool {
    order != 1.0 && case.isotropic_at(order)
}

/// Where the printed forms fail, each `true` unless a tuned group holds the
/// rotor still at the order: `[(18a) and the backward whirl at jN - 1,
/// (18b) and the forward whirl at jN + 1, (23), mu at jN - 1, mu at jN +
/// 1]`. The translation at `jN -+ 1` is elliptical with a pair in the
/// layout, and is two harmonics' at `N <= 2` (`jN + 1 = (j + 1) N - 1`),
/// whose absorber terms `sin[(jN + 1) Omega t + beta]` and `sin[((j + 1) N -
/// 1) Omega t - beta]` are then one frequency, so the orthogonality that
/// splits Eq. (17) into (18a) and (18b) is lost. At `N = 1` every order is
/// a rotation order and a translation order: (23) fails, and the rotation
/// reaches `jN -+ 1`.
fn failing(case: &TuningCase) -> [bool; 5] {
    let jn = f64::from(case.j * case.n());
    let pair = case.system.groups().iter().any(|g| g.len() == 2);
    let (n1, n2) = (case.n() == 1, case.n() <= 2);
    let whirl = |o: f64| (pair || n2) && !still(case, o);
    let mu = |o: f64| n1 && !still(case, o);
    [
        whirl(jn - 1.0),
        whirl(jn + 1.0),
        mu(jn),
        mu(jn - 1.0),
        mu(jn + 1.0),
    ]
}

fn cases() -> BoxedStrategy<TuningCase> {
    arb_tuning_case().boxed()
}

fn counterexample() -> Option<TuningCase> {
    // a pair beside a group of four, neither tuned to harmonic 1
    TuningCase::example(4, 1, &[(Role::Other, 4), (Role::Unity, 2)])
}

fn reference(case: &TuningCase) -> Result<Reference, Undecided> {
    let r = read(case)?;
    let mut values = Vec::new();
    for _ in &r.absorbers {
        values.extend(parts(&r.left));
    }
    values.extend(parts(&r.absent));
    let scale = 1.0 + r.left.iter().map(|v| v.norm()).sum::<f64>();
    Ok(Reference { values, scale })
}

fn candidate(case: &TuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let r = read(case)?;
    // the corrected form says nothing where the printed one is out of
    // its reach
    let [
        silent_minus,
        silent_plus,
        silent_rot,
        silent_mu_minus,
        silent_mu_plus,
    ] = if form == Form::Corrected {
        failing(case)
    } else {
        [false; 5]
    };
    let jn = r.jn;
    let i = C64::i();
    let mut values = Vec::new();
    let mut scale = 1.0;
    for &(n2, arm, beta, [s_minus, s_plus, s_rot]) in &r.absorbers {
        let turned = form == Form::Mutant(Mutant::PhaseTurned);
        let e = C64::from_polar(1.0, if turned { -beta } else { beta });
        let c = i * s_minus * e;
        let d = i * s_plus * e.conj();
        let h = i * s_rot;
        let sign_a = if form == Form::Mutant(Mutant::Sign18a) {
            -1.0
        } else {
            1.0
        };
        let a = c * (sign_a * (n2 - (jn - 1.0).powi(2)) / (jn * jn));
        let sign_b = if form == Form::Mutant(Mutant::Sign18b) {
            1.0
        } else {
            -1.0
        };
        let b = d * (sign_b * (n2 - (jn + 1.0).powi(2)) / (jn * jn));
        let arm = if form == Form::Mutant(Mutant::PlainDenominator) {
            1.0
        } else {
            arm
        };
        let e_j = h * ((n2 - jn * jn) / (arm * jn * jn));
        // the terms' magnitudes: the factors n_g^2 - n^2 cancel at and
        // near tuning, where the absorber amplitudes can be large
        let jn2 = jn * jn;
        scale += c.norm() * (n2 + (jn - 1.0).powi(2)) / jn2
            + d.norm() * (n2 + (jn + 1.0).powi(2)) / jn2
            + h.norm() * (n2 + jn2) / (arm * jn2);
        let [a, b, e_j] = [(a, silent_minus), (b, silent_plus), (e_j, silent_rot)]
            .map(|(v, silent)| (!silent).then_some(v));
        for v in [a, b, e_j] {
            values.extend([v.map(|v| v.re), v.map(|v| v.im)]);
        }
    }
    for silent in [silent_minus, silent_plus, silent_mu_minus, silent_mu_plus] {
        values.extend([(!silent).then_some(0.0); 2]);
    }
    Ok(Candidate { values, scale })
}

fn declared(case: &TuningCase) -> Result<Declared<f64>, Undecided> {
    Ok(Declared::Fails(failing(case).iter().any(|&f| f)))
}

fn tolerance(case: &TuningCase) -> Tolerance {
    Tolerance::roundoff(64 * case.system.dof())
}

fn component(case: &TuningCase, index: usize) -> String {
    let na = case.system.absorbers.len();
    let part = ["Re", "Im"][index % 2];
    if index < 6 * na {
        let (absorber, which) = (index / 6, (index % 6) / 2);
        format!(
            "{part} {} from absorber s{} (relative to the locked rotor)",
            ["A_j (18a)", "B_j (18b)", "E_j (23)"][which],
            absorber + 1
        )
    } else {
        let k = (index - 6 * na) / 2;
        format!(
            "{part} {} (zero by Eq. (14))",
            [
                "backward whirl at jN - 1",
                "forward whirl at jN + 1",
                "mu at jN - 1",
                "mu at jN + 1"
            ][k]
        )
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
