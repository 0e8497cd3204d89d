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

use serde::{Deserialize, Serialize};

/// What an item of the paper is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// A numbered equation.
    Equation,
    /// A sentence (or a tight group of sentences) that states a result.
    Result,
    /// A small printed slip (a symbol, a word) outside the equations.
    Slip,
}

/// What the catalogue has found of an item.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Every claim that checks it holds (exactly or numerically).
    Holds,
    /// Some claim that checks it is an erratum: the printed form fails, a
    /// corrected form holds.
    Erratum,
    /// No claim checks it yet.
    NotYetChecked,
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Status::Holds => "holds",
            Status::Erratum => "erratum",
            Status::NotYetChecked => "not yet checked",
        })
    }
}

/// One item of the paper.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Item {
    /// A stable key: `eq04`, `eq18a`, `s3-mode-types`.
    pub key: String,
    /// The section: `§2`, `§3.1`.
    pub section: String,
    /// Equation, result sentence or slip.
    pub kind: Kind,
    /// What it states, in the project's words.
    pub what: String,
    /// The claims that check what it states; their verdicts give the status.
    #[serde(default)]
    pub claims: Vec<String>,
    /// Claims that check one aspect of it among others (the dimensions of
    /// a list of equations, the symmetries of the matrices, the model beyond
    /// the paper); they do not set the status.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub partly: Vec<String>,
    /// The status label (checked against the verdicts by the tests).
    pub status: Status,
    /// Where the catalogue's reading differs from the item, or what is
    /// still to do.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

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
