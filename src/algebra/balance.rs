//! Harmonic balance over a symbolic harmonic index `j`: the algebra of the
//! proofs for every `N` and `j` of §3 (Eqs. (17), (18), (22), (23)).
//!
//! A [`Wave`] is the sum over `j` in a range of
//! `w(j, N) X_{j+s} exp(i alpha (N j + c) theta) exp(i b beta)`: an
//! amplitude of Eqs. (14)-(15) or (21) (`A, B, C, D, E, H`, subscript
//! `j + s`) at the order `N j + c` (`alpha = +-1` its sign), with the
//! absorber's pivot angle `beta` to the power `b`, and a weight polynomial
//! in `j`, `N` and the parameters (time derivatives bring factors
//! `i alpha Omega (N j + c)`). A [`Balance`] is a sum of waves for one
//! [`Regime`] of `N`.
//!
//! The canonical form gathers the waves by the order they reach. For a
//! number `N = n` the order `n j + c` is rewritten `n k + r` with
//! `0 <= r < n` (so `N = 2` puts `2j - 1` and `2(j - 1) + 1` on one key:
//! the two families of Eqs. (14)-(15) share orders there), and order 0,
//! where both signs of `alpha` meet, is a term of its own. For `N >= t`
//! symbolic the distinct `c` must stay distinct modulo `N` and every order
//! positive, which `t` must be large enough for ([`Balance::threshold`]);
//! otherwise the comparison is an error. On each key the weights form a
//! step function of the running index; a finite range is taken point by
//! point (a weight polynomial in `j` may vanish at one `j`), an infinite
//! one as a polynomial (zero for every `j` of an infinite range exactly
//! when zero as a polynomial).

use super::number::{Cq, q};
use super::poly::Poly;
use super::series::{Piece, Regime, big_n, sweep_pieces};
use super::symbol::Sym;
use std::collections::BTreeMap;

/// The running harmonic index `j`.
pub fn j_symbol() -> Sym {
    Sym::new("j")
}

/// `Omega`, as the concrete algebra names it.
pub fn omega() -> Sym {
    Sym::new(r"\Omega")
}

/// `sum_j weight(j, N) letter_{j + shift} e^{i alpha (N j + c) theta} e^{i b beta}`.
#[derive(Clone, Debug, PartialEq)]
pub struct Wave {
    /// The weight, polynomial in `j`, `N` and parameters.
    pub weight: Poly,
    /// The amplitude letter.
    pub letter: &'static str,
    /// Its subscript is `j + shift`.
    pub shift: i64,
    /// The sign of the order in the exponent of `theta` (`+-1`).
    pub alpha: i64,
    /// The order is `N j + c`.
    pub c: i64,
    /// The multiple of `beta`.
    pub b: i64,
    /// First `j`.
    pub from: i64,
    /// Last `j` (`None`: no end).
    pub to: Option<i64>,
}

/// A sum of waves for one regime of `N`.
#[derive(Clone, Debug, PartialEq)]
pub struct Balance {
    /// Where it holds.
    pub regime: Regime,
    /// The terms.
    pub waves: Vec<Wave>,
}

/// The key of a canonical segment.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Key {
    /// `X_sub e^{i e theta} e^{i b beta}` at one fixed order `e` (order 0).
    Point {
        /// Letter.
        letter: &'static str,
        /// Subscript.
        sub: i64,
        /// Multiple of `theta`.
        e: i64,
        /// Multiple of `beta`.
        b: i64,
    },
    /// `X_{k + shift} e^{i alpha (N k + r) theta} e^{i b beta}` over a range
    /// of the running index `k`.
    Run {
        /// Sign of the order.
        alpha: i64,
        /// The order's residue (modulo `N` when it is a number).
        r: i64,
        /// Letter.
        letter: &'static str,
        /// Subscript shift.
        shift: i64,
        /// Multiple of `beta`.
        b: i64,
    },
}

/// One piece of a canonical balance.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// What is summed.
    pub key: Key,
    /// First index.
    pub from: i64,
    /// Last index.
    pub to: Option<i64>,
    /// Weight (a point's is free of `j`).
    pub weight: Poly,
}

