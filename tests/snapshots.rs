//! Snapshots of `cpva verify` at its built-in default: the table and the
//! JSON. Residuals and tolerances are rounded to their decade so that the
//! snapshots hold on any machine; everything else (verdicts, case counts,
//! control outcomes, counterexamples) is exact.

use cpva::claim::RunConfig;
use cpva::report::{self, Rounding, Style};

#[test]
fn verify_table_and_json_at_the_default_seed() {
    let config = RunConfig::default();
    let reports: Vec<_> = cpva::proofs::catalogue()
        .iter()
        .map(|c| c.run(&config))
        .collect();
    insta::assert_snapshot!(
        "verify_table",
        report::to_table(&reports, &config, Rounding::Decade, Style::Plain)
    );
    let json = report::to_json(&reports, &config, Rounding::Decade);
    insta::assert_snapshot!("verify_json", serde_json::to_string_pretty(&json).unwrap());
}
