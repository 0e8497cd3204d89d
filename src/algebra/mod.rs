//! Exact algebra, no floating point: the symbolic half of the workbench.
//!
//! - [`number`]: rationals and Gaussian rationals `Q(i)`.
//! - [`symbol`]: interned symbols named in the paper's LaTeX.
//! - [`poly`]: multivariate polynomials over `Q(i)`.
//! - [`freq`]: frequencies, integer multiples of angle symbols.
//! - [`trig`]: trigonometric polynomials in angle variables over those
//!   polynomials, in the complex-exponential basis, with exact time
//!   derivatives and a real (cos/sin) form for LaTeX.
//! - [`cyclic`]: the cyclic-sum rule (the root-of-unity lemma) on them.
//! - [`series`]: infinite Fourier series with symbolic indices (`u = jN +
//!   c` over a range of `j`, weights polynomial in `N`) and their
//!   canonical form, for the proofs for every `N`.
//! - [`balance`]: harmonic balance over a symbolic harmonic index `j`
//!   (waves at the orders `N j + c`), for the proofs of §3 for every `N`.
//! - [`dimension`]: physical dimensions of symbols, and homogeneity.
//! - [`derivation`]: a derivation as a replayable list of steps.

pub mod balance;
pub mod cyclic;
pub mod derivation;
pub mod dimension;
pub mod freq;
pub mod number;
pub mod poly;
pub mod series;
pub mod symbol;
pub mod trig;

pub use number::{Cq, Q, q};
pub use poly::{Monomial, Poly};
pub use symbol::Sym;
pub use trig::{Clock, Freq, Trig};
