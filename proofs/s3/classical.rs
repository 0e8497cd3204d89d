//! The purely rotational model the two claims after Eq. (23) compare the
//! coupled model with (s3-classical-agreement, s3-classical-modes), and
//! their shared controls.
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
//! Both claims share the controls: the effective inertias added to
//! `J_tot`, orders for their squares, the pivot radius for the arm.

use crate::claim::*;
use crate::system::System;

crate::mutations! {
    /// The controls both classical claims share: slips of the classical model.
    pub enum Mutant {
        LockedInertiaTwice = "locked-inertia-twice": "the absorbers' effective inertias added to J_tot (their locked inertia counted twice) instead of to J_r",
        OrdersNotSquares = "orders-not-squares": "the effective inertia with n_g / (n_g - k) for n_g^2 / (n_g^2 - k^2)",
        PivotArm = "pivot-arm": "the effective inertia with the pivot radius l_g for the arm l_g + r_g",
    }
}

/// The groups' `(N_g, m_g, arm, n_g)` under a form (the arm is `l_g + r_g`,
/// or `l_g` for the pivot-arm control).
pub fn groups(system: &System, form: Form<Mutant>) -> Vec<(f64, f64, f64, f64)> {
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
pub fn inertia(system: &System, nu: f64, form: Form<Mutant>) -> Option<(f64, f64)> {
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
pub fn classical_orders(system: &System, form: Form<Mutant>) -> Vec<f64> {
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
