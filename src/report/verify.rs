//! What `cpva verify` and `cpva list` print: the claims table for a reader,
//! and JSON for scripts (schema `cpva-verify`, version
//! [`super::SCHEMA_VERSION`]), and the command that replays one case.

use super::SCHEMA_VERSION;
use super::format::*;
use crate::claim::{Claim, ClaimReport, ControlVerdict, RunConfig, Verdict};
use serde_json::{Value, json};
use std::fmt::Write;

/// Whether every claim has an acceptable verdict and every negative control
/// is rejected: the exit status of `cpva verify`.
pub fn all_ok(reports: &[ClaimReport]) -> bool {
    !reports.is_empty() && reports.iter().all(ClaimReport::ok)
}

/// The JSON document of a run.
pub fn to_json(reports: &[ClaimReport], config: &RunConfig, rounding: Rounding) -> Value {
    let claims: Vec<Value> = reports
        .iter()
        .map(|r| {
            let counterexample = |c: &crate::claim::Counterexample| {
                json!({
                    "index": c.index,
                    "replay": replay(r.id, config, c.index),
                    "case": c.case,
                    "component": c.component,
                    "reference": round_sig(c.reference, 6),
                    "candidate": round_sig(c.candidate, 6),
                    "residual": round(c.residual, rounding),
                    "tolerance": round(c.tolerance, rounding),
                })
            };
            let mut claim = json!({
                "id": r.id,
                "title": r.title,
                "source": { "equation": r.source.equation, "section": r.source.section },
                "statement": r.statement,
                "reference": r.reference,
                "candidate": r.candidate,
                "verdict": r.verdict,
                "cases": r.cases,
                "worst_residual": r.worst_residual.map(|x| round(x, rounding)),
                "tolerance": r.tolerance.map(|x| round(x, rounding)),
                "negative_control": control_summary(r),
                "negative_controls": r.controls.iter().map(control_json).collect::<Vec<_>>(),
                "erratum": r.erratum.as_ref().map(|e| json!({
                    "kind": e.kind,
                    "printed": e.printed,
                    "corrected": e.corrected,
                    "why": e.why,
                    "difference": e.difference,
                    "difference_cases": e.difference_cases,
                    "printed_failures": e.printed_failures,
                    "printed_cases": e.printed_cases,
                    "counterexample": e.counterexample.as_ref().map(counterexample),
                })),
                "counterexample": r.counterexample.as_ref().map(counterexample),
                "exact": r.exact.as_ref().map(exact_json),
                "undecided": r.undecided,
                "undecided_case": r.undecided_case.as_ref().map(|c| json!({
                    "index": c.index,
                    "replay": replay(r.id, config, c.index),
                    "case": c.case,
                })),
                "ok": r.ok(),
            });
            if !r.indistinct_controls.is_empty() {
                claim["indistinct_controls"] = json!(r.indistinct_controls);
            }
            claim
        })
        .collect();
    json!({
        "schema": "cpva-verify",
        "version": SCHEMA_VERSION,
        "seed": config.seed,
        "cases_per_claim": config.cases,
        "ok": all_ok(reports),
        "claims": claims,
    })
}

/// An exact check's JSON (with its check for every `N`, where it has one).
fn exact_json(e: &crate::claim::exact::ExactReport) -> Value {
    let mut v = json!({
        "description": e.description,
        "instances": e.instances,
        "printed_failures": e.printed_failures,
        "printed_counterexample": e.printed_counterexample,
        "corrected_failures": e.corrected_failures,
        "corrected_counterexample": e.corrected_counterexample,
        "declared_failures": e.declared_failures,
        "declared_counterexample": e.declared_counterexample,
        "derivation_steps": e.derivation.as_ref().map_or(0, |d| d.steps.len()),
        "negative_controls": e.controls.iter().map(control_json).collect::<Vec<_>>(),
    });
    if let Some(g) = &e.general {
        let mut general = exact_json(g);
        general["regimes"] = json!(g.outcomes.iter().map(|(l, _)| l).collect::<Vec<_>>());
        general["printed_differences"] = json!(
            g.printed_differences
                .iter()
                .map(|(regime, d)| json!({"regime": regime, "difference": d}))
                .collect::<Vec<_>>()
        );
        v["general"] = general;
    }
    v
}

fn control_json(c: &crate::claim::ControlReport) -> Value {
    let mut v = json!({
        "id": c.id,
        "description": c.description,
        "affected": c.affected,
        "rejected": c.rejected,
        "verdict": c.verdict,
    });
    if c.undecided > 0 {
        v["undecided"] = json!(c.undecided);
    }
    v
}

/// The claims table.
pub fn to_table(
    reports: &[ClaimReport],
    config: &RunConfig,
    rounding: Rounding,
    style: Style,
) -> String {
    table(reports, config, rounding, style, false)
}

