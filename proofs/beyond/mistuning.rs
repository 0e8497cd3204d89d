//! Mistuning, for engineers: how the cancellation of an exactly tuned group
//! degrades when its absorbers' orders spread. To first order the rotor's
//! residual amplitude at the order is proportional to the spread.
//!
//! An undamped absorber at exact tuning is a constraint on the rotor; one
//! off by `d_i = m Omega^2 (n_i^2 - n^2)` is eliminated with an update of
//! size `1 / d_i` to the rotor's dynamic stiffness. For a group of three or
//! more, with `n_i = n (1 + eps delta_i)`, those updates dominate and the
//! rotor's response is `eps` times a fixed vector plus `O(eps^2)`: linear in
//! the spread. The fixed vector comes from `sum_i z_i z_i^* / delta_i` over
//! the group (`z_i` the absorber's coupling to the rotor, Hermitian),
//! definite when every `delta_i` has the same sign: a spread to one side.
//! For a group of three the sum is nonsingular for any signs; for four or
//! more a spread to both sides can make it singular (on a set of patterns
//! of one dimension less), and then a coupled mode of the absorbers sits at
//! the order and the residual does not vanish with the spread. The claim
//! speaks of one-sided spreads, `delta_i` in `[0.2, 1]` or all in
//! `[-1, -0.2]`.
//!
//! Reference: the full model's steady response to the substructure loads
//! ([`crate::response`]) at the group's order (`jN - 1`, `jN + 1` or `jN`),
//! with the group's orders spread by `eps` and `2 eps` in a drawn pattern,
//! each absorber's arm `l + r` kept (so the layout stays balanced: `l = rho
//! n_i^2 / (1 + n_i^2)`, `r = rho / (1 + n_i^2)`): the ratio of the two
//! residual amplitudes (translation, or rotation at `jN`). The first order
//! dominates only while the detuned absorbers' stiffness is small against
//! the rotor's dynamic stiffness, so `eps` is `1e-5` times the case's
//! ratio of the two (light absorbers at high orders need a finer spread).
//! Candidate: 2, the first-order law. Tolerance: the neglected second
//! order with a margin, a stated hundredth of the value.

use crate::claim::*;
use crate::response::strategy::{Role, TuningCase, arb_tuning_case, role_order};
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        Quadratic = "quadratic": "the residual is second order in the spread (ratio 4), as for a minimum",
        Robust = "robust": "the cancellation is insensitive to a small spread (ratio 1)",
    }
}

static META: Meta = Meta {
    id: "x-mistuning",
    title: "mistuning: the residual grows linearly with the spread",
    source: Source {
        equation: "extends Eqs. (18), (23)",
        section: "beyond",
    },
    statement: r"\text{a tuned group of } N_g \ge 3 \text{ whose orders spread to one side, } n(1 + \varepsilon\delta_i) \text{ with all } \delta_i \text{ of one sign, leaves a rotor amplitude at its order proportional to } \varepsilon",
    printed: r"\text{(not in the paper: its theorems are for exact tuning)}",
    correction: None,
    reference: "the full model's steady response at the group's order with the orders spread to one side by eps and 2 eps in a drawn pattern, eps = 1e-5 of the ratio of the group's detuned stiffness to the rotor's dynamic stiffness (arms kept, so the layout stays balanced): the ratio of the rotor's two residual amplitudes",
    candidate: "2: the residual is first order in the spread",
    mutations: Mutant::LIST,
};

/// A tuning case, the group to spread, and the pattern.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MistuningCase {
    /// The case.
    pub case: TuningCase,
    /// The group (index into the file's groups) tuned to one of the orders
    /// of harmonic `j`, with three absorbers or more.
    pub group: usize,
    /// `delta_i` per absorber of the group.
    pub pattern: Vec<f64>,
}

/// The spreads compared, as multiples of the case's first-order scale
/// [`first_order_scale`].
const SPREADS: [f64; 2] = [1e-5, 2e-5];

/// The spread below which the first order dominates: the absorbers'
/// detuned stiffness `~ eps N_g m_g n^2 Omega^2` must stay small against
/// the rotor's dynamic stiffness at the order, `k_r + m_tot n^2 Omega^2`
/// in translation and `J n^2 Omega^2 / (l + r)^2` in rotation (in length
/// units at the arm), and against what the other absorbers add, `m_i n^4
/// Omega^2 / |n_i^2 - n^2|` each (large for a group tuned near the order).
/// Returns `N_g m_g n^2` over the sum of those divided by `Omega^2`: a
/// spread `eps` times this has its second order `eps` times smaller than
/// its first. Shared with x-imbalance, whose detuning comes from an offset
/// instead of a spread.
pub fn first_order_scale(s: &crate::system::System, group: usize, order: f64) -> f64 {
    let members = &s.groups()[group];
    let a = &s.absorbers[members[0]];
    let rho = a.arm();
    let n2 = order * order;
    let group_mass = a.mass * members.len() as f64;
    let omega2 = s.rotor.speed * s.rotor.speed;
    let inertia = s.total_inertia() / (rho * rho);
    let others: f64 = s
        .absorbers
        .iter()
        .enumerate()
        .filter(|(i, _)| !members.contains(i))
        .map(|(_, a)| a.mass * n2 * n2 / (a.order().powi(2) - n2).abs())
        .sum();
    group_mass * n2
        / (s.rotor.bearing_stiffness / omega2 + (s.total_mass() + inertia) * n2 + others)
}

