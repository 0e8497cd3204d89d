//! Infinite Fourier series with symbolic indices: the algebra of the proofs
//! for every `N` and `j`.
//!
//! A [`Family`] is the infinite (or finite) sum over a family index `j` of
//! `w(N) X_u exp(i (alpha u + beta) theta)`, `u = N j + c`, where `X_u` is
//! a Fourier coefficient of Eq. (2) (`P`, `Q`, `S` or `T` with the
//! subscript `u`) and `w` a polynomial in `N` (and parameters such as `L`).
//! Nothing is truncated: the index set is an arithmetic progression with
//! its end points. A [`Series`] is a sum of families stated for one
//! [`Regime`] of `N`: one value (`N = 2`) or every value from a bound on
//! (`N >= 3`), where `N` stays a symbol.
//!
//! Two series are compared by the canonical form of their difference
//! ([`Series::canonical`]; a series is zero exactly when its canonical form
//! is empty, while two equal series may have different canonical forms,
//! a single term being a point in one and a run in the other):
//! per coefficient letter, residue class of the subscript and exponent map,
//! a step function of `j` (its breakpoints and the weight between them),
//! plus the single terms where two exponent maps meet (such as `u = 0`,
//! where `exp(i u theta) = exp(-i u theta)`). For `N` symbolic this needs
//! the distinct residues `c` to stay distinct modulo `N` and the meeting
//! points to lie only at `j = 0`: true from a bound on
//! ([`Series::threshold`]); below it the regime must be split into single
//! values, which the caller does. A comparison the regime cannot decide is
//! an error, never a guess.
//!
//! Conventions: `Q_0 = T_0 = 0` (Eq. (2) has no sine at order 0).

use super::number::{Cq, q};
use super::poly::Poly;
use super::symbol::Sym;
use std::collections::BTreeMap;

/// The symbol `N`.
pub fn big_n() -> Sym {
    Sym::new("N")
}

/// The values of `N` a series is stated for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Regime {
    /// One value.
    Exactly(u64),
    /// Every value from this one on; `N` stays a symbol.
    AtLeast(u64),
}

impl Regime {
    /// `N = 2`, `N >= 3`.
    pub fn label(&self) -> String {
        match self {
            Regime::Exactly(n) => format!("N = {n}"),
            Regime::AtLeast(n) => format!("N >= {n}"),
        }
    }

    /// LaTeX: `N = 2`, `N \ge 3`.
    pub fn latex(&self) -> String {
        match self {
            Regime::Exactly(n) => format!("N = {n}"),
            Regime::AtLeast(n) => format!(r"N \ge {n}"),
        }
    }

    /// Whether `n` lies in it.
    pub fn contains(&self, n: u64) -> bool {
        match *self {
            Regime::Exactly(m) => n == m,
            Regime::AtLeast(m) => n >= m,
        }
    }

    /// The regimes `N = 1, ..., N = t - 1, N >= t`.
    pub fn split(t: u64) -> Vec<Regime> {
        let t = t.max(1);
        let mut out: Vec<Regime> = (1..t).map(Regime::Exactly).collect();
        out.push(Regime::AtLeast(t));
        out
    }
}

/// `sum_{j = from}^{to} weight(N) letter_u exp(i (alpha u + beta) theta)`,
/// `u = N j + offset` (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    /// The weight, a polynomial in `N` and parameters.
    pub weight: Poly,
    /// The coefficient letter (`P`, `Q`, `S`, `T`), subscript `u`.
    pub letter: &'static str,
    /// `c` in `u = N j + c`.
    pub offset: i64,
    /// First `j`.
    pub from: i64,
    /// Last `j` (`None`: the sum is infinite).
    pub to: Option<i64>,
    /// The multiple of `u` in the exponent of `theta`.
    pub alpha: i64,
    /// The constant of the exponent of `theta`.
    pub beta: i64,
}

impl Family {
    /// The single term `j = at`.
    pub fn at(mut self, at: i64) -> Family {
        self.from = at;
        self.to = Some(at);
        self
    }
}

/// A sum of families for one regime of `N`.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Where it holds.
    pub regime: Regime,
    /// The terms.
    pub families: Vec<Family>,
}

