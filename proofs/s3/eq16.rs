//! §3.1, Eq. (16): the equation of motion of one absorber, as printed.
//!
//! Two checks. Exactly: the printed equation must be dimensionally
//! homogeneous and name only the paper's coordinates. Numerically: its
//! coefficients must be the row of absorber `i` in the linearization of the
//! Lagrangian (claim eq08's reference), divided by the absorber's mass, over
//! random layouts.

use crate::algebra::{Freq, Poly, Trig};
use crate::claim::exact::{self, ExactReport};
use crate::claim::*;
use crate::system::System;
use crate::system::exact::absorber::{absorber_equation, jet, l_plus_r, omega2};
use crate::system::lagrangian::linearize;
use crate::system::strategy::arb_system;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        StiffnessWithoutOmega = "stiffness-without-omega": "the term x sin(beta) without its Omega^2",
        CoriolisOnce = "coriolis-once": "Omega x' cos(beta) + Omega y' sin(beta): the Coriolis terms without their factor 2",
    }
}

static META: Meta = Meta {
    id: "eq16",
    title: "the equation of one absorber",
    source: Source {
        equation: "Eq. (16)",
        section: "§3.1",
    },
    statement: r"-\ddot{x}\sin\beta + \ddot{y}\cos\beta + (l_g+r_g)\ddot{\mu} + \ddot{s} + 2\Omega\dot{x}\cos\beta + 2\Omega\dot{y}\sin\beta + \Omega^2 x\sin\beta - \Omega^2 y\cos\beta + \Omega^2 \frac{l_g}{r_g} s = 0 \text{ is dimensionally homogeneous}",
    printed: r"-\ddot{x} \sin\beta_g^{(i)} + \ddot{y} \cos\beta_g^{(i)} + (l_g + r_g)\ddot{u} + \dot{s}_g^{(i)} + 2\Omega\dot{x} \cos\beta_g^{(i)} + 2\Omega\dot{y} \sin\beta_g^{(i)} + \Omega^2 x \sin\beta_g^{(i)} - \Omega^2 y \cos\beta_g^{(i)} + \Omega^2 \frac{l_g}{r_g} s_g^{(i)} = 0. \quad (16)",
    correction: Some(Correction {
        latex: r"-\ddot{x} \sin\beta_g^{(i)} + \ddot{y} \cos\beta_g^{(i)} + (l_g + r_g)\ddot{\mu} + \ddot{s}_g^{(i)} + 2\Omega\dot{x} \cos\beta_g^{(i)} + 2\Omega\dot{y} \sin\beta_g^{(i)} + \Omega^2 x \sin\beta_g^{(i)} - \Omega^2 y \cos\beta_g^{(i)} + \Omega^2 \frac{l_g}{r_g} s_g^{(i)} = 0",
        why: "Two slips of the transcription or typesetting: the arc term carries one dot where the other terms are accelerations (its dimension is length/time where every other term is length/time^2), and the rotation appears as u, a symbol the paper never defines, where mu is meant. With s double-dotted and u read as mu the equation is homogeneous; it is the form that gives Eq. (17) (claim eq17).",
        kind: ErratumKind::Typo,
        difference: r"(l_g + r_g)\ddot{\mu} + \ddot{s}_g^{(i)} - \dot{s}_g^{(i)}\text{: the printed row has } \dot{s} \text{ in place of } \ddot{s}\text{, and its } (l_g + r_g)\ddot{u} \text{ names no coordinate; every other coefficient as printed}",
    }),
    reference: "the absorber's row of the linearized Lagrangian divided by its mass; and the dimension of every term",
    candidate: "the coefficients of Eq. (16); its terms",
    mutations: Mutant::LIST,
};

/// Eq. (16) as printed: `(l_g + r_g) \ddot{u}` in place of
/// `(l_g + r_g) \ddot{\mu}`, and a single dot on `s` where the absorber's
/// inertia needs two.
fn printed() -> Trig {
    let [_, _, mudd] = jet(r"\mu").map(Poly::var);
    let [_, sd, sdd] = jet("s").map(Poly::var);
    let rot = &l_plus_r() * &mudd;
    let rot_printed = &l_plus_r() * &Poly::sym(r"\ddot{u}");
    &(&absorber_equation() - &Trig::constant(&rot + &sdd)) + &Trig::constant(&rot_printed + &sd)
}

fn equations(form: Form<Mutant>) -> Vec<exact::EncodedEquation> {
    let e = match form {
        Form::Printed => printed(),
        Form::Corrected | Form::Mutant(Mutant::CoriolisOnce) => absorber_equation(),
        Form::Mutant(_) => {
            let sb = Trig::sin(Freq::of(crate::system::exact::absorber::beta(), 1));
            let x = Poly::sym("x");
            &(&absorber_equation() - &sb.scale(&(&omega2() * &x))) + &sb.scale(&x)
        }
    };
    vec![("Eq. (16)".to_string(), vec![e])]
}

