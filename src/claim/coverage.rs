//! The items of the paper that the coverage map lists (the map itself is
//! data, `proofs/coverage.toml`, read by `cpva::proofs::coverage::map`):
//! generic types, so that the report renders the map without knowing the
//! catalogue.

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
    /// A slip of notation, recorded in the errata: there is nothing to
    /// compute, so no claim can check it.
    Noted,
    /// A definition (a name given, an order of coordinates chosen): there
    /// is nothing to compute; the claims that use it say so.
    Definition,
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Status::Holds => "holds",
            Status::Erratum => "erratum",
            Status::NotYetChecked => "not yet checked",
            Status::Noted => "noted (notation)",
            Status::Definition => "definition (nothing to compute)",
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
