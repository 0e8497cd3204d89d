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

/// The LaTeX the catalogue writes, as plain text for a terminal: Greek
/// letters and relations as Unicode (`\Omega` is Ω, `\ge` is ≥), `\frac{a}{b}`
/// as `a/b` (parenthesized where needed), `\ddot{x}` as `x''`, sizing
/// commands and grouping braces dropped, subscripts kept as `P_11` or
/// `_(j=1)`. What it does not know it writes by name, without the
/// backslash: the output never holds one.
pub fn plain(latex: &str) -> String {
    let chars: Vec<char> = latex.chars().collect();
    let mut k = 0;
    let out = plain_until(&chars, &mut k, None);
    // runs of spaces from dropped commands
    let mut s = String::with_capacity(out.len());
    for c in out.chars() {
        if !(c == ' ' && s.ends_with(' ')) {
            s.push(c);
        }
    }
    s.replace(" )", ")")
        .replace("( ", "(")
        .replace(" ]", "]")
        .replace("[ ", "[")
        .trim()
        .to_string()
}

/// A simple operand prints without parentheses in a fraction or a power.
fn simple(s: &str) -> bool {
    s.chars().count() == 1
        || (!s.is_empty()
            && s.chars()
                .all(|c| c.is_alphanumeric() || c == '_' || c == '.'))
}

fn symbol(name: &str) -> Option<&'static str> {
    Some(match name {
        "Omega" => "Ω",
        "omega" => "ω",
        "theta" => "θ",
        "psi" => "ψ",
        "beta" => "β",
        "mu" => "μ",
        "lambda" => "λ",
        "sigma" => "σ",
        "delta" => "δ",
        "phi" => "φ",
        "Phi" => "Φ",
        "pi" => "π",
        "rho" => "ρ",
        "varepsilon" | "epsilon" => "ε",
        "zeta" => "ζ",
        "alpha" => "α",
        "gamma" => "γ",
        "eta" => "η",
        "kappa" => "κ",
        "nu" => "ν",
        "tau" => "τ",
        "chi" => "χ",
        "Delta" => "Δ",
        "Sigma" => "Σ",
        "Psi" => "Ψ",
        "Theta" => "Θ",
        "Lambda" => "Λ",
        "infty" => "∞",
        "dots" | "ldots" | "cdots" => "…",
        "ge" | "geq" => "≥",
        "le" | "leq" => "≤",
        "ne" | "neq" => "≠",
        "pm" => "±",
        "mp" => "∓",
        "times" => "×",
        "cdot" => "·",
        "circ" => "°",
        "to" | "rightarrow" => "→",
        "mid" => "|",
        "ll" => "≪",
        "gg" => "≫",
        "in" => "∈",
        "cup" => "∪",
        "sum" => "Σ",
        "prod" => "Π",
        "approx" => "≈",
        "equiv" => "≡",
        "partial" => "∂",
        "sin" => "sin",
        "cos" => "cos",
        "tan" => "tan",
        "exp" => "exp",
        "ln" => "ln",
        "log" => "log",
        "arg" => "arg",
        "max" => "max",
        "min" => "min",
        "quad" | "qquad" | "," | ";" | ":" | " " => " ",
        "!" => "",
        "{" => "{",
        "}" => "}",
        "|" => "‖",
        "\\" => "; ",
        // sizing and spacing that carry nothing in text
        "left" | "right" | "big" | "Big" | "bigg" | "Bigg" | "bigl" | "bigr" | "Bigl" | "Bigr"
        | "textstyle" | "displaystyle" | "nonumber" => "",
        _ => return None,
    })
}

