//! Exact algebra, no floating point: the symbolic half of the workbench.
//!
//! - [`number`]: rationals and Gaussian rationals `Q(i)`.
//! - [`symbol`]: interned symbols named in the paper's LaTeX.
//! - [`poly`]: multivariate polynomials over `Q(i)`.
//! - [`trig`]: trigonometric polynomials in angle variables over those
//!   polynomials, in the complex-exponential basis, with exact time
//!   derivatives, the cyclic-sum rule, and a real (cos/sin) form for LaTeX.
//! - [`dimension`]: physical dimensions of symbols, and homogeneity.
//! - [`derivation`]: a derivation as a replayable list of steps.

pub mod derivation;
pub mod dimension;
pub mod number;
pub mod poly;
pub mod symbol;
pub mod trig;

pub use number::{Cq, Q, q};
pub use poly::{Monomial, Poly};
pub use symbol::Sym;
pub use trig::{Clock, Freq, Trig};