impl Wave {
    /// `weight X_{j} cos((N j + c) theta + b beta)` (or `sin`), `j >= 1`,
    /// in exponential form.
    pub fn real(letter: &'static str, weight: &Poly, c: i64, b: i64, sine: bool) -> Vec<Wave> {
        [1i64, -1]
            .into_iter()
            .map(|alpha| {
                let factor = if sine {
                    // sin x = (e^{ix} - e^{-ix}) / 2i
                    Cq::new(q(0, 1), q(-alpha, 2))
                } else {
                    Cq::real(q(1, 2))
                };
                Wave {
                    weight: weight.scale(&factor),
                    letter,
                    shift: 0,
                    alpha,
                    c,
                    b: alpha * b,
                    from: 1,
                    to: None,
                }
            })
            .collect()
    }
}

impl Balance {
    /// A balance.
    pub fn new(regime: Regime, waves: Vec<Wave>) -> Self {
        Balance { regime, waves }
    }

    /// The time derivative (`theta = Omega t`): each wave times
    /// `i alpha Omega (N j + c)`.
    pub fn derivative(&self) -> Balance {
        let order = |c: i64| &(&Poly::var(big_n()) * &Poly::var(j_symbol())) + &Poly::int(c);
        let waves = self
            .waves
            .iter()
            .map(|w| Wave {
                weight: &(&w.weight * &order(w.c))
                    * &Poly::var(omega()).scale(&Cq::new(q(0, 1), q(w.alpha, 1))),
                ..w.clone()
            })
            .collect();
        Balance::new(self.regime, waves)
    }

    /// Times `p e^{i m beta}`.
    pub fn times(&self, p: &Poly, m: i64) -> Balance {
        let waves = self
            .waves
            .iter()
            .map(|w| Wave {
                weight: &w.weight * p,
                b: w.b + m,
                ..w.clone()
            })
            .collect();
        Balance::new(self.regime, waves)
    }

    /// The sum (same regime).
    pub fn plus(&self, o: &Balance) -> Result<Balance, String> {
        if self.regime != o.regime {
            return Err(format!(
                "balances of {} and {} added",
                self.regime.label(),
                o.regime.label()
            ));
        }
        let mut waves = self.waves.clone();
        waves.extend(o.waves.iter().cloned());
        Ok(Balance::new(self.regime, waves))
    }

    /// `self - o`, as the balance of its canonical segments.
    pub fn minus(&self, o: &Balance) -> Result<Balance, String> {
        let d = self.plus(&o.times(&Poly::int(-1), 0))?;
        Ok(Balance::from_segments(self.regime, &d.canonical()?))
    }

    /// Whether zero for every `N` in the regime and every `j`.
    pub fn is_zero(&self) -> Result<bool, String> {
        Ok(self.canonical()?.is_empty())
    }

    /// The least `t` from which the canonical form is decided for
    /// `N >= t`: distinct order offsets `c` distinct modulo `N`, every
    /// order `N j + c` positive on its range.
    pub fn threshold(&self) -> u64 {
        let mut t: u64 = 1;
        for a in &self.waves {
            for b in &self.waves {
                t = t.max(a.c.abs_diff(b.c) + 1);
            }
            // N from + c >= 1
            if a.from >= 1 {
                t = t.max(((1 - a.c).max(1) as u64).div_ceil(a.from as u64));
            }
        }
        t
    }

