//! The `cpva` command line (see [`cpva::cli`]).

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cpva::cli::Cli::parse();
    let catalogue = cpva::proofs::catalogue();
    let status = cpva::cli::run(
        cli,
        &catalogue,
        cpva::cli::Terminal::detect(),
        &mut std::io::stdout().lock(),
        &mut std::io::stderr(),
    );
    ExitCode::from(status)
}
