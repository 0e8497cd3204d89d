//! # cpva
//!
//! Machine checks of the argument of C. Shi, S. W. Shaw and R. G. Parker,
//! *Tuning of centrifugal pendulum vibration absorbers for translational and
//! rotational vibration reduction*, Mechanism and Machine Theory (2013):
//! absorbers tuned to orders `jN - 1` and `jN + 1` cancel a rotor's in-plane
//! translation at harmonic `j`, and order `jN` cancels its rotation.
//!
//! - [`claim`]: claims, cases, evidence, verdicts, tolerances, strategies.
//! - [`proofs`]: the catalogue, one module per step of the paper
//!   (compiled from the top-level `proofs/` folder).
//! - [`system`]: the physical system (so far the substructures of §2).
//! - [`numeric`]: reduced angles, direct cyclic sums, harmonic projection.
//! - [`report`]: the `verify` table and its JSON.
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
pub mod numeric;
#[path = "../proofs/mod.rs"]
pub mod proofs;
pub mod report;
pub mod system;

pub use claim::{Claim, ClaimReport, RunConfig, Verdict};
