//! §3.2, after Eq. (23): "Taylor \[8\], Den Hartog \[9\], and Thomson \[10\]
//! derived Eq. (23) ... All of these works used a purely rotational degree
//! of freedom model. The current derivation shows that Eq. (23) still holds
//! for the more general model with rotor translation. The reason is the
//! separation of modes into the three categories of translational,
//! rotational, and absorber modes. Only rotational modes affect rotor
//! rotation, and those modes are unchanged whether rotor translation is
//! admitted or neglected."
//!
//! The purely rotational model is the classical one: a rotor of inertia
//! `J_r` with no torsional stiffness carrying pendulums of mass `m_g` on
//! circles of radius `r_g` about pivots at radius `l_g`. At a frequency
//! `w = k Omega` each pendulum acts on the rotor as the effective inertia
//! `I_g(k) = m_g (l_g + r_g)^2 n_g^2 / (n_g^2 - k^2)`, `n_g^2 = l_g / r_g`
//! (Den Hartog's form), so a torque `T` at order `k` turns the rotor by
//! `mu = -T / (k^2 Omega^2 (J_r + sum_g N_g I_g(k)))` (zero where a group is
//! tuned to `k`), and the rotational modes are the roots of
//! `J_r + sum_g N_g I_g(nu) = 0` in the order `nu = w / Omega`: one between
//! each two neighbouring group orders and one above the highest, `p` in
//! all, `d` for groups at `d` distinct orders (groups at one order share
//! a pole: their combination that cancels the torque is an absorber mode,
//! x-mode-counts).
//!
//! Two claims. `s3-classical-agreement`: the rotation of the full model's
//! steady response ([`crate::response`]), the rotor free to translate,
//! under a random force `F_x, F_y` and torque `T` at order `k`, as
//! `mu (-k^2 Omega^2 J_tot) / T`, against the classical model's
//! `J_tot / (J_r + sum_g N_g I_g(k))`. Cases: balanced layouts of one to
//! three groups of two to six identical evenly spaced absorbers whose modes
//! the solver resolves, forced at a random order or at a group's own, away
//! from a rotational resonance. `s3-classical-modes`: the number and orders
//! of the full model's rotational modes ([`crate::modal`], classified from
//! the modes of Eq. (11)) against the classical frequency equation's roots
//! (bisection between the poles), on the same layouts but those with a
//! rotational mode in a cluster with another mode (its order is not its
//! own there), which are not drawn. Both share the controls: the effective inertias
//! added to `J_tot`, orders for their squares, the pivot radius for the
//! arm.

use crate::claim::*;
use crate::modal::classify::Kind;
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self};
use crate::response::{Harmonic, Plant};
use crate::system::System;
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The controls both claims share: slips of the classical model.
    pub enum Mutant {
        LockedInertiaTwice = "locked-inertia-twice": "the absorbers' effective inertias added to J_tot (their locked inertia counted twice) instead of to J_r",
        OrdersNotSquares = "orders-not-squares": "the effective inertia with n_g / (n_g - k) for n_g^2 / (n_g^2 - k^2)",
        PivotArm = "pivot-arm": "the effective inertia with the pivot radius l_g for the arm l_g + r_g",
    }
}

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