fn residual(m: &MistuningCase, eps: f64) -> Result<f64, Undecided> {
    let c = &m.case;
    let order = role_order(c.roles[m.group], c.n(), c.j).ok_or(Undecided("no order".into()))?;
    let scale = first_order_scale(&c.system, m.group, order);
    if !(scale.is_finite() && scale > 0.0) {
        return Err(Undecided(format!(
            "no first-order scale (another absorber at the order): {scale}"
        )));
    }
    residual_at_spread(m, eps * scale)
}

/// The rotor's residual at the group's order (translation, or rotation at
/// `jN`) over the locked rotor's, with the group's orders at
/// `n (1 + spread delta_i)` (arms kept): the data of the book's
/// mistuning figure.
pub fn residual_at_spread(m: &MistuningCase, spread_by: f64) -> Result<f64, Undecided> {
    let c = &m.case;
    let order = role_order(c.roles[m.group], c.n(), c.j).ok_or(Undecided("no order".into()))?;
    let mut spread = c.clone();
    let members = c.system.groups()[m.group].clone();
    for (k, &i) in members.iter().enumerate() {
        let a = &mut spread.system.absorbers[i];
        a.retune_keeping_arm(order * (1.0 + spread_by * m.pattern[k]));
    }
    let loads = spread.loads()?;
    let at = spread.at(&loads, order as usize)?;
    if !at.steady.tuned.is_empty() {
        return Err(Undecided(
            "the spread absorbers count as exactly tuned".into(),
        ));
    }
    Ok(if c.roles[m.group] == Role::Rotation {
        at.rotation()
    } else {
        at.translation()
    })
}

/// Tuning cases with a group of three or more at `jN - 1`, `jN + 1` or
/// `jN` (not at order 1), and a one-sided pattern for it.
pub fn arb_mistuning_case() -> impl Strategy<Value = MistuningCase> {
    (
        arb_tuning_case(),
        prop::collection::vec(0.2f64..1.0, 6),
        any::<bool>(),
        any::<prop::sample::Index>(),
    )
        .prop_filter_map(
            "a tuned group of three or more",
            |(case, pattern, below, pick)| {
                let groups = case.system.groups();
                // not at order 1: there the rotor keeps the j = 0 term's
                // static deflection whatever the tuning (x-order-one)
                let candidates = case.groups_where(|role, size| {
                    matches!(role, Role::Minus | Role::Plus | Role::Rotation)
                        && size >= 3
                        && role_order(role, case.n(), case.j) != Some(1.0)
                });
                if candidates.is_empty() {
                    return None;
                }
                let group = candidates[pick.index(candidates.len())];
                let sign = if below { -1.0 } else { 1.0 };
                let pattern = pattern
                    .get(..groups[group].len())?
                    .iter()
                    .map(|d| sign * d)
                    .collect();
                Some(MistuningCase {
                    case,
                    group,
                    pattern,
                })
            },
        )
}

fn cases() -> BoxedStrategy<MistuningCase> {
    arb_mistuning_case().boxed()
}

fn reference(m: &MistuningCase) -> Result<Reference, Undecided> {
    let [small, large] = SPREADS.map(|eps| residual(m, eps));
    let (small, large) = (small?, large?);
    if small == 0.0 {
        return Err(Undecided("no residual at the smaller spread".into()));
    }
    Ok(Reference {
        values: vec![large / small],
        scale: 2.0,
    })
}

fn candidate(_m: &MistuningCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let ratio = SPREADS[1] / SPREADS[0];
    let value = match form {
        Form::Mutant(Mutant::Quadratic) => ratio * ratio,
        Form::Mutant(Mutant::Robust) => 1.0,
        _ => ratio,
    };
    Ok(Candidate::all(vec![value], value))
}

fn tolerance(_m: &MistuningCase) -> Tolerance {
    // the second order is 1e-5 of the first at the spreads drawn, times
    // the case's own constants (seeds 1-12 at 256 cases: within 5e-4 of
    // 2): a hundredth leaves a margin for those
    Tolerance::truncation(1e-2)
}

fn component(_m: &MistuningCase, _index: usize) -> String {
    "residual at spread 2 eps over residual at eps".into()
}

/// The catalogue entry.
pub static CLAIM: Numeric<MistuningCase, Mutant> = Numeric {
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
