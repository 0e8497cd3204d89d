//! A derivation: the steps from the inputs to a result, each naming the
//! rule it applied and the expression it produced, so it can be printed
//! (`cpva derive`), embedded in the book, and replayed.
//!
//! A step may carry a [`Certificate`]: the rule as data, with the exact
//! expressions it took and gave. [`Derivation::replay`] applies every
//! certified rule again to what it took, checks that it gives what was
//! recorded, and that what it took was given earlier in the derivation
//! (an input of the paper, or an earlier step's result), so a derivation
//! is a chain that can be re-run, not only a text.

use super::{Sym, Trig};
use serde::Serialize;

/// One step.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Step {
    /// The rule or operation, in words (e.g. "cyclic-sum rule, N = 4:
    /// kept 12 terms, dropped 36").
    pub rule: String,
    /// The expression after the step, LaTeX.
    pub latex: String,
    /// The rules as data, in order, for a replay (not serialized: the
    /// expressions are large, and the text above says what they are).
    /// Empty for a step that is not certified.
    #[serde(skip)]
    pub certificates: Vec<Certificate>,
}

/// An exact operation on trigonometric polynomials, for the rules a claim
/// defines itself (a time derivative, the determinant of a balance at an
/// order): a replay calls it again.
#[derive(Clone)]
pub struct Operation(std::sync::Arc<OperationFn>);

type OperationFn = dyn Fn(&[Trig]) -> Trig + Send + Sync;

impl Operation {
    /// Wrap a function.
    pub fn new(f: impl Fn(&[Trig]) -> Trig + Send + Sync + 'static) -> Self {
        Operation(std::sync::Arc::new(f))
    }
}

impl std::fmt::Debug for Operation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Operation")
    }
}

/// A rule as data: what it took and what it gave.
#[derive(Clone, Debug)]
pub enum Certificate {
    /// Inputs stated by the paper (an equation, a response ansatz):
    /// nothing to replay; they may be taken by later steps.
    Given(Vec<Trig>),
    /// `gave = sum_i a_i b_i`, products expanded exactly (Eq. (1)'s
    /// projection, a cross product). In each pair one factor at least was
    /// given earlier; the other is a weight such as `cos psi`.
    Products {
        /// The pairs `(a_i, b_i)`.
        took: Vec<(Trig, Trig)>,
        /// The expanded sum.
        gave: Trig,
    },
    /// The cyclic-sum rule: `sum_{k=1}^{n}` of `took` at
    /// `angle = 2 pi (k-1)/n`.
    CyclicSum {
        /// The summed angle.
        angle: Sym,
        /// The number of terms.
        n: u64,
        /// One term, at a free angle.
        took: Trig,
        /// The sum.
        gave: Trig,
    },
    /// Symbols replaced, in order, by expressions given earlier.
    Substitution {
        /// The expression substituted into.
        took: Trig,
        /// The symbols and what replaces each.
        by: Vec<(Sym, Trig)>,
        /// The result.
        gave: Trig,
    },
    /// The part of `took` at frequency `order` of `angle` (both signs).
    Slice {
        /// The angle.
        angle: Sym,
        /// The order.
        order: i64,
        /// The whole.
        took: Trig,
        /// The part.
        gave: Trig,
    },
    /// A named operation defined by the claim.
    Apply {
        /// What it does, in words.
        name: String,
        /// The operation.
        operation: Operation,
        /// Its arguments.
        took: Vec<Trig>,
        /// Its result.
        gave: Trig,
    },
}

/// Two certificates are equal when they name the same rule with the same
/// expressions (a claim's own operation is known by its name).
impl PartialEq for Certificate {
    fn eq(&self, other: &Self) -> bool {
        use Certificate::*;
        match (self, other) {
            (Given(a), Given(b)) => a == b,
            (Products { took: a, gave: x }, Products { took: b, gave: y }) => a == b && x == y,
            (
                CyclicSum {
                    angle,
                    n,
                    took,
                    gave,
                },
                CyclicSum {
                    angle: angle2,
                    n: n2,
                    took: took2,
                    gave: gave2,
                },
            ) => angle == angle2 && n == n2 && took == took2 && gave == gave2,
            (
                Substitution { took, by, gave },
                Substitution {
                    took: took2,
                    by: by2,
                    gave: gave2,
                },
            ) => took == took2 && by == by2 && gave == gave2,
            (
                Slice {
                    angle,
                    order,
                    took,
                    gave,
                },
                Slice {
                    angle: angle2,
                    order: order2,
                    took: took2,
                    gave: gave2,
                },
            ) => angle == angle2 && order == order2 && took == took2 && gave == gave2,
            (
                Apply {
                    name, took, gave, ..
                },
                Apply {
                    name: name2,
                    took: took2,
                    gave: gave2,
                    ..
                },
            ) => name == name2 && took == took2 && gave == gave2,
            _ => false,
        }
    }
}

