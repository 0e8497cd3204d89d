//! Beyond the paper: the damped limit of exact tuning. The paper's model is
//! undamped, and there a group of three or more absorbers tuned to an
//! order holds the rotor exactly still at it (claims s3-translation-tuning,
//! s3-rotation-tuning, s4-general-forces). Real absorbers have damping; as
//! their damping ratio `zeta` goes to zero the residual goes to zero in
//! proportion, with a slope set by the rotor's own dynamic stiffness
//! against the group's coupling to it.
//!
//! **The law, derived.** For one group of `N_g >= 3` evenly spaced
//! absorbers (mass `m`, arm `rho = l + r`) tuned to the forcing order `n`,
//! damped by `c = 2 zeta m n Omega` along their paths, the absorber's own
//! dynamic stiffness at `n Omega` is `d = i n Omega c`, and its rows of Eq.
//! (8) couple it to the rotor's forward whirl `W_f`, backward whirl `V =
//! conj(W_b)` and rotation `mu` with the factors `i (n + 1)^2 e^{-i beta}`,
//! `-i (n - 1)^2 e^{i beta}` and `-n^2 rho` (times `m Omega^2`). Eliminating
//! the group (its patterns `e^{+-i beta}`, `e^{+-2 i beta}` sum to zero for
//! `N_g >= 3`) adds `-N_g m^2 Omega^4 (n +- 1)^4 / (2 d)` to the rotor's
//! whirl rows and `-N_g m^2 Omega^4 n^4 rho^2 / d` to its rotation row; the
//! locked rotor's rows are `k_r - m_tot (n +- 1)^2 Omega^2` and `-n^2
//! Omega^2 J_tot`. As `d -> 0` the residual over the locked rotor's is
//! therefore
//!
//! - forward whirl: `zeta 4 n^2 |k_r - m_tot (n + 1)^2 Omega^2| / (N_g m
//!   (n + 1)^4 Omega^2)`,
//! - backward whirl: the same with `n - 1`,
//! - rotation: `zeta 2 J_tot / (N_g m rho^2)`: twice the damping ratio over
//!   the ratio of the group's inertia to the whole rotor's,
//!
//! to first order in `zeta`. For this one group the next order is small:
//! the damped row adds an imaginary part to a real one, so the modulus
//! departs from the first order by `r^2 / 2`, `r` the residual ratio.
//!
//! Reference: the full model's damped steady response
//! ([`crate::response::Plant`], which never forms these slopes) at the
//! tuned order to random complex `F_x, F_y, T`, each component over the
//! locked rotor's and over `zeta`. Candidate: the three slopes. Both are
//! compared in logarithms (base 10), so that each component is held to its
//! own relative accuracy: the slopes of a case can differ by decades.
//! Cases: one group of 3 to 8 absorbers at a tuning order from 1.5 to 10,
//! random rotors at 0.1 to 1 times their bearing critical speed (the whirl
//! rows' `(n +- 1) Omega` straddle it), no bearing damping, damping ratios
//! chosen so that the residual is `1e-6` to `1e-3` of the locked rotor's
//! (where the first order is the whole story to that accuracy).

use crate::claim::*;
use crate::response::{Harmonic, Plant};
use crate::system::strategy::arb_magnitude;
use crate::system::{Group, Rotor, System, SystemSpec};
use num_complex::Complex64 as C64;
use proptest::prelude::*;

crate::mutations! {
    /// The declared mutations.
    pub enum Mutant {
        SecondOrder = "second-order": "damping enters at second order: the residual over the locked rotor's is (slope zeta)^2, not slope zeta",
        BareDampingRatio = "bare-damping-ratio": "the residual ratio is 2 zeta whatever the rotor (the inertia and stiffness ratios forgotten)",
        SameWhirlFactor = "same-whirl-factor": "both whirls with the factor (n + 1) of the forward one",
        RotorAlone = "rotor-alone": "the rotor's own mass and inertia in the slopes instead of the totals with the absorbers (m_r, J_r for m_tot, J_tot)",
        HalfWhirl = "half-whirl": "the whirl slopes with 2 n^2 for 4 n^2 (the half in the whirl's definition dropped)",
    }
}

