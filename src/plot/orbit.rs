//! The disk-centre orbit over the analysis window with the clearance
//! circle, drawn about the casing centre, so that an offset casing shows its
//! eccentric profile (paper figures 9a and 21a), on equal axes.

use super::style::{
    Axes, BLUE, Metrics, PanelEntry, RED, circle_points, equal_aspect, panel, square_and_panel,
    titled, xy_chart,
};
use super::{Figure, PlotError, RunData};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Orbit picture.
#[derive(Debug, Clone, Copy)]
pub struct Orbit<'a> {
    /// The run.
    pub run: &'a RunData,
    /// Show the last this many revolutions (default: the whole window).
    pub revolutions: Option<usize>,
}

impl Figure for Orbit<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let run = self.run;
        let m = Metrics::of(root);
        let range = run.window(self.revolutions);
        let h = &run.history;
        let mm = |v: f64| 1e3 * v;
        let orbit: Vec<(f64, f64)> = range
            .clone()
            .map(|i| (mm(h.disk_x_m[i]), mm(h.disk_y_m[i])))
            .collect();
        let centre = [mm(run.casing_centre_m[0]), mm(run.casing_centre_m[1])];
        let clearance = mm(run.clearance_m);
        let reach = orbit
            .iter()
            .map(|p| p.0.abs().max(p.1.abs()))
            .fold(0.0, f64::max)
            .max(centre[0].abs().max(centre[1].abs()) + clearance);
        let area = titled(
            root,
            &m,
            &format!("Disk orbit — {}", run.description()),
            &run.label_line(),
        )?;
        let (square, side) = square_and_panel(&area);
        let (x, y) = equal_aspect(&square, &m, [0.0, 0.0], 1.08 * reach.max(1e-6));
        let mut chart = xy_chart(
            &square,
            &m,
            Axes {
                x,
                y,
                x_desc: "Disk x (mm)",
                y_desc: "Disk y (mm)",
            },
        )?;
        chart.draw_series(LineSeries::new(
            circle_points(centre, clearance),
            RED.stroke_width(2),
        ))?;
        chart.draw_series(LineSeries::new(orbit.iter().copied(), BLUE.stroke_width(1)))?;
        let cross = (0.5 * m.tick) as i32;
        chart.draw_series([Cross::new((0.0, 0.0), cross, BLACK.stroke_width(2))])?;
        let eccentric = run.eccentricity_m() > 0.0;
        if eccentric {
            chart.draw_series([Cross::new(
                (centre[0], centre[1]),
                cross,
                RED.stroke_width(2),
            )])?;
        }
        let mut entries = vec![
            PanelEntry::Line(
                BLUE,
                format!(
                    "disk centre, last {:.0} rev",
                    run.revolutions_in(&range).round()
                ),
            ),
            PanelEntry::Line(
                RED,
                format!(
                    "clearance {:.1} mm{}",
                    clearance,
                    if eccentric { " (casing profile)" } else { "" }
                ),
            ),
            PanelEntry::Marker(BLACK, "bearing axis".into()),
        ];
        if eccentric {
            entries.push(PanelEntry::Marker(
                RED,
                format!("casing centre ({:.1} mm off)", 1e3 * run.eccentricity_m()),
            ));
        }
        // An orbit through the circle is the stator giving way, not the
        // disk going through it: say by how much, and what gives.
        let beyond = orbit
            .iter()
            .map(|p| (p.0 - centre[0]).hypot(p.1 - centre[1]) - clearance)
            .fold(0.0f64, f64::max);
        if beyond > 0.0 {
            let penetration = range
                .clone()
                .map(|i| mm(h.penetration_m[i]))
                .fold(0.0f64, f64::max);
            entries.push(PanelEntry::Text(format!(
                "orbit {beyond:.2} mm past the circle"
            )));
            if run.model == "rigid-ring" {
                entries.push(PanelEntry::Text("(the ring's support deflects)".into()));
            } else {
                entries.push(PanelEntry::Text("(casing deflection, and".into()));
                entries.push(PanelEntry::Text(format!(
                    "{penetration:.2} mm contact penetration)"
                )));
            }
        }
        panel(&side, &m, &entries)
    }
}
