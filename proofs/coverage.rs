//! The coverage map: every numbered equation of the paper and every
//! sentence of §2-§5 that states a result, with the claims that check it and
//! a status label (`holds`, `erratum`, `not-yet-checked`).
//!
//! The map is data (`proofs/coverage.toml`), held against the catalogue
//! both ways by `tests/coverage.rs`: every claim checks some item of the
//! map, every item's claims exist, every numbered equation is listed, and
//! the status labels agree with the verdicts in both directions (nothing
//! labelled `holds` has an erratum or a failing claim, nothing with an
//! erratum is labelled `holds`, nothing labelled `not-yet-checked` has a
//! claim, nothing with a claim is labelled `not-yet-checked`). `cpva
//! coverage` prints it; the book's coverage chapter shows it.

use serde::Deserialize;

pub use crate::claim::coverage::{Item, Kind, Status};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    item: Vec<Item>,
}

/// The source of the map.
pub const SOURCE: &str = include_str!("coverage.toml");

/// The map, in paper order.
pub fn map() -> Result<Vec<Item>, String> {
    toml::from_str::<File>(SOURCE)
        .map(|f| f.item)
        .map_err(|e| format!("proofs/coverage.toml: {e}"))
}
