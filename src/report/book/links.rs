//! The link checker of the built book: every relative `href` and `src`
//! points at a file that exists, and `page.html#id` at an element with that
//! id.

use std::path::{Path, PathBuf};

/// Every relative `href` and `src` in the built HTML points at a file that
/// exists (and, for `page.html#id`, at an element with that id).
pub fn check_links(root: &Path) -> Result<usize, String> {
    let mut pages = Vec::new();
    collect_html(root, &mut pages).map_err(|e| e.to_string())?;
    let mut broken = Vec::new();
    for page in &pages {
        let html = std::fs::read_to_string(page).map_err(|e| format!("{}: {e}", page.display()))?;
        for link in attributes(&html, "href").chain(attributes(&html, "src")) {
            if link.is_empty()
                || link.contains("://")
                || link.starts_with("mailto:")
                || link.starts_with("javascript:")
                || link.starts_with("data:")
                || link.starts_with('{')
            {
                continue;
            }
            let (path, fragment) = link.split_once('#').unwrap_or((link, ""));
            let target = if path.is_empty() {
                page.clone()
            } else {
                page.parent()
                    .unwrap_or(root)
                    .join(path.split('?').next().unwrap_or(path))
            };
            if !target.exists() {
                broken.push(format!(
                    "{}: link to '{link}' (no such file)",
                    rel(root, page)
                ));
                continue;
            }
            if !fragment.is_empty() && target.extension().is_some_and(|e| e == "html") {
                let text = std::fs::read_to_string(&target).unwrap_or_default();
                if !text.contains(&format!("id=\"{fragment}\"")) {
                    broken.push(format!(
                        "{}: link to '{link}' (no element with that id)",
                        rel(root, page)
                    ));
                }
            }
        }
    }
    if broken.is_empty() {
        Ok(pages.len())
    } else {
        broken.sort();
        broken.dedup();
        Err(format!("broken internal links:\n  {}", broken.join("\n  ")))
    }
}

pub(super) fn rel(root: &Path, p: &Path) -> String {
    p.strip_prefix(root).unwrap_or(p).display().to_string()
}

fn collect_html(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(dir)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.path());
    for entry in entries {
        let path = entry.path();
        if path.is_dir() {
            collect_html(&path, out)?;
        } else if path.extension().is_some_and(|e| e == "html") {
            out.push(path);
        }
    }
    Ok(())
}

fn attributes<'a>(html: &'a str, name: &str) -> impl Iterator<Item = &'a str> + 'a {
    let pattern = format!(" {name}=\"");
    let starts: Vec<usize> = html
        .match_indices(pattern.as_str())
        .map(|(i, _)| i + pattern.len())
        .collect();
    starts
        .into_iter()
        .filter_map(move |start| html[start..].find('"').map(|end| &html[start..start + end]))
}
