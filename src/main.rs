//! The `cpva` command line.

use clap::{Parser, Subcommand};
use cpva::claim::RunConfig;
use cpva::claim::{DEFAULT_CASES, DEFAULT_SEED};
use cpva::report::{self, Rounding, Style};
use std::io::{IsTerminal, Write};
use std::process::ExitCode;

/// Machine checks of the CPVA tuning theorems (Shi, Shaw & Parker, 2013).
///
/// Every step of the paper's argument is a claim: a printed equation or
/// sentence, an independent computation it is compared with, and negative
/// controls (plausible wrong variants that the same check must reject).
#[derive(Parser, Debug)]
#[command(name = "cpva", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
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
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::List => {
            for claim in cpva::proofs::catalogue() {
                let m = claim.meta();
                println!(
                    "{:<20} {} {:<14} {}",
                    m.id, m.source.section, m.source.equation, m.title
                );
            }
            ExitCode::SUCCESS
        }
        Command::Verify {
            seed,
            cases,
            only,
            json,
        } => verify(seed, cases, &only, json),
    }
}

fn verify(seed: u64, cases: u32, only: &[String], json: bool) -> ExitCode {
    let catalogue = cpva::proofs::catalogue();
    let unknown: Vec<&String> = only
        .iter()
        .filter(|id| !catalogue.iter().any(|c| c.meta().id == id.as_str()))
        .collect();
    if !unknown.is_empty() {
        let list: Vec<String> = unknown.iter().map(|s| format!("'{s}'")).collect();
        eprintln!(
            "error: unknown claim id {} for --only\n\nvalid ids:\n  {}",
            list.join(", "),
            cpva::proofs::ids().join("\n  ")
        );
        return ExitCode::from(2);
    }
    let selected: Vec<_> = catalogue
        .into_iter()
        .filter(|c| only.is_empty() || only.iter().any(|id| id == c.meta().id))
        .collect();
    let config = RunConfig { seed, cases };
    let progress = std::io::stderr().is_terminal();
    let total = selected.len();
    let reports: Vec<_> = selected
        .iter()
        .enumerate()
        .map(|(i, claim)| {
            if progress {
                eprint!("\r\x1b[2K[{}/{}] {}", i + 1, total, claim.meta().id);
                let _ = std::io::stderr().flush();
            }
            claim.run(&config)
        })
        .collect();
    if progress {
        eprint!("\r\x1b[2K");
    }
    let text = if json {
        let value = report::to_json(&reports, &config, Rounding::Digits);
        serde_json::to_string_pretty(&value).expect("JSON of plain data") + "\n"
    } else {
        let style = if std::io::stdout().is_terminal() && std::env::var_os("NO_COLOR").is_none() {
            Style::Ansi
        } else {
            Style::Plain
        };
        report::to_table(&reports, &config, Rounding::Digits, style)
    };
    let mut stdout = std::io::stdout().lock();
    if stdout.write_all(text.as_bytes()).is_err() {
        return ExitCode::from(1);
    }
    if report::all_ok(&reports) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
