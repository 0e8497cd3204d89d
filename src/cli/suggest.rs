//! Suggestions for an unknown claim id: the nearest ids by edit distance.

#[allow(unused_imports)]
use super::*;

/// The unknown-id message: the closest ids first ("did you mean"), then
/// every valid id.
pub fn unknown_id(id: &str, catalogue: &[&'static dyn Claim], what: &str) -> String {
    unknown_ids(&[id], catalogue, what)
}

/// The message for several unknown ids: each with its suggestions, then the
/// valid ids once.
pub fn unknown_ids(unknown: &[&str], catalogue: &[&'static dyn Claim], what: &str) -> String {
    let ids: Vec<&str> = catalogue.iter().map(|c| c.meta().id).collect();
    let mut text = String::new();
    for id in unknown {
        text.push_str(&format!("error: unknown claim id '{id}'{what}\n"));
        let near = nearest(id, &ids);
        if !near.is_empty() {
            text.push_str(&format!("  did you mean {}?\n", near.join(" or ")));
        }
    }
    text.push_str(&format!("\nvalid ids:\n  {}\n", ids.join("\n  ")));
    text
}

/// The ids within a small edit distance of `id` (at most a third of its
/// length, at least 1), nearest first; or those that contain it.
pub fn nearest<'a>(id: &str, ids: &[&'a str]) -> Vec<&'a str> {
    let id = id.to_lowercase();
    let id = id.as_str();
    let limit = (id.chars().count() / 3).max(1);
    let mut scored: Vec<(usize, &str)> = ids
        .iter()
        .map(|c| (edit_distance(id, c), *c))
        .filter(|(d, _)| *d <= limit)
        .collect();
    if scored.is_empty() && id.len() >= 3 {
        scored = ids
            .iter()
            .filter(|c| c.contains(id))
            .map(|c| (c.len() - id.len(), *c))
            .collect();
    }
    scored.sort();
    scored.into_iter().take(3).map(|(_, c)| c).collect()
}

/// Levenshtein distance over characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let here = row[j + 1];
            row[j + 1] = (here + 1)
                .min(row[j] + 1)
                .min(prev + usize::from(ca != *cb));
            prev = here;
        }
    }
    row[b.len()]
}