fn table(
    reports: &[ClaimReport],
    config: &RunConfig,
    rounding: Rounding,
    style: Style,
    quiet: bool,
) -> String {
    let mut out = String::new();
    let shown: Vec<&ClaimReport> = reports.iter().filter(|r| !quiet || !r.ok()).collect();
    if !quiet {
        let _ = writeln!(
            out,
            "cpva verify: {} claims, seed {}, {} drawn cases per claim (plus stored counterexamples){}\n",
            reports.len(),
            config.seed,
            config.cases,
            config
                .case
                .map_or(String::new(), |k| format!("; only case {k}"))
        );
    }
    // the id and source columns as wide as their longest entry
    let source_of =
        |r: &ClaimReport| format!("{} {}", r.source.section, short_equation(r.source.equation));
    let id_width = shown
        .iter()
        .map(|r| r.id.chars().count())
        .fold(5, usize::max);
    let source_width = shown
        .iter()
        .map(|r| source_of(r).chars().count())
        .fold(6, usize::max);
    if !shown.is_empty() {
        let _ = writeln!(
            out,
            "{:<id_width$} {:<source_width$} {:>5}  {:<20} {:<18} negative controls",
            "claim", "source", "cases", "residual / tol", "verdict"
        );
    }
    for r in shown.iter().copied() {
        let residual = match (r.worst_residual, r.tolerance) {
            (Some(res), Some(tol)) => {
                format!(
                    "{} / {}",
                    sci(round(res, rounding)),
                    sci(round(tol, rounding))
                )
            }
            _ if r.exact.is_some() => "0 (exact)".to_string(),
            _ => "-".to_string(),
        };
        let verdicts = r.control_verdicts();
        let rejected = verdicts
            .iter()
            .filter(|(_, v)| *v == ControlVerdict::Rejected)
            .count();
        let controls = format!("{rejected}/{} rejected", verdicts.len());
        let _ = writeln!(
            out,
            "{:<id_width$} {:<source_width$} {:>5}  {:<20} {} {}",
            r.id,
            source_of(r),
            r.cases,
            residual,
            // padded before it is painted: escapes take no column
            paint(
                &format!("{:<18}", r.verdict.to_string()),
                r.verdict.acceptable(),
                style
            ),
            paint(&controls, control_summary(r) == "rejected", style),
        );
        let _ = writeln!(out, "    compared: {}", r.reference);
        let _ = writeln!(out, "          vs: {}", r.candidate);
        let details: Vec<String> = r.controls.iter().map(control_text).collect();
        let _ = writeln!(out, "    controls: {}", details.join(", "));
        if !r.indistinct_controls.is_empty() {
            let pairs: Vec<String> = r
                .indistinct_controls
                .iter()
                .map(|(a, b)| format!("{a} = {b}"))
                .collect();
            let _ = writeln!(
                out,
                "    controls no case tells apart: {}",
                pairs.join(", ")
            );
        }
        if let Some(e) = &r.exact {
            let _ = writeln!(
                out,
                "    exact: {} ({} instances)",
                e.description, e.instances
            );
            if r.erratum.is_some() {
                let _ = writeln!(
                    out,
                    "           printed form differs on {} of {}; corrected form holds on all",
                    e.printed_failures, e.instances
                );
            }
            let details: Vec<String> = e.controls.iter().map(control_text).collect();
            let _ = writeln!(out, "    exact controls: {}", details.join(", "));
            if let Some(g) = &e.general {
                let regimes: Vec<&str> = g.outcomes.iter().map(|(l, _)| l.as_str()).collect();
                let _ = writeln!(
                    out,
                    "    for every N and j: {} regime{} ({}); printed form {}",
                    g.instances,
                    if g.instances == 1 { "" } else { "s" },
                    regimes.join(", "),
                    if g.printed_failures == 0 {
                        "holds in all".to_string()
                    } else {
                        format!("differs in {} of {}", g.printed_failures, g.instances)
                    }
                );
                let details: Vec<String> = g.controls.iter().map(control_text).collect();
                let _ = writeln!(out, "    controls for every N: {}", details.join(", "));
            }
        }
        if let Some(u) = &r.undecided {
            let _ = writeln!(out, "    undecided: {u}");
        }
        let inconclusive: Vec<&str> = r
            .control_verdicts()
            .into_iter()
            .filter(|(_, v)| *v == ControlVerdict::Inconclusive)
            .map(|(id, _)| id)
            .collect();
        if !inconclusive.is_empty() && config.case.is_none() {
            let _ = writeln!(
                out,
                "    note: {} changed the value on none of the {} cases; raise --cases (now {})",
                inconclusive.join(", "),
                r.cases,
                config.cases
            );
        }
        if let Some(c) = &r.counterexample {
            let _ = writeln!(
                out,
                "    fails at {}: reference {} vs {} (residual {} > {})",
                c.component,
                value(c.reference),
                value(c.candidate),
                sci(round(c.residual, rounding)),
                sci(round(c.tolerance, rounding))
            );
        }
        if let Some(k) = replay_case(r) {
            let _ = writeln!(out, "    replay: {}", replay(r.id, config, k));
        }
    }
    let errata: Vec<&ClaimReport> = if quiet {
        Vec::new()
    } else {
        reports.iter().filter(|r| r.erratum.is_some()).collect()
    };
    if !errata.is_empty() {
        let _ = writeln!(out, "\nerrata (printed form fails, corrected form holds):");
        for r in errata {
            let e = r.erratum.as_ref().expect("filtered");
            // an exact-only erratum counts instances, not drawn cases
            let (failures, of, unit) = match &r.exact {
                Some(x) if e.printed_cases == 0 => {
                    (x.printed_failures, x.instances, "exact instances")
                }
                _ => (e.printed_failures, e.printed_cases, "cases"),
            };
            let _ = writeln!(
                out,
                "  {} ({}): printed form fails on {failures} of {of} {unit}",
                r.id, e.kind
            );
            if let Some(c) = &e.counterexample {
                let _ = writeln!(
                    out,
                    "    e.g. {}: reference {} vs printed {}",
                    c.component,
                    value(c.reference),
                    value(c.candidate)
                );
            }
            if let Some(c) = &e.exact_counterexample {
                let _ = writeln!(
                    out,
                    "    exactly: {}",
                    crate::algebra::derivation::abbreviate(c)
                );
            }
            if let Some(g) = r.exact.as_ref().and_then(|x| x.general.as_ref()) {
                for (regime, d) in &g.printed_differences {
                    let _ = writeln!(
                        out,
                        "    for every j, {regime}: {}",
                        crate::algebra::derivation::abbreviate(d)
                    );
                }
            }
            let _ = writeln!(out, "    {}", e.why);
            let _ = writeln!(
                out,
                "    declared difference ({}): {}",
                declared_evidence(r),
                e.difference
            );
        }
    }
    let count = |v: Verdict| reports.iter().filter(|r| r.verdict == v).count();
    let controls: usize = reports.iter().map(|r| r.control_verdicts().len()).sum();
    let rejected: usize = reports
        .iter()
        .flat_map(|r| r.control_verdicts())
        .filter(|(_, v)| *v == ControlVerdict::Rejected)
        .count();
    let _ = writeln!(
        out,
        "{}{} claims: {} hold exactly, {} hold numerically, {} errata, {} fail, {} undecided; {}/{} negative controls rejected",
        if shown.is_empty() && quiet { "" } else { "\n" },
        reports.len(),
        count(Verdict::HoldsExactly),
        count(Verdict::HoldsNumerically),
        count(Verdict::Erratum),
        count(Verdict::Fails),
        count(Verdict::Undecided),
        rejected,
        controls
    );
    let _ = writeln!(
        out,
        "{}",
        if all_ok(reports) {
            paint("ok", true, style)
        } else {
            paint("NOT ok", false, style)
        }
    );
    out
}

