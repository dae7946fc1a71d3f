//! One speed of a sweep: simulated afresh or from the end of the speed
//! before, under the panic guard, reduced to its summary, its last
//! Poincaré points and its steady-state spectra.

use crate::pipeline::panic_guard::catch_panic;
use crate::pipeline::{RunSummary, spectrum_up_to};
use crate::solve::rub::periodicity::poincare_points;
use crate::solve::rub::{RubRun, RubScenario, RunEnd, simulate, simulate_from};
use std::time::Instant;

/// Once-per-revolution points kept per speed (the paper's figure 8 shows
/// the last 30 revolutions).
pub const POINTS_PER_SPEED: usize = 30;

/// The steady-state amplitude spectra of one speed (the Hann spectrum the
/// peaks are read from).
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedSpectra {
    /// Bin frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// Disk y amplitude per bin, m.
    pub rotor_amp_m: Vec<f64>,
    /// Casing probe y amplitude per bin, m.
    pub casing_amp_m: Vec<f64>,
}

/// What a speed that succeeded produced.
#[derive(Debug, Clone)]
pub struct SpeedData {
    /// Ground truth and peaks of the steady-state window.
    pub summary: RunSummary,
    /// The last [`POINTS_PER_SPEED`] once-per-revolution disk positions
    /// (x, y), m, oldest first.
    pub poincare_m: Vec<[f64; 2]>,
    /// The steady-state spectra.
    pub spectra: SpeedSpectra,
}

impl SpeedData {
    /// Smallest and largest distance of the Poincaré points from the
    /// bearing axis, m ((∞, 0) without points).
    pub fn poincare_radius_range_m(&self) -> (f64, f64) {
        self.poincare_m
            .iter()
            .map(|p| p[0].hypot(p[1]))
            .fold((f64::INFINITY, 0.0), |(lo, hi), r| (lo.min(r), hi.max(r)))
    }
}

/// The result of one speed.
#[derive(Debug, Clone)]
pub struct SpeedResult {
    /// Spin speed, Hz.
    pub speed_hz: f64,
    /// The speed's data, or why it failed (casing breach, divergence, a
    /// solver panic).
    pub outcome: Result<SpeedData, String>,
    /// Started from the end of the speed before (a continuation sweep).
    pub continued: bool,
    /// Wall time of the speed, s.
    pub wall_s: f64,
}

impl SpeedResult {
    /// The data of a speed that succeeded.
    pub fn data(&self) -> Option<&SpeedData> {
        self.outcome.as_ref().ok()
    }

    /// The run summary of a speed that succeeded.
    pub fn summary(&self) -> Option<&RunSummary> {
        self.data().map(|d| &d.summary)
    }
}

/// Runs `sc`, afresh or continuing from `from`; spectra are kept up to
/// `spectra_max_hz`. Returns the result and, when the run succeeded, its
/// end state.
pub(super) fn run_speed(
    sc: &RubScenario,
    spectra_max_hz: f64,
    from: Option<&RunEnd>,
) -> (SpeedResult, Option<RunEnd>) {
    let start = Instant::now();
    let result = catch_panic("solver", || match from {
        None => simulate(sc),
        Some(end) => simulate_from(sc, end),
    })
    .and_then(|r| r.map_err(|e| e.to_string()));
    let end = result.as_ref().ok().map(|run| run.end.clone());
    let result = SpeedResult {
        speed_hz: sc.speed_hz,
        outcome: result.map(|run| speed_data(sc, &run, spectra_max_hz)),
        continued: from.is_some(),
        wall_s: start.elapsed().as_secs_f64(),
    };
    (result, end)
}

/// Summary, last Poincaré points and spectra of the run of `sc`.
fn speed_data(sc: &RubScenario, run: &RubRun, spectra_max_hz: f64) -> SpeedData {
    let dt_s = sc.integration.dt_s;
    let points = poincare_points(&run.history, run.window_start, sc.speed_hz);
    let keep = points.len().saturating_sub(POINTS_PER_SPEED);
    let (h, w, fs_hz) = (&run.history, run.window_start, 1.0 / dt_s);
    let (freq_hz, rotor_amp_m) = spectrum_up_to(&h.disk_y_m[w..], fs_hz, spectra_max_hz);
    let (_, casing_amp_m) = spectrum_up_to(&h.casing_y_m[w..], fs_hz, spectra_max_hz);
    SpeedData {
        summary: RunSummary::of(run, dt_s),
        poincare_m: points[keep..].to_vec(),
        spectra: SpeedSpectra {
            freq_hz,
            rotor_amp_m,
            casing_amp_m,
        },
    }
}
