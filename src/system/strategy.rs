//! Proptest strategies that make cases, shared by `cpva verify` and the
//! tests (the binary draws from them with a seeded runner).
//!
//! They sample where the claims bite: small `N` often, harmonic orders near
//! multiples of `N`, coefficients over six decades with random signs and
//! some exact zeros.

use super::Substructures;
use proptest::prelude::*;
use serde::Serialize;
use std::f64::consts::TAU;

/// Number of substructures `N` for force and torque checks: 1 to 6 half of
/// the time, up to 16 often, up to 64 sometimes.
pub fn arb_n_blades() -> impl Strategy<Value = u32> {
    prop_oneof![
        5 => 1u32..=6,
        3 => 7u32..=16,
        2 => 17u32..=64,
    ]
}

/// `N` for the cyclic sums, which cost only `N` terms: also very large `N`,
/// including a prime and a power of two near a million.
pub fn arb_n_cyclic() -> impl Strategy<Value = u64> {
    prop_oneof![
        4 => 1u64..=6,
        3 => 7u64..=64,
        2 => 65u64..=1000,
        1 => prop::sample::select(vec![1_000_000u64, 999_983, 1 << 20]),
    ]
}

/// An integer order near a multiple of `n` (`m n + d`, `|m| <= 3`,
/// `|d| <= 2`), or a large arbitrary one, negative and zero included.
pub fn arb_order_near_multiple(n: u64) -> impl Strategy<Value = i64> {
    let n = n as i64;
    prop_oneof![
        7 => (-3i64..=3, -2i64..=2).prop_map(move |(m, d)| m * n + d),
        2 => (-1_000_000_000i64..=1_000_000_000).prop_map(move |m| m * n),
        1 => -1_000_000_000_000i64..=1_000_000_000_000,
    ]
}

/// A Fourier coefficient: zero one time in five, else `+-10^u`, `u` in
/// `[-3, 3]`.
pub fn arb_coefficient() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        4 => (any::<bool>(), -3.0f64..3.0).prop_map(|(neg, e)| {
            let v = 10f64.powf(e);
            if neg { -v } else { v }
        }),
    ]
}

/// A positive physical magnitude spread over the decades `[lo, hi]` of 10.
pub fn arb_magnitude(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..hi).prop_map(|e| 10f64.powf(e))
}

/// An angle in `[0, 2 pi)`.
pub fn arb_angle() -> impl Strategy<Value = f64> {
    0.0..TAU
}

/// N identical substructures with Fourier coefficients up to the truncation
/// `I = 3N + 2 + extra`, `extra` in `0..=3`; radius `L` over two decades.
pub fn arb_substructures() -> impl Strategy<Value = Substructures> {
    (arb_n_blades(), 0usize..=3).prop_flat_map(|(n, extra)| {
        let len = 3 * n as usize + 2 + extra + 1;
        let coefficients = || prop::collection::vec(arb_coefficient(), len);
        (
            Just(n),
            arb_magnitude(-1.0, 1.0),
            coefficients(),
            coefficients(),
            coefficients(),
            coefficients(),
        )
            .prop_map(|(n, radius, p, mut q, s, mut t)| {
                q[0] = 0.0;
                t[0] = 0.0;
                Substructures {
                    n,
                    radius,
                    p,
                    q,
                    s,
                    t,
                    deviations: Vec::new(),
                }
            })
    })
}

/// A §2 case: substructures, mean speed `Omega`, rotor angle
/// `theta = Omega t`, and a free angle for identities that hold at any
/// spacing.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LoadCase {
    /// The substructures and their loads.
    pub loads: Substructures,
    /// Mean rotor speed `Omega` (rad/s).
    pub omega: f64,
    /// Rotor angle `theta = Omega t` in `[0, 2 pi)`.
    pub theta: f64,
    /// An arbitrary angle, not on the cyclic grid.
    pub psi_free: f64,
}

