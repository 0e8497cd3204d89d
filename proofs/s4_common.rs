//! What the §4 claims share: the law of the rotor's amplitudes off tuning
//! (s4-detuning-amplitude), each whirl and the rotation over the locked
//! rotor's as `1 / (1 - sum_g t_g)`, with its coupling terms `t_g` in
//! closed form from the layout's parameters.

use crate::claim::Form;
use crate::system::System;

/// The groups' `(N_g, m_g, rho_g, n_g)`.
pub fn groups(system: &System) -> Vec<(f64, f64, f64, f64)> {
    system
        .groups()
        .iter()
        .map(|members| {
            let a = &system.absorbers[members[0]];
            (members.len() as f64, a.mass, a.arm(), a.order())
        })
        .collect()
}

/// The terms of the three laws' denominators, per group, under a form:
/// forward whirl, backward whirl, rotation (each law is `1 / (1 - sum)`).
pub fn terms(system: &System, k: f64, form: Form) -> [Vec<f64>; 3] {
    let r = &system.rotor;
    let o2 = r.speed * r.speed;
    let m_tot = system.total_mass();
    let inertia = match form {
        Form::Mutant("rotor-inertia") => r.inertia,
        _ => system.total_inertia(),
    };
    let half = match form {
        Form::Mutant("without-half") => 1.0,
        _ => 0.5,
    };
    let mut out = [Vec::new(), Vec::new(), Vec::new()];
    for (count, m, rho, n) in groups(system) {
        let gap = match form {
            Form::Mutant("orders-not-squares") => (n - k) * 2.0 * k,
            _ => n * n - k * k,
        };
        for (slot, sigma) in [(0usize, 1.0), (1, -1.0)] {
            let sigma = if form == Form::Mutant("same-whirl-factor") {
                1.0
            } else {
                sigma
            };
            let whirl = k + sigma;
            let z = r.bearing_stiffness - m_tot * whirl * whirl * o2;
            out[slot].push(half * count * m * whirl.powi(4) * o2 / (gap * z));
        }
        out[2].push(-count * m * rho * rho * k * k / (gap * inertia));
    }
    out
}

/// The law `1 / (1 - sum)` of one set of terms.
pub fn law(terms: &[f64]) -> f64 {
    1.0 / (1.0 - terms.iter().sum::<f64>())
}
