//! §4: off tuning, the rotor's amplitudes follow the difference of the
//! squared orders.
//!
//! The paper reads off Eqs. (18a)-(18c) and (23) that "the rotor
//! translational and rotational amplitudes of each harmonic are
//! proportional to the differences between the squares of the absorber
//! tuning order and the desired excitation orders" when the absorbers are
//! not tuned properly. Those equations relate the rotor's amplitude to the
//! absorbers' at a fixed absorber amplitude. Eliminating the absorbers from
//! the model's rows at order `k` (undamped, groups of three or more evenly
//! spaced absorbers, so that `sum e^{2 i beta} = 0` within each group)
//! gives the response itself, one law per whirl and one for the rotation,
//! each against the same rotor with the absorbers locked:
//!
//! `W_f / W_f^lock = 1 / (1 - sum_g (N_g m_g / 2) (k + 1)^4 Omega^2 / ((n_g^2 - k^2) Z_f))`,
//! `Z_f = k_r - m_tot (k + 1)^2 Omega^2`, the forward whirl `x + i y`;
//!
//! the backward whirl `x - i y` the same with `k - 1`; and
//!
//! `E / E^lock = 1 / (1 + sum_g N_g m_g rho_g^2 k^2 / ((n_g^2 - k^2) J_tot))`.
//!
//! One group near the order (`n_g^2 - k^2` small against the coupling)
//! leaves `W / W^lock = -(n_g^2 - k^2) 2 Z_f / (N_g m_g (k + 1)^4 Omega^2)`
//! to first order, and `E / E^lock = +(n_g^2 - k^2) J_tot / (N_g m_g
//! rho_g^2 k^2)`: proportional to the difference of the squares,
//! as the paper says, to first order. Far from the order the group's
//! effect fades (the ratio tends to 1, the locked rotor's vibration);
//! between, where `n_g^2 - k^2` equals the coupling term, the rotor meets
//! a resonance of the coupled system.
//!
//! Reference: the forced steady state of the model ([`crate::response`],
//! the absorbers eliminated numerically from the rows of Eq. (8)) over the
//! same solve with the absorbers locked, for random forces at an integer
//! order. Candidate: the three laws from the layout's parameters. Cases:
//! random rotors with one to three groups of three to six absorbers,
//! orders 1.5 to 8 kept a twentieth of `k^2` away from the forced order,
//! speeds from a tenth to five times the bearing critical speed, and cases
//! within a thousandth of a coupled resonance left out (the ratio's
//! conditioning).

use super::common::{TermSlip, groups, law_check_conditioning, slipped_terms, terms};
use crate::claim::*;
use crate::response::{Harmonic, Plant};
use crate::system::System;
use crate::system::strategy::arb_group_layout;
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        OrdersNotSquares = "orders-not-squares": "the difference of the orders, (n_g - k) 2k, for the difference of their squares",
        SameWhirlFactor = "same-whirl-factor": "the forward whirl's factor (k + 1)^4 for the backward whirl too",
        WithoutHalf = "without-half": "the whirl's coupling N_g m_g (k +- 1)^4 Omega^2 without its 1/2",
        RotorInertia = "rotor-inertia": "the rotation law over the rotor's own inertia J_r instead of J_tot",
    }
}

static META: Meta = Meta {
    id: "s4-detuning-amplitude",
    title: "off tuning, the rotor's amplitudes follow the difference of the squared orders",
    source: Source {
        equation: "Eqs. (18), (23)",
        section: "§4",
    },
    statement: r"\frac{W_{f,b}}{W_{f,b}^{lock}} = \Big(1 - \sum_g \frac{N_g m_g (k \pm 1)^4 \Omega^2}{2 (n_g^2 - k^2)(k_r - m_{tot}(k \pm 1)^2\Omega^2)}\Big)^{-1},\ \frac{E}{E^{lock}} = \Big(1 + \sum_g \frac{N_g m_g \rho_g^2 k^2}{(n_g^2 - k^2) J_{tot}}\Big)^{-1} \text{: proportional to } n_g^2 - k^2 \text{ near tuning}",
    printed: r"\text{``the rotor translational and rotational amplitudes of each harmonic are proportional to the differences between the squares of the absorber tuning order and the desired excitation orders } jN \pm 1 \text{ and } jN \text{, if the absorbers are not tuned properly''}",
    correction: None,
    reference: "the model's forced steady state at order k (absorbers eliminated numerically from Eq. (8)) over the same rotor with its absorbers locked: the forward whirl x + iy, the backward whirl x - iy, the rotation",
    candidate: "the three laws in closed form from the layout's parameters",
    mutations: Mutant::LIST,
};

