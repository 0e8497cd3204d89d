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
