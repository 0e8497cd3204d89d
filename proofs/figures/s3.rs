//! The figures of §3: the rotor with absorbers, the single group's
//! leftover translation, the Campbell diagram and the absorbers' phases in
//! the modes.

use super::{four_bladed, four_bladed_3_5};
use crate::claim::figure::{Figure, Frame, Layer, Mark, Scale};

/// The four-bladed loads on a rotor of mass 50 with one group of four
/// absorbers of mass 0.5 at `N - 1 = 3` (then at `N + 1 = 5`), against the
/// speed over the bearing critical speed: the translation left at
/// harmonic 1 over the locked rotor's (s3-single-group), from the model;
/// two groups leave none (off the logarithmic scale).
pub(super) fn single_group() -> Result<Figure, String> {
    use crate::response::strategy::{Role, TuningCase};
    use crate::system::Group;
    use crate::system::strategy::rotor_at_ratio;
    let mut layers = Vec::new();
    for (label, order, role) in [
        (
            "one group at N - 1 = 3: share of the translation left",
            3.0,
            Role::Minus,
        ),
        (
            "one group at N + 1 = 5: share of the translation left",
            5.0,
            Role::Plus,
        ),
    ] {
        let mut points = Vec::new();
        for i in 0..=240 {
            let ratio = 10f64.powf(-1.0 + 1.5 * f64::from(i) / 240.0);
            let group = Group::tuned(4, 0.5, 0.3, order, 0.0);
            let Some(system) =
                rotor_at_ratio(50.0, 2.0, 1.0e6, ratio, vec![group], Some(four_bladed()))
            else {
                return Err(format!("no layout at speed ratio {ratio}"));
            };
            let case = TuningCase {
                system,
                j: 1,
                roles: vec![role],
            };
            // a coupled resonance of the other whirl has no steady state
            if let Ok(share) = crate::proofs::s3::single_group::measured(&case)
                && share > 0.0
            {
                points.push((ratio.log10(), share.log10()));
            }
        }
        layers.push(Layer {
            label: label.into(),
            mark: Mark::Line,
            points,
        });
    }
    Ok(Figure {
        name: "single-group",
        caption: "N = 4, one group of four at N - 1 or N + 1: the translation left at harmonic 1 against the speed".into(),
        x_desc: "speed / bearing critical speed".into(),
        y_desc: "translation at harmonic 1 / absorbers locked".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers,
            x_scale: Scale::Log10,
        y_scale: Scale::Log10,
        ..Figure::default()
    })
}

/// The Campbell diagram of the rotor of `examples/four-bladed-3-5.toml`
/// (two groups of four, orders 3 and 5), from a tenth to twice the bearing
/// critical speed `sqrt(k_r / m_tot)`: every mode's frequency, by the type
/// the modal claims check, and the groups' order lines.
pub(super) fn campbell() -> Result<Figure, String> {
    let system = four_bladed_3_5()?;
    let critical = (system.rotor.bearing_stiffness / system.total_mass()).sqrt();
    let diagram =
        crate::modal::table::campbell(&system, (0.1 * critical, 2.0 * critical), 191, &mut |_| {})?;
    if let Some(e) = diagram.modes.iter().find_map(|m| m.as_ref().err()) {
        return Err(format!("campbell: {e}"));
    }
    let mut figure = crate::report::modes::campbell_figure(&diagram, "campbell");
    figure.caption = format!(
        "N = 4 rotor with groups of four at orders 3 and 5: mode frequencies from 0.1 to 2 times the bearing critical speed ({critical:.0} rad/s), by type"
    );
    Ok(figure)
}

/// The rotor of `examples/four-bladed-3-5.toml` at its speed: the phase of
/// each absorber's motion against its pivot angle in three of its modes
/// (the lowest translational mode of each whirl and the lowest rotational
/// one), from the modal solver: Eq. (15)'s phases `-sigma beta` for the
/// translational modes, one phase for the rotational one.
pub(super) fn mode_phases() -> Result<Figure, String> {
    use crate::modal::classify::Kind;
    let system = four_bladed_3_5()?;
    let table = crate::modal::table::table(&system).map_err(|e| e.to_string())?;
    let pick = |kind: Kind, sigma: f64| {
        table
            .modes
            .iter()
            .find(|m| m.mode.kind == kind && (kind != Kind::Translational || m.mode.sigma == sigma))
            .ok_or(format!("no {} mode", kind.name()))
    };
    let mut order: Vec<usize> = (0..system.absorbers.len()).collect();
    order.sort_by(|&a, &b| {
        system.absorbers[a]
            .angle
            .total_cmp(&system.absorbers[b].angle)
    });
    let mut layers = Vec::new();
    for (label, kind, sigma) in [
        ("translational, x = +i y", Kind::Translational, 1.0),
        ("translational, x = -i y", Kind::Translational, -1.0),
        ("rotational", Kind::Rotational, 0.0),
    ] {
        let m = pick(kind, sigma)?;
        let s = |k: usize| m.shape[crate::system::linear::S1 + k];
        let reference = s(order[0]);
        // the phase relative to the first absorber, unwrapped along the
        // pivot angles
        let mut points = Vec::new();
        let mut last = 0.0f64;
        for &k in &order {
            let mut phase = (s(k) / reference).arg().to_degrees();
            while phase - last > 180.0 {
                phase -= 360.0;
            }
            while phase - last < -180.0 {
                phase += 360.0;
            }
            last = phase;
            points.push((system.absorbers[k].angle.to_degrees(), phase));
        }
        layers.push(Layer {
            label: format!("{label} at order {:.3}", m.frequency() / system.rotor.speed),
            mark: Mark::Line,
            points,
        });
    }
    Ok(Figure {
        name: "mode-phases",
        caption: "N = 4 rotor, groups of four at orders 3 and 5 (pivots at 0, 45, 90, ... deg): the phase of each absorber's motion in three modes against its pivot angle".into(),
        x_desc: "pivot angle beta_i (deg)".into(),
        y_desc: "phase of s_i relative to the first absorber (deg)".into(),
        size: (720, 400),
        frame: Frame::Lines,
        layers,
            ..Figure::default()
    })
}
