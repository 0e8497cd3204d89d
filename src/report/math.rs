//! LaTeX to MathML at build time, so the book's formulas render in the
//! reader's browser without any script or network access.

use pulldown_latex::config::DisplayMode;
use pulldown_latex::{Parser, RenderConfig, Storage, push_mathml};

/// Convert one LaTeX formula to MathML; `display` for a block formula.
/// A formula that does not parse is an error naming the formula.
pub fn to_mathml(latex: &str, display: bool) -> Result<String, String> {
    let storage = Storage::new();
    let events: Vec<_> = Parser::new(latex, &storage).collect();
    if let Some(Err(e)) = events.iter().find(|e| e.is_err()) {
        return Err(format!("LaTeX does not parse: {e}\n  in: {latex}"));
    }
    let config = RenderConfig {
        display_mode: if display {
            DisplayMode::Block
        } else {
            DisplayMode::Inline
        },
        annotation: Some(latex),
        ..RenderConfig::default()
    };
    let mut out = String::new();
    push_mathml(&mut out, events.into_iter(), config).map_err(|e| e.to_string())?;
    // keep each formula on one line so Markdown sees one inline HTML run,
    // and hide from Markdown the characters it would read as emphasis or
    // escapes (in the LaTeX annotation above all)
    // (pulldown-latex writes the space of `\ ` as an escaped entity, which
    // would show as the text "&nbsp;")
    Ok(out
        .replace("&amp;nbsp;", "&#160;")
        .replace('\n', " ")
        .replace('_', "&#95;")
        .replace('*', "&#42;")
        .replace('\\', "&#92;"))
}

/// Replace `$...$` (inline) and `$$...$$` (display) in Markdown by MathML,
/// leaving code spans and fenced code blocks alone. `\$` is a literal
/// dollar sign.
pub fn render_markdown_math(text: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len());
    let mut in_fence = false;
    for (number, line) in text.split_inclusive('\n').enumerate() {
        if line.trim_start().starts_with("```") {
            in_fence = !in_fence;
            out.push_str(line);
            continue;
        }
        if in_fence {
            out.push_str(line);
            continue;
        }
        out.push_str(&render_line(line).map_err(|e| format!("line {}: {e}", number + 1))?);
    }
    Ok(out)
}

fn render_line(line: &str) -> Result<String, String> {
    let chars: Vec<char> = line.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        match chars[i] {
            '\\' if chars.get(i + 1) == Some(&'$') => {
                out.push('$');
                i += 2;
            }
            '`' => {
                let end = (i + 1..chars.len()).find(|&j| chars[j] == '`');
                let end = end.unwrap_or(chars.len() - 1);
                out.extend(&chars[i..=end]);
                i = end + 1;
            }
            '$' => {
                let display = chars.get(i + 1) == Some(&'$');
                let start = if display { i + 2 } else { i + 1 };
                let close = if display { "$$" } else { "$" };
                let rest: String = chars[start..].iter().collect();
                let Some(len) = rest.find(close) else {
                    return Err(format!("unclosed {close} in: {}", line.trim_end()));
                };
                let latex: String = rest[..len].to_string();
                out.push_str(&to_mathml(latex.trim(), display)?);
                i = start + latex.chars().count() + close.len();
            }
            c => {
                out.push(c);
                i += 1;
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inline_and_display_math_become_mathml() {
        let s = render_markdown_math("so $x^2$ and\n$$\\frac{N}{2}$$\n`$code$`\n").unwrap();
        assert!(s.contains("<math"));
        assert!(s.contains("display=\"block\""));
        assert!(s.contains("`$code$`"));
        assert_eq!(s.matches("<math").count(), 2);
    }

    #[test]
    fn a_latex_space_is_a_space() {
        let s = to_mathml(r"a,\ b", false).unwrap();
        assert!(!s.contains("nbsp"), "{s}");
    }

    #[test]
    fn broken_latex_is_an_error() {
        assert!(render_markdown_math("$\\frac{1}$").is_err());
        assert!(render_markdown_math("an unclosed $x").is_err());
    }
}