static META: Meta = Meta {
    id: "x-damped-limit",
    title: "with damping, a tuned group leaves a residual proportional to it",
    source: Source {
        equation: "Eq. (8)",
        section: "beyond §3",
    },
    statement: r"\frac{|W_f|}{|W_f^{lock}|} = \zeta \frac{4 n^2 |k_r - m_{tot}(n+1)^2\Omega^2|}{N_g m (n+1)^4 \Omega^2},\; \frac{|W_b|}{|W_b^{lock}|} = \zeta \frac{4 n^2 |k_r - m_{tot}(n-1)^2\Omega^2|}{N_g m (n-1)^4 \Omega^2},\; \frac{|\mu|}{|\mu^{lock}|} = \zeta \frac{2 J_{tot}}{N_g m \rho^2} \text{ to first order in } \zeta, \text{ for one group of } N_g \ge 3 \text{ tuned to the forcing order } n",
    printed: r"\text{(not in the paper: its model is undamped, and there the residual is zero)}",
    correction: None,
    reference: "the full model's damped steady response at the tuned order to random F_x, F_y, T: forward whirl, backward whirl and rotation, each over the locked rotor's and over the absorbers' damping ratio zeta (in log10)",
    candidate: "the first-order slopes derived from the group's rows of Eq. (8): the locked rotor's dynamic stiffness of each row over the group's coupling to it (in log10)",
    mutations: Mutant::LIST,
};

/// A rotor with one damped group tuned to the forcing order.
#[derive(Clone, Debug, serde::Serialize)]
pub struct DampedCase {
    /// The layout, its group damped.
    pub system: System,
    /// The tuning and forcing order.
    pub order: f64,
    /// The group's damping ratio at its order.
    pub zeta: f64,
    /// `F_x, F_y, T` as `[re, im]`.
    pub force: [[f64; 2]; 3],
}

/// The three slopes, `(n +- 1)` of the whirls as the form says.
fn slopes(case: &DampedCase, form: Form<Mutant>) -> [f64; 3] {
    let s = &case.system;
    let a = &s.absorbers[0];
    let (n, omega) = (case.order, s.rotor.speed);
    let count = s.absorbers.len() as f64;
    let k = s.rotor.bearing_stiffness;
    let (mass, inertia) = if form == Form::Mutant(Mutant::RotorAlone) {
        (s.rotor.mass, s.rotor.inertia)
    } else {
        (s.total_mass(), s.total_inertia())
    };
    let factor = if form == Form::Mutant(Mutant::HalfWhirl) {
        2.0
    } else {
        4.0
    };
    let whirl = |p: f64| {
        factor * n * n * (k - mass * p * p * omega * omega).abs()
            / (count * a.mass * p.powi(4) * omega * omega)
    };
    let backward = if form == Form::Mutant(Mutant::SameWhirlFactor) {
        n + 1.0
    } else {
        n - 1.0
    };
    [
        whirl(n + 1.0),
        whirl(backward),
        2.0 * inertia / (count * a.mass * a.arm() * a.arm()),
    ]
}

/// The group's damping for a damping ratio `zeta` at order `n`.
fn damping(mass: f64, n: f64, omega: f64, zeta: f64) -> f64 {
    2.0 * zeta * mass * n * omega
}

fn arb_damped_case() -> impl Strategy<Value = DampedCase> {
    (
        1.5f64..10.0,
        3u32..=8,
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(-1.0, 0.7),
            arb_magnitude(-3.0, -1.0),
            0.1f64..1.0,
        ),
        -6.0f64..-3.0,
        prop::array::uniform3(prop::array::uniform2(-1.0f64..1.0)),
    )
        .prop_filter_map(
            "a valid layout with a damping ratio the solve resolves",
            |(order, count, (mass, inertia, k, ratio, m_g, l_g), log_residual, force)| {
                let build = |zeta: f64| {
                    let m = m_g * mass;
                    let m_tot = mass + m * f64::from(count);
                    let speed = ratio * (k / m_tot).sqrt();
                    System::from_spec(SystemSpec {
                        rotor: Rotor {
                            mass,
                            inertia,
                            bearing_stiffness: k,
                            speed,
                            bearing_damping: 0.0,
                        },
                        groups: vec![Group {
                            count,
                            mass: m,
                            pivot_radius: l_g,
                            path_radius: None,
                            tuning_order: Some(order),
                            offset_deg: 0.0,
                            damping: damping(m, order, speed, zeta),
                        }],
                        absorbers: Vec::new(),
                        substructures: None,
                    })
                    .ok()
                };
                // the damping ratio that puts the largest residual ratio at
                // 10^log_residual, by the slopes of the undamped layout
                let probe = DampedCase {
                    system: build(0.0)?,
                    order,
                    zeta: 0.0,
                    force,
                };
                let largest = slopes(&probe, Form::Printed)
                    .iter()
                    .fold(0.0f64, |a, &b| a.max(b));
                let zeta = 10f64.powf(log_residual) / largest;
                if !(1e-9..=1e-2).contains(&zeta) {
                    return None;
                }
                Some(DampedCase {
                    system: build(zeta)?,
                    order,
                    zeta,
                    force,
                })
            },
        )
}

