//! Eq. (13): the uncoupled modal equations `a_i' - lambda_i a_i =
//! conj(lambda_i) conj(phi_i)^T F`, from `z = U a` premultiplied by
//! `conj(U)^T` with the orthogonality relations after Eq. (12).
//!
//! With the energy normalization `conj(u_i)^T A u_i = e_i = +-1` (claim
//! s3-orthogonality: `e_i = -1` for the negative-energy modes above the
//! speed where `K` is no longer positive semi-definite) the same steps give
//! `a_i' - lambda_i a_i = e_i conj(lambda_i) conj(phi_i)^T F`: the printed
//! equation is the case `e_i = +1`.
//!
//! Reference: the steady response of the full model to one harmonic
//! `F = Re(F e^{i n Omega t})` of in-plane force ([`crate::response`],
//! independent of the modes). Candidate: the modal superposition of Eq.
//! (13): `q = sum_i e_i conj(lambda_i) (conj(phi_i)^T F) phi_i /
//! (i n Omega - lambda_i)` over every mode but the rigid-body pair, with
//! `e_i = 1` (printed) or the mode's energy sign (corrected). The torque is left at
//! zero, and the statement says so (in-plane forcing only): the rigid-body
//! rotation, which Eq. (13) leaves out, would answer it; the in-plane force
//! does not reach it in a balanced layout. The torque branch of Eq. (13) is
//! not checked. Cases:
//! balanced layouts whose modes the solve resolves, speeds on both sides
//! of the bearing critical speed, an order drawn off every mode. Layouts
//! with a mode of zero energy form (the undamped system flutters: modes of
//! opposite energy have met, claim s3-orthogonality) are not drawn: Eq.
//! (13) has no normalization for them.

use crate::claim::*;
use crate::modal::state::energy_normalized;
use crate::modal::strategy::arb_resolved_system;
use crate::modal::{self, C64};
use crate::response::{Harmonic, Plant};
use crate::system::{Linear, System};
use nalgebra::DVector;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        LambdaUnconjugated = "lambda-unconjugated": "lambda_i in place of conj(lambda_i) on the right-hand side",
        Half = "half": "the steady modal response with a factor 1/2 (the real forcing split into its two exponentials, counted once)",
        PhiUnconjugated = "phi-unconjugated": "phi_i^T F in place of conj(phi_i)^T F",
    }
}

static META: Meta = Meta {
    id: "eq13",
    title: "the modal equations",
    source: Source {
        equation: "Eq. (13)",
        section: "§3",
    },
    statement: r"\dot a_i - \lambda_i a_i = e_i\,\bar\lambda_i \bar\phi_i^T \mathbf F,\quad e_i = \bar{\mathbf u}_i^T \mathbf A \mathbf u_i = \pm 1 \text{, for in-plane forcing (no torque on the rotor: the rigid-body rotation, which the sum leaves out, would answer one)}",
    printed: r"\dot{a}_i - \lambda_i a_i = \bar{\lambda}_i \bar{\phi}_i^T \mathbf{F}",
    correction: Some(Correction {
        latex: r"\dot a_i - \lambda_i a_i = e_i\,\bar\lambda_i \bar\phi_i^T \mathbf F \text{ with } e_i = \bar{\mathbf u}_i^T \mathbf A \mathbf u_i = \pm 1",
        why: "Premultiplying A z' + B z = (F, 0) by conj(u_i)^T gives e_i (a_i' - lambda_i a_i) = conj(lambda_i) conj(phi_i)^T F, where e_i is the mode's energy form. The printed equation takes e_i = 1 for every mode (the printed orthogonality relation); above the speed where K_b - Omega^2 K_Omega is no longer positive semi-definite some stable modes have e_i = -1 (claim s3-orthogonality), and for them the printed forcing has the wrong sign.",
        kind: ErratumKind::LimitOfValidity,
        difference: r"\text{the printed superposition misses } -2\sum_{e_i = -1} \bar\lambda_i (\bar\phi_i^T \mathbf F)\,\phi_i / (i n\Omega - \lambda_i) \text{: its terms for the negative-energy modes have the wrong sign}",
    }),
    reference: "the steady response of the full model to one harmonic of in-plane force (x, y, every absorber), solved directly from Z(n Omega), independent of the modes",
    candidate: "the superposition of Eq. (13)'s steady modal responses over every mode but the rigid-body pair, with the energy-normalized state vectors (e_i = 1 printed, the mode's energy sign corrected)",
    mutations: Mutant::LIST,
};

