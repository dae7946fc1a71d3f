//! The speed sweep of `rubgen sweep`: the bifurcation data of the paper's
//! figure 8 — for each speed of a range, the once-per-revolution (Poincaré)
//! disk positions over the last revolutions of the steady-state window,
//! plus the run's ground truth, its largest rotor and casing peaks and its
//! steady-state spectra. The files it is written to are described in
//! [`files`], beside the driver, with the column names its writer and
//! the plots' reader share.
//!
//! * [`grid`]: the speeds of a range;
//! * [`speed_run`]: one speed, reduced to a [`SpeedResult`];
//! * [`continuation`]: the speeds one after another along one branch.
//!
//! Speeds run in parallel (rayon) and are collected in speed order, so the
//! data do not depend on the thread count (only the wall times do). A speed
//! that fails (casing breach, divergence, even a solver panic, see
//! [`crate::pipeline::panic_guard`]) is recorded with its reason and the
//! sweep goes on.
//!
//! With a [`Continuation`] (`up` or `down`) the speeds run one after
//! another, rising from the lowest (or falling from the highest), each
//! continuing from the state in which the one before ended: a stepped
//! run-up or run-down that follows one solution branch, where every speed
//! of a parallel sweep starts afresh. A run-up and a run-down together show
//! the hysteresis of the rub response. After a failed speed the next one
//! starts afresh; [`SpeedResult::continued`] says which did not.

pub mod continuation;
mod error;
pub mod files;
pub mod grid;
pub mod speed_run;

pub use continuation::Continuation;
pub use error::SweepError;
pub use files::{
    SPECTRA_PART, SUMMARY_PART, SWEEP_FOOTER_KEY, SweepFiles, sweep_companion, sweep_points_path,
};
pub use grid::{MAX_SPEEDS, speed_grid};
pub use speed_run::{POINTS_PER_SPEED, SpeedData, SpeedResult, SpeedSpectra};

use crate::solve::rub::RubScenario;
use rayon::prelude::*;
use speed_run::run_speed;
use std::time::Instant;

/// The spectra cover 0 Hz to this many times the highest speed (casing
/// responses carry 2X-4X and combination tones).
pub const SPECTRA_MAX_ORDER: f64 = 6.0;

/// A sweep's speed range and how its speeds follow each other.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepSpec {
    /// First speed, Hz.
    pub from_hz: f64,
    /// Last speed, Hz (included when on the grid).
    pub to_hz: f64,
    /// Speed step, Hz.
    pub step_hz: f64,
    /// Run the speeds one after another in this direction, each from the
    /// end of the one before; `None`: every speed afresh, in parallel.
    pub continuation: Option<Continuation>,
}

impl SweepSpec {
    /// The speeds of the range, Hz ([`speed_grid`]).
    pub fn speeds_hz(&self) -> Result<Vec<f64>, SweepError> {
        speed_grid(self.from_hz, self.to_hz, self.step_hz)
    }

    /// The sweep's parameters as JSON (the files' `rubgen.sweep` footer and
    /// the report): the range, the number of speeds, the continuation and
    /// the `scenario` parameters.
    pub fn parameters_json(&self, speeds: usize, scenario: serde_json::Value) -> serde_json::Value {
        serde_json::json!({
            "from_hz": self.from_hz,
            "to_hz": self.to_hz,
            "step_hz": self.step_hz,
            "speeds": speeds,
            "continuation": self.continuation.map(Continuation::as_str),
            "scenario": scenario,
        })
    }
}

/// Every speed of a sweep, in speed order, and the sweep's wall time.
#[derive(Debug, Clone)]
pub struct SweepRun {
    /// One result per speed, in rising speed order, failed speeds included.
    pub speeds: Vec<SpeedResult>,
    /// Wall time of the whole sweep, s.
    pub wall_s: f64,
}

impl SweepRun {
    /// Number of speeds that failed.
    pub fn failed(&self) -> usize {
        self.speeds.iter().filter(|r| r.outcome.is_err()).count()
    }
}

/// Runs `scenarios` (one per speed, in rising speed order) with
/// `continuation` (see [`SweepSpec::continuation`]) on `threads` worker
/// threads (0: one per core; a continuation runs on the calling thread);
/// `progress(1)` is called as each speed finishes.
pub fn run_sweep(
    scenarios: &[RubScenario],
    continuation: Option<Continuation>,
    threads: usize,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<SweepRun, SweepError> {
    let spectra_max_hz =
        SPECTRA_MAX_ORDER * scenarios.iter().map(|s| s.speed_hz).fold(0.0, f64::max);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let start = Instant::now();
    let speeds = match continuation {
        Some(direction) => {
            continuation::run_continuation(scenarios, direction, spectra_max_hz, progress)
        }
        None => pool.install(|| {
            scenarios
                .par_iter()
                .map(|sc| {
                    let (r, _) = run_speed(sc, spectra_max_hz, None);
                    progress(1);
                    r
                })
                .collect()
        }),
    };
    Ok(SweepRun {
        speeds,
        wall_s: start.elapsed().as_secs_f64(),
    })
}
