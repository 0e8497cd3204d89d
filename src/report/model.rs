//! `cpva model`: a system, the matrices of Eq. (8), its relative
//! equilibrium and (with substructures) the force vector of Eq. (10), as a
//! table or as JSON (schema `cpva-model`). Everything shown is computed by
//! [`crate::system::Summary`]; this module only writes it, row by row, so
//! that a large model never sits in memory twice.

use super::{SCHEMA_VERSION, value};
use crate::system::{Summary, System};
use nalgebra::DMatrix;
use serde::Serialize;
use serde::ser::{SerializeSeq, Serializer};
use std::io::{self, Write};

/// A matrix as a JSON array of rows, written without copying.
struct Rows<'a>(&'a DMatrix<f64>);

impl Serialize for Rows<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let m = self.0;
        let mut seq = s.serialize_seq(Some(m.nrows()))?;
        for i in 0..m.nrows() {
            let row: Vec<f64> = (0..m.ncols()).map(|j| m[(i, j)]).collect();
            seq.serialize_element(&row)?;
        }
        seq.end()
    }
}

/// One harmonic order of the force vector: the coefficients of
/// `cos(n Omega t)` and `sin(n Omega t)` in `F_x`, `F_y` and `T`.
#[derive(Serialize)]
struct Order {
    order: usize,
    fx: [f64; 2],
    fy: [f64; 2],
    torque: [f64; 2],
}

fn orders(loads: &crate::system::NetLoads) -> Vec<Order> {
    (0..=loads.fx.max_order())
        .map(|n| Order {
            order: n,
            fx: [loads.fx.cos[n], loads.fx.sin[n]],
            fy: [loads.fy.cos[n], loads.fy.sin[n]],
            torque: [loads.torque.cos[n], loads.torque.sin[n]],
        })
        .collect()
}

#[derive(Serialize)]
#[allow(non_snake_case)] // the paper's names
struct Document<'a> {
    schema: &'static str,
    version: u32,
    coordinates: Vec<String>,
    speed: f64,
    absorbers: &'a [crate::system::Absorber],
    imbalance: [f64; 2],
    relative_equilibrium: Option<&'a Vec<f64>>,
    relative_equilibrium_error: Option<&'a String>,
    /// `F = (F_x, F_y, T, 0, ..., 0)` of Eq. (10), order by order.
    force_vector: Option<Vec<Order>>,
    force_vector_error: Option<&'a String>,
    M: Rows<'a>,
    G: Rows<'a>,
    K_b: Rows<'a>,
    K_Omega: Rows<'a>,
    D: Rows<'a>,
    H: Rows<'a>,
}

/// Write the JSON document.
pub fn write_json(system: &System, summary: &Summary, w: &mut dyn Write) -> io::Result<()> {
    let (ix, iy) = summary.imbalance;
    let lin = &summary.linear;
    let doc = Document {
        schema: "cpva-model",
        version: SCHEMA_VERSION,
        coordinates: system.coordinates(),
        speed: system.rotor.speed,
        absorbers: &system.absorbers,
        imbalance: [ix, iy],
        relative_equilibrium: summary.equilibrium.as_ref().ok().map(|(q, _)| q),
        relative_equilibrium_error: summary.equilibrium.as_ref().err(),
        force_vector: summary
            .forcing
            .as_ref()
            .and_then(|f| f.as_ref().ok())
            .map(orders),
        force_vector_error: summary.forcing.as_ref().and_then(|f| f.as_ref().err()),
        M: Rows(&lin.M),
        G: Rows(&lin.G),
        K_b: Rows(&lin.K_b),
        K_Omega: Rows(&lin.K_Omega),
        D: Rows(&lin.D),
        H: Rows(&lin.H),
    };
    let mut buffered = io::BufWriter::new(w);
    serde_json::to_writer_pretty(&mut buffered, &doc).map_err(io::Error::from)?;
    buffered.write_all(b"\n")?;
    buffered.flush()
}

fn number(v: f64) -> String {
    if v == 0.0 {
        "0".to_string()
    } else {
        format!("{v:.5e}")
    }
}

/// Write the table.
pub fn write_text(system: &System, summary: &Summary, w: &mut dyn Write) -> io::Result<()> {
    let mut w = io::BufWriter::new(w);
    let names = system.coordinates();
    write!(w, "{system}")?;
    let (ix, iy) = summary.imbalance;
    writeln!(
        w,
        "imbalance sum m (l + r) (cos beta, sin beta) = ({}, {}){}",
        value(ix),
        value(iy),
        if summary.balanced {
            ""
        } else {
            ": not balanced, q = 0 is not the relative equilibrium"
        }
    )?;
    match &summary.equilibrium {
        Ok((q, _)) if q.iter().any(|v| v.abs() > 0.0) => writeln!(
            w,
            "relative equilibrium (undamped, mu = 0): q0 = ({}); the matrices below are the expansion about q = 0 (Eq. (8)); cpva response and cpva sweep linearize about q0",
            q.iter().map(|v| value(*v)).collect::<Vec<_>>().join(", ")
        )?,
        Ok(_) => writeln!(w, "relative equilibrium: q = 0")?,
        Err(e) => writeln!(w, "relative equilibrium: {e}")?,
    }
    writeln!(
        w,
        "\nM q'' + (Omega G + D) q' + (K_b - Omega^2 K_Omega + Omega H) q = F, q = ({})",
        names.join(", ")
    )?;
    match &summary.forcing {
        None => writeln!(
            w,
            "F = 0: the file has no [substructures] (add them to see the force vector of Eq. (10))"
        )?,
        Some(Err(e)) => writeln!(w, "F: {e}")?,
        Some(Ok(loads)) => {
            let s = system
                .substructures
                .as_ref()
                .expect("forcing from substructures");
            writeln!(
                w,
                "F = (F_x, F_y, T, 0, ..., 0), Eq. (10): the loads of the N = {} substructures at radius L = {}, summed directly over k; coefficients of cos(n Omega t) and sin(n Omega t) (below {:.1e}, the round-off bound of the sums, printed as 0):",
                s.n,
                value(s.radius),
                summary.forcing_roundoff
            )?;
            writeln!(
                w,
                "{:>6} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}",
                "order", "F_x cos", "F_x sin", "F_y cos", "F_y sin", "T cos", "T sin"
            )?;
            // orders that carry nothing but round-off print 0
            let floor = summary.forcing_roundoff;
            let clean = |v: f64| if v.abs() <= floor { 0.0 } else { v };
            for o in orders(loads) {
                let cells = [o.fx, o.fy, o.torque]
                    .iter()
                    .flat_map(|p| p.iter().map(|v| number(clean(*v))))
                    .map(|c| format!("{c:>12}"))
                    .collect::<Vec<_>>()
                    .join(" ");
                writeln!(w, "{:>6} {cells}", o.order)?;
            }
        }
    }
    let lin = &summary.linear;
    for (name, m) in [
        ("M", &lin.M),
        ("G", &lin.G),
        ("K_b", &lin.K_b),
        ("K_Omega", &lin.K_Omega),
    ] {
        writeln!(w, "\n{name}:")?;
        let width = 12;
        write!(w, "{:>14}", "")?;
        for n in &names {
            write!(w, " {:>width$}", n.chars().take(width).collect::<String>())?;
        }
        writeln!(w)?;
        for (i, n) in names.iter().enumerate() {
            write!(w, "{:>14}", n.chars().take(14).collect::<String>())?;
            for j in 0..m.ncols() {
                write!(w, " {:>width$}", number(m[(i, j)]))?;
            }
            writeln!(w)?;
        }
    }
    w.flush()
}