/// A layout, a forcing order and the in-plane force.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ForcedCase {
    /// The layout (balanced, modes resolved).
    pub system: System,
    /// The order, as a fraction of the way between two neighbouring mode
    /// frequencies (kept off every mode).
    pub between: f64,
    /// Which gap between mode frequencies (an index, reduced modulo their
    /// number).
    pub gap: usize,
    /// `F_x`, `F_y` as `[re, im]`.
    pub force: [[f64; 2]; 2],
}

const ZERO: f64 = 1e-9;

/// Whether a mode's energy form vanishes (it has left the imaginary axis:
/// the undamped layout flutters), or the modes cannot be computed.
pub fn flutters(system: &System) -> bool {
    let Ok(modes) = modal::of(system) else {
        return true;
    };
    let lin = Linear::of(system);
    energy_normalized(&lin, system.rotor.speed, &modes, ZERO)
        .iter()
        .any(|m| m.sign == 0)
}

/// A forced case solved two ways: the forcing order, the model's steady
/// response (rotor, then absorbers), and per mode but the rigid-body pair
/// `(lambda_i, conj(phi_i)^T F, phi_i^T F, e_i, phi_i)` with the
/// energy-normalized shapes.
pub struct Solved {
    /// The forcing order.
    pub order: f64,
    /// The model's steady response.
    pub reference: DVector<C64>,
    /// The modes' terms.
    pub terms: Vec<(C64, C64, C64, i8, DVector<C64>)>,
}

impl Solved {
    /// Eq. (13)'s steady superposition with the energy signs (the
    /// corrected form), over every mode but the rigid-body pair.
    pub fn superposition(&self, omega: f64) -> DVector<C64> {
        let w = C64::new(0.0, self.order * omega);
        let mut q = DVector::from_element(self.reference.len(), C64::new(0.0, 0.0));
        for (lambda, projection, _, sign, phi) in &self.terms {
            q += phi * (lambda.conj() * projection * f64::from(*sign) / (w - lambda));
        }
        q
    }
}

fn solve(case: &ForcedCase) -> Result<Solved, Undecided> {
    solve_with_torque(case, C64::new(0.0, 0.0))
}

/// The case solved with a torque `torque` on the rotor beside its in-plane
/// force (Eq. (13)'s projection then has the term `conj(mu_i) T`).
pub fn solve_with_torque(case: &ForcedCase, torque: C64) -> Result<Solved, Undecided> {
    let system = &case.system;
    let modes = modal::of(system)?;
    let omega = system.rotor.speed;
    // the positive frequencies, as orders, and a forcing order between two
    let mut orders: Vec<f64> = modes
        .modes
        .iter()
        .map(|m| m.lambda.im / omega)
        .filter(|o| *o > 0.0)
        .collect();
    orders.sort_by(f64::total_cmp);
    orders.dedup_by(|a, b| (*a - *b).abs() <= 1e-6 * b.abs());
    orders.insert(0, 0.0);
    let k = case.gap % (orders.len() - 1).max(1);
    let (lo, hi) = (
        orders[k],
        orders.get(k + 1).copied().unwrap_or(orders[k] + 1.0),
    );
    let order = lo + case.between * (hi - lo);
    let f = [
        C64::new(case.force[0][0], case.force[0][1]),
        C64::new(case.force[1][0], case.force[1][1]),
    ];
    let h = Harmonic {
        order,
        fx: f[0],
        fy: f[1],
        torque,
    };
    let plant = Plant::of(system)?;
    let steady = plant.steady(&h)?;
    let mut reference: Vec<C64> = steady.rotor.to_vec();
    reference.extend(&steady.absorbers);
    let lin = Linear::of(system);
    let normalized = energy_normalized(&lin, omega, &modes, ZERO);
    let n = system.dof();
    let mut terms = Vec::new();
    for m in &normalized {
        if m.sign == 0 {
            return Err(Undecided(format!(
                "a mode with zero energy form (lambda = {}): Eq. (13) has no normalization for it",
                m.lambda
            )));
        }
        let phi = m.u.rows(n, n).into_owned();
        let (px, py, pmu) = (phi[0], phi[1], phi[2]);
        // conj(phi)^T F and phi^T F over the rotor rows x, y, mu
        let projection = px.conj() * f[0] + py.conj() * f[1] + pmu.conj() * torque;
        let plain = px * f[0] + py * f[1] + pmu * torque;
        terms.push((m.lambda, projection, plain, m.sign, phi));
    }
    Ok(Solved {
        order,
        reference: DVector::from_vec(reference),
        terms,
    })
}

