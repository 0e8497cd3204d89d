//! The forcing of the model one harmonic at a time: the force vector of
//! Eq. (10) at one order, below the steady response ([`crate::response`],
//! which re-exports it), the time domain and the modes, so that none of
//! them imports another for it.

use nalgebra::Vector3;
use num_complex::Complex64 as C64;
use serde::Serialize;

/// One harmonic of the force vector of Eq. (10).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Harmonic {
    /// The order `n`: the frequency is `n Omega` in the rotating frame.
    pub order: f64,
    /// Complex amplitude of `F_x`: `a cos + b sin` is `a - i b`.
    pub fx: C64,
    /// Complex amplitude of `F_y`.
    pub fy: C64,
    /// Complex amplitude of the torque `T`.
    pub torque: C64,
}

impl Harmonic {
    /// Order `n` of the substructure loads (their spectra, in the rotating
    /// basis).
    pub fn of_loads(loads: &crate::system::NetLoads, order: usize) -> Harmonic {
        Harmonic {
            order: order as f64,
            fx: loads.fx.phasor(order),
            fy: loads.fy.phasor(order),
            torque: loads.torque.phasor(order),
        }
    }

    /// The forward and backward whirls of the force, `F_x + i F_y = Phi_f
    /// e^{i n Omega t} + Phi_b e^{-i n Omega t}`.
    pub fn whirls(&self) -> (C64, C64) {
        let i = C64::i();
        (
            (self.fx + i * self.fy) / 2.0,
            (self.fx - i * self.fy).conj() / 2.0,
        )
    }

    /// The same harmonic with each whirl of the force, and the torque, set
    /// to zero where its modulus is at most `floor` (unchanged where none
    /// is): what a direct sum
    /// leaves at an order where the exact loads vanish is round-off, and
    /// an amplifying solve would take it for forcing.
    pub fn cleaned(&self, floor: f64) -> Harmonic {
        let (mut f, mut b) = self.whirls();
        let zero = C64::new(0.0, 0.0);
        let mut out = *self;
        if f.norm() <= floor || b.norm() <= floor {
            if f.norm() <= floor {
                f = zero;
            }
            if b.norm() <= floor {
                b = zero;
            }
            out.fx = f + b.conj();
            out.fy = -C64::i() * (f - b.conj());
        }
        if self.torque.norm() <= floor {
            out.torque = zero;
        }
        out
    }

    /// The rotor-row forcing `(F_x, F_y, T)`.
    pub fn vector(&self) -> Vector3<C64> {
        Vector3::new(self.fx, self.fy, self.torque)
    }

    /// The Euclidean norm of `(F_x, F_y, T)`, in the units of the input
    /// (the scale of the consistency test of a singular solve).
    pub fn norm(&self) -> f64 {
        self.vector().norm()
    }
}
