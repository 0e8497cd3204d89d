//! Cases for the tuning claims: a rotor with `N` substructures, a harmonic
//! `j`, and groups of absorbers each tuned to one order with a role.

use super::{Harmonic, Plant, ResponseError, Steady};
use crate::system::strategy::{arb_magnitude, rotor_at_ratio};
use crate::system::{Group, NetLoads, Rotor, Substructures, System, SystemSpec};
use num_complex::Complex64 as C64;
use proptest::prelude::*;
use serde::Serialize;

/// What order a group is tuned to, for harmonic `j` of `N` substructures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Role {
    /// `jN - 1`: the order of `A_j`.
    Minus,
    /// `jN + 1`: the order of `B_j`.
    Plus,
    /// `jN`: the order of `E_j`.
    Rotation,
    /// Order 1 (unity tuning).
    Unity,
    /// `N - 1`, the first harmonic's (another harmonic's when `j >= 2`).
    FirstMinus,
    /// `N + 1`.
    FirstPlus,
    /// An order drawn at random, `0.5` to `(j + 1) N + 2`.
    Other,
}

/// A tuning case.
#[derive(Clone, Debug, Serialize)]
pub struct TuningCase {
    /// The rotor, its groups (one per role, in order) and substructures.
    pub system: System,
    /// The harmonic.
    pub j: u32,
    /// Each group's role.
    pub roles: Vec<Role>,
}

/// One of the three amplitudes of harmonic `j` the paper's tuning
/// sentences name: `A_j`, the forward whirl at order `jN - 1`; `B_j`, the
/// backward whirl at `jN + 1`; `E_j`, the rotation at `jN`. Where the
/// orders of two harmonics meet (`N = 1, 2`) the other whirl at the same
/// order belongs to another harmonic (at `N = 2`, order 1's backward whirl
/// is the `j = 0` term of the `jN + 1` family).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Amplitude {
    /// `A_j`.
    A,
    /// `B_j`.
    B,
    /// `E_j`.
    E,
}

impl Amplitude {
    /// The three, in the order of their orders.
    pub const ALL: [Amplitude; 3] = [Amplitude::A, Amplitude::E, Amplitude::B];

    /// The order the amplitude sits at.
    pub fn order(self, n: u32, j: u32) -> f64 {
        let jn = f64::from(j * n);
        match self {
            Amplitude::A => jn - 1.0,
            Amplitude::B => jn + 1.0,
            Amplitude::E => jn,
        }
    }

    /// Whether a group of `k` evenly spaced absorbers tuned exactly to
    /// `order` removes the amplitude there, from the group's rows of Eq.
    /// (8) alone: at exact tuning each absorber's row reads `e^{i beta}
    /// (n - 1)^2 W_b + e^{-i beta} (n + 1)^2 W_f - 2 n^2 (l + r) mu = 0`.
    /// Three or more angles make `W_b = W_f = mu = 0`, except the backward
    /// whirl at order 1, whose factor vanishes; a pair (angles `pi` apart)
    /// gives `mu = 0` and one line of `(W_b, W_f)`, which is `W_f = 0` only
    /// at order 1. (One absorber would be one row, but it unbalances the
    /// rotor, and its model is about a relative equilibrium.)
    pub fn removed_by(self, k: usize, order: f64) -> bool {
        match self {
            Amplitude::A => k >= 3 || (k == 2 && order == 1.0),
            Amplitude::B => k >= 3 && order != 1.0,
            Amplitude::E => k >= 2,
        }
    }

    /// The paper's name.
    pub fn name(self) -> &'static str {
        match self {
            Amplitude::A => "A_j",
            Amplitude::B => "B_j",
            Amplitude::E => "E_j",
        }
    }
}

/// The rotor's steady response at one order, beside the same rotor with
/// its absorbers locked.
#[derive(Clone, Debug)]
pub struct Against {
    /// With the absorbers free.
    pub steady: Steady,
    /// `x, y, mu` with the absorbers locked.
    pub locked: [C64; 3],
}

impl Against {
    /// Translation at this order, relative to the locked rotor's.
    pub fn translation(&self) -> f64 {
        self.steady.translation() / super::translation(&self.locked)
    }

    /// Rotation relative to the locked rotor's.
    pub fn rotation(&self) -> f64 {
        self.steady.rotation() / self.locked[2].norm()
    }

