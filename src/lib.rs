//! # cpva
//!
//! Machine checks of the argument of C. Shi, S. W. Shaw and R. G. Parker,
//! *Tuning of centrifugal pendulum vibration absorbers for translational and
//! rotational vibration reduction*, Mechanism and Machine Theory (2013):
//! absorbers tuned to orders `jN - 1` and `jN + 1` cancel a rotor's in-plane
//! translation at harmonic `j`, and order `jN` cancels its rotation.
//!
//! The imports run one way (a module uses only those to its left):
//! [`algebra`], [`numeric`] <- [`system`] <- [`modal`] and [`response`]
//! side by side (the forcing they share, [`system::forcing`], below both)
//! <- [`simulate`] (on the response) <- [`proofs`]; [`algebra`],
//! [`numeric`] <- [`claim`] <- [`proofs`]; [`report`] renders what all of
//! these produce, and [`cli`] drives them.
//!
//! - [`algebra`]: the exact algebra (rationals, polynomials, trigonometric
//!   polynomials, dimensions, derivations, and Fourier series and harmonic
//!   balances with symbolic `N` and `j`: [`algebra::series`],
//!   [`algebra::balance`]); no floating point.
//! - [`numeric`]: reduced angles, direct cyclic sums, harmonic projection,
//!   and the one tolerance type (the claims and the model both use it).
//! - [`system`]: the physics: the rotor, its absorbers and substructures,
//!   the Lagrangian and its linearization, the matrices of Eq. (8), the
//!   nonlinear dynamics, the same physics in exact algebra
//!   ([`system::exact`]), and the proptest strategies (`arb_*`) that draw
//!   them.
//! - [`claim`]: the generic framework: claims, forms, mutations, declared
//!   differences, the runner, verdicts, evidence, figures and
//!   coverage items as data. It knows no physics.
//! - [`proofs`]: the catalogue, one module per step of the paper (compiled
//!   from the top-level `proofs/` folder), the coverage map and the
//!   figures.
//! - [`report`]: renders finished reports (the `verify` table and JSON,
//!   `cpva model`, `cpva coverage`, the book); it computes nothing.
//! - [`cli`]: the command line.
//!
//! - [`modal`]: the eigen-solutions of Eq. (11) with the rigid-body
//!   rotation treated explicitly, repeated frequencies as subspaces, and
//!   the mode types of §3.1 measured; the damped model's modes beside
//!   them.
//!
//! - [`response`]: the forced steady state of Eq. (8), one harmonic at a
//!   time, exact at exact tuning and accurate near it, a true resonance
//!   reported as one; an unbalanced layout about its relative equilibrium.
//!
//! - [`simulate`]: the forced time domain: the nonlinear equations driven
//!   by the substructure loads, settled, and their harmonics read off.
//!
//! ```
//! use cpva::claim::RunConfig;
//! let claim = cpva::proofs::find("eq07").expect("eq07 is in the catalogue");
//! let report = claim.run(&RunConfig::new(1, 4));
//! assert!(report.ok());
//! ```

pub mod algebra;
pub mod claim;
pub mod cli;
pub mod modal;
pub mod numeric;
#[path = "../proofs/mod.rs"]
pub mod proofs;
pub mod report;
pub mod response;
pub mod simulate;
pub mod system;

pub use claim::{Claim, ClaimReport, RunConfig, Verdict};
