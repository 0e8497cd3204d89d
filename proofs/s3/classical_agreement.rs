//! §3.2, after Eq. (23): "Taylor \[8\], Den Hartog \[9\], and Thomson \[10\]
//! derived Eq. (23) ... All of these works used a purely rotational degree
//! of freedom model. The current derivation shows that Eq. (23) still holds
//! for the more general model with rotor translation. The reason is the
//! separation of modes into the three categories of translational,
//! rotational, and absorber modes. Only rotational modes affect rotor
//! rotation, and those modes are unchanged whether rotor translation is
//! admitted or neglected."
//!
//!
//! s3-classical-agreement: the rotation of the full model's steady response
//! ([`crate::response`]), the rotor free to translate, under a random force
//! `F_x, F_y` and torque `T` at order `k`, as `mu (-k^2 Omega^2 J_tot) / T`,
//! against the classical model's `J_tot / (J_r + sum_g N_g I_g(k))`
//! ([`super::classical`]). Cases: balanced layouts of one to three groups
//! of two to six identical evenly spaced absorbers whose modes the solver
//! resolves, forced at a random order or at a group's own, away from a
//! rotational resonance.

use super::classical::{Mutant, groups, inertia};
use crate::claim::*;
use crate::modal::strategy::arb_resolved_system;
use crate::response::{Harmonic, Plant};
use crate::system::System;
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

static META: Meta = Meta {
    id: "s3-classical-agreement",
    title: "the rotation is the purely rotational model's, with the rotor free to translate",
    source: Source {
        equation: "Eq. (23)",
        section: "§3.2",
    },
    statement: r"\text{with the rotor free to translate, } \mu = -T / \big(k^2\Omega^2 (J_r + \textstyle\sum_g N_g I_g(k))\big),\ I_g(k) = m_g (l_g + r_g)^2 \frac{n_g^2}{n_g^2 - k^2}",
    printed: r"\text{Taylor [8], Den Hartog [9], and Thomson [10] derived Eq. (23) and Newland [15] derived a nonlinear version of it. All of these works used a purely rotational degree of freedom model. The current derivation shows that Eq. (23) still holds for the more general model with rotor translation. The reason is the separation of modes into the three categories of translational, rotational, and absorber modes. Only rotational modes affect rotor rotation, and those modes are unchanged whether rotor translation is admitted or neglected.}",
    correction: None,
    reference: "the full model with the rotor free to translate: its steady rotation under a random force and torque at order k, as mu (-k^2 Omega^2 J_tot) / T",
    candidate: "the purely rotational model with Den Hartog's effective inertias: J_tot / (J_r + sum_g N_g I_g(k))",
    mutations: Mutant::LIST,
};

/// A layout forced at one order.
#[derive(Clone, Debug, Serialize)]
pub struct ForcedLayout {
    /// The layout (identical evenly spaced groups, undamped).
    pub system: System,
    /// The forced order `k`.
    pub order: f64,
    /// `F_x, F_y, T` as `(re, im)`.
    pub forces: [(f64, f64); 3],
}

fn arb_case() -> impl Strategy<Value = ForcedLayout> {
    (
        arb_resolved_system(),
        prop_oneof![1 => Just(None), 3 => (1.5f64..8.0).prop_map(Some)],
        0usize..3,
        prop::array::uniform6(-1.0f64..1.0),
    )
        .prop_filter_map(
            "a torque, away from a rotational resonance",
            |(system, order, tuned, f)| {
                let orders: Vec<f64> = groups(&system, Form::Printed).iter().map(|g| g.3).collect();
                let order = order.unwrap_or(orders[tuned % orders.len()]);
                if (f[4] * f[4] + f[5] * f[5]).sqrt() < 0.1 {
                    return None;
                }
                if let Some((sum, size)) = inertia(&system, order, Form::Printed)
                    && sum.abs() < 1e-3 * size
                {
                    return None;
                }
                Some(ForcedLayout {
                    system,
                    order,
                    forces: [(f[0], f[1]), (f[2], f[3]), (f[4], f[5])],
                })
            },
        )
}

/// The full model's steady rotation as `mu (-k^2 Omega^2 J_tot) / T`, and
/// the leak factor `sum_i m_i rho_i |x, y| k^2 Omega^2 / |T|`: the
/// rotation's share, on the same scale, of the translation's terms in the
/// mu row, which cancel over each group only to round-off.
fn forced(case: &ForcedLayout) -> Result<(C64, f64), Undecided> {
    let plant = Plant::of(&case.system)?;
    let c = |(re, im): (f64, f64)| C64::new(re, im);
    let h = Harmonic {
        order: case.order,
        fx: c(case.forces[0]),
        fy: c(case.forces[1]),
        torque: c(case.forces[2]),
    };
    let steady = plant.steady(&h)?;
    let s = &case.system;
    let w2 = (case.order * s.rotor.speed).powi(2);
    let mu = steady.rotor[2] * (-w2 * s.total_inertia()) / h.torque;
    let arms: f64 = s.absorbers.iter().map(|a| a.mass * a.arm()).sum();
    let leak = arms * steady.translation() * w2 / h.torque.norm();
    Ok((mu, leak))
}

fn cases() -> BoxedStrategy<ForcedLayout> {
    arb_case().boxed()
}

fn reference(case: &ForcedLayout) -> Result<Reference, Undecided> {
    let (mu, _) = forced(case)?;
    Ok(Reference {
        values: vec![mu.re, mu.im],
        scale: 1.0f64.max(mu.norm()),
    })
}

fn candidate(case: &ForcedLayout, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let ratio = inertia(&case.system, case.order, form)
        .map_or(0.0, |(sum, _)| case.system.total_inertia() / sum);
    Ok(Candidate::all(vec![ratio, 0.0], 1.0f64.max(ratio.abs())))
}

fn tolerance(case: &ForcedLayout) -> Tolerance {
    // round-off of the solve, amplified by the cancellations of the
    // classical inertia (its terms over its value) and of each group's
    // n_g^2 - k^2, and by the translation: the mu row's coupling to x
    // and y cancels over each group only to round-off, which leaks
    // sum_i m_i rho_i |x, y| k^2 Omega^2 / |T| (on the values' scale)
    let k = case.order;
    let inertia =
        inertia(&case.system, k, Form::Printed).map_or(1.0, |(sum, size)| size / sum.abs());
    let gaps = groups(&case.system, Form::Printed)
        .iter()
        .filter(|g| g.3 != k)
        .map(|g| (g.3 * g.3 + k * k) / (g.3 * g.3 - k * k).abs())
        .fold(1.0f64, f64::max);
    let leak = forced(case).map_or(1.0, |(_, leak)| 1.0 + leak);
    Tolerance::roundoff(16 * case.system.dof()).scaled(inertia * gaps * leak)
}

fn component(_case: &ForcedLayout, index: usize) -> String {
    match index {
        0 => "Re of mu (-k^2 Omega^2 J_tot) / T, the rotation over the locked rotor's".into(),
        _ => "Im of mu (-k^2 Omega^2 J_tot) / T".into(),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<ForcedLayout, Mutant> = Numeric {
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