static MODES_META: Meta = Meta {
    id: "s3-classical-modes",
    title: "the rotational modes are the purely rotational model's",
    source: Source {
        equation: "after Eq. (23)",
        section: "§3.2",
    },
    statement: r"\text{the full model's rotational modes, with the rotor free to translate, are the } d \text{ roots of } J_r + \textstyle\sum_g N_g I_g(\nu) = 0,\ I_g(\nu) = m_g (l_g + r_g)^2 \frac{n_g^2}{n_g^2 - \nu^2} \text{ over the groups at } d \text{ distinct orders}",
    printed: r"\text{Taylor [8], Den Hartog [9], and Thomson [10] derived Eq. (23) and Newland [15] derived a nonlinear version of it. All of these works used a purely rotational degree of freedom model. The current derivation shows that Eq. (23) still holds for the more general model with rotor translation. The reason is the separation of modes into the three categories of translational, rotational, and absorber modes. Only rotational modes affect rotor rotation, and those modes are unchanged whether rotor translation is admitted or neglected.}",
    correction: None,
    reference: "the full model with the rotor free to translate: the number of its rotational modes (Im lambda > 0) and their orders |lambda| / Omega, from the modes of Eq. (11), classified",
    candidate: "the purely rotational model with Den Hartog's effective inertias: one mode per distinct group order (groups at one order share a pole), at the roots of J_r + sum_g N_g I_g(nu) = 0",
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

/// The groups' `(N_g, m_g, arm, n_g)` under a form (the arm is `l_g + r_g`,
/// or `l_g` for the pivot-arm control).
fn groups(system: &System, form: Form<Mutant>) -> Vec<(f64, f64, f64, f64)> {
    system
        .groups()
        .iter()
        .map(|members| {
            let a = &system.absorbers[members[0]];
            let arm = match form {
                Form::Mutant(Mutant::PivotArm) => a.pivot_radius,
                _ => a.arm(),
            };
            (members.len() as f64, a.mass, arm, a.order())
        })
        .collect()
}

/// The classical model's inertia at order `nu`, `J + sum_g N_g I_g(nu)`,
/// with its terms' magnitude; `None` where a group is tuned to `nu`
/// (infinite effective inertia).
fn inertia(system: &System, nu: f64, form: Form<Mutant>) -> Option<(f64, f64)> {
    let base = match form {
        Form::Mutant(Mutant::LockedInertiaTwice) => system.total_inertia(),
        _ => system.rotor.inertia,
    };
    let (mut sum, mut size) = (base, base.abs());
    for (count, m, arm, n) in groups(system, form) {
        let (num, gap) = match form {
            Form::Mutant(Mutant::OrdersNotSquares) => (n, n - nu),
            _ => (n * n, n * n - nu * nu),
        };
        if gap == 0.0 {
            return None;
        }
        let term = count * m * arm * arm * num / gap;
        sum += term;
        size += term.abs();
    }
    Some((sum, size))
}

/// The roots of the classical frequency equation `inertia(nu) = 0` in
/// `nu > 0`: one between each two neighbouring distinct group orders and
/// one above the highest, by bisection on `nu^2`.
fn classical_orders(system: &System, form: Form<Mutant>) -> Vec<f64> {
    let mut poles: Vec<f64> = groups(system, form).iter().map(|g| g.3).collect();
    poles.sort_by(f64::total_cmp);
    // groups at one order share a pole (their orders differ by round-off)
    poles.dedup_by(|a, b| crate::system::layout::same_order(*a, *b));
    let f = |nu2: f64| inertia(system, nu2.sqrt(), form).map_or(f64::NAN, |(s, _)| s);
    let top = poles.last().copied().unwrap_or(1.0);
    let mut brackets: Vec<(f64, f64)> = poles
        .windows(2)
        .map(|w| (w[0] * w[0], w[1] * w[1]))
        .collect();
    // above the highest pole the inertia rises from -infinity to J_r > 0
    let mut hi = 4.0 * top * top;
    while f(hi) < 0.0 && hi.is_finite() {
        hi *= 4.0;
    }
    brackets.push((top * top, hi));
    brackets
        .into_iter()
        .map(|(a, b)| {
            // just above a pole the inertia is -infinity, just below the
            // next +infinity (or J_r > 0 above the highest)
            let (mut lo, mut hi) = (a, b);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if f(mid) < 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            (0.5 * (lo + hi)).sqrt()
        })
        .collect()
}

/// The full model's rotational mode orders (`Im lambda > 0`, sorted) and
/// the largest separation among their clusters, or `None` when one shares
/// a cluster with another mode (its order is then not its own).
fn model_orders(system: &System) -> Result<Option<(Vec<f64>, f64)>, Undecided> {
    let modes = modal::of(system)?;
    let kinds = modes.kinds(system);
    let mut out: Vec<f64> = Vec::new();
    let mut separation: f64 = 1.0;
    for (m, kind) in modes.modes.iter().zip(kinds) {
        if kind == Kind::Rotational && m.lambda.im > 0.0 {
            if modes.clusters[m.cluster].len() != 1 {
                return Ok(None);
            }
            separation = separation.max(modes.separation(m.cluster));
            out.push(m.lambda.im / system.rotor.speed);
        }
    }
    out.sort_by(f64::total_cmp);
    Ok(Some((out, separation)))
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

fn classical_agreement_cases() -> BoxedStrategy<ForcedLayout> {
    arb_case().boxed()
}

fn classical_agreement_reference(case: &ForcedLayout) -> Result<Reference, Undecided> {
    let (mu, _) = forced(case)?;
    Ok(Reference {
        values: vec![mu.re, mu.im],
        scale: 1.0f64.max(mu.norm()),
    })
}

fn classical_agreement_candidate(
    case: &ForcedLayout,
    form: Form<Mutant>,
) -> Result<Candidate, Undecided> {
    let ratio = inertia(&case.system, case.order, form)
        .map_or(0.0, |(sum, _)| case.system.total_inertia() / sum);
    Ok(Candidate::all(vec![ratio, 0.0], 1.0f64.max(ratio.abs())))
}

fn classical_agreement_tolerance(case: &ForcedLayout) -> Tolerance {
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

fn classical_agreement_component(_case: &ForcedLayout, index: usize) -> String {
    match index {
        0 => "Re of mu (-k^2 Omega^2 J_tot) / T, the rotation over the locked rotor's".into(),
        _ => "Im of mu (-k^2 Omega^2 J_tot) / T".into(),
    }
}

/// The catalogue entry.
pub static CLAIM: Numeric<ForcedLayout, Mutant> = Numeric {
    meta: &META,
    cases: classical_agreement_cases,
    counterexample: || None,
    reference: classical_agreement_reference,
    candidate: classical_agreement_candidate,
    declared: None,
    tolerance: classical_agreement_tolerance,
    case_budget: None,
    exact: None,
    component: Some(classical_agreement_component),
};

fn classical_modes_cases() -> BoxedStrategy<System> {
    arb_resolved_system()
        .prop_filter("a rotational mode shares a cluster", |s| {
            model_orders(s).is_ok_and(|o| o.is_some())
        })
        .boxed()
}

fn classical_modes_reference(system: &System) -> Result<Reference, Undecided> {
    let (orders, separation) = model_orders(system)?
        .ok_or_else(|| Undecided("a rotational mode shares a cluster with another mode".into()))?;
    let largest = orders.iter().copied().fold(1.0, f64::max);
    let mut values = vec![orders.len() as f64];
    values.extend(orders);
    Ok(Reference {
        values,
        scale: separation * largest,
    })
}

fn classical_modes_candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (orders, _) = model_orders(system)?
        .ok_or_else(|| Undecided("a rotational mode shares a cluster with another mode".into()))?;
    let roots = classical_orders(system, form);
    let mut values = vec![Some(roots.len() as f64)];
    // one value per measured mode: a missing or extra mode fails the
    // count above
    values.extend((0..orders.len()).map(|i| roots.get(i).copied()));
    Ok(Candidate { values, scale: 1.0 })
}

fn classical_modes_tolerance(system: &System) -> Tolerance {
    // an eigenvalue's round-off relative to the largest, amplified by
    // the rotational clusters' separation (in the reference's scale)
    Tolerance::roundoff(16 * system.dof() * system.dof())
}

fn classical_modes_component(_system: &System, index: usize) -> String {
    match index {
        0 => "number of rotational modes (Im lambda > 0)".into(),
        i => format!("rotational mode {i}: order |lambda| / Omega"),
    }
}

/// The catalogue entry on the modes.
pub static MODES: Numeric<System, Mutant> = Numeric {
    meta: &MODES_META,
    cases: classical_modes_cases,
    counterexample: || None,
    reference: classical_modes_reference,
    candidate: classical_modes_candidate,
    declared: None,
    tolerance: classical_modes_tolerance,
    case_budget: None,
    exact: None,
    component: Some(classical_modes_component),
};
