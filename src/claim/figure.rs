//! Figures as data: what a plot shows (its layers of points, their labels
//! and marks, its axes), computed by the catalogue and drawn by the report,
//! which knows nothing of the physics behind the points.

/// How a layer is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    /// A bar from zero to each point (a spectrum).
    Bars,
    /// A marker at each point (its shape differs from layer to layer).
    Markers,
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

/// How values map to an axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Scale {
    /// The values as they are.
    #[default]
    Linear,
    /// The values are the base-10 logarithms of the quantity the axis
    /// names: ticks at whole decades, labelled `10^k`. A value of minus
    /// infinity (the logarithm of an exact zero) is drawn at the axis floor
    /// with its own marker and said in the legend.
    Log10,
}

/// One layer of a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Layer {
    /// The legend's label.
    pub label: String,
    /// How it is drawn.
    pub mark: Mark,
    /// Its points. A point with a NaN coordinate is a gap (a line is not
    /// drawn across it: a resonance in a sweep, say); on a
    /// [`Scale::Log10`] axis minus infinity is an exact zero.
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
    /// How x values map to the axis.
    pub x_scale: Scale,
    /// How y values map to the axis.
    pub y_scale: Scale,
    /// The layers, drawn in order (and coloured in order).
    pub layers: Vec<Layer>,
    /// Further panels drawn below this one, each with its own axes and
    /// legend (one quantity per axis: a translation in m and a rotation in
    /// rad are two panels). Their names, captions and sizes are not used;
    /// the whole figure is `size` high.
    pub panels: Vec<Figure>,
}

impl Default for Figure {
    fn default() -> Figure {
        Figure {
            name: "",
            caption: String::new(),
            x_desc: String::new(),
            y_desc: String::new(),
            size: (760, 440),
            frame: Frame::Lines,
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            layers: Vec::new(),
            panels: Vec::new(),
        }
    }
}