/// A [`LoadCase`]: `Omega` over three decades.
pub fn arb_load_case() -> impl Strategy<Value = LoadCase> {
    (
        arb_substructures(),
        arb_magnitude(0.0, 3.0),
        arb_angle(),
        arb_angle(),
    )
        .prop_map(|(loads, omega, theta, psi_free)| LoadCase {
            loads,
            omega,
            theta,
            psi_free,
        })
}

impl LoadCase {
    /// A case with every coefficient zero but the ones given as
    /// `(list, order, value)` with `list` one of `'p'`, `'q'`, `'s'`, `'t'`:
    /// the small, readable counterexamples that claims store.
    pub fn sparse(n: u32, terms: &[(char, usize, f64)]) -> Self {
        let len = 3 * n as usize + 3;
        let mut loads = Substructures {
            n,
            radius: 1.0,
            p: vec![0.0; len],
            q: vec![0.0; len],
            s: vec![0.0; len],
            t: vec![0.0; len],
            deviations: Vec::new(),
        };
        for &(list, order, value) in terms {
            let target = match list {
                'p' => &mut loads.p,
                'q' => &mut loads.q,
                's' => &mut loads.s,
                _ => &mut loads.t,
            };
            target[order] = value;
        }
        LoadCase {
            loads,
            omega: 1.0,
            theta: 0.3,
            psi_free: 0.9,
        }
    }
}

/// A random rotor-absorber layout: rotor parameters over decades, up to
/// three groups (counts 1 to 6, tuning orders near small multiples of the
/// count plus or minus one, random offsets) and up to three single
/// absorbers (mistuned, unevenly placed).
pub fn arb_system() -> impl Strategy<Value = crate::system::System> {
    use crate::system::{Group, Rotor, Single, SystemSpec};
    let rotor = (
        arb_magnitude(0.0, 3.0),
        arb_magnitude(-1.0, 2.0),
        arb_magnitude(3.0, 7.0),
        arb_magnitude(0.0, 3.0),
    )
        .prop_map(|(mass, inertia, bearing_stiffness, speed)| Rotor {
            mass,
            inertia,
            bearing_stiffness,
            speed,
            bearing_damping: 0.0,
        });
    let group = (
        1u32..=6,
        arb_magnitude(-2.0, 0.0),
        0.1f64..1.0,
        1i32..=3,
        -1i32..=1,
        0.0f64..360.0,
    )
        .prop_map(|(count, mass, pivot_radius, j, d, offset_deg)| {
            let order = f64::from((j * count as i32 + d).max(1));
            Group::tuned(count, mass, pivot_radius, order, offset_deg)
        });
    let single = (
        arb_magnitude(-2.0, 0.0),
        0.1f64..1.0,
        0.5f64..8.0,
        0.0f64..360.0,
    )
        .prop_map(|(mass, pivot_radius, order, angle_deg)| Single {
            mass,
            pivot_radius,
            path_radius: Some(pivot_radius / (order * order)),
            tuning_order: None,
            angle_deg,
            damping: 0.0,
        });
    (
        rotor,
        prop::collection::vec(group, 0..=3),
        prop::collection::vec(single, 0..=3),
    )
        .prop_filter_map("pivots must not coincide", |(rotor, groups, absorbers)| {
            crate::system::System::from_spec(SystemSpec {
                rotor,
                groups,
                absorbers,
                substructures: None,
            })
            .ok()
        })
}

/// A balanced, undamped layout for the modal claims: one to three groups
/// of two to six evenly spaced absorbers each (no single absorbers: a
/// layout that is not balanced has no rigid-body rotation about `q = 0`),
/// tuning orders over `0.5..6`, each absorber's mass from a thousandth to
/// a tenth of the rotor's (the range of practice, and couplings the modal
/// classification resolves), rotor parameters over decades, and the speed
/// from a tenth to five times the bearing critical speed `sqrt(k_r /
/// m_tot)`, so that both sides of it are drawn.
///
/// The values the modal statements treat apart are drawn with positive
/// probability (see [`arb_group_layout`]): groups sharing an order, order
/// 1, integer and half-integer orders, offsets of 0, 45 and 90 degrees,
/// and speeds just across the bearing critical speed and just across the
/// speed where the stiffness loses definiteness.
pub fn arb_balanced_system() -> impl Strategy<Value = crate::system::System> {
    arb_group_layout(2..=6, 0.5..6.0)
}

