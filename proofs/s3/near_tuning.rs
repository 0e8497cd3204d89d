//! §3.2, after Eq. (23): "Note that the vibration can be reduced by
//! tuning the absorbers close to order `jN`".
//!
//! Off tuning, one group leaves the rotation at harmonic `j` at `1 / (1 -
//! t)` of the locked rotor's (s4-detuning-amplitude), `t = -c / (n^2 -
//! (jN)^2)` with `c = N_g m_g rho^2 (jN)^2 / J_tot` (its arm `rho` and
//! `J_tot` kept as the group is retuned). Above `jN`, `t < 0` and the
//! rotation is reduced at any detuning; below, `t > 0` and it is reduced
//! only while `t > 2`, that is for `n` above `n_c = sqrt((jN)^2 - c / 2)`:
//! "close" has a width set by the group's inertia, and past it on the low
//! side the rotation is raised above the locked level, through a coupled
//! resonance at `t = 1`.
//!
//! Reference: the full model's steady rotation at `jN` ([`crate::response`])
//! under a harmonic torque, over the locked rotor's, with the group retuned
//! (its arm kept) to a near order `n = jN + u (jN - n_c)` (`u` drawn in
//! `[-0.9, 0.9]`, exact tuning among them), to the orders just inside and
//! just outside the edge (`t = 2.1`, reduced to `1 / 1.1`, and `t = 1.9`,
//! raised to `1 / 0.9`: they pin the edge to five percent in `t`), and to
//! two twins on which the category must come out the other way: between
//! the coupled resonance and the edge (`t = 3/2`) and beyond the resonance
//! (`t = 1/2`), both raised to twice the locked level: 1 where the modulus
//! is below 1, 0 where not. Candidate: the sentence, reduced at the near
//! order and just inside the edge, and not reduced past it. Cases: `N` from 3 to 8, `j` from 1 to 3, one group
//! of two to six absorbers of a thousandth to a tenth of the rotor's mass
//! each, speeds on both sides of the bearing critical speed; layouts where
//! the outer twin would lie below order 0.5 are not drawn. (The law's
//! values are s4-detuning-amplitude's claim.)

use crate::claim::*;
use crate::proofs::s4::common::{arb_one_group_rotor, terms};
use crate::response::{Harmonic, Plant};
use crate::system::System;
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        AnyDetuning = "any-detuning": "any detuning reduces the rotation (the twins below the edge reduced too)",
        FirstOrderEdge = "first-order-edge": "the edge where the near-tuning law -1 / t reaches 1 (t = 1, n^2 = (jN)^2 - c), not t = 2: the twin between the resonance and the edge (t = 3/2) counted as reduced",
        LockedInertia = "locked-inertia": "the law's t over J_r instead of J_tot (the absorbers' locked inertia left out)",
    }
}

static META: Meta = Meta {
    id: "s3-near-tuning",
    title: "tuning close to jN still reduces the rotation",
    source: Source {
        equation: "after Eq. (23)",
        section: "§3.2",
    },
    statement: r"|E_j / E_j^{lock}| = |1/(1 - t)| < 1 \text{ for } n > n_c = \sqrt{(jN)^2 - c/2},\ t = -c/(n^2 - (jN)^2),\ c = N_g m_g \rho^2 (jN)^2 / J_{tot} \text{; below } n_c \text{ the rotation is raised}",
    printed: r"\text{Note that the vibration can be reduced by tuning the absorbers close to order } jN \text{, and such detuning has some advantages when considering the effects of nonlinearity and mistuning among absorbers [15–17].}",
    correction: None,
    reference: "the full model's steady rotation at jN under a harmonic torque over the locked rotor's, with the group retuned (its arm kept) to a near order jN + u (jN - n_c), |u| <= 0.9, to the orders just inside and outside the edge (t = 2.1, 1.9), and, as twins, to the orders where t is 3/2 (between the coupled resonance and the edge) and 1/2 (beyond the resonance): 1 where the modulus is below 1, 0 where not",
    candidate: "the sentence: reduced at the near order and just inside the edge (1); not reduced past it (0)",
    mutations: Mutant::LIST,
};

/// A rotor with one group, and where to retune it.
#[derive(Clone, Debug, Serialize)]
pub struct NearCase {
    /// The rotor with its group tuned to `jN` exactly (undamped).
    pub system: System,
    /// `jN`.
    pub jn: u32,
    /// Where the near order lies: `jN + u (jN - n_c)`.
    pub u: f64,
}

impl NearCase {
    /// `c = N_g m_g rho^2 (jN)^2 / J` (with `J_tot`, or `J_r` under
    /// `locked-inertia`), from the law's rotation term at `jN`.
    fn c(&self, form: Form<Mutant>) -> f64 {
        let jn = f64::from(self.jn);
        let terms_at = |n: f64| {
            let mut s = self.system.clone();
            for a in &mut s.absorbers {
                a.retune_keeping_arm(n);
            }
            terms(&s, jn)[2].iter().sum::<f64>() * (jn * jn - n * n)
        };
        let c = terms_at(0.5 * jn);
        if form == Form::Mutant(Mutant::LockedInertia) {
            c * self.system.total_inertia() / self.system.rotor.inertia
        } else {
            c
        }
    }

