//! Rendering, and nothing else: every function here receives finished
//! reports and writes them. One file per output: `cpva verify`'s table and
//! JSON ([`verify`]), `cpva derive` ([`mod@derive`]), `cpva model` ([`model`]),
//! `cpva coverage` ([`coverage`]), `cpva response` and `cpva sweep`
//! ([`response`]), `cpva modes` ([`modes`]), `cpva simulate` ([`simulate`]), the book ([`book`]), with the shared
//! formatting in [`mod@format`], LaTeX to MathML in [`math`] and SVG figures in
//! [`plots`].
//!
//! Residuals and tolerances are printed to [`RESIDUAL_DIGITS`] significant
//! digits, counterexample values to six: the verdicts and the rounded
//! numbers are the same on every machine for the same seed.

pub mod book;
pub mod coverage;
pub mod derive;
pub mod format;
pub mod math;
pub mod model;
pub mod modes;
pub mod plots;
pub mod response;
pub mod simulate;
pub mod tolerance;
pub mod verify;

pub use derive::derivation_text;
pub use format::{RESIDUAL_DIGITS, Rounding, Style, declared_evidence, round_sig, value};
pub use verify::{all_ok, list_text, replay, to_json, to_summary, to_table};

/// Version of the JSON schemas; bumped on any incompatible change.
pub const SCHEMA_VERSION: u32 = 1;