/// How far across the bearing critical speed (and the speed where the
/// stiffness loses definiteness) the layouts of [`arb_group_layout`] are
/// drawn, relative to it. At the critical speed
/// itself the locked rotor's whirls in the rotating frame are at orders 0
/// and 2, so its steady response there has no finite value, and the free
/// model has a second zero eigenvalue near it (its stiffness loses
/// definiteness): a speed no statement of the paper speaks of.
pub const ACROSS_CRITICAL: f64 = 1e-3;

/// A tuning order in `orders`: continuous most of the time, an integer of
/// the range one time in eight, a half-integer one time in eight, and
/// order 1 (where a whirl's coupling vanishes) one time in sixteen where
/// the range holds it.
pub fn arb_order(orders: std::ops::Range<f64>) -> BoxedStrategy<f64> {
    let (lo, hi) = (orders.start, orders.end);
    let grid = |offset: f64| -> Vec<f64> {
        let first = (lo - offset).ceil() as i64;
        (first..)
            .map(|k| k as f64 + offset)
            .take_while(|&n| n < hi)
            .collect()
    };
    let mut choices: Vec<(u32, BoxedStrategy<f64>)> = vec![(12, orders.clone().boxed())];
    for (weight, values) in [(2, grid(0.0)), (2, grid(0.5))] {
        if !values.is_empty() {
            choices.push((weight, prop::sample::select(values).boxed()));
        }
    }
    if orders.contains(&1.0) {
        choices.push((1, Just(1.0).boxed()));
    }
    prop::strategy::Union::new_weighted(choices).boxed()
}

/// An offset in degrees: anywhere one time in two, else 0, 45 or 90.
pub fn arb_offset_deg() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => 0.0f64..360.0,
        1 => prop::sample::select(vec![0.0, 45.0, 90.0]),
    ]
}

/// The layouts of [`arb_balanced_system`] with groups of `counts`
/// absorbers tuned to `orders` ([`arb_order`], offsets [`arb_offset_deg`]);
/// one time in four a group after the first takes the order of the group
/// before it (absorbers split over two radii), and one time in eight each
/// the rotor turns just across its bearing critical speed or just across
/// the speed where its stiffness loses definiteness
/// ([`super::Linear::definiteness_speed`]), [`ACROSS_CRITICAL`] below or
/// above it.
pub fn arb_group_layout(
    counts: std::ops::RangeInclusive<u32>,
    orders: std::ops::Range<f64>,
) -> impl Strategy<Value = crate::system::System> {
    use crate::system::Group;
    let group = (
        counts,
        arb_magnitude(-3.0, -1.0),
        0.1f64..1.0,
        arb_order(orders),
        arb_offset_deg(),
        prop::bool::weighted(0.25),
    )
        .prop_map(|(count, mass, pivot_radius, order, offset_deg, shares)| {
            let group = Group::tuned(count, mass, pivot_radius, order, offset_deg);
            (group, shares)
        });
    // the speed as a ratio to the bearing critical speed, or (a negative
    // code) just across the speed where the stiffness loses definiteness
    let ratio = prop_oneof![
        6 => arb_magnitude(-1.0, 0.7),
        1 => prop::sample::select(vec![1.0 - ACROSS_CRITICAL, 1.0 + ACROSS_CRITICAL]),
        1 => prop::sample::select(vec![-(1.0 - ACROSS_CRITICAL), -(1.0 + ACROSS_CRITICAL)]),
    ];
    (
        arb_magnitude(0.0, 3.0),
        arb_magnitude(-1.0, 2.0),
        arb_magnitude(3.0, 7.0),
        ratio,
        prop::collection::vec(group, 1..=3),
    )
        .prop_filter_map(
            "pivots must not coincide",
            |(mass, inertia, bearing_stiffness, ratio, drawn)| {
                let mut groups: Vec<Group> = Vec::with_capacity(drawn.len());
                for (mut g, shares) in drawn {
                    // the absorbers' masses were drawn relative to the rotor's
                    g.mass *= mass;
                    if shares && let Some(before) = groups.last() {
                        g.tuning_order = before.tuning_order;
                    }
                    groups.push(g);
                }
                if ratio > 0.0 {
                    return rotor_at_ratio(mass, inertia, bearing_stiffness, ratio, groups, None);
                }
                let at_critical =
                    rotor_at_ratio(mass, inertia, bearing_stiffness, 1.0, groups.clone(), None)?;
                let critical = at_critical.rotor.speed;
                let definiteness =
                    super::Linear::of(&at_critical).definiteness_speed(critical)? / critical;
                rotor_at_ratio(
                    mass,
                    inertia,
                    bearing_stiffness,
                    -ratio * definiteness,
                    groups,
                    None,
                )
            },
        )
}

