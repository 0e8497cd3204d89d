//! `cpva verify`: run the catalogue and print the table or JSON.

#[allow(unused_imports)]
use super::*;

#[allow(clippy::too_many_arguments)]
pub(super) fn verify(
    catalogue: &[&'static dyn Claim],
    only: &[String],
    config: RunConfig,
    json: bool,
    style: Style,
    quiet: bool,
    progress: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let unknown: Vec<&str> = only
        .iter()
        .map(String::as_str)
        .filter(|id| !catalogue.iter().any(|c| c.meta().id == *id))
        .collect();
    if !unknown.is_empty() {
        let _ = write!(err, "{}", unknown_ids(&unknown, catalogue, " for --only"));
        return USAGE;
    }
    if let Some(k) = config.case
        && k > config.cases as usize
    {
        let _ = writeln!(
            err,
            "error: --case {k}: a run of {} drawn cases has cases 0 to {} (0 is the stored counterexample where a claim has one); raise --cases to reach case {k}",
            config.cases, config.cases
        );
        return USAGE;
    }
    let selected: Vec<&'static dyn Claim> = catalogue
        .iter()
        .copied()
        .filter(|c| only.is_empty() || only.iter().any(|id| id == c.meta().id))
        .collect();
    let reports = run_claims(&selected, &config, progress);
    let status = if report::all_ok(&reports) { OK } else { FAILED };
    let text = if json {
        let value = report::to_json(&reports, &config, Rounding::Digits);
        serde_json::to_string_pretty(&value).expect("JSON of plain data") + "\n"
    } else if quiet {
        report::to_summary(&reports, &config, Rounding::Digits, style)
    } else {
        report::to_table(&reports, &config, Rounding::Digits, style)
    };
    put(out, err, &text, status)
}
