//! The figures of the book, computed from the same code the claims check
//! (the directly summed loads, the steady solver, the modes, the nonlinear
//! model in time), one file per chapter as the catalogue is; the report
//! draws them (`cpva::report::plots`).
//!
//! Contents:
//! - [`s2`]: `force-spectrum`, `force-orbits`;
//! - [`s3`]: `single-group`, `campbell`, `mode-phases`;
//! - [`s4`]: `tuning-sweep`, `compromise`;
//! - [`beyond`]: `mode-purity`, `time-history`, `damped-limit`,
//!   `large-amplitude`, `mistuning`, `imbalance`, `imperfections`.
//!
//! A chapter embeds a figure with `{{#plot NAME}}`; a figure is added to a
//! chapter's file and named in `FIGURES`.

use crate::claim::figure::Figure;
use crate::system::Substructures;
use crate::system::strategy::LoadCase;

pub mod beyond;
pub mod s2;
pub mod s3;
pub mod s4;

pub use beyond::{imbalance_curves, imperfection_medians};

/// Every figure, by name.
///
/// The figures are computed once per process, in parallel (one worker per
/// core: three of them integrate the nonlinear model in time), and kept:
/// they depend on nothing but the code, so a second call (a second book
/// build in the same process) returns the same figures at once.
pub fn all() -> Result<Vec<Figure>, String> {
    static ONCE: std::sync::OnceLock<Result<Vec<Figure>, String>> = std::sync::OnceLock::new();
    ONCE.get_or_init(compute_all).clone()
}

fn compute_all() -> Result<Vec<Figure>, String> {
    let order: Vec<usize> = (0..FIGURES.len()).collect();
    crate::claim::runner::parallel_map(FIGURES, &order, |(_, figure)| figure())
        .into_iter()
        .collect()
}

/// The figure a chapter names, computed alone (`None` for a name no
/// figure has).
pub fn named(name: &str) -> Option<Result<Figure, String>> {
    FIGURES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, figure)| figure())
}

/// The names of the figures, in the order [`all`] gives them.
pub fn names() -> Vec<&'static str> {
    FIGURES.iter().map(|(n, _)| *n).collect()
}

type Compute = fn() -> Result<Figure, String>;

/// Every figure by the name a chapter asks for (`{{#plot NAME}}`), in the
/// order of the chapters.
const FIGURES: &[(&str, Compute)] = &[
    ("force-spectrum", s2::force_spectrum),
    ("force-orbits", s2::force_orbits),
    ("single-group", s3::single_group),
    ("campbell", s3::campbell),
    ("mode-phases", s3::mode_phases),
    ("tuning-sweep", s4::tuning_sweep),
    ("compromise", s4::compromise),
    ("mode-purity", beyond::mode_purity),
    ("time-history", beyond::time_history),
    ("damped-limit", beyond::damped_limit),
    ("large-amplitude", beyond::large_amplitude),
    ("mistuning", beyond::mistuning),
    ("imbalance", beyond::imbalance),
    ("imperfections", beyond::imperfections),
];

/// Loads of a four-bladed rotor with every harmonic up to 14 present:
/// `P_i = 1/i`, `T_i = 1/(2i)`, `Q_i = S_i = 0`.
fn four_bladed() -> Substructures {
    let len = 15;
    let mut l = LoadCase::sparse(4, &[]).loads;
    l.p = (0..len)
        .map(|i| if i == 0 { 0.0 } else { 1.0 / i as f64 })
        .collect();
    l.q = vec![0.0; len];
    l.s = vec![0.0; len];
    l.t = (0..len)
        .map(|i| if i == 0 { 0.0 } else { 0.5 / i as f64 })
        .collect();
    l
}

/// The layout of `examples/four-bladed-3-5.toml` without its substructures:
/// groups of four at orders 3 and 5 (pivots at 0 and 45 degrees).
fn four_bladed_3_5() -> Result<crate::system::System, String> {
    crate::system::SystemBuilder::new(50.0, 2.0, 1.0e6, 30.0)
        .group(4, 0.5, 0.3, 3.0, 0.0)
        .group(4, 0.4, 0.25, 5.0, 45.0)
        .build()
        .map_err(|e| e.to_string())
}
