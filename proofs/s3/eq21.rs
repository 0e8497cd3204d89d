//! §3.2, Eq. (21): the steady part of the rotational response.
//!
//! The steady torque `-N L S_0` of Eq. (7) accelerates the rotor; Eq. (21)
//! gives the quadratic drift of `mu` and the constant offset of the
//! absorbers. Two checks:
//!
//! - numerically, on the model's own rows: the drift and offset of each form
//!   are put into the linear model of Eq. (8) (its matrices `M`, `G`, `K`
//!   from the Lagrangian's closed form, not retyped), `M q'' + Omega G q' +
//!   K q`, at two times, and compared with the generalized force of the
//!   steady torque, `(0, 0, T_0, 0, ..., 0)`; over random rotors and one
//!   balanced group of 2 to 6 absorbers, with random `G_2`, `G_3`;
//! - exactly: the steady part substituted into Eqs. (20a)-(20b) (one group;
//!   `l_g = n_g^2 r_g`), with `G_1 = Num / Den` from Eq. (21c) cleared of its
//!   denominator, must leave no residual.

use crate::algebra::derivation::Derivation;
use crate::algebra::{Poly, Sym, Trig};
use crate::claim::exact::{self, Derived, ExactReport};
use crate::claim::*;
use crate::system::exact::absorber::{l_plus_r, n2, omega2};
use crate::system::{Linear, System, SystemBuilder};
use proptest::prelude::*;
use serde::Serialize;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        WithoutHalf = "without-half": "t^2 coefficient -(l_g Omega^2)/(r_g (l_g + r_g)) G_1, without the 1/2",
        PrintedOffsetSign = "printed-offset-sign": "the corrected drift with the printed offset -G_1",
    }
}

static META: Meta = Meta {
    id: "eq21",
    title: "the steady drift of the rotational response",
    source: Source {
        equation: "Eq. (21)",
        section: "§3.2",
    },
    statement: r"\mu = a t^2 + G_2 t + G_3,\ \bar{s}_g = c \text{ solve Eqs. (20a)-(20b) under the steady torque } -NLS_0",
    printed: r"\mu(t) = \frac{l_g}{r_g} (l_g + r_g) G_1 t^2 + G_2 t + G_3 + \sum_{j=1}^{\infty} E_j \sin(jN\Omega t), \quad (21a) \qquad \bar{s}_g(t) = -G_1 + \sum_{j=1}^{\infty} H_{g,j} \sin(jN\Omega t), \quad (21b) \qquad G_1 = \frac{NLS_0 r_g (l_g + r_g)}{\left[J_r + \sum_{g=1}^p N_g m_g (l_g + r_g)^2 \right] l_g \Omega^2} \quad (21c)",
    correction: Some(Correction {
        latex: r"\mu(t) = -\frac{l_g\,\Omega^2}{2 r_g (l_g + r_g)} G_1 t^2 + G_2 t + G_3 + \dots = -\frac{N L S_0}{2\left[J_r + \sum_g N_g m_g (l_g+r_g)^2\right]} t^2 + \dots, \qquad \bar{s}_g(t) = +G_1 + \dots, \qquad G_1 \text{ as in (21c)}",
        why: "Substituted into Eqs. (20a)-(20b), the printed drift leaves a residual: its t^2 coefficient (l_g/r_g)(l_g + r_g) G_1 has the dimension length^2 where mu is an angle (the factor should be l_g Omega^2 / (2 r_g (l_g + r_g))), and with G_1 as in (21c) the absorber offset is +G_1, not -G_1. Corrected, the rotor (with the absorbers' inertia) accelerates uniformly under the steady torque and each group sits at a constant offset.",
        kind: ErratumKind::Error,
        difference: r"\mu_{\text{printed}} - \mu = \left[\frac{l_g}{r_g}(l_g + r_g) + \frac{l_g\,\Omega^2}{2 r_g (l_g + r_g)}\right] G_1 t^2, \qquad \bar{s}_{g,\text{printed}} - \bar{s}_g = -2 G_1",
    }),
    reference: "the generalized force of the steady torque, (0, 0, T_0, 0, ...); exactly: Eqs. (20a)-(20b) with the steady torque, cleared of denominators",
    candidate: "the model's rows M q'' + Omega G q' + K q at the drift and offset of Eq. (21), at two times; exactly: the residual left by the steady part of Eq. (21)",
    mutations: Mutant::LIST,
};

fn p(name: &str) -> Poly {
    Poly::sym(name)
}