/// The key of a canonical segment.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Key {
    /// `letter_u exp(i e theta)` for one fixed `u`.
    Point {
        /// The letter.
        letter: &'static str,
        /// The subscript.
        u: i64,
        /// The multiple of `theta`.
        e: i64,
    },
    /// `letter_u exp(i (alpha u + beta) theta)` for `u = N j + residue`.
    Run {
        /// The letter.
        letter: &'static str,
        /// The residue of the subscript (reduced modulo `N` when `N` is a
        /// number).
        residue: i64,
        /// The multiple of `u`.
        alpha: i64,
        /// The constant.
        beta: i64,
    },
}

/// One piece of a canonical series: the weight on a range of `j` (a point
/// key has the range `0..=0`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Segment {
    /// What is summed.
    pub key: Key,
    /// First `j`.
    pub from: i64,
    /// Last `j`, `None` for no end.
    pub to: Option<i64>,
    /// The weight.
    pub weight: Poly,
}

/// A family resolved for a regime: weight with `N` substituted where it is
/// a number, residue reduced.
struct Resolved {
    weight: Poly,
    letter: &'static str,
    residue: i64,
    from: i64,
    to: Option<i64>,
    alpha: i64,
    beta: i64,
}

impl Series {
    /// A series.
    pub fn new(regime: Regime, families: Vec<Family>) -> Self {
        Series { regime, families }
    }

    /// The empty series.
    pub fn zero(regime: Regime) -> Self {
        Series::new(regime, Vec::new())
    }

    /// The sum (same regime).
    pub fn plus(&self, o: &Series) -> Result<Series, String> {
        if self.regime != o.regime {
            return Err(format!(
                "series of {} and {} added",
                self.regime.label(),
                o.regime.label()
            ));
        }
        let mut f = self.families.clone();
        f.extend(o.families.iter().cloned());
        Ok(Series::new(self.regime, f))
    }

    /// The opposite.
    pub fn negated(&self) -> Series {
        let families = self
            .families
            .iter()
            .map(|f| Family {
                weight: -&f.weight,
                ..f.clone()
            })
            .collect();
        Series::new(self.regime, families)
    }

    /// The same families stated for a narrower regime: a series for
    /// `N >= t` holds for every `N = n >= t` and every `N >= t' >= t`.
    pub fn restricted(&self, to: Regime) -> Result<Series, String> {
        let ok = match (self.regime, to) {
            (Regime::AtLeast(t), Regime::Exactly(n)) => n >= t,
            (Regime::AtLeast(t), Regime::AtLeast(u)) => u >= t,
            (a, b) => a == b,
        };
        if ok {
            Ok(Series::new(to, self.families.clone()))
        } else {
            Err(format!(
                "a series for {} restricted to {}",
                self.regime.label(),
                to.label()
            ))
        }
    }

    /// The least `t` such that the canonical form of this series is
    /// decided for `N >= t`: distinct residues of one letter stay distinct
    /// modulo `N`, and every meeting point of two exponent maps lies at
    /// `j = 0` of its residue.
    pub fn threshold(&self) -> u64 {
        let mut t: u64 = 1;
        let mut by_letter: BTreeMap<&str, Vec<&Family>> = BTreeMap::new();
        for f in &self.families {
            by_letter.entry(f.letter).or_default().push(f);
        }
        for fams in by_letter.values() {
            for a in fams {
                for b in fams {
                    t = t.max(a.offset.abs_diff(b.offset) + 1);
                }
                for u in meeting_points(fams, a.letter) {
                    t = t.max(u.abs_diff(a.offset) + 1);
                }
            }
        }
        t
    }

    fn resolve(&self) -> Result<Vec<Resolved>, String> {
        let n = big_n();
        self.families
            .iter()
            .map(|f| {
                if f.to.is_some_and(|t| t < f.from) {
                    return Ok(None);
                }
                Ok(Some(match self.regime {
                    Regime::Exactly(v) => {
                        let v = v as i64;
                        let shift = f.offset.div_euclid(v);
                        Resolved {
                            weight: f.weight.substitute(n, &Poly::int(v)),
                            letter: f.letter,
                            residue: f.offset.rem_euclid(v),
                            from: f.from + shift,
                            to: f.to.map(|t| t + shift),
                            alpha: f.alpha,
                            beta: f.beta,
                        }
                    }
                    Regime::AtLeast(_) => Resolved {
                        weight: f.weight.clone(),
                        letter: f.letter,
                        residue: f.offset,
                        from: f.from,
                        to: f.to,
                        alpha: f.alpha,
                        beta: f.beta,
                    },
                }))
            })
            .filter_map(Result::transpose)
            .collect()
    }

