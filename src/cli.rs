//! The `cpva` command line's arguments (the binary in `src/main.rs` runs
//! them; the book prints their help).

use crate::claim::{DEFAULT_CASES, DEFAULT_SEED};
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// Machine checks of the CPVA tuning theorems (Shi, Shaw & Parker, 2013).
///
/// Every step of the paper's argument is a claim: a printed equation or
/// sentence, an independent computation it is compared with, and negative
/// controls (plausible wrong variants that the same check must reject).
#[derive(Parser, Debug)]
#[command(name = "cpva", version, about, long_about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run the claim catalogue and print the claims table (or JSON).
    ///
    /// Exit status: 0 when every verdict is holds-exactly, holds-numerically
    /// or erratum and every negative control is rejected; 1 otherwise; 2 for
    /// usage errors.
    Verify {
        /// Seed of the case generator; the same seed gives the same output.
        #[arg(long, default_value_t = DEFAULT_SEED)]
        seed: u64,
        /// Drawn cases per claim (stored counterexamples are run on top).
        #[arg(long, default_value_t = DEFAULT_CASES, value_parser = clap::value_parser!(u32).range(1..))]
        cases: u32,
        /// Run only these claims (ids as listed by `cpva list`).
        #[arg(long, num_args = 1.., value_name = "ID")]
        only: Vec<String>,
        /// Print JSON (schema `cpva-verify`, with a version field).
        #[arg(long)]
        json: bool,
    },
    /// List the claim ids with their sources and titles.
    List,
    /// Read a system file and print the matrices of Eq. (8): M, G, K_b and
    /// K_Omega in the coordinates q = (x, y, mu, s...).
    ///
    /// Exit status: 0 printed; 1 the file cannot be read or is invalid (the
    /// message names the field and the rule); 2 usage error.
    Model {
        /// The system file (TOML; see examples/ and the book's reference).
        #[arg(value_name = "FILE")]
        file: PathBuf,
        /// Print JSON (schema `cpva-model`, with a version field).
        #[arg(long)]
        json: bool,
    },
    /// Print the exact derivation of a claim step by step: the inputs, each
    /// rule applied, the result, and its comparison with the printed form.
    ///
    /// Exit status: 0 when the exact check holds (or is an erratum whose
    /// corrected form holds), 1 otherwise, 2 for usage errors (an unknown id,
    /// or a claim without an exact check).
    Derive {
        /// The claim id (see `cpva list`), e.g. eq04.
        #[arg(value_name = "ID")]
        id: String,
        /// Print LaTeX instead of text.
        #[arg(long, conflicts_with = "json")]
        latex: bool,
        /// Print JSON (the steps, and the comparison).
        #[arg(long)]
        json: bool,
    },
    /// Build the book: the paper's argument with the evidence beside every
    /// step, computed now from the catalogue at the default seed.
    ///
    /// Stops with an error (and leaves any earlier output as it was) on an
    /// unknown directive, a claim that fails, a claim missing from the book
    /// or shown twice, a formula that does not parse, or a broken internal
    /// link. Exit status: 0 built, 1 not built, 2 usage error.
    Book {
        /// The book's sources (holding book.toml).
        #[arg(long, default_value = "book", value_name = "DIR")]
        book: PathBuf,
        /// Where to write the HTML (default: `out` inside the book folder).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
}
