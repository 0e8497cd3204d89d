//! §3.2, Eqs. (19)-(20): the rotational equations from Eq. (8).
//!
//! The paper substitutes the rotational form of the response, Eq. (19)
//! (no rotor translation, every absorber of group `g` at the same `s_g`),
//! into the equations of motion, Eq. (8), and obtains the rotor's rotation
//! equation (20a) and one equation per group (20b); the two translation
//! equations are "not shown" (the paper's reason: the in-plane forces do
//! not reach the rotational modes, claim s3-mode-excitation). The check
//! does the substitution on the model's own matrices: with `P` the matrix
//! that maps `(mu, s_1, ..., s_p)` to the full coordinates as Eq. (19)
//! does, the rows of `M P`, `Omega G P` and `(K_b - Omega^2 K_Omega) P`
//! (the closed form of Eq. (8) from the Lagrangian, which claim eq08 holds
//! against automatic differentiation): the rotor's `mu` row against the
//! left-hand side of (20a), and each absorber's row against (20b) over
//! `N_g` (Eq. (20b) is a group's rows summed, as its factor `N_g` says;
//! comparing every row shows each absorber of the group obeys the same
//! equation, as identical `s_i` need). The `x` and `y` rows must vanish
//! for the form to be consistent (no force is needed to keep the rotor
//! from translating). The right-hand sides (`T` and `0`) are not compared.
//!
//! Reference: those reduced rows. Candidate: the coefficients Eqs.
//! (20a)-(20b) print, evaluated from the layout's parameters (`J_r`, and
//! per group `N_g`, `m_g`, `l_g`, `r_g`), with zero for the absent
//! Coriolis terms and the translation rows. Each matrix block is measured
//! against its own size (the stiffness block's entries carry `Omega^2`),
//! so that no block's bound is set by another's units. Cases: balanced
//! layouts of one to three groups of two to six evenly spaced absorbers at
//! any offset.

use crate::claim::*;
use crate::system::linear::{MU, S1};
use crate::system::strategy::arb_balanced_system;
use crate::system::{Linear, System};
use nalgebra::DMatrix;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        PivotInertia = "pivot-inertia": "the absorbers' inertia taken at their pivots: J_r + sum N_g m_g l_g^2",
        PivotCoupling = "pivot-coupling": "the coupling N_g m_g l_g (the pivot radius for the arm l_g + r_g) in both equations",
        InvertedOrder = "inverted-order": "the restoring term Omega^2 N_g m_g r_g / l_g",
        OneAbsorber = "one-absorber": "the restoring term of one absorber, Omega^2 m_g l_g / r_g, in the group's summed equation",
    }
}

static META: Meta = Meta {
    id: "eq20",
    title: "Eq. (19) substituted into Eq. (8) gives the rotational equations (20a)-(20b)",
    source: Source {
        equation: "Eqs. (19), (20)",
        section: "§3.2",
    },
    statement: r"\text{with } \bar{\mathbf q} \text{ of Eq. (19) in Eq. (8): the } \mu \text{ row is the left-hand side of (20a), each absorber's row that of (20b) over } N_g \text{, the } x, y \text{ rows vanish}",
    printed: r"\left[J_r + \sum_{g=1}^p N_g m_g (l_g + r_g)^2 \right] \ddot{\mu} + \sum_{g=1}^p N_g m_g (l_g + r_g) \ddot{\bar{s}}_g = T, \quad (20a) \qquad N_g m_g (l_g + r_g) \ddot{\mu} + N_g m_g \ddot{\bar{s}}_g + \Omega^2 N_g m_g \frac{l_g}{r_g} \bar{s}_g = 0, \quad g = 1, 2, \dots, p. \quad (20b)",
    correction: None,
    reference: "the model's rows (closed form of Eq. (8)) times the matrix P of Eq. (19): M P, Omega G P, (K_b - Omega^2 K_Omega) P; the x, y, mu and every absorber's row, each block over its own size",
    candidate: "the left-hand coefficients printed in Eqs. (20a)-(20b) (the latter over N_g, per absorber) from J_r, N_g, m_g, l_g, r_g; zero Coriolis terms and translation rows",
    mutations: Mutant::LIST,
};

/// The matrix `P` of Eq. (19): column 0 is `mu`, column `1 + g` puts one
/// on every absorber of group `g`.
fn projection(system: &System, groups: &[Vec<usize>]) -> DMatrix<f64> {
    let mut p = DMatrix::zeros(system.dof(), 1 + groups.len());
    p[(MU, 0)] = 1.0;
    for (g, members) in groups.iter().enumerate() {
        for &k in members {
            p[(S1 + k, 1 + g)] = 1.0;
        }
    }
    p
}

/// The reduced rows of one matrix: `x`, `y`, `mu`, then each absorber's
/// (in the order of [`System::absorbers`]).
fn reduced(matrix: &DMatrix<f64>, p: &DMatrix<f64>) -> Vec<f64> {
    let mp = matrix * p;
    (0..mp.nrows())
        .flat_map(|r| mp.row(r).iter().copied().collect::<Vec<_>>())
        .collect()
}

