//! `cpva coverage`: the paper's equations and result sentences with the
//! claims that check them and their status, as a table, JSON (schema
//! `cpva-coverage`) or a Markdown table for the book.

use super::SCHEMA_VERSION;
use crate::claim::coverage::{Item, Kind, Status};
use serde_json::json;
use std::fmt::Write;

fn counts(items: &[Item]) -> String {
    let n = |s: Status| items.iter().filter(|i| i.status == s).count();
    format!(
        "{} items: {} hold, {} errata, {} slips of notation noted, {} definitions, {} not yet checked",
        items.len(),
        n(Status::Holds),
        n(Status::Erratum),
        n(Status::Noted),
        n(Status::Definition),
        n(Status::NotYetChecked)
    )
}

fn kind(k: Kind) -> &'static str {
    match k {
        Kind::Equation => "equation",
        Kind::Result => "result",
        Kind::Slip => "slip",
    }
}

/// `a, b (partly: c)`, or `-`.
fn claims_text(i: &Item) -> String {
    let mut t = i.claims.join(", ");
    if !i.partly.is_empty() {
        if !t.is_empty() {
            t.push(' ');
        }
        t.push_str(&format!("(partly: {})", i.partly.join(", ")));
    }
    if t.is_empty() { "-".to_string() } else { t }
}

/// The table.
pub fn to_text(items: &[Item]) -> String {
    let width = |f: &dyn Fn(&Item) -> usize| items.iter().map(f).max().unwrap_or(0);
    let wk = width(&|i| i.key.len()).max(4);
    let ws = width(&|i| i.section.chars().count()).max(7);
    let wc = width(&|i| claims_text(i).len()).max(6);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<wk$}  {:<ws$}  {:<8}  {:<15}  {:<wc$}  what",
        "item", "section", "kind", "status", "claims"
    );
    for i in items {
        let claims = claims_text(i);
        let _ = writeln!(
            out,
            "{:<wk$}  {:<ws$}  {:<8}  {:<15}  {:<wc$}  {}",
            i.key,
            i.section,
            kind(i.kind),
            i.status.to_string(),
            claims,
            i.what
        );
    }
    let _ = writeln!(out, "\n{}", counts(items));
    out
}

/// The JSON document.
pub fn to_json(items: &[Item]) -> String {
    let v = json!({
        "schema": "cpva-coverage",
        "version": SCHEMA_VERSION,
        "items": items,
    });
    serde_json::to_string_pretty(&v).expect("plain data") + "\n"
}

/// A Markdown table for the book, each claim id linked by `link`.
pub fn to_markdown(items: &[Item], link: &dyn Fn(&str) -> String) -> String {
    let mut out =
        String::from("| item | section | status | claims | what |\n|---|---|---|---|---|\n");
    for i in items {
        let linked = |list: &[String]| {
            list.iter()
                .map(|c| format!("[`{c}`]({})", link(c)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut claims = linked(&i.claims);
        if !i.partly.is_empty() {
            if !claims.is_empty() {
                claims.push(' ');
            }
            claims.push_str(&format!("(partly: {})", linked(&i.partly)));
        }
        if claims.is_empty() {
            claims = "—".to_string();
        }
        let what = match &i.note {
            Some(n) => format!("{} ({n})", i.what),
            None => i.what.clone(),
        };
        let _ = writeln!(
            out,
            "| `{}` | {} | {} | {} | {} |",
            i.key,
            i.section,
            i.status,
            claims,
            what.replace('|', "\\|")
        );
    }
    let _ = writeln!(out, "\n{}.", counts(items));
    out
}