    /// The canonical form (see the module documentation).
    pub fn canonical(&self) -> Result<Vec<Segment>, String> {
        let j = j_symbol();
        let mut runs: BTreeMap<Key, Vec<Piece>> = BTreeMap::new();
        let mut points: BTreeMap<Key, Poly> = BTreeMap::new();
        match self.regime {
            Regime::AtLeast(t) => {
                if t < self.threshold() {
                    return Err(format!(
                        "N >= {t} does not decide this balance: it needs N >= {}",
                        self.threshold()
                    ));
                }
                if let Some(w) = self.waves.iter().find(|w| w.from < 1) {
                    return Err(format!(
                        "a wave of {} from j = {} (its order may vanish for N >= {t})",
                        w.letter, w.from
                    ));
                }
                for w in &self.waves {
                    runs.entry(Key::Run {
                        alpha: w.alpha,
                        r: w.c,
                        letter: w.letter,
                        shift: w.shift,
                        b: w.b,
                    })
                    .or_default()
                    .push((w.from, w.to, w.weight.clone()));
                }
            }
            Regime::Exactly(n) => {
                let n = n as i64;
                for w in &self.waves {
                    // order n j + c = n k + r, k = j + q
                    let (r, qq) = (w.c.rem_euclid(n), w.c.div_euclid(n));
                    let weight = w
                        .weight
                        .substitute(big_n(), &Poly::int(n))
                        .substitute(j, &(&Poly::var(j) - &Poly::int(qq)));
                    let (from, to) = (w.from + qq, w.to.map(|t| t + qq));
                    if from < 0 {
                        return Err(format!(
                            "a wave of {} reaches negative orders at N = {n}",
                            w.letter
                        ));
                    }
                    let shift = w.shift - qq;
                    let mut start = from;
                    if r == 0 && from == 0 {
                        // order 0: both signs of alpha meet
                        let key = Key::Point {
                            letter: w.letter,
                            sub: shift,
                            e: 0,
                            b: w.b,
                        };
                        let at = weight.substitute(j, &Poly::int(0));
                        let slot = points.entry(key).or_insert_with(Poly::zero);
                        *slot = &*slot + &at;
                        start = 1;
                    }
                    if to.is_none_or(|t| start <= t) {
                        runs.entry(Key::Run {
                            alpha: w.alpha,
                            r,
                            letter: w.letter,
                            shift,
                            b: w.b,
                        })
                        .or_default()
                        .push((start, to, weight));
                    }
                }
            }
        }
        let mut out = Vec::new();
        for (key, weight) in points {
            if !weight.is_zero() {
                out.push(Segment {
                    key,
                    from: 0,
                    to: Some(0),
                    weight,
                });
            }
        }
        for (key, pieces) in runs {
            for (from, to, weight) in sweep_pieces(&pieces) {
                match to {
                    None => out.push(Segment {
                        key: key.clone(),
                        from,
                        to,
                        weight,
                    }),
                    Some(t) => {
                        if t - from > 10_000 {
                            return Err(format!("a finite range of {} terms", t - from + 1));
                        }
                        // point by point: a weight in j may vanish at one j
                        for k in from..=t {
                            let at = weight.substitute(j, &Poly::int(k));
                            if !at.is_zero() {
                                out.push(Segment {
                                    key: key.clone(),
                                    from: k,
                                    to: Some(k),
                                    weight: at,
                                });
                            }
                        }
                    }
                }
            }
        }
        Ok(out)
    }

    /// A balance whose waves are these segments.
    pub fn from_segments(regime: Regime, segments: &[Segment]) -> Balance {
        let waves = segments
            .iter()
            .map(|s| match s.key {
                Key::Point { letter, sub, b, .. } => Wave {
                    // order 0 is N * 0 + 0; the subscript k + shift at k = 0
                    weight: s.weight.clone(),
                    letter,
                    shift: sub,
                    alpha: 1,
                    c: 0,
                    b,
                    from: 0,
                    to: Some(0),
                },
                Key::Run {
                    alpha,
                    r,
                    letter,
                    shift,
                    b,
                } => Wave {
                    weight: s.weight.clone(),
                    letter,
                    shift,
                    alpha,
                    c: r,
                    b,
                    from: s.from,
                    to: s.to,
                },
            })
            .collect();
        Balance::new(regime, waves)
    }

    /// The part at the orders `{N j + c0 : j >= 1}` (both signs): what a
    /// harmonic balance at those frequencies keeps.
    pub fn slice(&self, c0: i64) -> Result<Balance, String> {
        let segments = self.canonical()?;
        let kept: Vec<Segment> = match self.regime {
            Regime::AtLeast(_) => segments
                .into_iter()
                .filter_map(|s| match s.key {
                    Key::Run { r, .. } if r == c0 => {
                        let from = s.from.max(1);
                        s.to.is_none_or(|t| from <= t)
                            .then_some(Segment { from, ..s })
                    }
                    _ => None,
                })
                .collect(),
            Regime::Exactly(n) => {
                let n = n as i64;
                let (r0, k0) = (c0.rem_euclid(n), 1 + c0.div_euclid(n));
                segments
                    .into_iter()
                    .filter_map(|s| match s.key {
                        Key::Run { r, .. } if r == r0 => {
                            let from = s.from.max(k0);
                            s.to.is_none_or(|t| from <= t)
                                .then_some(Segment { from, ..s })
                        }
                        Key::Point { .. } => (r0 == 0 && k0 <= 0).then_some(s),
                        _ => None,
                    })
                    .collect()
            }
        };
        Ok(Balance::from_segments(self.regime, &kept))
    }