/// The residuals of (20a) and (20b), both multiplied by `W = 2 (l_g + r_g)`
/// and with `G_1 = Num / Den` cleared: `alpha Num + beta Den` for each
/// residual `alpha G_1 + beta`.
fn residuals(form: Form<Mutant>) -> Vec<Option<Trig>> {
    let g1p = Poly::var(Sym::new("G_{1}"));
    let w = &Poly::int(2) * &l_plus_r();
    // W * mu'' and the offset c, per form
    let (w_mu_dd, offset) = match form {
        // mu = n^2 (l + r) G1 t^2: mu'' = 2 n^2 (l + r) G1
        Form::Printed => (
            &w * &(&(&Poly::int(2) * &n2()) * &(&l_plus_r() * &g1p)),
            -&g1p,
        ),
        // mu = -n^2 Omega^2 G1 t^2 / (2 (l + r)): W mu'' = -2 n^2 Omega^2 G1
        Form::Corrected => (&Poly::int(-2) * &(&(&n2() * &omega2()) * &g1p), g1p.clone()),
        Form::Mutant(Mutant::WithoutHalf) => {
            (&Poly::int(-4) * &(&(&n2() * &omega2()) * &g1p), g1p.clone())
        }
        Form::Mutant(_) => (&Poly::int(-2) * &(&(&n2() * &omega2()) * &g1p), -&g1p),
    };
    residuals_of(&w_mu_dd, &offset, true)
}

/// What the correction declares (derived minus printed): the printed drift
/// and offset minus the corrected ones, in closed form, substituted into
/// the torque-free left-hand sides of (20a)-(20b) (which are linear), with
/// the sign turned.
fn declared() -> Vec<Trig> {
    let g1p = Poly::var(Sym::new("G_{1}"));
    // W times the second derivative of [n^2 (l + r) + n^2 Omega^2 / (2 (l + r))] G1 t^2
    let w_mu_dd = &(&(&Poly::int(4) * &n2()) * &(&l_plus_r() * &l_plus_r()))
        + &(&Poly::int(2) * &(&n2() * &omega2()));
    let w_mu_dd = &w_mu_dd * &g1p;
    let offset = &Poly::int(-2) * &g1p;
    residuals_of(&w_mu_dd, &offset, false)
        .into_iter()
        .map(|r| -&r.unwrap_or_else(Trig::zero))
        .collect()
}

/// The residuals of (20a)-(20b) for a steady solution with `W mu''` and
/// offset `c` (polynomials in `G_1`), with or without the steady torque.
fn residuals_of(w_mu_dd: &Poly, offset: &Poly, torque: bool) -> Vec<Option<Trig>> {
    let g1 = Sym::new("G_{1}");
    let w = &Poly::int(2) * &l_plus_r();
    let nm = &p("N_g") * &p("m_g");
    let j_total = &p("J_r") + &(&nm * &(&l_plus_r() * &l_plus_r()));
    let steady_torque = if torque {
        &-&Poly::int(1) * &(&(&p("N") * &p("L")) * &p("S_{0}"))
    } else {
        Poly::zero()
    };
    let num = &(&(&p("N") * &p("L")) * &p("S_{0}")) * &l_plus_r();
    let den = &(&j_total * &n2()) * &omega2();
    // (20a) * W: J mu'' W + N m (l + r) W s'' - W T, with s'' = 0
    let r_a = &(&j_total * w_mu_dd) - &(&w * &steady_torque);
    // (20b) * W: N m (l + r) W mu'' + N m W s'' + Omega^2 N m n^2 W s
    let r_b = &(&nm * &(&l_plus_r() * w_mu_dd)) + &(&(&omega2() * &(&nm * &n2())) * &(&w * offset));
    // l_g = n_g^2 r_g (the definition of n_g), then G_1 = Num / Den cleared
    let l_g = Sym::new("l_g");
    let l_value = &n2() * &p("r_g");
    let clear = |r: &Poly| {
        let alpha = r.derivative(g1);
        let beta = r.substitute(g1, &Poly::zero());
        (&(&alpha * &num) + &(&beta * &den)).substitute(l_g, &l_value)
    };
    vec![
        Some(Trig::constant(clear(&r_a))),
        Some(Trig::constant(clear(&r_b))),
    ]
}

