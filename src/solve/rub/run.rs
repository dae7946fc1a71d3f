//! Running a scenario: the start, the stator's time loop, and the clock
//! that decides when the analysis window begins and ends.
//!
//! Time integration: the linear parts are propagated exactly in their
//! complex modal coordinates ([`crate::solve::propagator`]); the contact
//! forces vary linearly over each step and are solved *at the end of the
//! step* from the end-of-step state by Newton's method, so the contact force
//! never lags the state (a force lagged by one step acts as negative damping
//! of order k·dt and diverges at k = 1e7 N/m, dt = 1e-4 s). The only
//! time-step error left comes from the force's variation within a step and
//! from contact onsets falling between steps; the test suite checks it by
//! halving the step (V8).

use super::casing_plant::CasingPlant;
use super::continuation::{self, RunEnd};
use super::error::RubError;
use super::flexible::{self, FlexibleRun};
use super::frame_load_response::{CasingProbe, FrameLoadResponse, frame_load_response};
use super::ground_truth::GroundTruth;
use super::history::History;
use super::rigid_ring_step;
use super::rotor_plant::RotorPlant;
use super::scenario::{AUTO_START_GAP_FRACTION, RubScenario, Start, Stator};
use super::steady::SteadyDetector;
use super::unbalance_ramp::{AUTO_START_RAMP_S, UnbalanceRamp};
use crate::model::casing::reduced_casing;

/// Diagnostics of the integration.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct RunStats {
    /// Steps taken.
    pub steps: usize,
    /// Steps whose contact Newton solve did not converge.
    pub unconverged_steps: usize,
    /// Most Newton iterations in one step.
    pub max_newton_iterations: usize,
    /// Newton iterations over the run (flexible casing; the rigid ring's
    /// two-unknown solve is not counted).
    pub newton_iterations: usize,
    /// Contact Jacobian factorisations over the run (flexible casing).
    pub jacobian_factorisations: usize,
    /// Active-set solves in which the low-rank Jacobian did not contract and
    /// the exact Jacobian was used (flexible casing).
    pub exact_jacobian_fallbacks: usize,
    /// Steps solved again with a wider contact search margin because the
    /// verified displacement bound exceeded the first one (flexible casing).
    pub search_widenings: usize,
    /// Candidate ring nodes over the run, summed over steps (flexible casing).
    pub contact_candidates: usize,
    /// Simulated time, s.
    pub simulated_s: f64,
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct RubRun {
    /// Every step's signals.
    pub history: History,
    /// First sample of the analysis window.
    pub window_start: usize,
    /// True when the steady-state detector fired (else the window is the
    /// end of the maximum duration).
    pub steady_state_reached: bool,
    /// Ground truth over the analysis window.
    pub truth: GroundTruth,
    /// Integration diagnostics.
    pub stats: RunStats,
    /// The state at the end, for a run at another speed to continue from
    /// ([`simulate_from`]).
    pub end: RunEnd,
    /// The machine's response to the scenario's frame load
    /// ([`RubScenario::frame_load`]), by superposition; `None` without one.
    /// The history and the ground truth leave it out (they describe the
    /// rub); the sensors see it ([`Self::sensed_history`]).
    pub frame_load_response: Option<FrameLoadResponse>,
}

impl RubRun {
    /// The history as the machine's sensors see it: with the response to
    /// the frame load added, when there is one.
    pub fn sensed_history(&self) -> std::borrow::Cow<'_, History> {
        match &self.frame_load_response {
            Some(r) => std::borrow::Cow::Owned(r.added_to(&self.history)),
            None => std::borrow::Cow::Borrowed(&self.history),
        }
    }
}

/// Run a scenario to steady state and analyse its window.
///
/// The dense linear algebra is switched to sequential execution
/// ([`crate::solve::sequential_linear_algebra`]): results must not depend on
/// the thread count, and scenarios are parallelised across, not within.
pub fn simulate(scenario: &RubScenario) -> Result<RubRun, RubError> {
    run(scenario, None)
}

/// [`simulate`], continuing from the end of an earlier run (see
/// [`RunEnd`]) instead of the scenario's start: a step of a speed sweep that
/// follows one branch. The scenario's unbalance phase is replaced by the
/// angle at which the earlier run's unbalance stood, so that the unbalance
/// force turns on without a jump; the rotor, the stator kind and the casing
/// must be those of the earlier run (anything else is refused with
/// [`RubError::InvalidParameter`]).
pub fn simulate_from(scenario: &RubScenario, from: &RunEnd) -> Result<RubRun, RubError> {
    from.check_fits(scenario)?;
    let mut continued = scenario.clone();
    continued.unbalance_phase_rad = from.unbalance_angle_rad;
    run(&continued, Some(from))
}