    /// The rotor's whole response at this order (translation and rotation
    /// times `arm`, in lengths) over the locked rotor's amplitude of the
    /// kind of `which` in the same units: the scale of the solve's
    /// round-off in [`Against::amplitude`]. Above 1 where the order carries
    /// more than the amplitude (at `N = 1` translation and rotation share
    /// every order).
    pub fn size_over(&self, which: Amplitude, arm: f64) -> f64 {
        let s = &self.steady;
        let size = s.translation() + arm * s.rotation();
        let locked = match which {
            Amplitude::E => arm * self.locked[2].norm(),
            _ => super::translation(&self.locked),
        };
        size / locked
    }

    /// One amplitude at this order, relative to the locked rotor's: the
    /// whirl `|W_f|` (`A_j`) or `|W_b|` (`B_j`) over the locked rotor's
    /// translation, or the rotation (`E_j`).
    pub fn amplitude(&self, which: Amplitude) -> f64 {
        match which {
            Amplitude::A => self.steady.forward().norm() / super::translation(&self.locked),
            Amplitude::B => self.steady.backward().norm() / super::translation(&self.locked),
            Amplitude::E => self.rotation(),
        }
    }
}

impl TuningCase {
    /// The number of substructures.
    pub fn n(&self) -> u32 {
        self.system.substructures.as_ref().map_or(1, |s| s.n)
    }

    /// The group sizes of the groups tuned to `order` exactly.
    pub fn sizes_at(&self, order: f64) -> Vec<usize> {
        let groups = self.system.groups();
        self.roles
            .iter()
            .enumerate()
            .filter(|(_, r)| role_order(**r, self.n(), self.j) == Some(order))
            .map(|(g, _)| groups[g].len())
            .collect()
    }

    /// The groups (indices into the file's groups, in order) whose role and
    /// size `admit` takes: the groups a claim may pick from.
    pub fn groups_where(&self, admit: impl Fn(Role, usize) -> bool) -> Vec<usize> {
        let groups = self.system.groups();
        self.roles
            .iter()
            .enumerate()
            .filter(|(g, r)| admit(**r, groups[*g].len()))
            .map(|(g, _)| g)
            .collect()
    }

    /// Whether a group is tuned to `order`.
    pub fn tuned_to(&self, order: f64) -> bool {
        !self.sizes_at(order).is_empty()
    }

    /// Whether a group of three or more is tuned to `order`.
    pub fn isotropic_at(&self, order: f64) -> bool {
        self.sizes_at(order).iter().any(|&n| n >= 3)
    }

    /// Whether a group tuned to its order removes `amplitude` there.
    pub fn removes(&self, amplitude: Amplitude) -> bool {
        let order = amplitude.order(self.n(), self.j);
        self.sizes_at(order)
            .iter()
            .any(|&k| amplitude.removed_by(k, order))
    }

    /// The longest absorber arm `l + r` (0 without absorbers): a rotation
    /// times it is a length, to compare with the translation.
    pub fn longest_arm(&self) -> f64 {
        self.system
            .absorbers
            .iter()
            .map(|a| a.arm())
            .fold(0.0f64, f64::max)
    }

    /// The substructure loads.
    pub fn loads(&self) -> Result<NetLoads, String> {
        self.system
            .substructures
            .as_ref()
            .ok_or("the case has no substructures")?
            .net_loads(0.0)
    }

    /// Order `order` of the loads, its whirls and torque below the
    /// round-off of the direct sums set to zero.
    pub fn harmonic(&self, loads: &NetLoads, order: usize) -> Harmonic {
        let floor = self
            .system
            .substructures
            .as_ref()
            .map_or(0.0, |s| s.roundoff(loads));
        Harmonic::of_loads(loads, order).cleaned(floor)
    }

    /// One measure of the response against the locked rotor at each of
    /// `orders` (integer orders of the loads), or why it has none.
    pub fn measure(
        &self,
        orders: &[f64],
        what: impl Fn(&Against) -> f64,
    ) -> Result<Vec<f64>, String> {
        let loads = self.loads()?;
        orders
            .iter()
            .map(|&o| {
                self.at(&loads, o as usize)
                    .map(|a| what(&a))
                    .map_err(|e| e.to_string())
            })
            .collect()
    }

