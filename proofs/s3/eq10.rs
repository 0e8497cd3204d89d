//! §3, Eq. (10): the substructure loads enter the equations of motion only
//! on the rotor's coordinates, as `(F_x, F_y, T, 0, ..., 0)`.
//!
//! Reference: the generalized forces by virtual work. Substructure `k` pushes
//! at the rotor point `L e(psi_k)`, which moves with the rotor; its position
//! in the frame turning at `Omega` is `(x, y) + Rot(mu) L e(psi_k)`, and the
//! generalized force on coordinate `a` is `sum_k F_k . dp_k/dq_a`, the
//! derivative taken by automatic differentiation at `q = 0`. Candidate: Eq.
//! (10) with `F_x, F_y` summed from Eq. (1) and `T` from Eq. (6).

use crate::claim::*;
use crate::system::lagrangian::HyperDual;
use crate::system::strategy::{arb_coefficient, arb_system};
use crate::system::{Substructures, System};
use proptest::prelude::*;
use serde::Serialize;

/// A layout, substructure loads at one instant.
#[derive(Clone, Debug, Serialize)]
pub struct ForcingCase {
    /// The system (its absorbers give the coordinates).
    pub system: System,
    /// Number of substructures.
    pub n: u32,
    /// Radius `L`.
    pub radius: f64,
    /// `(R_1k, R_2k)` of each substructure at this instant.
    pub reactions: Vec<(f64, f64)>,
}

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        TorqueSign = "torque-sign": "T = +L sum_k R_2k",
        LoadsOnAbsorbers = "loads-on-absorbers": "the net force also acting along each absorber's path",
    }
}

static META: Meta = Meta {
    id: "eq10",
    title: "the force vector of the substructure loads",
    source: Source {
        equation: "Eq. (10)",
        section: "§3",
    },
    statement: r"\text{the generalized forces of the substructure loads are } (F_x, F_y, T, 0, \dots, 0)",
    printed: r"\mathbf{F} = \left(F_x, F_y, T, \underbrace{0, 0, \dots, 0}_{N_a} \right)^T, \quad (10)",
    correction: None,
    reference: "virtual work: sum_k F_k . dp_k/dq at q = 0, by automatic differentiation",
    candidate: "Eq. (10): sums of Eq. (1), the torque of Eq. (6), zeros on the absorbers",
    mutations: Mutant::LIST,
};

fn arb_forcing() -> impl Strategy<Value = ForcingCase> {
    (
        arb_system(),
        1u32..=8,
        crate::system::strategy::arb_magnitude(-1.0, 1.0),
    )
        .prop_flat_map(|(system, n, radius)| {
            (
                Just(system),
                Just(n),
                Just(radius),
                prop::collection::vec((arb_coefficient(), arb_coefficient()), n as usize),
            )
        })
        .prop_map(|(system, n, radius, reactions)| ForcingCase {
            system,
            n,
            radius,
            reactions,
        })
}

fn psi(n: u32, k: usize) -> f64 {
    std::f64::consts::TAU * k as f64 / f64::from(n)
}

fn cases() -> BoxedStrategy<ForcingCase> {
    arb_forcing().boxed()
}

fn reference(c: &ForcingCase) -> Result<Reference, Undecided> {
    let dof = c.system.dof();
    let mut q = vec![0.0; dof];
    let mut scale = 0.0;
    for (k, &(r1, r2)) in c.reactions.iter().enumerate() {
        let f = Substructures::reaction_vector(r1, r2, psi(c.n, k));
        scale += (r1.abs() + r2.abs()) * (1.0 + c.radius);
        let (sp, cp) = psi(c.n, k).sin_cos();
        for (a, slot) in q.iter_mut().enumerate() {
            // p = (x, y) + Rot(mu) L e(psi), differentiated along q_a
            let seed = |i: usize| HyperDual {
                a: 0.0,
                b: if i == a { 1.0 } else { 0.0 },
                c: 0.0,
                d: 0.0,
            };
            let (x, y, mu) = (seed(0), seed(1), seed(2));
            let (cm, sm) = (mu.cos(), mu.sin());
            let px = x + (cm * cp - sm * sp) * c.radius;
            let py = y + (sm * cp + cm * sp) * c.radius;
            *slot += f.x * px.b + f.y * py.b;
        }
    }
    Ok(Reference { values: q, scale })
}

fn candidate(c: &ForcingCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (mut fx, mut fy, mut t) = (0.0, 0.0, 0.0);
    let mut scale = 0.0;
    for (k, &(r1, r2)) in c.reactions.iter().enumerate() {
        let (s, co) = psi(c.n, k).sin_cos();
        fx += r1 * co + r2 * s;
        fy += r1 * s - r2 * co;
        t += -c.radius * r2;
        scale += (r1.abs() + r2.abs()) * (1.0 + c.radius);
    }
    if form == Form::Mutant(Mutant::TorqueSign) {
        t = -t;
    }
    let mut values = vec![fx, fy, t];
    for a in &c.system.absorbers {
        let (s, co) = a.angle.sin_cos();
        values.push(if form == Form::Mutant(Mutant::LoadsOnAbsorbers) {
            -fx * s + fy * co
        } else {
            0.0
        });
    }
    Ok(Candidate::all(values, scale))
}

fn tolerance(c: &ForcingCase) -> Tolerance {
    Tolerance::roundoff(16 * c.reactions.len())
}

fn component(c: &ForcingCase, index: usize) -> String {
    format!("generalized force on {}", c.system.coordinates()[index])
}

/// The catalogue entry.
pub static CLAIM: Numeric<ForcingCase, Mutant> = Numeric {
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
