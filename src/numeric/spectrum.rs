//! Harmonic content of a periodic signal sampled on a uniform grid.
//!
//! For samples `f(theta_0 + 2 pi m / M)`, `m = 0..M`, of a trigonometric
//! polynomial of degree below `M / 2`, discrete orthogonality gives its
//! cosine and sine coefficients exactly (up to round-off), whatever the
//! offset `theta_0`.

use super::AngleTable;
use num_complex::Complex64;

/// Cosine and sine coefficients of orders `0..=max_order`:
/// `f(theta) = sum_n cos[n] cos(n theta) + sin[n] sin(n theta)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// Coefficient of `cos(n theta)`.
    pub cos: Vec<f64>,
    /// Coefficient of `sin(n theta)` (zero at `n = 0`).
    pub sin: Vec<f64>,
}

impl Spectrum {
    /// A spectrum of zeros up to `max_order`.
    pub fn zeros(max_order: usize) -> Self {
        Spectrum {
            cos: vec![0.0; max_order + 1],
            sin: vec![0.0; max_order + 1],
        }
    }

    /// Highest order held.
    pub fn max_order(&self) -> usize {
        self.cos.len() - 1
    }

    /// Add `a cos(n theta) + b sin(n theta)`; orders above the maximum are
    /// an error of the caller.
    pub fn add(&mut self, n: usize, a: f64, b: f64) {
        self.cos[n] += a;
        self.sin[n] += b;
    }

    /// Amplitude `sqrt(a^2 + b^2)` of order `n`.
    pub fn amplitude(&self, n: usize) -> f64 {
        self.cos[n].hypot(self.sin[n])
    }

    /// Complex amplitude `X` with `a cos + b sin = Re(X e^{i n theta})`,
    /// i.e. `X = a - i b`.
    pub fn phasor(&self, n: usize) -> Complex64 {
        Complex64::new(self.cos[n], -self.sin[n])
    }

    /// Coefficients interleaved `[cos 0, sin 0, cos 1, sin 1, ...]`.
    pub fn interleaved(&self) -> Vec<f64> {
        self.cos
            .iter()
            .zip(&self.sin)
            .flat_map(|(a, b)| [*a, *b])
            .collect()
    }

    /// Project `samples[m] = f(theta_0 + 2 pi m / M)` onto orders
    /// `0..=max_order`. `table` must have a denominator that is a multiple
    /// of `M`; `max_order` must be below `M / 2`.
    pub fn project(
        samples: &[f64],
        theta0: f64,
        max_order: usize,
        table: &AngleTable,
    ) -> Result<Self, String> {
        let m = samples.len() as u64;
        if m == 0 || !table.denominator().is_multiple_of(m) {
            return Err(format!(
                "{m} samples do not divide the angle table's {}",
                table.denominator()
            ));
        }
        if 2 * max_order as u64 >= m {
            return Err(format!(
                "{m} samples cannot resolve order {max_order} (aliasing)"
            ));
        }
        let stride = i128::from(table.denominator() / m);
        let mut out = Spectrum::zeros(max_order);
        for n in 0..=max_order {
            let (s0, c0) = ((n as f64) * theta0).sin_cos();
            let (mut a, mut b) = (0.0, 0.0);
            for (k, f) in samples.iter().enumerate() {
                let r = ((n as i128) * (k as i128)) % i128::from(m);
                let (cr, sr) = table.cos_sin(r * stride);
                // angle n theta_0 + 2 pi n k / M
                let c = c0 * cr - s0 * sr;
                let s = s0 * cr + c0 * sr;
                a += f * c;
                b += f * s;
            }
            let w = if n == 0 { 1.0 } else { 2.0 } / (m as f64);
            out.cos[n] = a * w;
            out.sin[n] = if n == 0 { 0.0 } else { b * w };
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn projection_recovers_a_known_polynomial() {
        let m = 16;
        let theta0 = 0.7;
        let table = AngleTable::new(m as u64);
        let f = |t: f64| 1.5 + 2.0 * (3.0 * t).cos() - 0.25 * (7.0 * t).sin();
        let samples: Vec<f64> = (0..m)
            .map(|k| f(theta0 + std::f64::consts::TAU * k as f64 / m as f64))
            .collect();
        let s = Spectrum::project(&samples, theta0, 7, &table).unwrap();
        assert!((s.cos[0] - 1.5).abs() < 1e-13);
        assert!((s.cos[3] - 2.0).abs() < 1e-13);
        assert!((s.sin[7] + 0.25).abs() < 1e-13);
        assert!(s.amplitude(5) < 1e-13);
        assert!(Spectrum::project(&samples, theta0, 8, &table).is_err());
    }
}