/// An equation field without the words `Eq.`, `Eqs.` and `extends` (a
/// claim beyond the paper says so in its section).
fn short_equation(e: &str) -> String {
    e.replace("Eqs. ", "")
        .replace("Eq. ", "")
        .replace("extends ", "")
}

/// The text of `cpva list`: id, source and title in aligned columns.
pub fn list_text(claims: &[&'static dyn Claim]) -> String {
    let rows: Vec<[String; 3]> = claims
        .iter()
        .map(|c| {
            let m = c.meta();
            [
                m.id.to_string(),
                format!("{} {}", m.source.section, m.source.equation),
                m.title.to_string(),
            ]
        })
        .collect();
    let width = |k: usize| rows.iter().map(|r| r[k].chars().count()).max().unwrap_or(0);
    let (a, b) = (width(0), width(1));
    let mut out = String::new();
    for [id, source, title] in &rows {
        let _ = writeln!(out, "{id:<a$}  {source:<b$}  {title}");
    }
    out
}

/// The command that reruns one case of a claim alone.
pub fn replay(id: &str, config: &RunConfig, index: usize) -> String {
    let cases = if config.cases == crate::claim::DEFAULT_CASES {
        String::new()
    } else {
        format!(" --cases {}", config.cases)
    };
    format!(
        "cpva verify --only {id} --seed {}{cases} --case {index}",
        config.seed
    )
}

/// The case a reader should rerun first: the first failing case of a
/// failing claim, else the first undecided case.
fn replay_case(r: &ClaimReport) -> Option<usize> {
    r.counterexample
        .as_ref()
        .map(|c| c.index)
        .or(r.undecided_case.as_ref().map(|c| c.index))
}

/// The `--quiet` table: only the claims that are not ok (with their
/// replay commands), then the summary of the whole run.
pub fn to_summary(
    reports: &[ClaimReport],
    config: &RunConfig,
    rounding: Rounding,
    style: Style,
) -> String {
    table(reports, config, rounding, style, true)
}