fn exact_check() -> ExactReport {
    exact::judge(
        &META,
        "steady part of Eq. (21) in Eqs. (20a)-(20b), one group, denominators cleared",
        &[()],
        |_| "one group".to_string(),
        |_, record| {
            let mut derivation = Derivation::new("eq21");
            if record {
                let show = |form: Form<Mutant>| {
                    let r = residuals(form);
                    let latex = |k: usize| r[k].as_ref().map(Trig::latex).unwrap_or_default();
                    format!(
                        r"\text{{(20a): }} {} \qquad \text{{(20b): }} {}",
                        latex(0),
                        latex(1)
                    )
                };
                derivation.step(
                    "residuals of the corrected drift (both zero)",
                    show(Form::Corrected),
                );
                derivation.step("residuals of the printed drift", show(Form::Printed));
            }
            Ok(Derived {
                parts: vec![Trig::zero(), Trig::zero()],
                derivation,
            })
        },
        |_, form| Ok(residuals(form)),
        |_| Ok(Declared::Difference(declared())),
    )
}

/// A rotor with one balanced group under a steady torque, and the
/// constants of the drift.
#[derive(Clone, Debug, Serialize)]
pub struct DriftCase {
    /// The system.
    pub system: System,
    /// The steady torque `T_0 = -N L S_0`.
    pub torque: f64,
    /// The free constants `G_2` (rad/s) and `G_3` (rad) of the drift.
    pub g2: f64,
    /// See `g2`.
    pub g3: f64,
    /// The times at which the rows are compared.
    pub times: [f64; 2],
}

fn arb_drift_case() -> impl Strategy<Value = DriftCase> {
    use crate::system::strategy::{arb_angle, arb_magnitude};
    (
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(0.0, 3.0),
        ),
        (
            2u32..=6,
            arb_magnitude(-2.0, 0.0),
            0.1f64..1.0,
            0.5f64..8.0,
            arb_angle(),
        ),
        (arb_magnitude(-2.0, 3.0), any::<bool>()),
        (-1.0f64..1.0, -1.0f64..1.0, 0.01f64..3.0),
    )
        .prop_filter_map(
            "a valid layout",
            |(
                (mass, inertia, k, speed),
                (count, m, pivot, order, offset),
                (t, sign),
                (g2, g3, later),
            )| {
                let system = SystemBuilder::new(mass, inertia, k, speed)
                    .group(count, m, pivot, order, offset.to_degrees())
                    .build()
                    .ok()?;
                let period = std::f64::consts::TAU / speed;
                Some(DriftCase {
                    torque: if sign { t } else { -t },
                    g2: g2 * speed,
                    g3,
                    times: [0.0, later * period],
                    system,
                })
            },
        )
}

impl DriftCase {
    /// `J = J_r + sum N_g m_g (l_g + r_g)^2`, `l_g`, `r_g`, and `G_1` of
    /// Eq. (21c) (with `N L S_0 = -T_0`).
    fn constants(&self) -> (f64, f64, f64, f64) {
        let a = &self.system.absorbers[0];
        let (l, r) = (a.pivot_radius, a.path_radius);
        let j = self.system.total_inertia();
        let o2 = self.system.rotor.speed * self.system.rotor.speed;
        let g1 = -self.torque * r * (l + r) / (j * l * o2);
        (j, l, r, g1)
    }

    /// `(q, q', q'')` at time `t` of the drift `mu = c t^2 + G_2 t + G_3`
    /// with every absorber at `offset`.
    fn state(&self, c: f64, offset: f64, t: f64) -> [Vec<f64>; 3] {
        let n = self.system.dof();
        let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        q[2] = c * t * t + self.g2 * t + self.g3;
        qd[2] = 2.0 * c * t + self.g2;
        qdd[2] = 2.0 * c;
        for v in &mut q[3..] {
            *v = offset;
        }
        [q, qd, qdd]
    }