/// A layout of groups forced at one integer order.
#[derive(Clone, Debug, Serialize)]
pub struct DetunedCase {
    /// The layout (groups of three or more, undamped).
    pub system: System,
    /// The forced order `k` and the forces.
    pub order: f64,
    /// `F_x, F_y, T` as `(re, im)`.
    pub forces: [(f64, f64); 3],
}

impl DetunedCase {
    fn harmonic(&self) -> Harmonic {
        let c = |(re, im): (f64, f64)| C64::new(re, im);
        Harmonic {
            order: self.order,
            fx: c(self.forces[0]),
            fy: c(self.forces[1]),
            torque: c(self.forces[2]),
        }
    }
}

fn arb_case() -> impl Strategy<Value = DetunedCase> {
    (
        arb_group_layout(3..=6, 1.5..8.0),
        2u32..=8,
        prop::array::uniform6(-1.0f64..1.0),
    )
        .prop_filter_map(
            "orders away from the forced one and from a coupled resonance",
            |(system, k, f)| {
                let k = f64::from(k);
                if groups(&system)
                    .iter()
                    .any(|g| (g.3 * g.3 - k * k).abs() < 0.05 * k * k)
                {
                    return None;
                }
                // away from a coupled resonance (and from a locked whirl's)
                let t = terms(&system, k);
                if t.iter().any(|g| (1.0 - g.iter().sum::<f64>()).abs() < 1e-3) {
                    return None;
                }
                Some(DetunedCase {
                    system,
                    order: k,
                    forces: [(f[0], f[1]), (f[2], f[3]), (f[4], f[5])],
                })
            },
        )
}

/// `(x + i y, x - i y, mu)` of a response.
fn whirls(q: &[C64; 3]) -> [C64; 3] {
    let i = C64::new(0.0, 1.0);
    [q[0] + i * q[1], q[0] - i * q[1], q[2]]
}

fn flatten(ratios: &[C64; 3]) -> Vec<f64> {
    ratios.iter().flat_map(|r| [r.re, r.im]).collect()
}

fn cases() -> BoxedStrategy<DetunedCase> {
    arb_case().boxed()
}

fn reference(case: &DetunedCase) -> Result<Reference, Undecided> {
    let plant = Plant::of(&case.system)?;
    let h = case.harmonic();
    let free = plant.steady(&h)?;
    let locked = plant.locked(&h)?;
    let (f, l) = (whirls(&free.rotor), whirls(&locked));
    let ratios = [f[0] / l[0], f[1] / l[1], f[2] / l[2]];
    let values = flatten(&ratios);
    let scale = values.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    Ok(Reference { values, scale })
}

fn candidate(case: &DetunedCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let slip = match form {
        Form::Mutant(m) => Some(match m {
            Mutant::OrdersNotSquares => TermSlip::OrdersNotSquares,
            Mutant::SameWhirlFactor => TermSlip::SameWhirlFactor,
            Mutant::WithoutHalf => TermSlip::WithoutHalf,
            Mutant::RotorInertia => TermSlip::RotorInertia,
        }),
        _ => None,
    };
    let t = slipped_terms(&case.system, case.order, slip);
    let law = |g: &Vec<f64>| C64::new(1.0 / (1.0 - g.iter().sum::<f64>()), 0.0);
    let values = flatten(&[law(&t[0]), law(&t[1]), law(&t[2])]);
    let scale = values.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    Ok(Candidate::all(values, scale))
}

fn tolerance(case: &DetunedCase) -> Tolerance {
    // round-off of the solves and of the law, amplified by the
    // cancellations they carry: each law's denominator (its terms over
    // its value), the locked whirl's row k_r - m_tot (k +- 1)^2 Omega^2
    // (its terms over its value), and each group's n_g^2 - k^2
    let factor = law_check_conditioning(&case.system, case.order);
    Tolerance::roundoff(64 * case.system.dof()).scaled(factor)
}

fn component(_case: &DetunedCase, index: usize) -> String {
    let what = ["forward whirl x + iy", "backward whirl x - iy", "rotation"][index / 2];
    format!(
        "{} of the {what} over the locked rotor's",
        ["Re", "Im"][index % 2]
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<DetunedCase, Mutant> = Numeric {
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