    /// The order below `jN` where the law's `t` (the true one) is `t`, or
    /// `None` where `c / t >= (jN)^2`.
    fn at_t(&self, t: f64) -> Option<f64> {
        let jn = f64::from(self.jn);
        let n2 = jn * jn - self.c(Form::Printed) / t;
        (n2 > 0.0).then(|| n2.sqrt())
    }

    /// The near order, the orders just inside and just outside the edge
    /// (`t = 2.1` and `t = 1.9`), and the two twins' (`t = 3/2` and `t =
    /// 1/2`).
    pub fn orders(&self) -> Option<[f64; 5]> {
        let jn = f64::from(self.jn);
        let edge = self.at_t(2.0)?;
        Some([
            jn + self.u * (jn - edge),
            self.at_t(2.1)?,
            self.at_t(1.9)?,
            self.at_t(1.5)?,
            self.at_t(0.5)?,
        ])
    }

    /// The law's coupling term `t` at order `n`, under a form.
    fn t(&self, n: f64, form: Form<Mutant>) -> f64 {
        let jn = f64::from(self.jn);
        -self.c(form) / (n * n - jn * jn)
    }

    /// The model's rotation at `jN` over the locked rotor's, with the group
    /// at order `n`.
    fn ratio(&self, n: f64) -> Result<f64, Undecided> {
        let mut s = self.system.clone();
        for a in &mut s.absorbers {
            a.retune_keeping_arm(n);
        }
        let plant = Plant::of(&s)?;
        let zero = C64::new(0.0, 0.0);
        let h = Harmonic {
            order: f64::from(self.jn),
            fx: zero,
            fy: zero,
            torque: C64::new(1.0, 0.3),
        };
        let free = plant.steady(&h)?;
        let locked = plant.locked(&h)?;
        Ok((free.rotor[2] / locked[2]).norm())
    }
}

fn arb_case() -> impl Strategy<Value = NearCase> {
    (
        (3u32..=8, 1u32..=3),
        -0.9f64..0.9,
        arb_one_group_rotor(2..=6, -1.0..0.7),
    )
        .prop_filter_map("twins below jN above order 0.5", |((n, j), u, drawn)| {
            let jn = n * j;
            let case = NearCase {
                system: drawn.at(f64::from(jn))?,
                jn,
                u,
            };
            let [.., outer] = case.orders()?;
            (outer >= 0.5).then_some(case)
        })
}

fn cases() -> BoxedStrategy<NearCase> {
    arb_case().boxed()
}

fn reference(case: &NearCase) -> Result<Reference, Undecided> {
    let orders = case
        .orders()
        .ok_or_else(|| Undecided("no twin below jN".into()))?;
    let mut flags = [0usize; 5];
    for (flag, n) in flags.iter_mut().zip(orders) {
        *flag = usize::from(case.ratio(n)? < 1.0);
    }
    Ok(Reference::counts(&flags))
}

fn candidate(case: &NearCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let orders = case
        .orders()
        .ok_or_else(|| Undecided("no twin below jN".into()))?;
    let reduced = |t: f64| match form {
        // the sentence: reduced close to jN; the twins, past the edge,
        // are the category that must come out the other way
        Form::Printed => None,
        Form::Mutant(Mutant::AnyDetuning) => Some(true),
        Form::Mutant(Mutant::FirstOrderEdge) => Some(!(0.0..=1.0).contains(&t)),
        _ => Some(!(0.0..=2.0).contains(&t)),
    };
    let mut flags: Vec<Option<usize>> = orders
        .iter()
        .map(|&n| reduced(case.t(n, form)).map(usize::from))
        .collect();
    if form == Form::Printed {
        flags = vec![Some(1), Some(1), Some(0), Some(0), Some(0)];
    }
    Ok(Candidate::counts(&flags))
}

fn tolerance(_case: &NearCase) -> Tolerance {
    Tolerance::exact()
}

fn component(case: &NearCase, index: usize) -> String {
    let orders = case.orders().unwrap_or([f64::NAN; 5]);
    let what = [
        "the near order",
        "just inside the edge, t = 2.1,",
        "just outside the edge, t = 1.9,",
        "the twin at t = 3/2",
        "the twin at t = 1/2",
    ];
    format!(
        "rotation at jN reduced (1) or not (0), the group at {} {:.6}",
        what.get(index).copied().unwrap_or("?"),
        orders.get(index).copied().unwrap_or(f64::NAN)
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<NearCase, Mutant> = Numeric {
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