    /// The model's rows at `(q, q', q'')`: `M q'' + (D + Omega G) q' + (K +
    /// Omega H) q`, one vector per time, concatenated.
    fn rows(&self, c: f64, offset: f64) -> (Vec<f64>, f64) {
        let lin = Linear::of(&self.system);
        let omega = self.system.rotor.speed;
        let damping = &lin.D + &lin.G * omega;
        let stiffness = &lin.stiffness(omega) + &lin.H * omega;
        let mut values = Vec::new();
        let mut scale = 0.0;
        for &t in &self.times {
            let [q, qd, qdd] = self.state(c, offset, t);
            let (q, qd, qdd) = (
                nalgebra::DVector::from_vec(q),
                nalgebra::DVector::from_vec(qd),
                nalgebra::DVector::from_vec(qdd),
            );
            let terms = [&lin.M * &qdd, &damping * &qd, &stiffness * &q];
            // the size of every product summed, before anything cancels
            // (the balanced group's terms cancel in the rows of x and y)
            let sizes = [
                lin.M.abs() * qdd.abs(),
                damping.abs() * qd.abs(),
                stiffness.abs() * q.abs(),
            ];
            for k in 0..q.len() {
                values.push(terms.iter().map(|v| v[k]).sum());
                scale += sizes.iter().map(|v| v[k]).sum::<f64>();
            }
            // the entries of the mu column in the rows of x and y are
            // themselves sums over the absorbers that cancel for a balanced
            // group: their round-off is relative to sum m (l + r)
            let inertial: f64 = self.system.absorbers.iter().map(|a| a.mass * a.arm()).sum();
            scale +=
                inertial * (qdd[2].abs() + 2.0 * omega * qd[2].abs() + omega * omega * q[2].abs());
        }
        (values, scale)
    }
}

fn cases() -> BoxedStrategy<DriftCase> {
    arb_drift_case().boxed()
}

fn counterexample() -> Option<DriftCase> {
    // four absorbers tuned to order 4 on a rotor at 100 rad/s, 1 N m
    let system = SystemBuilder::new(10.0, 1.0, 1.0e5, 100.0)
        .group(4, 0.1, 0.2, 4.0, 0.0)
        .build()
        .ok()?;
    Some(DriftCase {
        system,
        torque: -1.0,
        g2: 0.0,
        g3: 0.0,
        times: [0.0, std::f64::consts::TAU / 100.0],
    })
}

fn reference(case: &DriftCase) -> Result<Reference, Undecided> {
    let n = case.system.dof();
    let mut values = vec![0.0; 2 * n];
    values[2] = case.torque;
    values[n + 2] = case.torque;
    Ok(Reference {
        values,
        scale: 2.0 * case.torque.abs(),
    })
}

fn candidate(case: &DriftCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let (_, l, r, g1) = case.constants();
    let o2 = case.system.rotor.speed * case.system.rotor.speed;
    // the t^2 coefficient and the offset of each form
    let (c, offset) = match form {
        // (21a)-(21b) as printed: (l/r)(l + r) G_1 t^2, offset -G_1
        Form::Printed => (l / r * (l + r) * g1, -g1),
        // corrected: -(l Omega^2 / (2 r (l + r))) G_1 t^2, offset +G_1
        Form::Corrected => (-l * o2 / (2.0 * r * (l + r)) * g1, g1),
        Form::Mutant(Mutant::WithoutHalf) => (-l * o2 / (r * (l + r)) * g1, g1),
        Form::Mutant(_printed_offset_sign) => (-l * o2 / (2.0 * r * (l + r)) * g1, -g1),
    };
    let (values, scale) = case.rows(c, offset);
    Ok(Candidate::all(values, scale))
}

fn case_declared(case: &DriftCase) -> Result<Declared<f64>, Undecided> {
    // printed minus corrected, in closed form: the t^2 coefficient
    // [(l/r)(l + r) + l Omega^2 / (2 r (l + r))] G_1 and the offset
    // -2 G_1; through the model's rows (linear), with the sign turned
    let (_, l, r, g1) = case.constants();
    let o2 = case.system.rotor.speed * case.system.rotor.speed;
    let dc = (l / r * (l + r) + l * o2 / (2.0 * r * (l + r))) * g1;
    let mut shifted = case.clone();
    shifted.g2 = 0.0;
    shifted.g3 = 0.0;
    let (rows, _) = shifted.rows(dc, -2.0 * g1);
    Ok(Declared::Difference(rows.into_iter().map(|v| -v).collect()))
}

fn tolerance(case: &DriftCase) -> Tolerance {
    Tolerance::roundoff(16 * case.system.dof())
}

fn component(case: &DriftCase, index: usize) -> String {
    let n = case.system.dof();
    let row = match index % n {
        0 => "x".to_string(),
        1 => "y".to_string(),
        2 => "mu".to_string(),
        k => format!("s of {}", case.system.absorbers[k - 3].origin),
    };
    format!("row {row} at t = {:.3e}", case.times[index / n])
}

/// The catalogue entry.
pub static CLAIM: Numeric<DriftCase, Mutant> = Numeric {
    meta: &META,
    cases,
    counterexample,
    reference,
    candidate,
    declared: Some(case_declared),
    tolerance,
    case_budget: None,
    exact: Some(Exact {
        check: exact_check,
        general: false,
    }),
    component: Some(component),
};