    /// The canonical form: sorted segments with non-zero weights. A series
    /// is zero (as a function of `theta`, for every value of the
    /// coefficients and of `N` in the regime) exactly when its canonical
    /// form is empty; compare two series by their difference. An error when
    /// the regime is too wide to decide (see [`Series::threshold`]) or a
    /// subscript can be negative (no coefficient of Eq. (2) has one).
    pub fn canonical(&self) -> Result<Vec<Segment>, String> {
        for f in &self.families {
            if f.to.is_some_and(|t| t < f.from) {
                continue;
            }
            let negative = match self.regime {
                Regime::Exactly(n) => n as i64 * f.from + f.offset < 0,
                // N from + c for every N >= t
                Regime::AtLeast(t) => f.from < 0 || (t as i64) * f.from + f.offset < 0,
            };
            if negative {
                return Err(format!(
                    "a subscript of {} (jN + {}, j >= {}) is negative for {}",
                    f.letter,
                    f.offset,
                    f.from,
                    self.regime.label()
                ));
            }
        }
        if let Regime::AtLeast(t) = self.regime {
            let need = self.threshold();
            if t < need {
                return Err(format!(
                    "N >= {t} does not decide this series: its residues or meeting points need N >= {need}"
                ));
            }
        }
        let modulus = match self.regime {
            Regime::Exactly(n) => Some(n as i64),
            Regime::AtLeast(_) => None,
        };
        let resolved = self.resolve()?;
        // meeting points per letter, as subscripts
        let mut points: BTreeMap<&str, Vec<i64>> = BTreeMap::new();
        {
            let mut by_letter: BTreeMap<&str, Vec<Family>> = BTreeMap::new();
            for r in &resolved {
                by_letter.entry(r.letter).or_default().push(Family {
                    weight: Poly::zero(),
                    letter: r.letter,
                    offset: r.residue,
                    from: r.from,
                    to: r.to,
                    alpha: r.alpha,
                    beta: r.beta,
                });
            }
            for (letter, fams) in &by_letter {
                let refs: Vec<&Family> = fams.iter().collect();
                points.insert(letter, meeting_points(&refs, letter));
            }
        }
        // the j of subscript u in a run of this residue, if any
        let j_of = |u: i64, residue: i64| -> Option<i64> {
            match modulus {
                Some(m) => (u - residue)
                    .rem_euclid(m)
                    .eq(&0)
                    .then(|| (u - residue) / m),
                None => (u == residue).then_some(0),
            }
        };
        let mut runs: BTreeMap<Key, Vec<Piece>> = BTreeMap::new();
        let mut singles: BTreeMap<Key, Poly> = BTreeMap::new();
        for r in resolved {
            // split the range at the meeting points it contains
            let mut cuts: Vec<(i64, i64)> = points[r.letter]
                .iter()
                .filter_map(|&u| j_of(u, r.residue).map(|j| (j, u)))
                .filter(|(j, _)| *j >= r.from && r.to.is_none_or(|t| *j <= t))
                .collect();
            cuts.sort();
            cuts.dedup();
            let mut start = r.from;
            for (j, u) in &cuts {
                if *j > start {
                    push_run(&mut runs, &r, start, Some(j - 1));
                }
                let key = Key::Point {
                    letter: r.letter,
                    u: *u,
                    e: r.alpha * u + r.beta,
                };
                let slot = singles.entry(key).or_insert_with(Poly::zero);
                *slot = &*slot + &r.weight;
                start = j + 1;
            }
            if r.to.is_none_or(|t| start <= t) {
                push_run(&mut runs, &r, start, r.to);
            }
        }
        let mut out = Vec::new();
        for (key, weight) in singles {
            let Key::Point { letter, u, .. } = key else {
                unreachable!()
            };
            if weight.is_zero() || (u == 0 && (letter == "Q" || letter == "T")) {
                continue;
            }
            out.push(Segment {
                key,
                from: 0,
                to: Some(0),
                weight,
            });
        }
        for (key, pieces) in runs {
            out.extend(sweep(&key, &pieces));
        }
        out.sort_by(|a, b| (&a.key, a.from).cmp(&(&b.key, b.from)));
        Ok(out)
    }

    /// Whether zero for every `N` in the regime.
    pub fn is_zero(&self) -> Result<bool, String> {
        Ok(self.canonical()?.is_empty())
    }

    /// `self - o`, in canonical form, as a series of its segments.
    pub fn minus(&self, o: &Series) -> Result<Series, String> {
        let d = self.plus(&o.negated())?;
        Ok(Series::from_segments(self.regime, &d.canonical()?))
    }