    /// The response at `order` (an integer order of the loads, cleaned as
    /// [`TuningCase::harmonic`]) against the locked rotor.
    pub fn at(&self, loads: &NetLoads, order: usize) -> Result<Against, ResponseError> {
        let plant = Plant::of(&self.system)?;
        let h = self.harmonic(loads, order);
        Ok(Against {
            steady: plant.steady(&h)?,
            locked: plant.locked(&h)?,
        })
    }
}

impl TuningCase {
    /// A fixed case (for stored counterexamples): `N` substructures with
    /// every coefficient up to order `(j + 1) N + 1` nonzero, a rotor of
    /// mass 2, inertia 0.7, bearing stiffness 900 at speed 11 (below the
    /// bearing critical speed, about 20 with the absorbers), and one group per `(role, size)`, other
    /// roles at order 2.5.
    pub fn example(n: u32, j: u32, groups: &[(Role, u32)]) -> Option<TuningCase> {
        let order = ((j + 1) * n + 1) as usize;
        let list = |base: f64| -> Vec<f64> {
            (0..=order)
                .map(|i| {
                    base * (1.0 + 0.3 * i as f64).recip() * if i % 2 == 0 { 1.0 } else { -0.7 }
                })
                .collect()
        };
        let (p, mut q, s, mut t) = (list(3.0), list(1.5), list(-2.0), list(0.8));
        q[0] = 0.0;
        t[0] = 0.0;
        let spec = SystemSpec {
            rotor: Rotor {
                mass: 2.0,
                inertia: 0.7,
                bearing_stiffness: 900.0,
                speed: 11.0,
                bearing_damping: 0.0,
            },
            groups: groups
                .iter()
                .enumerate()
                .map(|(k, (role, count))| {
                    Group::tuned(
                        *count,
                        0.03 + 0.01 * k as f64,
                        0.3,
                        role_order(*role, n, j).unwrap_or(2.5),
                        17.0 * k as f64,
                    )
                })
                .collect(),
            absorbers: Vec::new(),
            substructures: Some(Substructures {
                n,
                radius: 0.8,
                p,
                q,
                s,
                t,
                deviations: Vec::new(),
            }),
        };
        let system = System::from_spec(spec).ok()?;
        Some(TuningCase {
            system,
            j,
            roles: groups.iter().map(|(r, _)| *r).collect(),
        })
    }
}

/// The order a role tunes to, `None` for [`Role::Other`] (drawn).
pub fn role_order(role: Role, n: u32, j: u32) -> Option<f64> {
    let (n, j) = (f64::from(n), f64::from(j));
    match role {
        Role::Minus => Some(j * n - 1.0),
        Role::Plus => Some(j * n + 1.0),
        Role::Rotation => Some(j * n),
        Role::Unity => Some(1.0),
        Role::FirstMinus => Some(n - 1.0),
        Role::FirstPlus => Some(n + 1.0),
        Role::Other => None,
    }
}

/// Tuning cases: `N` from 1 to 8 (1 one time in eight, 2 one time in
/// four: where the orders of two harmonics meet, `jN + 1 = (j + 2) N - 1`
/// at `N = 1`, order 1 of `j = 0` and `j = 1` at `N = 2`), `j` from 1 to 3
/// (2 to 3 at `N = 1`, where `jN - 1 = 0` at `j = 1`);
/// each of the groups at `jN - 1`, `jN + 1`, `jN` present or not (one
/// time in two), and up to two more at order 1, `N -+ 1` (not order 0) or
/// a random order; groups of two to six absorbers (a pair one time in
/// five; not one, which unbalances the rotor: the linear model is then
/// about a relative equilibrium that detunes every group, x-imbalance's
/// subject), each absorber's mass from a
/// thousandth to a tenth of the rotor's; rotor parameters over decades,
/// the speed from a tenth to five times the bearing critical speed;
/// substructure coefficients up to order `(j + 1) N + 1`, each of either
/// sign over six decades.
pub fn arb_tuning_case() -> impl Strategy<Value = TuningCase> {
    let n = prop_oneof![1 => Just(1u32), 2 => Just(2u32), 5 => 3u32..=8];
    arb_case(n, 1..=3, None)
}