/// A layout and one of its absorbers.
#[derive(Clone, Debug, serde::Serialize)]
pub struct AbsorberCase {
    /// The system.
    pub system: System,
    /// Which absorber (index into `system.absorbers`).
    pub absorber: usize,
}

fn cases() -> BoxedStrategy<AbsorberCase> {
    (arb_system(), any::<prop::sample::Index>())
        .prop_filter_map("needs an absorber", |(system, i)| {
            (!system.absorbers.is_empty()).then(|| AbsorberCase {
                absorber: i.index(system.absorbers.len()),
                system,
            })
        })
        .boxed()
}

fn counterexample() -> Option<AbsorberCase> {
    let system = crate::system::SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(4, 0.5, 0.3, 3.0, 0.0)
        .build()
        .ok()?;
    Some(AbsorberCase {
        system,
        absorber: 1,
    })
}

/// Coefficients of `x'', y'', mu'', s_i''`, then of `x', y', mu', s_i'`,
/// then of `x, y, mu, s_i`, then the row's entries on other absorbers.
fn reference(c: &AbsorberCase) -> Result<Reference, Undecided> {
    let (m, g, k) = linearize(&c.system);
    let row = 3 + c.absorber;
    let mass = c.system.absorbers[c.absorber].mass;
    let cols = [0, 1, 2, row];
    let mut values = Vec::new();
    for matrix in [&m, &g, &k] {
        values.extend(cols.iter().map(|&j| matrix[(row, j)] / mass));
    }
    for matrix in [&m, &g, &k] {
        for j in 3..c.system.dof() {
            if j != row {
                values.push(matrix[(row, j)] / mass);
            }
        }
    }
    let scale = values.iter().map(|v| v.abs()).sum::<f64>();
    Ok(Reference { values, scale })
}

fn candidate(c: &AbsorberCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let a = &c.system.absorbers[c.absorber];
    let omega = c.system.rotor.speed;
    let (sb, cb) = a.angle.sin_cos();
    let o2 = omega * omega;
    let printed = form == Form::Printed;
    let coriolis = if form == Form::Mutant(Mutant::CoriolisOnce) {
        1.0
    } else {
        2.0
    };
    let x_stiffness = if form == Form::Mutant(Mutant::StiffnessWithoutOmega) {
        sb
    } else {
        o2 * sb
    };
    // printed: (l + r) multiplies u'' (not mu''), and s carries one dot
    let (mu_dd, s_dd, s_d) = if printed {
        (0.0, 0.0, 1.0)
    } else {
        (a.arm(), 1.0, 0.0)
    };
    let mut values = vec![
        -sb,
        cb,
        mu_dd,
        s_dd,
        coriolis * omega * cb,
        coriolis * omega * sb,
        0.0,
        s_d,
        x_stiffness,
        -o2 * cb,
        0.0,
        o2 * a.pivot_radius / a.path_radius,
    ];
    values.extend(std::iter::repeat_n(0.0, 3 * (c.system.absorbers.len() - 1)));
    let scale = values.iter().map(|v| v.abs()).sum::<f64>();
    Ok(Candidate::all(values, scale))
}

fn declared(c: &AbsorberCase) -> Result<Declared<f64>, Undecided> {
    let mut d = vec![0.0; 12 + 3 * (c.system.absorbers.len() - 1)];
    d[2] = c.system.absorbers[c.absorber].arm(); // mu''
    d[3] = 1.0; // s''
    d[7] = -1.0; // s'
    Ok(Declared::Difference(d))
}

fn tolerance(c: &AbsorberCase) -> Tolerance {
    Tolerance::roundoff(64 * c.system.dof())
}

fn component(c: &AbsorberCase, index: usize) -> String {
    const NAMES: [&str; 12] = [
        "x''", "y''", "mu''", "s''", "x'", "y'", "mu'", "s'", "x", "y", "mu", "s",
    ];
    match NAMES.get(index) {
        Some(n) => format!(
            "coefficient of {n} in the equation of {}",
            c.system.absorbers[c.absorber].origin
        ),
        None => "coupling to another absorber".to_string(),
    }
}

/// The exact check (the framework computes it once: it depends on
/// neither seed nor case count).
fn exact() -> ExactReport {
    exact::judge_dimensions(
        &META,
        "dimensions of the terms of Eq. (16)",
        equations,
        &["Eq. (16)"],
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<AbsorberCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: None,
    exact: Some(Exact {
        check: exact,
        general: false,
    }),
    component: Some(component),
};