fn run(scenario: &RubScenario, from: Option<&RunEnd>) -> Result<RubRun, RubError> {
    crate::solve::sequential_linear_algebra();
    scenario.validate()?;
    let disk_radius_m = scenario.disk_radius_m();
    let plant = RotorPlant::of(scenario)?;
    let (initial, ramp) = match from {
        None => initial_state(scenario, &plant),
        Some(end) => (
            plant.deviation_of(&end.rotor_state).ok_or_else(|| {
                continuation::mismatch("rotor_state", "a state of the same rotor")
            })?,
            None,
        ),
    };
    let plant = plant.with_ramp(ramp);
    let scenario = &settling_past(scenario, ramp);
    let load = scenario.frame_load.as_ref();
    match &scenario.stator {
        Stator::RigidRing(ring) => {
            let mut run = rigid_ring_step::run(scenario, &plant, ring, disk_radius_m, initial)?;
            run.frame_load_response = load
                .map(|l| frame_load_response(run.history.len(), run.window_start, &plant, None, l));
            Ok(run)
        }
        Stator::FlexibleCasing(c) => {
            let reduced = reduced_casing(&c.params)?;
            let mut casing = CasingPlant::new(
                &reduced,
                c.solver_cutoff_hz,
                c.geometry.centre_m(),
                scenario.integration.dt_s,
            )?;
            if let Some(s) = plant.frame_acceleration_sensitivity() {
                casing.mount_on_frame(s);
            }
            let stator_start = match from.map(|e| &e.stator) {
                Some(continuation::StatorEnd::FlexibleCasing {
                    casing: state,
                    contacts,
                    ..
                }) => {
                    if state.0.len() != casing.kept_modes {
                        return Err(continuation::mismatch(
                            "casing",
                            "a state of the same casing",
                        ));
                    }
                    Some((state.clone(), contacts.clone()))
                }
                _ => None,
            };
            let mut run = flexible::run(FlexibleRun {
                scenario,
                rotor: &plant,
                casing: &casing,
                stator: c,
                disk_radius_m,
                initial,
                stator_start,
            })?;
            run.frame_load_response = load.map(|l| {
                let probe = CasingProbe {
                    casing: &casing,
                    node: c.probe_node,
                };
                frame_load_response(run.history.len(), run.window_start, &plant, Some(probe), l)
            });
            Ok(run)
        }
    }
}

/// The initial modal state of the rotor for the scenario's start, and the
/// unbalance ramp that goes with it ([`Start::Auto`] when the linear orbit
/// does not fit: the rotor starts on the exact steady orbit of the scaled
/// unbalance, which then grows to the full value).
fn initial_state(
    scenario: &RubScenario,
    plant: &RotorPlant,
) -> (crate::solve::propagator::ModalState, Option<UnbalanceRamp>) {
    match scenario.integration.start {
        Start::Rest => (plant.scaled_linear_steady_state(0.0), None),
        Start::LinearSteadyState => (plant.scaled_linear_steady_state(1.0), None),
        Start::Auto => {
            let max_radius = plant.linear_orbit_radius_m(64);
            let allowed = AUTO_START_GAP_FRACTION * scenario.min_gap_m().max(0.0);
            if max_radius <= allowed {
                return (plant.scaled_linear_steady_state(1.0), None);
            }
            let scale = allowed / max_radius;
            let ramp = UnbalanceRamp {
                start_scale: scale,
                duration_s: AUTO_START_RAMP_S,
            };
            (plant.scaled_linear_steady_state(scale), Some(ramp))
        }
    }
}

/// The scenario, settling at least until the unbalance `ramp` has ended
/// (so that the analysis window never sees a growing unbalance).
fn settling_past(
    scenario: &RubScenario,
    ramp: Option<UnbalanceRamp>,
) -> std::borrow::Cow<'_, RubScenario> {
    match ramp {
        Some(r) if scenario.integration.min_settle_s < r.duration_s => {
            let mut s = scenario.clone();
            s.integration.min_settle_s = r.duration_s;
            std::borrow::Cow::Owned(s)
        }
        _ => std::borrow::Cow::Borrowed(scenario),
    }
}

/// Bookkeeping shared by the stators' loops: revolution sampling, steady
/// state, window end.
pub(crate) struct RunClock {
    speed_hz: f64,
    next_revolution: u64,
    detector: SteadyDetector,
    min_settle_s: f64,
    max_duration_s: f64,
    analysis_revolutions: usize,
    window: Option<(usize, f64)>,
    /// Time of the window's first sample, s (once it has begun).
    window_start_s: f64,
    steady: bool,
}

impl RunClock {
    pub(crate) fn new(s: &RubScenario) -> Self {
        RunClock {
            speed_hz: s.speed_hz,
            next_revolution: 1,
            detector: SteadyDetector::new(s.integration.steady),
            min_settle_s: s.integration.min_settle_s,
            max_duration_s: s.integration.max_duration_s,
            analysis_revolutions: s.integration.analysis_revolutions,
            window: None,
            window_start_s: f64::NAN,
            steady: false,
        }
    }

    /// Window length, s.
    fn window_s(&self) -> f64 {
        self.analysis_revolutions as f64 / self.speed_hz
    }

    /// Record sample `index` at time `t_s` with whirl radius `radius_m`;
    /// returns true when the run is complete.
    pub(crate) fn tick(&mut self, index: usize, t_s: f64, radius_m: f64) -> bool {
        if self.window.is_none() {
            if t_s * self.speed_hz >= self.next_revolution as f64 {
                self.next_revolution += 1;
                let steady = self.detector.push(radius_m);
                if steady && t_s >= self.min_settle_s {
                    self.steady = true;
                    self.window = Some((index, t_s + self.window_s()));
                    self.window_start_s = t_s;
                }
            }
            if self.window.is_none() && t_s >= self.max_duration_s - self.window_s() {
                self.window = Some((index, self.max_duration_s));
                self.window_start_s = t_s;
            }
        }
        matches!(self.window, Some((_, end)) if t_s >= end - 1e-12)
    }

    /// The analysis window once it has begun: (first sample index, its
    /// time, the window's end time), s.
    pub(crate) fn window(&self) -> Option<(usize, f64, f64)> {
        self.window
            .map(|(start, end_s)| (start, self.window_start_s, end_s))
    }

    pub(crate) fn finish(&self, len: usize) -> (usize, bool) {
        (
            self.window.map_or(0, |w| w.0).min(len.saturating_sub(1)),
            self.steady,
        )
    }
}