    /// The terms whose amplitudes have subscripts `1..=harmonics`, at
    /// `N = n`, as a trigonometric polynomial in `theta` and `beta`, with
    /// `amplitude(letter, subscript)` for the amplitude symbols (the
    /// concrete algebra's, so that the two can be compared).
    pub fn instantiate(
        &self,
        n: u64,
        harmonics: i64,
        (theta, beta): (Sym, Sym),
        amplitude: impl Fn(&str, i64) -> Poly,
    ) -> Result<super::Trig, String> {
        if !self.regime.contains(n) {
            return Err(format!(
                "a balance for {} taken at N = {n}",
                self.regime.label()
            ));
        }
        let nn = n as i64;
        let j = j_symbol();
        let mut out = super::Trig::zero();
        for w in &self.waves {
            let weight = w.weight.substitute(big_n(), &Poly::int(nn));
            let mut k = w.from;
            while w.to.is_none_or(|t| k <= t) && k + w.shift <= harmonics {
                let sub = k + w.shift;
                let at = weight.substitute(j, &Poly::int(k));
                if sub < 1 {
                    if !at.is_zero() {
                        return Err(format!(
                            "the amplitude {}_{sub} (j = {k}) is none of the responses' (they start at 1)",
                            w.letter
                        ));
                    }
                } else {
                    let e = w.alpha * (nn * k + w.c);
                    out += &super::Trig::exp(
                        super::Freq::from_pairs(&[(theta, e), (beta, w.b)]),
                        &at * &amplitude(w.letter, sub),
                    );
                }
                k += 1;
            }
        }
        Ok(out)
    }

