//! The `cpva` command line.

use clap::Parser;
use cpva::claim::RunConfig;
use cpva::cli::{Cli, Command};
use cpva::report::{self, Rounding, Style};
use std::io::{IsTerminal, Write};
use std::process::ExitCode;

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
        Command::Derive { id, latex, json } => derive(&id, latex, json),
        Command::Model { file, json } => {
            let text = match std::fs::read_to_string(&file) {
                Ok(t) => t,
                Err(e) => {
                    eprintln!("error: cannot read {}: {e}", file.display());
                    return ExitCode::from(1);
                }
            };
            match cpva::system::System::from_toml(&text) {
                Ok(system) => {
                    print!("{}", report::model_text(&system, json));
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {}: {e}", file.display());
                    ExitCode::from(1)
                }
            }
        }
        Command::Book { book, out } => {
            let progress = std::io::stderr().is_terminal();
            match report::book::build(&book, out.as_deref(), &RunConfig::default(), progress) {
                Ok(summary) => {
                    println!("{summary}");
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: the book was not built\n{e}");
                    ExitCode::from(1)
                }
            }
        }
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
    let reports = report::run_with_progress(&selected, &config, progress);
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

fn derive(id: &str, latex: bool, json: bool) -> ExitCode {
    let Some(claim) = cpva::proofs::find(id) else {
        eprintln!(
            "error: unknown claim id '{id}'\n\nvalid ids:\n  {}",
            cpva::proofs::ids().join("\n  ")
        );
        return ExitCode::from(2);
    };
    let Some(exact) = claim.exact_report() else {
        let with: Vec<&str> = cpva::proofs::catalogue()
            .iter()
            .filter(|c| c.exact_report().is_some())
            .map(|c| c.meta().id)
            .collect();
        eprintln!(
            "error: claim '{id}' has no exact derivation (it is checked numerically)\n\nclaims with one:\n  {}",
            with.join("\n  ")
        );
        return ExitCode::from(2);
    };
    let meta = claim.meta();
    let holds = exact.error.is_none()
        && exact.instances > 0
        && if meta.correction.is_some() {
            exact.corrected_failures == 0
        } else {
            exact.printed_failures == 0
        };
    let text = report::derivation_text(meta, &exact, latex, json);
    print!("{text}");
    if holds {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}