/// Cases of two substructures (`N = 2`, `j = 1`) with a group at order 1
/// always (unity tuning, §4), the rest drawn as in [`arb_tuning_case`].
pub fn arb_unity_case() -> impl Strategy<Value = TuningCase> {
    arb_case(Just(2u32), 1..=1, Some(Role::Unity))
}

/// Tuning cases over `ns` substructures and harmonics `js`, with a group in
/// role `always` in every case when given.
fn arb_case(
    ns: impl Strategy<Value = u32>,
    js: std::ops::RangeInclusive<u32>,
    always: Option<Role>,
) -> impl Strategy<Value = TuningCase> {
    let extra = prop_oneof![
        Just(Role::Unity),
        Just(Role::FirstMinus),
        Just(Role::FirstPlus),
        Just(Role::Other)
    ];
    let size = prop_oneof![1 => Just(2u32), 4 => 3u32..=6];
    let group = (
        size,
        arb_magnitude(-3.0, -1.0),
        0.1f64..1.0,
        0.0f64..1.0,
        0.0f64..360.0,
    );
    (
        ns,
        js,
        prop::array::uniform3(any::<bool>()),
        prop::collection::vec(extra, 0..=2),
        prop::collection::vec(group, 5),
        (
            arb_magnitude(0.0, 3.0),
            arb_magnitude(-1.0, 2.0),
            arb_magnitude(3.0, 7.0),
            arb_magnitude(-1.0, 0.7),
        ),
        (
            arb_magnitude(-1.0, 0.5),
            prop::collection::vec((arb_magnitude(-2.0, 4.0), any::<bool>()), 4 * 34),
        ),
    )
        .prop_filter_map(
            "pivots must not coincide",
            move |(n, j, main, extra, groups, rotor, (radius, coefficients))| {
                // at N = 1 harmonic 1's order jN - 1 is 0, no order of
                // vibration: j from 2
                let j = if n == 1 { j.max(2) } else { j };
                let mut roles: Vec<Role> = always.into_iter().collect();
                for role in [Role::Minus, Role::Plus, Role::Rotation]
                    .into_iter()
                    .zip(main)
                    .filter(|(_, on)| *on)
                    .map(|(r, _)| r)
                {
                    let order = role_order(role, n, j);
                    // order 0 (N - 1 at N = 1) is no tuning
                    if order.is_some_and(|o| o > 0.0)
                        && roles.iter().all(|r| role_order(*r, n, j) != order)
                    {
                        roles.push(role);
                    }
                }
                // one group per order: a second group at an order already
                // taken (N - 1 = jN - 1 when j = 1) is left out
                for role in extra {
                    let order = role_order(role, n, j);
                    if order.is_none()
                        || order.is_some_and(|o| o > 0.0)
                            && roles.iter().all(|r| role_order(*r, n, j) != order)
                    {
                        roles.push(role);
                    }
                }
                if roles.is_empty() {
                    roles.push(Role::Other);
                }
                let (mass, inertia, bearing_stiffness, ratio) = rotor;
                let top = f64::from((j + 1) * n + 2);
                let groups: Vec<Group> = roles
                    .iter()
                    .zip(groups)
                    .map(|(role, (count, m, pivot_radius, u, offset_deg))| {
                        Group::tuned(
                            count,
                            m * mass,
                            pivot_radius,
                            role_order(*role, n, j).unwrap_or(0.5 + u * (top - 0.5)),
                            offset_deg,
                        )
                    })
                    .collect();
                let order = ((j + 1) * n + 1) as usize;
                let mut c = coefficients
                    .iter()
                    .map(|(v, negative)| if *negative { -v } else { *v });
                let mut list = || {
                    (0..=order)
                        .map(|_| c.next().unwrap_or(0.0))
                        .collect::<Vec<f64>>()
                };
                let (p, mut q, s, mut t) = (list(), list(), list(), list());
                q[0] = 0.0;
                t[0] = 0.0;
                let subs = Substructures {
                    n,
                    radius,
                    p,
                    q,
                    s,
                    t,
                    deviations: Vec::new(),
                };
                rotor_at_ratio(mass, inertia, bearing_stiffness, ratio, groups, Some(subs))
                    .map(|system| TuningCase { system, j, roles })
            },
        )
}
