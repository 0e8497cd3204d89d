//! A derivation: the steps from the inputs to a result, each naming the
//! rule it applied and the expression it produced, so it can be printed
//! (`cpva derive`), embedded in the book, and replayed.

use serde::Serialize;

/// One step.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Step {
    /// The rule or operation, in words (e.g. "cyclic-sum rule, N = 4:
    /// kept 12 terms, dropped 36").
    pub rule: String,
    /// The expression after the step, LaTeX.
    pub latex: String,
}

/// A derivation and its conclusion.
#[derive(Clone, Debug, PartialEq, Serialize, Default)]
pub struct Derivation {
    /// Which claim it serves.
    pub claim: String,
    /// The steps in order.
    pub steps: Vec<Step>,
}

impl Derivation {
    /// A new derivation for a claim.
    pub fn new(claim: &str) -> Self {
        Derivation {
            claim: claim.to_string(),
            steps: Vec::new(),
        }
    }

    /// Record a step.
    pub fn step(&mut self, rule: impl Into<String>, latex: impl Into<String>) {
        self.steps.push(Step {
            rule: rule.into(),
            latex: latex.into(),
        });
    }

    /// Plain text, one step per paragraph.
    pub fn text(&self) -> String {
        let mut out = format!("derivation for {}\n", self.claim);
        for (i, s) in self.steps.iter().enumerate() {
            out.push_str(&format!("\n{}. {}\n   {}\n", i + 1, s.rule, s.latex));
        }
        out
    }

    /// LaTeX (an `enumerate` of steps, each with its display formula).
    pub fn latex(&self) -> String {
        let mut out = String::from("\\begin{enumerate}\n");
        for s in &self.steps {
            out.push_str(&format!("\\item {}\n\\[ {} \\]\n", s.rule, s.latex));
        }
        out.push_str("\\end{enumerate}\n");
        out
    }

    /// Markdown with `$$` display math, for the book.
    pub fn markdown(&self) -> String {
        let mut out = String::new();
        for (i, s) in self.steps.iter().enumerate() {
            out.push_str(&format!("{}. {}\n\n   $${}$$\n\n", i + 1, s.rule, s.latex));
        }
        out
    }
}

/// Long expressions cut to their first terms, for readable derivations.
/// The cut falls between two terms, outside every brace; inside a
/// `\left( ... \right)` coefficient only when the first term alone is too
/// long, and then the parenthesis is closed again.
pub fn abbreviate(latex: &str) -> String {
    const MAX: usize = 600;
    if latex.len() <= MAX {
        return latex.to_string();
    }
    let bytes = latex.as_bytes();
    let (mut braces, mut lefts) = (0i32, 0i32);
    let (mut outer, mut inner) = (None, None);
    let mut i = 0;
    while i < latex.len() && i < MAX {
        let rest = &latex[i..];
        if rest.starts_with("\\left") {
            lefts += 1;
        } else if rest.starts_with("\\right") {
            lefts -= 1;
        }
        match bytes[i] {
            b'{' => braces += 1,
            b'}' => braces -= 1,
            b' ' if braces == 0 && (rest.starts_with(" + ") || rest.starts_with(" - ")) => {
                if lefts == 0 {
                    outer = Some(i);
                } else if lefts == 1 {
                    inner = Some(i);
                }
            }
            _ => {}
        }
        i += 1;
    }
    match (outer, inner) {
        (Some(cut), _) => format!("{} + \\dots", &latex[..cut]),
        (None, Some(cut)) => format!("{} + \\dots\\right)", &latex[..cut]),
        (None, None) => "\\dots".to_string(),
    }
}
