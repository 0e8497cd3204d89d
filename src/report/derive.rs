//! What `cpva derive` prints: a claim's exact derivation as text, LaTeX or
//! JSON (schema `cpva-derive`).

use super::SCHEMA_VERSION;
use super::math::plain;
use serde_json::json;
use std::fmt::Write;

/// The text of `cpva derive`: plain, LaTeX or JSON.
pub fn derivation_text(
    meta: &crate::claim::Meta,
    exact: &crate::claim::exact::ExactReport,
    latex: bool,
    json: bool,
) -> String {
    let derivation = exact.derivation.clone().unwrap_or_default();
    if json {
        let v = json!({
            "schema": "cpva-derive",
            "version": SCHEMA_VERSION,
            "id": meta.id,
            "source": { "equation": meta.source.equation, "section": meta.source.section },
            "printed": meta.printed,
            "corrected": meta.correction.as_ref().map(|c| c.latex),
            "description": exact.description,
            "instances": exact.instances,
            "derivation_instance": exact.derivation_instance,
            "steps": derivation.steps,
            "printed_failures": exact.printed_failures,
            "printed_counterexample": exact.printed_counterexample,
            "corrected_failures": exact.corrected_failures,
            "corrected_counterexample": exact.corrected_counterexample,
            "printed_differences": exact
                .printed_differences
                .iter()
                .map(|(instance, d)| json!({"instance": instance, "difference": d}))
                .collect::<Vec<_>>(),
        });
        return serde_json::to_string_pretty(&v).expect("plain data") + "\n";
    }
    let mut out = String::new();
    let verdict = |failures: usize| {
        if failures == 0 {
            format!("identical on all {} instances", exact.instances)
        } else {
            format!("differs on {} of {} instances", failures, exact.instances)
        }
    };
    if latex {
        let _ = writeln!(out, "% cpva derive {}: {}", meta.id, exact.description);
        let _ = writeln!(out, "\\paragraph{{As printed}} \\[ {} \\]", meta.printed);
        out.push_str(&derivation.latex());
    } else {
        let _ = writeln!(
            out,
            "{} ({}, {}): {}",
            meta.id, meta.source.section, meta.source.equation, meta.title
        );
        let _ = writeln!(out, "checked: {}", exact.description);
        let _ = writeln!(out, "printed: {}", plain(meta.printed));
        if let Some(at) = &exact.derivation_instance {
            let _ = writeln!(out, "derivation shown: {at}");
        }
        let _ = writeln!(out, "derivation for {}", derivation.claim);
        for (i, step) in derivation.steps.iter().enumerate() {
            let _ = writeln!(out, "\n{}. {}\n   {}", i + 1, step.rule, plain(&step.latex));
        }
        out.push('\n');
        for (regime, d) in &exact.printed_differences {
            if exact.general.is_none() && exact.derivation_instance.as_deref() == Some("every N") {
                let _ = writeln!(
                    out,
                    "derived minus printed, for every j, {regime}: {}",
                    plain(d)
                );
            }
        }
        if exact.outcomes.len() > 1 {
            let by = |identical: bool| {
                exact
                    .outcomes
                    .iter()
                    .filter(|(_, i)| *i == identical)
                    .map(|(l, _)| l.as_str())
                    .collect::<Vec<_>>()
            };
            let (same, differ) = (by(true), by(false));
            let list = |v: &[&str]| {
                if v.len() > 8 {
                    format!(
                        "{}, ..., {} ({})",
                        v[..3].join(", "),
                        v[v.len() - 1],
                        v.len()
                    )
                } else {
                    v.join(", ")
                }
            };
            if !same.is_empty() {
                let _ = writeln!(out, "printed form identical at: {}", list(&same));
            }
            if !differ.is_empty() {
                let _ = writeln!(out, "printed form differs at: {}", list(&differ));
            }
        }
    }
    let _ = writeln!(
        out,
        "{}printed form: {}",
        if latex { "% " } else { "" },
        verdict(exact.printed_failures)
    );
    if let Some(c) = &exact.printed_counterexample {
        if latex {
            let _ = writeln!(out, "%   first difference: {c}");
        } else {
            let _ = writeln!(out, "  first difference: {}", plain(c));
        }
    }
    if let Some(c) = &meta.correction {
        let _ = writeln!(
            out,
            "{}corrected form: {}",
            if latex { "% " } else { "" },
            verdict(exact.corrected_failures)
        );
        if !latex {
            let _ = writeln!(out, "corrected: {}", plain(c.latex));
        }
    }
    out
}