impl Certificate {
    /// The expressions the rule takes that must have been given earlier.
    fn inputs(&self) -> Vec<&Trig> {
        match self {
            Certificate::Given(_) => Vec::new(),
            Certificate::Products { .. } => Vec::new(),
            Certificate::CyclicSum { took, .. } | Certificate::Slice { took, .. } => vec![took],
            Certificate::Substitution { took, by, .. } => std::iter::once(took)
                .chain(by.iter().map(|(_, t)| t))
                .collect(),
            Certificate::Apply { took, .. } => took.iter().collect(),
        }
    }

    /// What the step gave.
    pub fn gave(&self) -> Vec<&Trig> {
        match self {
            Certificate::Given(g) => g.iter().collect(),
            Certificate::Products { gave, .. }
            | Certificate::CyclicSum { gave, .. }
            | Certificate::Substitution { gave, .. }
            | Certificate::Slice { gave, .. }
            | Certificate::Apply { gave, .. } => vec![gave],
        }
    }

    /// The rule applied again to what it took.
    fn apply(&self) -> Option<Trig> {
        Some(match self {
            Certificate::Given(_) => return None,
            Certificate::Products { took, .. } => {
                let mut sum = Trig::zero();
                for (a, b) in took {
                    sum += &(a * b);
                }
                sum
            }
            Certificate::CyclicSum { angle, n, took, .. } => took.cyclic_sum(*angle, *n).0,
            Certificate::Substitution { took, by, .. } => by
                .iter()
                .fold(took.clone(), |acc, (s, t)| acc.substitute(*s, t)),
            Certificate::Slice {
                angle, order, took, ..
            } => took.slice(*angle, *order),
            Certificate::Apply {
                operation, took, ..
            } => (operation.0)(took),
        })
    }
}

/// Why a replay failed: the step (counted from 1) and what went wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct ReplayError {
    /// The step, from 1.
    pub step: usize,
    /// What went wrong.
    pub reason: String,
}

impl std::fmt::Display for ReplayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "step {}: {}", self.step, self.reason)
    }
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
            certificates: Vec::new(),
        });
    }

    /// Record a step with the certified rules it applied, in order.
    pub fn certified(
        &mut self,
        rule: impl Into<String>,
        latex: impl Into<String>,
        certificates: Vec<Certificate>,
    ) {
        self.steps.push(Step {
            rule: rule.into(),
            latex: latex.into(),
            certificates,
        });
    }

    /// Whether every step carries a certificate.
    pub fn is_certified(&self) -> bool {
        !self.steps.is_empty() && self.steps.iter().all(|s| !s.certificates.is_empty())
    }

    /// Replay the derivation: every certified rule applied again to what
    /// it took must give what it recorded, and what it took must have been
    /// given by an earlier step. Returns the last step's result.
    pub fn replay(&self) -> Result<Option<Trig>, ReplayError> {
        let mut known: Vec<&Trig> = Vec::new();
        let mut last = None;
        for (i, step) in self.steps.iter().enumerate() {
            let fail = |reason: String| ReplayError {
                step: i + 1,
                reason,
            };
            for c in &step.certificates {
                for input in c.inputs() {
                    // zero needs no source: a coordinate set to zero is a choice
                    if !input.is_zero() && !known.contains(&input) {
                        return Err(fail(format!(
                            "takes an expression no earlier step gave ({} terms)",
                            input.len()
                        )));
                    }
                }
                if let Certificate::Products { took, .. } = c
                    && let Some(k) = took
                        .iter()
                        .position(|(a, b)| !known.contains(&a) && !known.contains(&b))
                {
                    return Err(fail(format!(
                        "product {}: neither factor was given earlier",
                        k + 1
                    )));
                }
                if let Some(again) = c.apply() {
                    let recorded = c.gave()[0];
                    if &again != recorded {
                        return Err(fail(format!(
                            "{} gives another result than recorded ({} terms of difference)",
                            step.rule,
                            (&again - recorded).len()
                        )));
                    }
                }
                known.extend(c.gave());
                last = c.gave().last().map(|t| (*t).clone());
            }
        }
        Ok(last)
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