    /// A series whose families are these segments.
    pub fn from_segments(regime: Regime, segments: &[Segment]) -> Series {
        let families = segments
            .iter()
            .map(|s| match s.key {
                Key::Point { letter, u, e } => Family {
                    weight: s.weight.clone(),
                    letter,
                    offset: u,
                    from: 0,
                    to: Some(0),
                    alpha: 0,
                    beta: e,
                },
                Key::Run {
                    letter,
                    residue,
                    alpha,
                    beta,
                } => Family {
                    weight: s.weight.clone(),
                    letter,
                    offset: residue,
                    from: s.from,
                    to: s.to,
                    alpha,
                    beta,
                },
            })
            .collect();
        Series::new(regime, families)
    }

    /// The terms with subscripts `0..=truncation` at `N = n`, as a
    /// trigonometric polynomial in `theta`, with `coefficient(letter, u)`
    /// for the coefficient symbols (the concrete algebra's, so that the
    /// two can be compared).
    pub fn instantiate(
        &self,
        n: u64,
        truncation: i64,
        theta: Sym,
        coefficient: impl Fn(&str, i64) -> Poly,
    ) -> Result<super::Trig, String> {
        if !self.regime.contains(n) {
            return Err(format!(
                "a series for {} taken at N = {n}",
                self.regime.label()
            ));
        }
        let nn = n as i64;
        let mut out = super::Trig::zero();
        for f in &self.families {
            let w = f.weight.substitute(big_n(), &Poly::int(nn));
            let mut j = f.from;
            while f.to.is_none_or(|t| j <= t) {
                let u = nn * j + f.offset;
                if u > truncation {
                    break;
                }
                if u < 0 {
                    return Err(format!(
                        "the subscript {u} of {} (j = {j}) is negative: no coefficient of Eq. (2)",
                        f.letter
                    ));
                }
                let e = f.alpha * u + f.beta;
                out += &super::Trig::exp(super::Freq::of(theta, e), &w * &coefficient(f.letter, u));
                j += 1;
            }
        }
        Ok(out)
    }

    /// LaTeX of the canonical form in real (cos, sin) form, families of
    /// one subscript progression and frequency gathered as the paper
    /// gathers them; `0` when zero.
    pub fn latex(&self) -> Result<String, String> {
        Ok(latex_segments(self.regime, &self.canonical()?))
    }
}