/// Each block over its own size, so that the bound of a block is not set
/// by another's units (the stiffness block's entries carry `Omega^2`, the
/// mass block's do not): the sum of the moduli of the printed
/// coefficients of `M` and of `K`, and `Omega` times `M`'s for the
/// gyroscopic block (whose printed coefficients are zero).
fn normalizers(system: &System) -> [f64; 3] {
    let printed =
        candidate_blocks(system, Form::Printed).map(|b| b.iter().map(|v| v.abs()).sum::<f64>());
    [printed[0], printed[0] * system.rotor.speed, printed[2]]
}

fn normalized(blocks: [Vec<f64>; 3], by: [f64; 3]) -> Vec<f64> {
    blocks
        .iter()
        .zip(by)
        .flat_map(|(b, n)| b.iter().map(move |v| v / n))
        .collect()
}

/// The printed coefficients, block by block (`M`, `Omega G`, `K`), rows
/// `x`, `y`, `mu` (Eq. (20a)) and each absorber's (Eq. (20b) over
/// `N_g`), columns `mu, s_1, ..., s_p`.
fn candidate_blocks(system: &System, form: Form<Mutant>) -> [Vec<f64>; 3] {
    let groups = system.groups();
    let p = groups.len();
    let cols = 1 + p;
    let rows = 3 + system.absorbers.len();
    let mut m = vec![0.0; rows * cols];
    let g_part = vec![0.0; rows * cols];
    let mut k = vec![0.0; rows * cols];
    let omega = system.rotor.speed;
    let mut inertia = system.rotor.inertia;
    for (g, members) in groups.iter().enumerate() {
        let a = &system.absorbers[members[0]];
        let n_g = members.len() as f64;
        let (mass, l, r) = (a.mass, a.pivot_radius, a.path_radius);
        let arm = match form {
            Form::Mutant(Mutant::PivotCoupling) => l,
            _ => l + r,
        };
        inertia += n_g
            * mass
            * match form {
                Form::Mutant(Mutant::PivotInertia) => l * l,
                _ => (l + r) * (l + r),
            };
        // (20a): the coupling to the group's s''
        m[2 * cols + 1 + g] = n_g * mass * arm;
        // (20b) over N_g, for each absorber of the group
        let restoring = omega
            * omega
            * match form {
                Form::Mutant(Mutant::InvertedOrder) => n_g * mass * r / l,
                Form::Mutant(Mutant::OneAbsorber) => mass * l / r,
                _ => n_g * mass * l / r,
            };
        for &member in members {
            let row = (3 + member) * cols;
            m[row] = n_g * mass * arm / n_g;
            m[row + 1 + g] = n_g * mass / n_g;
            k[row + 1 + g] = restoring / n_g;
        }
    }
    m[2 * cols] = inertia;
    [m, g_part, k]
}

fn cases() -> BoxedStrategy<System> {
    arb_balanced_system().boxed()
}

fn reference(system: &System) -> Result<Reference, Undecided> {
    let groups = system.groups();
    if groups.iter().any(Vec::is_empty) || groups.is_empty() {
        return Err(Undecided("the layout is not made of groups".into()));
    }
    let lin = Linear::of(system);
    let omega = system.rotor.speed;
    let p = projection(system, &groups);
    let blocks = [
        reduced(&lin.M, &p),
        reduced(&(&lin.G * omega), &p),
        reduced(&lin.stiffness(omega), &p),
    ];
    let values = normalized(blocks, normalizers(system));
    Ok(Reference { values, scale: 3.0 })
}

fn candidate(system: &System, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let values = normalized(candidate_blocks(system, form), normalizers(system));
    Ok(Candidate::all(values, 3.0))
}

fn tolerance(system: &System) -> Tolerance {
    // each reduced entry sums a group's terms of a row; each block is
    // measured against its own size (scale 3: one per block)
    Tolerance::roundoff(16 * system.dof())
}

fn component(system: &System, index: usize) -> String {
    let p = system.groups().len();
    let (cols, rows) = (1 + p, 3 + system.absorbers.len());
    let matrix = ["M", "Omega G", "K_b - Omega^2 K_Omega"][index / (rows * cols)];
    let within = index % (rows * cols);
    let row = match within / cols {
        0 => "x row".to_string(),
        1 => "y row".to_string(),
        2 => "mu row (20a)".to_string(),
        r => format!("row of {} ((20b) over N_g)", system.absorbers[r - 3].origin),
    };
    let col = match within % cols {
        0 => "mu".to_string(),
        c => format!("s_{c}"),
    };
    format!("{matrix}: {row}, column {col}")
}

/// The catalogue entry.
pub static CLAIM: Numeric<System, Mutant> = Numeric {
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
