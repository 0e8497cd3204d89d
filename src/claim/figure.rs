//! Figures as data: what a plot shows (its layers of points, their labels
//! and marks, its axes), computed by the catalogue and drawn by the report,
//! which knows nothing of the physics behind the points.

/// How a layer is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    /// A bar from zero to each point (a spectrum).
    Bars,
    /// A cross at each point with a non-zero value.
    Crosses,
    /// A line through the points, a dot at the first and a triangle at the
    /// seventh (where it goes next).
    Path,
    /// A line through the points, nothing more (a curve against a swept
    /// parameter).
    Line,
}

/// How the axes are framed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// Integer orders on x (one label each), amplitudes from zero on y.
    Spectrum,
    /// A square centred on the origin, wide enough for every layer.
    Square,
    /// The points' own extent on both axes (curves against a parameter).
    Lines,
}

/// One layer of a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Layer {
    /// The legend's label.
    pub label: String,
    /// How it is drawn.
    pub mark: Mark,
    /// Its points.
    pub points: Vec<(f64, f64)>,
}

impl Layer {
    /// The layer read at `x` by linear interpolation between its points
    /// (taken in increasing `x`); `None` outside them.
    pub fn interpolate(&self, x: f64) -> Option<f64> {
        let k = self.points.iter().position(|p| p.0 >= x)?;
        let (a, b) = (self.points[k.saturating_sub(1)], self.points[k]);
        if k == 0 && x < a.0 {
            return None;
        }
        let t = if b.0 > a.0 {
            (x - a.0) / (b.0 - a.0)
        } else {
            0.0
        };
        Some(a.1 + t * (b.1 - a.1))
    }
}

/// A figure for the book.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The name a chapter asks for (`{{#plot NAME}}`).
    pub name: &'static str,
    /// The caption.
    pub caption: String,
    /// The x axis.
    pub x_desc: String,
    /// The y axis.
    pub y_desc: String,
    /// Width and height in pixels.
    pub size: (u32, u32),
    /// How the axes are framed.
    pub frame: Frame,
    /// The layers, drawn in order (and coloured in order).
    pub layers: Vec<Layer>,
}