/// The subscripts at which two exponent maps of one letter meet
/// (`alpha u + beta = alpha' u + beta'`), and `u = 0` for `Q`, `T`.
fn meeting_points(fams: &[&Family], letter: &str) -> Vec<i64> {
    let mut out = Vec::new();
    if letter == "Q" || letter == "T" {
        out.push(0);
    }
    for a in fams {
        for b in fams {
            if a.alpha > b.alpha {
                let (num, den) = (b.beta - a.beta, a.alpha - b.alpha);
                if num % den == 0 {
                    out.push(num / den);
                }
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

/// A weight on a range of `j`: `(from, to, weight)`.
pub(crate) type Piece = (i64, Option<i64>, Poly);

fn push_run(runs: &mut BTreeMap<Key, Vec<Piece>>, r: &Resolved, from: i64, to: Option<i64>) {
    runs.entry(Key::Run {
        letter: r.letter,
        residue: r.residue,
        alpha: r.alpha,
        beta: r.beta,
    })
    .or_default()
    .push((from, to, r.weight.clone()));
}

/// The step function of `j` that pieces on one key sum to, as segments
/// with non-zero weight, neighbours of equal weight merged.
fn sweep(key: &Key, pieces: &[Piece]) -> Vec<Segment> {
    sweep_pieces(pieces)
        .into_iter()
        .map(|(from, to, weight)| Segment {
            key: key.clone(),
            from,
            to,
            weight,
        })
        .collect()
}

/// The step function of `j` that weighted ranges `(from, to, weight)` sum
/// to: the ranges between breakpoints with a non-zero sum, neighbours of
/// equal weight merged.
pub(crate) fn sweep_pieces(pieces: &[Piece]) -> Vec<Piece> {
    // weight changes at each breakpoint
    let mut events: BTreeMap<i64, Poly> = BTreeMap::new();
    for (from, to, w) in pieces {
        let e = events.entry(*from).or_insert_with(Poly::zero);
        *e = &*e + w;
        if let Some(t) = to {
            let e = events.entry(t + 1).or_insert_with(Poly::zero);
            *e = &*e - w;
        }
    }
    let points: Vec<(i64, Poly)> = events.into_iter().collect();
    let mut out: Vec<Piece> = Vec::new();
    let mut level = Poly::zero();
    for (k, (at, change)) in points.iter().enumerate() {
        level = &level + change;
        let to = points.get(k + 1).map(|(next, _)| next - 1);
        if level.is_zero() {
            continue;
        }
        match out.last_mut() {
            Some(last) if last.2 == level && last.1 == Some(at - 1) => last.1 = to,
            _ => out.push((*at, to, level.clone())),
        }
    }
    out
}

/// The subscript `u = N j + c` in LaTeX, for a range of `j` (a single `j`
/// substituted).
fn subscript(regime: Regime, residue: i64, from: i64, to: Option<i64>) -> String {
    let (m, symbol) = match regime {
        Regime::Exactly(n) => (Some(n as i64), String::new()),
        Regime::AtLeast(_) => (None, "N".to_string()),
    };
    let single = to == Some(from);
    let lead = match (single, m) {
        (true, Some(m)) => return (m * from + residue).to_string(),
        (true, None) => match from {
            0 => String::new(),
            1 => symbol,
            -1 => format!("-{symbol}"),
            k => format!("{k}{symbol}"),
        },
        (false, Some(1)) => "j".to_string(),
        (false, Some(m)) => format!("{m}j"),
        (false, None) => "jN".to_string(),
    };
    match (lead.is_empty(), residue) {
        (true, c) => c.to_string(),
        (false, 0) => lead,
        (false, c) if c > 0 => format!("{lead}+{c}"),
        (false, c) => format!("{lead}-{}", -c),
    }
}

fn range_latex(from: i64, to: Option<i64>) -> String {
    match to {
        None => format!(r"\sum_{{j \ge {from}}}"),
        Some(t) => format!(r"\sum_{{j={from}}}^{{{t}}}"),
    }
}

/// Real and imaginary parts of a polynomial over `Q(i)` with real symbols.
fn re_im(w: &Poly) -> (Poly, Poly) {
    let half = Cq::real(q(1, 2));
    let re = (w + &w.conj()).scale(&half);
    let im = (w - &w.conj()).scale(&Cq::new(q(0, 1), q(-1, 2)));
    (re, im)
}

fn latex_segments(regime: Regime, segments: &[Segment]) -> String {
    if segments.is_empty() {
        return "0".into();
    }
    // gather e^{+i x} with e^{-i x}: x = u + beta on a subscript range,
    // or a fixed multiple e >= 0 at one subscript
    type Group = BTreeMap<&'static str, (Poly, Poly)>;
    let mut groups: BTreeMap<(i64, i64, i64, Option<i64>), Group> = BTreeMap::new();
    let mut others: Vec<String> = Vec::new();
    for s in segments {
        let (residue, beta, from, to, sign, letter) = match s.key {
            Key::Point { letter, u, e } => (u, e.abs(), i64::MIN, None, e.signum(), letter),
            Key::Run {
                letter,
                residue,
                alpha,
                beta,
            } if alpha != 0 => (residue, beta * alpha, s.from, s.to, alpha, letter),
            Key::Run { .. } => {
                others.push(format!("[{:?}: {}]", s.key, s.weight.latex()));
                continue;
            }
        };
        let entry = groups
            .entry((residue, beta, from, to))
            .or_default()
            .entry(letter)
            .or_insert((Poly::zero(), Poly::zero()));
        // w e^{i s x}: cos x carries w, sin x carries i s w
        let (re, im) = re_im(&s.weight);
        if sign == 0 {
            entry.0 = &entry.0 + &s.weight;
        } else {
            // the pair w e^{ix} + conj(w) e^{-ix} = 2 Re w cos x - 2 Im w sin x
            // is gathered from each half: (Re w cos x - s Im w sin x)
            entry.0 = &entry.0 + &re;
            let s_im = if sign > 0 { -&im } else { im.clone() };
            entry.1 = &entry.1 + &s_im;
        }
    }
    let mut parts = Vec::new();
    for ((residue, beta, from, to), letters) in groups {
        let point = from == i64::MIN;
        let (index, freq) = if point {
            let e = beta;
            (
                residue.to_string(),
                match e {
                    0 => String::new(),
                    1 => r"\theta".to_string(),
                    e => format!(r"{e}\theta"),
                },
            )
        } else {
            let u = subscript(regime, residue, from, to);
            let x = match beta {
                0 => u.clone(),
                b if b > 0 => format!("{u}+{b}"),
                b => format!("{u}-{}", -b),
            };
            let x = if x == "1" {
                r"\theta".to_string()
            } else if x.contains(['+', '-']) {
                format!(r"({x})\theta")
            } else {
                format!(r"{x}\theta")
            };
            (u, x)
        };
        let mut terms = Vec::new();
        for (trig, pick) in [("cos", 0), ("sin", 1)] {
            // the coefficients as a polynomial in symbols named X_{u}
            let mut inner = Poly::zero();
            for (letter, (c, s)) in &letters {
                let w = if pick == 0 { c } else { s };
                inner += &(w * &Poly::sym(&format!("{letter}_{{{index}}}")));
            }
            if inner.is_zero() {
                continue;
            }
            let body = inner.latex();
            if freq.is_empty() {
                if pick == 0 {
                    terms.push(body);
                }
            } else {
                terms.push(if inner.len() == 1 {
                    format!(r"{body} \{trig} {freq}")
                } else {
                    format!(r"\left({body}\right) \{trig} {freq}")
                });
            }
        }
        if terms.is_empty() {
            continue;
        }
        let body = signed_join(&terms);
        parts.push(if point || to == Some(from) {
            body
        } else {
            format!(r"{} \left\{{ {body} \right\}}", range_latex(from, to))
        });
    }
    parts.extend(others);
    signed_join(&parts)
}

/// Terms joined by `+`, or by `-` before a term that starts with one.
fn signed_join(terms: &[String]) -> String {
    let mut out = String::new();
    for (k, t) in terms.iter().enumerate() {
        match (k, t.strip_prefix('-')) {
            (0, _) => out.push_str(t),
            (_, Some(rest)) => {
                out.push_str(" - ");
                out.push_str(rest.trim_start());
            }
            (_, None) => {
                out.push_str(" + ");
                out.push_str(t);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fam(letter: &'static str, offset: i64, from: i64, alpha: i64, w: i64) -> Family {
        Family {
            weight: Poly::int(w),
            letter,
            offset,
            from,
            to: None,
            alpha,
            beta: 0,
        }
    }

    #[test]
    fn ranges_that_overlap_cancel_to_their_difference() {
        let r = Regime::AtLeast(3);
        let a = Series::new(r, vec![fam("P", 1, 0, 1, 1)]);
        let b = Series::new(r, vec![fam("P", 1, 1, 1, 1)]);
        let d = a.minus(&b).unwrap().canonical().unwrap();
        assert_eq!(d.len(), 1);
        assert_eq!((d[0].from, d[0].to), (0, Some(0)));
        assert!(a.minus(&a).unwrap().is_zero().unwrap());
    }

    #[test]
    fn residues_coincide_only_where_n_is_a_number() {
        // jN - 1 and jN + 1: the same subscripts at N = 2, never for N >= 3
        let minus = fam("P", -1, 1, 1, 1);
        let plus = fam("P", 1, 0, 1, 1);
        let s = Series::new(Regime::AtLeast(1), vec![minus.clone()]);
        let t = Series::new(Regime::AtLeast(1), vec![plus.clone()]);
        let (s3, t3) = (
            s.restricted(Regime::AtLeast(3)).unwrap(),
            t.restricted(Regime::AtLeast(3)).unwrap(),
        );
        assert!(!s3.minus(&t3).unwrap().is_zero().unwrap());
        let s2 = s.restricted(Regime::Exactly(2)).unwrap();
        let t2 = t.restricted(Regime::Exactly(2)).unwrap();
        assert!(s2.minus(&t2).unwrap().is_zero().unwrap());
        // N >= 2 cannot decide it
        let wide = Series::new(Regime::AtLeast(2), vec![minus, plus]);
        assert!(wide.canonical().is_err());
        assert_eq!(wide.threshold(), 3);
    }

    #[test]
    fn order_zero_merges_conjugate_exponents_and_drops_sines_coefficients() {
        // P_u e^{i u theta} - P_u e^{-i u theta} vanishes at u = 0 only
        let r = Regime::Exactly(1);
        let s = Series::new(
            r,
            vec![
                fam("P", 0, 0, 1, 1).at(0),
                fam("P", 0, 0, -1, -1).at(0),
                fam("Q", 0, 0, 1, 1).at(0),
            ],
        );
        assert!(s.is_zero().unwrap());
    }
}