fn parts(v: &DVector<C64>) -> Vec<f64> {
    v.iter().flat_map(|c| [c.re, c.im]).collect()
}

fn cases() -> BoxedStrategy<ForcedCase> {
    (
        arb_resolved_system().prop_filter(
            "no mode of zero energy form (the undamped layout does not flutter)",
            |system| !flutters(system),
        ),
        0.2f64..0.8,
        0usize..64,
        prop::array::uniform2(prop::array::uniform2(-1.0f64..1.0)),
    )
        .prop_map(|(system, between, gap, force)| ForcedCase {
            system,
            between,
            gap,
            force,
        })
        .boxed()
}

fn counterexample() -> Option<ForcedCase> {
    // above the bearing critical speed (about 14 rad/s here): the
    // backward translational modes carry negative energy
    let system = crate::system::SystemBuilder::new(2.0, 0.5, 400.0, 30.0)
        .group(3, 0.05, 0.3, 2.5, 0.0)
        .build()
        .ok()?;
    Some(ForcedCase {
        system,
        between: 0.5,
        gap: 0,
        force: [[1.0, 0.2], [-0.3, 0.7]],
    })
}

fn reference(case: &ForcedCase) -> Result<Reference, Undecided> {
    let s = solve(case)?;
    let scale = s.reference.norm();
    Ok(Reference {
        values: parts(&s.reference),
        scale,
    })
}

fn candidate(case: &ForcedCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let s = solve(case)?;
    let w = C64::new(0.0, s.order * case.system.rotor.speed);
    let mut q = DVector::from_element(s.reference.len(), C64::new(0.0, 0.0));
    let mut scale = 0.0;
    for (lambda, projection, plain, sign, phi) in &s.terms {
        // the mutants vary the corrected equation
        let e = match form {
            Form::Printed => 1.0,
            _ => f64::from(*sign),
        };
        let l = if form == Form::Mutant(Mutant::LambdaUnconjugated) {
            *lambda
        } else {
            lambda.conj()
        };
        let p = if form == Form::Mutant(Mutant::PhiUnconjugated) {
            *plain
        } else {
            *projection
        };
        let half = if form == Form::Mutant(Mutant::Half) {
            0.5
        } else {
            1.0
        };
        let coefficient = l * p * e * half / (w - lambda);
        scale += coefficient.norm() * phi.norm();
        q += phi * coefficient;
    }
    Ok(Candidate {
        values: parts(&q).into_iter().map(Some).collect(),
        scale,
    })
}

fn declared(case: &ForcedCase) -> Result<Declared<f64>, Undecided> {
    let s = solve(case)?;
    // truth - printed = sum (e_i - 1) term_i: the negative-energy
    // modes' terms, twice, with the sign turned
    let w = C64::new(0.0, s.order * case.system.rotor.speed);
    let mut missing = DVector::from_element(s.reference.len(), C64::new(0.0, 0.0));
    for (lambda, projection, _, sign, phi) in &s.terms {
        if *sign < 0 {
            missing -= phi * (lambda.conj() * projection * 2.0 / (w - lambda));
        }
    }
    Ok(Declared::Difference(parts(&missing)))
}

fn tolerance(case: &ForcedCase) -> Tolerance {
    // eigenvectors resolved to the cluster tolerance of the modal solve
    let _ = case;
    modal::CLUSTER
}

fn component(case: &ForcedCase, index: usize) -> String {
    let names = case.system.coordinates();
    format!(
        "{} of {}",
        ["Re", "Im"][index % 2],
        names.get(index / 2).map_or("?", String::as_str)
    )
}

/// The catalogue entry.
pub static CLAIM: Numeric<ForcedCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(declared),
    tolerance,
    case_budget: None,
    exact: None,
    component: Some(component),
};