/// Convert up to the closing brace (when `close` is `Some('}')`) or the end.
fn plain_until(chars: &[char], k: &mut usize, close: Option<char>) -> String {
    let mut out = String::new();
    while *k < chars.len() {
        let c = chars[*k];
        if Some(c) == close {
            *k += 1;
            return out;
        }
        *k += 1;
        match c {
            '{' => {
                let inner = plain_until(chars, k, Some('}'));
                out.push_str(&inner);
            }
            '_' | '^' => {
                let arg = argument(chars, k);
                out.push(c);
                if simple(&arg) {
                    out.push_str(&arg);
                } else {
                    out.push('(');
                    out.push_str(&arg);
                    out.push(')');
                }
                spaced(chars, *k, &mut out);
            }
            '&' => out.push(' '),
            '~' => out.push(' '),
            '\\' => {
                // a command: letters, or one other character
                let start = *k;
                while *k < chars.len() && chars[*k].is_ascii_alphabetic() {
                    *k += 1;
                }
                if *k == start && *k < chars.len() {
                    *k += 1;
                }
                let name: String = chars[start..*k].iter().collect();
                match name.as_str() {
                    "frac" | "tfrac" | "dfrac" => {
                        let a = argument(chars, k);
                        let b = argument(chars, k);
                        let wrap = |s: String| if simple(&s) { s } else { format!("({s})") };
                        out.push_str(&format!("{}/{}", wrap(a), wrap(b)));
                        spaced(chars, *k, &mut out);
                    }
                    "sqrt" => {
                        let a = argument(chars, k);
                        out.push_str(&format!("√({a})"));
                    }
                    "ddot" => {
                        let a = argument(chars, k);
                        out.push_str(&format!("{a}''"));
                    }
                    "dot" => {
                        let a = argument(chars, k);
                        out.push_str(&format!("{a}'"));
                    }
                    "bar" | "overline" => {
                        let a = argument(chars, k);
                        out.push_str(&format!("{a}\u{0304}"));
                    }
                    "hat" | "widehat" => {
                        let a = argument(chars, k);
                        out.push_str(&format!("{a}\u{0302}"));
                    }
                    "text" | "mathrm" | "mathbf" | "mathit" | "operatorname" | "boldsymbol"
                    | "mathcal" | "textrm" | "textit" | "underbrace" | "overbrace" => {
                        let a = argument(chars, k);
                        out.push_str(&a);
                    }
                    "begin" | "end" => {
                        let _ = argument(chars, k);
                    }
                    other => match symbol(other) {
                        Some(s) => {
                            // a word-like symbol keeps a space from what follows
                            out.push_str(s);
                            if !s.is_empty()
                                && s.chars().all(|c| c.is_ascii_alphabetic())
                                && chars
                                    .get(*k)
                                    .is_some_and(|c| c.is_alphanumeric() || *c == '\\')
                            {
                                out.push(' ');
                            }
                        }
                        None => out.push_str(other),
                    },
                }
            }
            other => out.push(other),
        }
    }
    out
}

/// A space before what follows when it would run into the last token
/// (`r_g s_g`, not `r_gs_g`).
fn spaced(chars: &[char], k: usize, out: &mut String) {
    if chars
        .get(k)
        .is_some_and(|c| c.is_alphanumeric() || *c == '\\')
    {
        out.push(' ');
    }
}

/// One argument: a braced group, a command with its own arguments, or one
/// character.
fn argument(chars: &[char], k: &mut usize) -> String {
    while *k < chars.len() && chars[*k] == ' ' {
        *k += 1;
    }
    match chars.get(*k) {
        Some('{') => {
            *k += 1;
            plain_until(chars, k, Some('}'))
        }
        Some('\\') => {
            // the command alone (a Greek letter, say)
            let start = *k;
            *k += 1;
            while *k < chars.len() && chars[*k].is_ascii_alphabetic() {
                *k += 1;
            }
            let text: String = chars[start..*k].iter().collect();
            plain(&text)
        }
        Some(&c) => {
            *k += 1;
            c.to_string()
        }
        None => String::new(),
    }
}

#[cfg(test)]
mod plain_tests {
    use super::plain;

    #[test]
    fn latex_reads_as_plain_text() {
        assert_eq!(
            plain(
                r"F_x = \frac{N}{2} \sum_{j=1}^{\infty} \left\{ (P_{jN-1} - T_{jN-1}) \cos[(jN - 1)\Omega t] \right\} \quad (4)"
            ),
            "F_x = N/2 Σ_(j=1)^∞ { (P_(jN-1) - T_(jN-1)) cos[(jN - 1)Ω t] } (4)"
        );
        assert_eq!(
            plain(r"\left(\frac{1}{2} P_{11} + \frac{1}{2} T_{11}\right)"),
            "(1/2 P_11 + 1/2 T_11)"
        );
        assert_eq!(
            plain(r"\ddot{\mu} + \frac{l_g}{r_g}\bar{s}_g"),
            "μ'' + l_g/r_g s\u{0304}_g"
        );
        assert_eq!(
            plain(r"\delta_{N1}P_0 \ge 1,\ j \ne 0"),
            "δ_N1 P_0 ≥ 1, j ≠ 0"
        );
        assert_eq!(plain(r"\sin\theta"), "sin θ");
        assert!(!plain(r"\unknowncommand{x} \\ y").contains('\\'));
    }
}