    /// Where `self = 0` and `other = 0` are different equations: at each
    /// order (a key of the canonical form without its letter, shift and
    /// power of `beta`) and each range of the running index, the two
    /// vectors of coefficients must be proportional by a non-zero
    /// single-term factor (each side may carry its own factor, such as
    /// `-Omega^2`). The orders where they are not, in words; an error where
    /// the two are proportional only by a factor of more than one term
    /// (which could vanish at some `j`: not decided).
    pub fn equation_mismatches(&self, other: &Balance) -> Result<Vec<String>, String> {
        if self.regime != other.regime {
            return Err(format!(
                "equations of {} and {} compared",
                self.regime.label(),
                other.regime.label()
            ));
        }
        if let Regime::AtLeast(t) = self.regime {
            let both = self.plus(other)?;
            if both.threshold() > t {
                return Err(format!(
                    "N >= {t} does not decide the two together: they need N >= {}",
                    both.threshold()
                ));
            }
        }
        // an amplitude's coefficient at an order is a polynomial in
        // z = e^{i beta} (beta is a fixed angle): the powers b of the waves
        // are folded into it, shifted to start at 0
        type Component = (&'static str, i64);
        type Sided = (usize, Component, i64, Segment);
        let z = Sym::new(r"e^{i\beta}");
        // order key -> (side, component, power of z, piece)
        let mut groups: BTreeMap<(i64, i64), Vec<Sided>> = BTreeMap::new();
        for (side, b) in [self, other].into_iter().enumerate() {
            for seg in b.canonical()? {
                let (order, component, power) = match seg.key {
                    Key::Point { letter, sub, b, .. } => ((0, i64::MIN), (letter, sub), b),
                    Key::Run {
                        alpha,
                        r,
                        letter,
                        shift,
                        b,
                    } => ((alpha, r), (letter, shift), b),
                };
                groups
                    .entry(order)
                    .or_default()
                    .push((side, component, power, seg));
            }
        }
        let j = j_symbol();
        let mut out = Vec::new();
        for ((alpha, r), pieces) in groups {
            let lowest = pieces.iter().map(|p| p.2).min().unwrap_or(0);
            // the common refinement of the ranges
            let mut cuts: Vec<i64> = pieces
                .iter()
                .flat_map(|(_, _, _, s)| [Some(s.from), s.to.map(|t| t + 1)])
                .flatten()
                .collect();
            cuts.sort_unstable();
            cuts.dedup();
            for (k, &from) in cuts.iter().enumerate() {
                let to = cuts.get(k + 1).map(|next| next - 1);
                let covers =
                    |s: &Segment| s.from <= from && s.to.is_none_or(|t| to.is_some_and(|u| u <= t));
                // one index at a time on a finite range, the polynomial on the last
                let points: Vec<Option<i64>> = match to {
                    Some(t) => (from..=t).map(Some).collect(),
                    None => vec![None],
                };
                for at in points {
                    let mut vectors: [BTreeMap<Component, Poly>; 2] = Default::default();
                    for (side, component, power, s) in &pieces {
                        if covers(s) {
                            let w = match at {
                                Some(v) => s.weight.substitute(j, &Poly::int(v)),
                                None => s.weight.clone(),
                            };
                            let mut zp = Poly::int(1);
                            for _ in 0..(power - lowest) {
                                zp = &zp * &Poly::var(z);
                            }
                            let slot = vectors[*side].entry(*component).or_insert_with(Poly::zero);
                            *slot = &*slot + &(&w * &zp);
                        }
                    }
                    for v in &mut vectors {
                        v.retain(|_, w| !w.is_zero());
                    }
                    let [u, v] = &vectors;
                    let order = if r == i64::MIN {
                        "the order 0".to_string()
                    } else {
                        let n = match self.regime {
                            Regime::Exactly(n) => n.to_string(),
                            Regime::AtLeast(_) => "N".into(),
                        };
                        let c = match r {
                            0 => String::new(),
                            r if r > 0 => format!(" + {r}"),
                            r => format!(" - {}", -r),
                        };
                        format!("the order {}({n}j{c})", if alpha < 0 { "-" } else { "" })
                    };
                    let here = || match at {
                        Some(v) => format!("{order} at j = {v}"),
                        None => format!("{order} for j >= {from}"),
                    };
                    match (u.is_empty(), v.is_empty()) {
                        (true, true) => continue,
                        (true, false) | (false, true) => {
                            out.push(format!("{}: one side is 0 = 0", here()));
                            continue;
                        }
                        _ => {}
                    }
                    if u.keys().ne(v.keys()) {
                        out.push(format!("{}: different amplitudes", here()));
                        continue;
                    }
                    // a single-term factor maps the terms of one component
                    // onto the other's one to one: try the first term of one
                    // against each term of the other, either way round; the
                    // factor must be non-zero wherever it is taken (a power
                    // of Omega, N, e^{i beta}, and of j where j >= 1)
                    let (pivot, up) = u.iter().next().expect("non-empty");
                    let (mu, cu) = up.terms().next().expect("non-zero");
                    let nonvanishing = |m: &super::poly::Monomial| {
                        m.0.iter().all(|(sym, _)| {
                            *sym == omega()
                                || *sym == big_n()
                                || *sym == z
                                || (*sym == j && from >= 1)
                        })
                    };
                    let mut vanishing_factor = false;
                    let mut proportional = false;
                    for (mv, cv) in v[pivot].terms() {
                        // u = f v, or v = f u
                        for (num, den, cn, cd, u_over_v) in
                            [(mu, mv, cu, cv, true), (mv, mu, cv, cu, false)]
                        {
                            let Some(f) = num
                                .divide(den)
                                .zip(cd.inv())
                                .map(|(m, inv)| Poly::term(m, cn * &inv))
                            else {
                                continue;
                            };
                            let holds = u.iter().all(|(c, uc)| {
                                let d = if u_over_v {
                                    uc - &(&f * &v[c])
                                } else {
                                    &v[c] - &(&f * uc)
                                };
                                d.is_zero()
                            });
                            if holds {
                                let (m, _) = f.single_term().expect("one term");
                                if nonvanishing(m) {
                                    proportional = true;
                                } else {
                                    vanishing_factor = true;
                                }
                            }
                        }
                    }
                    if proportional {
                        continue;
                    }
                    if vanishing_factor {
                        return Err(format!(
                            "{}: the two equations are proportional by a factor that may vanish",
                            here()
                        ));
                    }
                    // proportional at all (every 2x2 minor zero)?
                    let comps: Vec<&Component> = u.keys().collect();
                    let minors_vanish = comps.iter().all(|a| {
                        comps
                            .iter()
                            .all(|b| (&(&u[*a] * &v[*b]) - &(&u[*b] * &v[*a])).is_zero())
                    });
                    if minors_vanish {
                        return Err(format!(
                            "{}: the two equations are proportional by a factor of more than one term",
                            here()
                        ));
                    }
                    out.push(format!("{}: not proportional", here()));
                }
            }
        }
        Ok(out)
    }

    /// LaTeX of the canonical form: each wave with its conjugate partner
    /// (the opposite sign of the order and of the power of `beta`, the
    /// conjugate weight) in real form, `2 Re w cos(x) - 2 Im w sin(x)`; a
    /// wave without one in exponential form.
    pub fn latex(&self) -> Result<String, String> {
        let segments = self.canonical()?;
        if segments.is_empty() {
            return Ok("0".into());
        }
        let n = match self.regime {
            Regime::Exactly(n) => n.to_string(),
            Regime::AtLeast(_) => "N".into(),
        };
        let affine = |a: &str, c: i64| match c {
            0 => a.to_string(),
            c if c > 0 => format!("{a}+{c}"),
            c => format!("{a}-{}", -c),
        };
        let lead = if n == "1" {
            "j".to_string()
        } else {
            format!("{n}j")
        };
        let beta = |b: i64| match b {
            0 => String::new(),
            1 => r" + \beta".to_string(),
            -1 => r" - \beta".to_string(),
            b if b > 0 => format!(r" + {b}\beta"),
            b => format!(r" - {}\beta", -b),
        };
        let range = |s: &Segment| match s.to {
            None => format!(r"\sum_{{j \ge {}}} ", s.from),
            Some(t) if t == s.from => format!("[j = {t}]\\, "),
            Some(t) => format!(r"\sum_{{j={}}}^{{{t}}} ", s.from),
        };
        let half = Cq::real(q(1, 2));
        let mut used = vec![false; segments.len()];
        let mut parts = Vec::new();
        for (k, s) in segments.iter().enumerate() {
            if used[k] {
                continue;
            }
            used[k] = true;
            match &s.key {
                Key::Point { letter, sub, b, .. } => parts.push(format!(
                    r"\left({}\right) {letter}_{{{sub}}} e^{{i({b})\beta}}",
                    s.weight.latex()
                )),
                Key::Run {
                    alpha,
                    r,
                    letter,
                    shift,
                    b,
                } => {
                    let x = format!(
                        r"({})\theta{}",
                        affine(&lead, *r),
                        beta(if *alpha > 0 { *b } else { -b })
                    );
                    let partner = segments.iter().enumerate().position(|(m, o)| {
                        !used[m]
                            && o.from == s.from
                            && o.to == s.to
                            && o.key
                                == Key::Run {
                                    alpha: -alpha,
                                    r: *r,
                                    letter,
                                    shift: *shift,
                                    b: -b,
                                }
                            && o.weight == s.weight.conj()
                    });
                    let amplitude = format!("{letter}_{{{}}}", affine("j", *shift));
                    match partner {
                        Some(m) => {
                            used[m] = true;
                            // w e^{i a x} + conj: 2 Re w cos x - 2 a Im w sin x
                            let w = &s.weight;
                            let re = (w + &w.conj()).scale(&half).scale(&Cq::int(2));
                            let im = (w - &w.conj())
                                .scale(&Cq::new(q(0, 1), q(-1, 2)))
                                .scale(&Cq::int(2 * alpha));
                            let mut terms = Vec::new();
                            if !re.is_zero() {
                                terms.push(format!(r"\left({}\right) \cos[{x}]", re.latex()));
                            }
                            if !im.is_zero() {
                                terms.push(format!(r"-\left({}\right) \sin[{x}]", im.latex()));
                            }
                            parts.push(format!(
                                r"{}{amplitude} \left\{{ {} \right\}}",
                                range(s),
                                terms.join(" ")
                            ));
                        }
                        None => parts.push(format!(
                            r"{}\left({}\right) {amplitude} e^{{{}i[{x}]}}",
                            range(s),
                            s.weight.latex(),
                            if *alpha < 0 { "-" } else { "" },
                        )),
                    }
                }
            }
        }
        Ok(parts.join(" + "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn a_family(c: i64) -> Vec<Wave> {
        Wave::real("A", &Poly::int(1), c, 0, false)
    }

    #[test]
    fn the_two_families_share_orders_at_n_2_only() {
        let minus = Balance::new(Regime::AtLeast(1), a_family(-1));
        let plus = Balance::new(Regime::AtLeast(1), a_family(1));
        let sum = minus.plus(&plus).unwrap();
        for (r, shared) in [
            (Regime::Exactly(2), true),
            (Regime::Exactly(3), false),
            (Regime::AtLeast(3), false),
        ] {
            let s = Balance::new(r, sum.waves.clone());
            // the slice at jN - 1 holds the other family too where they share
            let slice = s.slice(-1).unwrap();
            let alone = Balance::new(r, minus.waves.clone());
            assert_eq!(
                !slice.minus(&alone).unwrap().is_zero().unwrap(),
                shared,
                "{r:?}"
            );
        }
        assert!(
            Balance::new(Regime::AtLeast(2), sum.waves)
                .canonical()
                .is_err()
        );
    }

    #[test]
    fn a_weight_that_vanishes_at_one_j_is_zero_there() {
        // (j - 1) A_j on j = 1 alone is zero
        let w = &Poly::var(j_symbol()) - &Poly::int(1);
        let mut waves = a_family(0);
        for wave in &mut waves {
            wave.weight = &wave.weight * &w;
            wave.to = Some(1);
        }
        assert!(Balance::new(Regime::AtLeast(1), waves).is_zero().unwrap());
    }

    #[test]
    fn equations_are_compared_up_to_a_factor_at_each_order() {
        let r = Regime::AtLeast(3);
        let pair = |wa: i64, wc: i64| {
            Balance::new(
                r,
                [
                    Wave::real("A", &Poly::int(wa), -1, 0, true),
                    Wave::real("C", &Poly::int(wc), -1, 0, true),
                ]
                .concat(),
            )
        };
        // 2 A + 6 C = 0 is A + 3 C = 0; A - 3 C = 0 is not
        assert!(
            pair(2, 6)
                .equation_mismatches(&pair(1, 3))
                .unwrap()
                .is_empty()
        );
        assert!(
            !pair(1, -3)
                .equation_mismatches(&pair(1, 3))
                .unwrap()
                .is_empty()
        );
        // a factor of two terms is not decided
        let scaled = pair(1, 3).times(&(&Poly::var(j_symbol()) + &Poly::int(1)), 0);
        assert!(scaled.equation_mismatches(&pair(1, 3)).is_err());
        // nor one that may vanish (n_g)
        let by_n = pair(1, 3).times(&Poly::sym("n_g"), 0);
        assert!(by_n.equation_mismatches(&pair(1, 3)).is_err());
        // a power of e^{i beta} is a non-zero factor (beta is a fixed
        // angle), and a factor is found either way round
        let turned = pair(1, 3).times(&Poly::var(omega()), 2);
        assert!(pair(1, 3).equation_mismatches(&turned).unwrap().is_empty());
        assert!(turned.equation_mismatches(&pair(1, 3)).unwrap().is_empty());
    }

    #[test]
    fn the_derivative_brings_the_order() {
        // d/dt cos((N j) theta) = -Omega N j sin(N j theta)
        let r = Regime::AtLeast(1);
        let cos = Balance::new(r, a_family(0));
        let njo = &(&Poly::var(big_n()) * &Poly::var(j_symbol())) * &Poly::var(omega());
        let sin = Balance::new(r, Wave::real("A", &-&njo, 0, 0, true));
        assert!(cos.derivative().minus(&sin).unwrap().is_zero().unwrap());
    }
}
