//! What every stator's time loop does with a finished step: check it,
//! record it, watch for steady state, and finally analyse the window.

use super::continuation::RunEnd;
use super::error::RubError;
use super::ground_truth::ground_truth;
use super::history::{History, Sample};
use super::regime::{RegimeSet, WindowTally};
use super::run::{RubRun, RunClock, RunStats};
use super::scenario::RubScenario;

/// Samples reserved up front, at most (26 s at the default step): the
/// columns are written once per step, and growing them by doubling cost the
/// rigid ring 4 % of its stepping instructions in copies. Longer runs grow
/// beyond it as usual; the part of the reservation a run that stops at
/// steady state leaves unused is address space, not memory (pages are
/// committed when first written).
const RESERVED_SAMPLES: usize = 1 << 18;

/// History, diagnostics and the run clock of one simulation.
pub(crate) struct Recorder {
    pub(crate) history: History,
    pub(crate) stats: RunStats,
    clock: RunClock,
    breach_penetration_m: f64,
    /// What the run is wanted for, and the window's contacts so far.
    wanted: RegimeSet,
    tally: WindowTally,
    dt_s: f64,
}

impl Recorder {
    /// Start recording with the initial sample.
    pub(crate) fn new(scenario: &RubScenario, initial: &Sample) -> Self {
        let i = &scenario.integration;
        let steps = (i.max_duration_s / i.dt_s).ceil() as usize;
        let mut history = History::with_capacity(steps.min(RESERVED_SAMPLES) + 1);
        history.push(initial);
        Recorder {
            history,
            stats: RunStats::default(),
            clock: RunClock::new(scenario),
            breach_penetration_m: scenario.breach_penetration_m,
            wanted: i.give_up_unless,
            tally: WindowTally::default(),
            dt_s: i.dt_s,
        }
    }

    /// Check and record the sample at the end of a step; `Ok(true)` when the
    /// analysis window is complete. A non-finite state or a penetration
    /// beyond the breach bound stops the run with its typed error.
    pub(crate) fn accept(&mut self, s: &Sample) -> Result<bool, RubError> {
        self.stats.steps += 1;
        if !s.disk.iter().all(|v| v.is_finite()) {
            return Err(RubError::NonFinite { time_s: s.time_s });
        }
        // √(x² + y²), not hypot: no overflow is possible at these scales,
        // and this runs every step.
        let radius = (s.disk[0] * s.disk[0] + s.disk[1] * s.disk[1]).sqrt();
        if s.penetration_m > self.breach_penetration_m {
            return Err(RubError::CasingBreach {
                time_s: s.time_s,
                penetration_m: s.penetration_m,
                bound_m: self.breach_penetration_m,
                whirl_radius_m: radius,
            });
        }
        self.history.push(s);
        let index = self.history.len() - 1;
        let done = self.clock.tick(index, s.time_s, radius);
        if self.wanted != RegimeSet::ALL
            && let Some((start, start_s, end_s)) = self.clock.window()
            && index >= start
        {
            self.tally.push(s.nodes_in_contact > 0);
            let max_samples = ((end_s - start_s) / self.dt_s).ceil() + 2.0;
            if !done && self.tally.rules_out(self.wanted, max_samples) {
                return Err(RubError::NotWanted { time_s: s.time_s });
            }
        }
        Ok(done)
    }

    /// Close the run: window, steady-state flag and ground truth.
    pub(crate) fn finish(
        mut self,
        scenario: &RubScenario,
        unbalance_force_n: f64,
        end: RunEnd,
    ) -> RubRun {
        self.stats.simulated_s = self.stats.steps as f64 * scenario.integration.dt_s;
        let (window_start, steady_state_reached) = self.clock.finish(self.history.len());
        let truth = ground_truth(
            &self.history,
            window_start,
            scenario.speed_hz,
            unbalance_force_n,
        );
        RubRun {
            history: self.history,
            window_start,
            steady_state_reached,
            truth,
            stats: self.stats,
            end,
            frame_load_response: None,
        }
    }
}
