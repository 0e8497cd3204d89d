//! Every formula the catalogue stores converts to MathML.
use cpva::report::math::{render_markdown_math, to_mathml};

#[test]
fn every_stored_formula_renders() {
    let mut failures = Vec::new();
    for claim in cpva::proofs::catalogue() {
        let m = claim.meta();
        let mut forms = vec![("statement", m.statement), ("printed", m.printed)];
        if let Some(c) = &m.correction {
            forms.push(("corrected", c.latex));
        }
        for (what, text) in forms {
            let r = if text.contains('$') {
                render_markdown_math(text)
            } else {
                to_mathml(text, true)
            };
            if let Err(e) = r {
                failures.push(format!("{} {what}: {e}", m.id));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The style checks every figure passes, read from the drawing: tick
/// labels distinct on every axis and present in the SVG, every layer in the
/// legend with something drawn (or saying that it is exactly zero).
pub fn assert_reads_right(name: &str, svg: &str, drawn: &cpva::report::plots::Drawn) {
    assert!(svg.starts_with("<svg"), "{name}");
    // the texts of the SVG, as drawn
    let texts: std::collections::BTreeSet<&str> = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| {
            t.split_once('>')
                .and_then(|(_, rest)| rest.split_once("</text>"))
        })
        .map(|(text, _)| text.trim())
        .collect();
    for (k, p) in drawn.panels.iter().enumerate() {
        for (axis, ticks) in [("x", &p.x_ticks), ("y", &p.y_ticks)] {
            assert!(ticks.len() >= 2, "{name} panel {k}: {axis} ticks {ticks:?}");
            let mut seen = std::collections::BTreeSet::new();
            for t in ticks {
                assert!(
                    seen.insert(t),
                    "{name} panel {k}: {axis} tick {t} twice in {ticks:?}"
                );
                assert!(
                    texts.contains(t.as_str()),
                    "{name}: tick {t} not in the SVG"
                );
            }
        }
        for (text, count) in &p.legend {
            assert!(texts.contains(text.as_str()), "{name}: legend {text}");
            assert!(
                *count > 0 || text.contains("exactly 0 everywhere"),
                "{name}: {text} has nothing drawn"
            );
        }
    }
}

#[test]
fn every_figure_draws_as_svg_with_its_legend() {
    let figures = cpva::proofs::figures::all().expect("figures");
    assert!(!figures.is_empty());
    // each figure is listed under its own name (what `figures::named` finds)
    let names: Vec<&str> = figures.iter().map(|f| f.name).collect();
    assert_eq!(names, cpva::proofs::figures::names());
    // CPVA_FIGURES=DIR writes them there, to look at
    let dir = std::env::var_os("CPVA_FIGURES").map(std::path::PathBuf::from);
    for f in &figures {
        let (svg, drawn) = cpva::report::plots::render_drawn(f).expect("drawn");
        if let Some(dir) = &dir {
            std::fs::write(dir.join(format!("{}.svg", f.name)), &svg).expect("written");
        }
        assert_reads_right(f.name, &svg, &drawn);
        let layers = std::iter::once(f).chain(&f.panels).flat_map(|p| &p.layers);
        for layer in layers {
            assert!(!layer.points.is_empty(), "{}: {}", f.name, layer.label);
            assert!(
                svg.contains(&layer.label),
                "{}: legend {}",
                f.name,
                layer.label
            );
        }
    }
    // a figure with no points still draws (empty axes), never panics
    let mut empty = figures[0].clone();
    for layer in &mut empty.layers {
        layer.points.clear();
    }
    assert!(cpva::report::plots::render(&empty).is_ok());
}

#[test]
fn the_chapters_hold_no_control_characters() {
    // a formula typed through an escaping layer can lose its backslash
    // ("\v" of \varepsilon becoming a vertical tab) and still render
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("book/src");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            let text = std::fs::read_to_string(&path).unwrap();
            for (n, line) in text.lines().enumerate() {
                assert!(
                    !line.chars().any(|c| c.is_control() && c != '\t'),
                    "{}:{}: a control character",
                    path.display(),
                    n + 1
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 5, "the chapters were read");
}