fn cases() -> BoxedStrategy<DampedCase> {
    arb_damped_case().boxed()
}

fn reference(case: &DampedCase) -> Result<Reference, Undecided> {
    let plant = Plant::of(&case.system)?;
    let c = |k: usize| C64::new(case.force[k][0], case.force[k][1]);
    let h = Harmonic {
        order: case.order,
        fx: c(0),
        fy: c(1),
        torque: c(2),
    };
    let locked = plant.locked(&h)?;
    let s = plant.steady(&h)?;
    let i = C64::i();
    let whirls = |r: &[C64; 3]| {
        (
            ((r[0] + i * r[1]) / 2.0).norm(),
            ((r[0] - i * r[1]) / 2.0).norm(),
        )
    };
    let (f_lock, b_lock) = whirls(&locked);
    let (f, b) = whirls(&s.rotor);
    if f_lock == 0.0 || b_lock == 0.0 || locked[2].norm() == 0.0 {
        return Err(Undecided("the locked rotor does not move".into()));
    }
    let values = vec![
        (f / f_lock / case.zeta).log10(),
        (b / b_lock / case.zeta).log10(),
        (s.rotor[2].norm() / locked[2].norm() / case.zeta).log10(),
    ];
    Ok(Reference { values, scale: 1.0 })
}

fn candidate(case: &DampedCase, form: Form<Mutant>) -> Result<Candidate, Undecided> {
    let mut v = slopes(case, form).to_vec();
    match form {
        Form::Mutant(Mutant::SecondOrder) => v.iter_mut().for_each(|x| *x = *x * *x * case.zeta),
        Form::Mutant(Mutant::BareDampingRatio) => v = vec![2.0; 3],
        _ => {}
    }
    Ok(Candidate::all(v.iter().map(|x| x.log10()).collect(), 1.0))
}

fn tolerance(case: &DampedCase) -> Tolerance {
    // each row is W / W_lock = -(d Z / T) / (1 - d Z / T) with d Z / T
    // imaginary (d = i n Omega c, the undamped rotor's row Z and the
    // coupling T real): the modulus departs from the first order by the
    // factor 1 / sqrt(1 + r^2), r the residual ratio, so by r^2 / 2
    // (bounded here by r^2). The round-off of the group's undamped
    // stiffness m Omega^2 (l / r - n^2) is real, orthogonal to the
    // damping 2 i zeta m n^2 Omega^2: it moves the modulus by r eps /
    // zeta, the slope times eps. A relative error delta is at most
    // delta in log10 (log10(1 + delta) < delta)
    let slope = slopes(case, Form::Printed)
        .iter()
        .fold(0.0f64, |a, &b| a.max(b));
    let r = slope * case.zeta;
    let roundoff = Tolerance::roundoff(16 * case.system.dof()).rel;
    Tolerance {
        abs: r * r + roundoff * (1.0 + slope),
        rel: 0.0,
    }
}

fn component(_case: &DampedCase, index: usize) -> String {
    [
        "log10 of the forward whirl at the tuned order over the locked rotor's, per unit damping ratio",
        "log10 of the backward whirl at the tuned order over the locked rotor's, per unit damping ratio",
        "log10 of the rotation at the tuned order over the locked rotor's, per unit damping ratio",
    ][index.min(2)]
    .to_string()
}

/// The catalogue entry.
pub static CLAIM: Numeric<DampedCase, Mutant> = Numeric {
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
