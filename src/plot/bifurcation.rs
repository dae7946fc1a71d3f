//! Bifurcation diagram (paper figure 8): at every speed of a sweep, the
//! disk-centre radius once per revolution over the last revolutions of the
//! steady-state window. One dot per speed means a period-1 orbit, n dots
//! period-n, a smear quasi-periodic or irregular motion. Dots are coloured
//! by the speed's regime; failed speeds (casing breach) are crosses on the
//! clearance line.

use super::style::{
    Axes, BLUE, GREEN, Metrics, ORANGE, PURPLE, RED, legend_at, padded, titled, xy_chart,
};
use super::sweep_data::SweepData;
use super::{Figure, PlotError};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Bifurcation picture.
#[derive(Debug, Clone, Copy)]
pub struct Bifurcation<'a> {
    /// The sweep.
    pub sweep: &'a SweepData,
}

/// The colour of a regime label.
pub fn regime_color(regime: &str) -> RGBColor {
    REGIMES
        .iter()
        .position(|r| *r == regime)
        .map_or(RGBColor(0, 0, 0), |i| REGIME_COLORS[i])
}

/// The colours of [`REGIMES`], in their order.
const REGIME_COLORS: [RGBColor; 4] = [BLUE, GREEN, ORANGE, PURPLE];

const REGIMES: [&str; 4] = crate::pipeline::labels::REGIME_VALUES;

impl Figure for Bifurcation<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        let sw = self.sweep;
        let m = Metrics::of(root);
        let (s_lo, s_hi) = sw
            .speeds
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |a, s| {
                (a.0.min(s.speed_hz), a.1.max(s.speed_hz))
            });
        let clearance = 1e3 * sw.clearance_m;
        let r_max = sw.points.iter().map(|p| 1e3 * p.radius_m).fold(
            if clearance.is_finite() {
                clearance
            } else {
                0.0
            },
            f64::max,
        );
        let failed = sw.speeds.iter().filter(|s| s.failure.is_some()).count();
        let area = titled(
            root,
            &m,
            &format!("Bifurcation diagram — {}", sw.description()),
            &format!(
                "disk-centre radius once per revolution, last revolutions of each speed's steady state; {failed} failed speed(s)"
            ),
        )?;
        let mut chart = xy_chart(
            &area,
            &m,
            Axes {
                x: padded(s_lo, s_hi, 0.03),
                y: 0.0..1.12 * r_max.max(1e-6),
                x_desc: "Spin speed (Hz)",
                y_desc: "Disk radius once per revolution (mm)",
            },
        )?;
        let regime_of = |speed: f64| {
            sw.speeds
                .iter()
                .find(|s| s.speed_hz == speed)
                .and_then(|s| s.regime.clone())
                .unwrap_or_default()
        };
        for regime in REGIMES {
            let color = regime_color(regime);
            let dots: Vec<Circle<(f64, f64), i32>> = sw
                .points
                .iter()
                .filter(|p| regime_of(p.speed_hz) == regime)
                .map(|p| Circle::new((p.speed_hz, 1e3 * p.radius_m), 3, color.filled()))
                .collect();
            if dots.is_empty() {
                continue;
            }
            chart
                .draw_series(dots)?
                .label(regime)
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
        }
        if clearance.is_finite() {
            chart
                .draw_series(DashedLineSeries::new(
                    [(s_lo, clearance), (s_hi, clearance)],
                    8,
                    5,
                    RED.stroke_width(2),
                ))?
                .label(format!("radial clearance {clearance:.1} mm"))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
        }
        if failed > 0 {
            let y = if clearance.is_finite() {
                clearance
            } else {
                r_max
            };
            chart
                .draw_series(
                    sw.speeds
                        .iter()
                        .filter(|s| s.failure.is_some())
                        .map(|s| Cross::new((s.speed_hz, y), 6, BLACK.stroke_width(2))),
                )?
                .label("failed (casing breach or divergence)")
                .legend(|(x, y)| Cross::new((x + 10, y), 5, BLACK.stroke_width(2)));
        }
        legend_at(&mut chart, &m, SeriesLabelPosition::UpperLeft)
    }
}
