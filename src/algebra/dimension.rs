//! Physical dimensions (mass, length, time exponents) of the paper's
//! symbols, and the homogeneity of an encoded equation: every monomial of
//! every side must carry one dimension. Angles, orders and counts are
//! dimensionless; `d/dt` brings `Omega` (1/time) or lowers a power of `t`,
//! so derivatives need no special case once expanded.

use super::poly::Monomial;
use super::symbol::Sym;
use super::trig::Trig;
use std::collections::BTreeMap;
use std::fmt;

/// `M^m L^l T^t`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Dim {
    /// Mass exponent.
    pub m: i32,
    /// Length exponent.
    pub l: i32,
    /// Time exponent.
    pub t: i32,
}

impl Dim {
    /// Dimensionless.
    pub const ONE: Dim = Dim { m: 0, l: 0, t: 0 };
    /// Mass.
    pub const MASS: Dim = Dim { m: 1, l: 0, t: 0 };
    /// Length.
    pub const LENGTH: Dim = Dim { m: 0, l: 1, t: 0 };
    /// Time.
    pub const TIME: Dim = Dim { m: 0, l: 0, t: 1 };
    /// Force.
    pub const FORCE: Dim = Dim { m: 1, l: 1, t: -2 };

    /// The product.
    pub fn times(self, o: Dim) -> Dim {
        Dim {
            m: self.m + o.m,
            l: self.l + o.l,
            t: self.t + o.t,
        }
    }

    /// The power.
    pub fn pow(self, e: i32) -> Dim {
        Dim {
            m: self.m * e,
            l: self.l * e,
            t: self.t * e,
        }
    }
}

impl fmt::Display for Dim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if *self == Dim::ONE {
            return f.write_str("1");
        }
        let mut parts = Vec::new();
        for (name, e) in [("M", self.m), ("L", self.l), ("T", self.t)] {
            match e {
                0 => {}
                1 => parts.push(name.to_string()),
                e => parts.push(format!("{name}^{e}")),
            }
        }
        f.write_str(&parts.join(" "))
    }
}

/// The dimension of a symbol of the paper, from its name; `None` for a name
/// the paper does not define.
pub fn of(sym: Sym) -> Option<Dim> {
    let name = sym.name();
    let (base, dots) = strip_dots(&name);
    let d = base_dimension(&base)?;
    Some(d.times(Dim::TIME.pow(-(dots as i32))))
}

/// `\ddot{x}` -> (`x`, 2), `\dot{x}` -> (`x`, 1).
fn strip_dots(name: &str) -> (String, u32) {
    for (prefix, n) in [("\\ddot{", 2), ("\\dot{", 1)] {
        if let Some(rest) = name.strip_prefix(prefix) {
            if let Some(inner) = rest.strip_suffix('}') {
                return (inner.to_string(), n);
            }
            // \dot{s}_g^{(i)}: the dot covers the letter only
            if let Some(close) = rest.find('}') {
                return (format!("{}{}", &rest[..close], &rest[close + 1..]), n);
            }
        }
    }
    (name.to_string(), 0)
}

fn base_dimension(name: &str) -> Option<Dim> {
    let torque = Dim::FORCE.times(Dim::LENGTH);
    // whole names first
    let whole = match name {
        "T" => Some(torque),
        "F_x" | "F_y" => Some(Dim::FORCE),
        "t" => Some(Dim::TIME),
        r"\Omega" => Some(Dim::TIME.pow(-1)),
        r"\theta" | r"\psi" | r"\beta" | r"\mu" | "N" | "j" => Some(Dim::ONE),
        "L" => Some(Dim::LENGTH),
        // the secular constants of Eq. (21): G_1 a length (Eq. (21c)),
        // G_2 a rate and G_3 an angle (initial conditions of mu)
        "G_{1}" => Some(Dim::LENGTH),
        "G_{2}" => Some(Dim::TIME.pow(-1)),
        "G_{3}" => Some(Dim::ONE),
        _ => None,
    };
    if whole.is_some() {
        return whole;
    }
    let head = name.split(['_', '^']).next().unwrap_or(name);
    match head {
        // Fourier coefficients of the reactions (forces)
        "P" | "Q" | "S" | "T" | "R" | "F" => Some(Dim::FORCE),
        // displacements and absorber arcs, their amplitudes, lengths
        "x" | "y" | "s" | r"\bar{s}" | "A" | "B" | "C" | "D" | "H" | "l" | "r" => Some(Dim::LENGTH),
        // rotation amplitudes, orders, counts, angle parameters
        "E" | "n" | "N" | r"\psi" | r"\beta" | r"\mu" => Some(Dim::ONE),
        "m" => Some(Dim::MASS),
        "J" => Some(Dim::MASS.times(Dim::LENGTH.pow(2))),
        "k" => Some(Dim::MASS.times(Dim::TIME.pow(-2))),
        _ => None,
    }
}

/// The dimension of a monomial; the symbols without one are returned as
/// the error.
pub fn of_monomial(m: &Monomial) -> Result<Dim, Vec<Sym>> {
    let mut d = Dim::ONE;
    let mut unknown = Vec::new();
    for (s, e) in &m.0 {
        match of(*s) {
            Some(x) => d = d.times(x.pow(*e as i32)),
            None => unknown.push(*s),
        }
    }
    if unknown.is_empty() {
        Ok(d)
    } else {
        Err(unknown)
    }
}

/// The outcome of a homogeneity check.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Homogeneity {
    /// Each distinct dimension with one monomial (LaTeX) that carries it.
    pub dimensions: BTreeMap<Dim, String>,
    /// Symbols the paper does not define.
    pub unknown: Vec<String>,
}

impl Homogeneity {
    /// One dimension and no unknown symbol.
    pub fn holds(&self) -> bool {
        self.dimensions.len() <= 1 && self.unknown.is_empty()
    }

    /// In words.
    pub fn describe(&self) -> String {
        let mut parts: Vec<String> = self
            .dimensions
            .iter()
            .map(|(d, m)| format!("[{d}] (e.g. {m})"))
            .collect();
        if !self.unknown.is_empty() {
            parts.push(format!("undefined symbols: {}", self.unknown.join(", ")));
        }
        parts.join("; ")
    }
}

/// Check that all monomials of all `sides` (an equation's terms, before
/// anything cancels) share one dimension. Monomials from different
/// coefficients of one trigonometric polynomial are all checked: angles
/// are dimensionless.
pub fn homogeneity(sides: &[Trig]) -> Homogeneity {
    let mut dimensions = BTreeMap::new();
    let mut unknown = Vec::new();
    for side in sides {
        for (_, c) in side.terms() {
            for (m, _) in c.terms() {
                match of_monomial(m) {
                    Ok(d) => {
                        dimensions.entry(d).or_insert_with(|| m.latex());
                    }
                    Err(syms) => unknown.extend(syms.into_iter().map(|s| s.name())),
                }
            }
        }
    }
    unknown.sort();
    unknown.dedup();
    Homogeneity {
        dimensions,
        unknown,
    }
}
