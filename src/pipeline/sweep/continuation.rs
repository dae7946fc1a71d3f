//! A continuation sweep: the speeds one after another, each from the state
//! in which the one before ended ([`simulate_from`]), a stepped run-up or
//! run-down that follows one solution branch.
//!
//! [`simulate_from`]: crate::solve::rub::simulate_from

use super::speed_run::{SpeedResult, run_speed};
use crate::solve::rub::{RubScenario, RunEnd};

/// The direction of a continuation sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Continuation {
    /// Rising speed, from the lowest.
    Up,
    /// Falling speed, from the highest.
    Down,
}

impl Continuation {
    /// `up` or `down` (the sweep's footer and the command line).
    pub fn as_str(self) -> &'static str {
        match self {
            Continuation::Up => "up",
            Continuation::Down => "down",
        }
    }
}

/// The speeds of `scenarios` (in rising speed order) one after another in
/// `direction`, each from the end of the one before (afresh after a
/// failure); the results in speed order. `progress(1)` after each speed.
pub(super) fn run_continuation(
    scenarios: &[RubScenario],
    direction: Continuation,
    spectra_max_hz: f64,
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<SpeedResult> {
    let order: Vec<&RubScenario> = match direction {
        Continuation::Up => scenarios.iter().collect(),
        Continuation::Down => scenarios.iter().rev().collect(),
    };
    let mut end: Option<RunEnd> = None;
    let mut results = Vec::with_capacity(scenarios.len());
    for sc in order {
        let (r, e) = run_speed(sc, spectra_max_hz, end.as_ref());
        end = e;
        results.push(r);
        progress(1);
    }
    if direction == Continuation::Down {
        results.reverse();
    }
    results
}