/// An undamped rotor of `mass`, `inertia` and `bearing_stiffness` turning
/// at `ratio` times its bearing critical speed `sqrt(k_r / m_tot)` (the
/// absorbers' mass counted in `m_tot`), carrying `groups` and the
/// substructures if any; `None` for a layout the file's rules refuse.
pub fn rotor_at_ratio(
    mass: f64,
    inertia: f64,
    bearing_stiffness: f64,
    ratio: f64,
    groups: Vec<crate::system::Group>,
    substructures: Option<Substructures>,
) -> Option<crate::system::System> {
    use crate::system::{Rotor, SystemSpec};
    let m_tot = mass
        + groups
            .iter()
            .map(|g| g.mass * f64::from(g.count))
            .sum::<f64>();
    crate::system::System::from_spec(SystemSpec {
        rotor: Rotor {
            mass,
            inertia,
            bearing_stiffness,
            speed: ratio * (bearing_stiffness / m_tot).sqrt(),
            bearing_damping: 0.0,
        },
        groups,
        absorbers: Vec::new(),
        substructures,
    })
    .ok()
}

/// A layout of [`arb_system`] with viscous damping: on the bearing and on
/// the absorbers' paths, zero one time in four, else over three decades.
pub fn arb_damped_system() -> impl Strategy<Value = crate::system::System> {
    let damping = || prop_oneof![1 => Just(0.0), 3 => arb_magnitude(-1.0, 2.0)];
    (arb_system(), damping(), damping()).prop_map(|(mut system, bearing, path)| {
        system.rotor.bearing_damping = bearing * system.rotor.mass;
        for a in &mut system.absorbers {
            a.damping = path * a.mass;
        }
        system
    })
}

/// One reaction at one angle.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReactionCase {
    /// Radial reaction `R_1`.
    pub r1: f64,
    /// Tangential reaction `R_2`.
    pub r2: f64,
    /// Angle `psi` of the substructure from `e1`.
    pub psi: f64,
}

/// Radial and tangential reactions over six decades, at an arbitrary angle
/// or at a cyclic angle `psi_k`.
pub fn arb_reaction_case() -> impl Strategy<Value = ReactionCase> {
    let cyclic = (arb_n_blades(), 0u32..64)
        .prop_map(|(n, k)| TAU * f64::from(k % n) / f64::from(n))
        .boxed();
    let angle = prop_oneof![arb_angle().boxed(), cyclic];
    (arb_coefficient(), arb_coefficient(), angle).prop_map(|(r1, r2, psi)| ReactionCase {
        r1,
        r2,
        psi,
    })
}
