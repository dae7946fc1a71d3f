//! The coupled rub-impact simulation: rotor + stator (rigid ring, or the
//! flexible casing) + unbalance + contact, integrated to steady state.
//!
//! Time integration: the linear parts are propagated exactly in their
//! complex modal coordinates ([`crate::solve::propagator`]); the contact
//! forces vary linearly over each step and are solved *at the end of the
//! step* from the end-of-step state by Newton's method, so the contact force
//! never lags the state (a force lagged by one step acts as negative damping
//! of order k·dt and diverges at k = 1e7 N/m, dt = 1e-4 s: DESIGN.md
//! section 2a). The only time-step error left comes from the force's
//! variation within a step and from contact onsets falling between steps;
//! the test suite checks it by halving the step (V8).

mod casing_plant;
mod continuation;
pub mod defaults;
mod error;
mod flexible;
mod ground_truth;
mod history;
mod low_rank_jacobian;
mod newton;
pub mod periodicity;
mod recorder;
pub mod regime;
mod rigid_ring_step;
mod rotor_plant;
mod steady;

pub use continuation::RunEnd;
pub use error::RubError;
pub use ground_truth::{GroundTruth, WHIRL_DIRECTION_SHARE, WhirlDirection, ground_truth};
pub use history::{History, Sample};
pub use periodicity::Periodicity;
pub use regime::Regime;
pub use rotor_plant::RotorPlant;
pub use steady::{SteadyDetector, SteadySettings};

pub use casing_plant::CasingPlant;

use crate::contact::{ClearanceGeometry, Friction, RigidRing};
use crate::model::casing::{CasingParams, reduced_casing};
use crate::model::rotor::Rotor;
use error::check;

/// Default time step, s: 100 steps per revolution at 100 Hz and ≈ 120 steps
/// per period of the ≈ 80 Hz contact-constrained mode. V8 (halving the step)
/// is checked at this value.
pub const DEFAULT_DT_S: f64 = 1e-4;
/// Longest simulated duration accepted, s.
pub const MAX_DURATION_S: f64 = 600.0;

/// What the disk rubs against.
#[derive(Debug, Clone, PartialEq)]
pub enum Stator {
    /// The massless rigid ring on an elastic support (paper eqs. 9–10).
    RigidRing(RigidRing),
    /// The flexible cylindrical-shell casing with the paper's multi-node law.
    FlexibleCasing(FlexibleCasing),
}

/// The flexible casing as a rub partner.
#[derive(Debug, Clone, PartialEq)]
pub struct FlexibleCasing {
    /// Casing geometry, mesh, boundary conditions, damping, cut-off.
    pub params: CasingParams,
    /// Contact stiffness per ring node k_c, N/m (paper: the multi-node law's k_casing).
    pub contact_stiffness_n_per_m: f64,
    /// Friction law.
    pub friction: Friction,
    /// Position of the casing centre.
    pub geometry: ClearanceGeometry,
    /// Ring node recorded as the "stator node" signal.
    pub probe_node: usize,
    /// Casing modes kept as dynamic states below this frequency, Hz (the
    /// rest enter through the residual flexibility).
    pub solver_cutoff_hz: f64,
}

impl FlexibleCasing {
    /// The casing `params` with the default contact stiffness
    /// ([`defaults::CONTACT_STIFFNESS_N_PER_M`]), Coulomb friction `mu`,
    /// the clearance `geometry`, the default probe node (a quarter of the
    /// ring from node 0), and the casing's own solver cut-off.
    pub fn with_defaults(params: CasingParams, mu: f64, geometry: ClearanceGeometry) -> Self {
        FlexibleCasing {
            solver_cutoff_hz: params.cutoff_hz,
            probe_node: (params.circumferential_elements as f64
                * defaults::PROBE_NODE_FRACTION_OF_RING)
                .round() as usize,
            params,
            contact_stiffness_n_per_m: defaults::CONTACT_STIFFNESS_N_PER_M,
            friction: Friction::coulomb(mu),
            geometry,
        }
    }
}

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// From rest (zero displacement and velocity).
    Rest,
    /// From the linear (contact-free) unbalance steady state.
    LinearSteadyState,
    /// From the linear steady state, scaled down where needed so that its
    /// orbit stays within [`AUTO_START_GAP_FRACTION`] of the smallest gap:
    /// no transient to wait for when the run does not rub, and a gentle
    /// approach (the orbit grows into the casing at the rate of the free
    /// transient) instead of the impact of a start from rest at full speed,
    /// or a start already deep inside the casing.
    Auto,
}

/// Share of the smallest gap the scaled linear orbit of [`Start::Auto`] may reach.
pub const AUTO_START_GAP_FRACTION: f64 = 0.9;

/// Time-integration settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integration {
    /// Fixed step, s.
    pub dt_s: f64,
    /// Initial condition.
    pub start: Start,
    /// Minimum simulated time before steady state may be declared, s.
    pub min_settle_s: f64,
    /// Maximum simulated time, s (the analysis window ends here at the latest).
    pub max_duration_s: f64,
    /// Length of the analysis window, revolutions (the paper shows 30).
    pub analysis_revolutions: usize,
    /// Steady-state detector.
    pub steady: SteadySettings,
}

impl Default for Integration {
    /// dt = 1e-4 s, start with [`Start::Auto`] (a contact-free run starts on
    /// its exact steady state, so it is exactly periodic from the first
    /// revolution and labelled so; a rubbing run approaches the casing
    /// gently; above the first critical speed a rubbing branch can coexist
    /// with the contact-free one, and `Start::Rest` reaches it more often —
    /// see docs/calibration.md), settle at least 1 s (about three decay
    /// times of the paper rotor's ≈1 %-damped first mode), at most 20 s,
    /// then a 30-revolution window.
    fn default() -> Self {
        Integration {
            dt_s: DEFAULT_DT_S,
            start: Start::Auto,
            min_settle_s: 1.0,
            max_duration_s: 20.0,
            analysis_revolutions: 30,
            steady: SteadySettings::default(),
        }
    }
}

/// One rub scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct RubScenario {
    /// The rotor.
    pub rotor: Rotor,
    /// Node of the rubbing disk (its rim radius comes from the rotor's disk).
    pub disk_node: usize,
    /// Constant spin speed, Hz.
    pub speed_hz: f64,
    /// Unbalance at the disk, kg·m.
    pub unbalance_kgm: f64,
    /// Angular position of the unbalance at t = 0, rad.
    pub unbalance_phase_rad: f64,
    /// What the disk rubs against.
    pub stator: Stator,
    /// Integration settings.
    pub integration: Integration,
    /// Penetration beyond which the run stops as a casing breach, m
    /// (default: the radial clearance, i.e. a whirl radius of twice it).
    pub breach_penetration_m: f64,
}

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
}

impl RubScenario {
    /// Check every parameter; errors name the parameter and its range.
    pub fn validate(&self) -> Result<(), RubError> {
        self.rotor
            .validate("rotor")
            .map_err(crate::solve::SolveError::from)?;
        check("speed_hz", self.speed_hz, 1e-3, 1e4)?;
        check("unbalance_kgm", self.unbalance_kgm, 0.0, 1e3)?;
        check("unbalance_phase_rad", self.unbalance_phase_rad, -1e3, 1e3)?;
        let i = &self.integration;
        check("dt_s", i.dt_s, 1e-7, 1e-2)?;
        check("max_duration_s", i.max_duration_s, i.dt_s, MAX_DURATION_S)?;
        check("min_settle_s", i.min_settle_s, 0.0, i.max_duration_s)?;
        if self.disk(&self.rotor).is_none() {
            return Err(RubError::InvalidParameter {
                name: "disk_node".into(),
                value: self.disk_node.to_string(),
                allowed: "the node of one of the rotor's disks".into(),
            });
        }
        match &self.stator {
            Stator::RigidRing(ring) => {
                check("ring.stiffness_n_per_m", ring.stiffness_n_per_m, 0.0, 1e12)?;
                check("clearance_m", ring.clearance_m, 1e-6, 1.0)?;
                check_friction(&ring.friction)?;
                check(
                    "eccentricity_m",
                    ring.geometry.eccentricity_m,
                    0.0,
                    ring.clearance_m,
                )?;
            }
            Stator::FlexibleCasing(c) => {
                c.params.validate()?;
                let disk_radius_m = self.disk(&self.rotor).map_or(0.0, |d| d.radius_m);
                let clearance = c.params.inner_radius_m - disk_radius_m;
                if clearance <= 0.0 {
                    return Err(RubError::InvalidParameter {
                        name: "rotor.disks.radius_m".into(),
                        value: disk_radius_m.to_string(),
                        allowed: format!(
                            "a disk radius below the casing inner radius {} m",
                            c.params.inner_radius_m
                        ),
                    });
                }
                check(
                    "contact_stiffness_n_per_m",
                    c.contact_stiffness_n_per_m,
                    0.0,
                    1e12,
                )?;
                check_friction(&c.friction)?;
                check("eccentricity_m", c.geometry.eccentricity_m, 0.0, clearance)?;
                check(
                    "probe_node",
                    c.probe_node as f64,
                    0.0,
                    (c.params.circumferential_elements - 1) as f64,
                )?;
                check("solver_cutoff_hz", c.solver_cutoff_hz, 1.0, 1e6)?;
            }
        }
        check("breach_penetration_m", self.breach_penetration_m, 0.0, 10.0)
    }

    /// Radial clearance between the disk rim and the stator when
    /// concentric, m: the rigid ring's r0, or the casing's inner radius minus
    /// the disk radius.
    pub fn clearance_m(&self) -> f64 {
        match &self.stator {
            Stator::RigidRing(r) => r.clearance_m,
            Stator::FlexibleCasing(c) => {
                let disk_radius_m = self.disk(&self.rotor).map_or(0.0, |d| d.radius_m);
                c.params.inner_radius_m - disk_radius_m
            }
        }
    }

    /// Smallest radial gap between the disk rim and the stator at rest, m
    /// (clearance minus eccentricity).
    pub fn min_gap_m(&self) -> f64 {
        let eccentricity_m = match &self.stator {
            Stator::RigidRing(r) => r.geometry.eccentricity_m,
            Stator::FlexibleCasing(c) => c.geometry.eccentricity_m,
        };
        self.clearance_m() - eccentricity_m
    }

    fn disk<'a>(&self, rotor: &'a Rotor) -> Option<&'a crate::model::rotor::Disk> {
        rotor.disks.iter().find(|d| d.node == self.disk_node)
    }
}

/// Run a scenario to steady state and analyse its window.
///
/// The dense linear algebra (faer) is switched to sequential execution: its
/// default pool-wide parallelism changes results in the last bits with the
/// thread count (DESIGN.md section 6 forbids that), and scenarios are
/// parallelised across, not within (section 8).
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
    let continued = RubScenario {
        unbalance_phase_rad: from.unbalance_angle_rad,
        ..scenario.clone()
    };
    run(&continued, Some(from))
}

fn run(scenario: &RubScenario, from: Option<&RunEnd>) -> Result<RubRun, RubError> {
    faer::set_global_parallelism(faer::Par::Seq);
    scenario.validate()?;
    let disk_radius_m = scenario.disk(&scenario.rotor).map_or(0.0, |d| d.radius_m);
    let plant = RotorPlant::new(
        &scenario.rotor,
        scenario.disk_node,
        scenario.speed_hz,
        scenario.unbalance_kgm,
        scenario.unbalance_phase_rad,
        scenario.integration.dt_s,
    )?;
    let initial = match from {
        None => initial_state(scenario, &plant),
        Some(end) => plant
            .deviation_of(&end.rotor_state)
            .ok_or_else(|| continuation::mismatch("rotor_state", "a state of the same rotor"))?,
    };
    match &scenario.stator {
        Stator::RigidRing(ring) => {
            rigid_ring_step::run(scenario, &plant, ring, disk_radius_m, initial)
        }
        Stator::FlexibleCasing(c) => {
            let reduced = reduced_casing(&c.params)?;
            let casing = CasingPlant::new(
                &reduced,
                c.solver_cutoff_hz,
                c.geometry.centre_m(),
                scenario.integration.dt_s,
            )?;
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
            flexible::run(flexible::FlexibleRun {
                scenario,
                rotor: &plant,
                casing: &casing,
                stator: c,
                disk_radius_m,
                initial,
                stator_start,
            })
        }
    }
}

/// The initial modal state of the rotor for the scenario's start.
fn initial_state(
    scenario: &RubScenario,
    plant: &RotorPlant,
) -> crate::solve::propagator::ModalState {
    match scenario.integration.start {
        Start::Rest => plant.scaled_linear_steady_state(0.0),
        Start::LinearSteadyState => plant.scaled_linear_steady_state(1.0),
        Start::Auto => {
            let period = 1.0 / scenario.speed_hz;
            let max_radius = (0..64)
                .map(|k| {
                    let y = plant.linear_disk(k as f64 * period / 64.0);
                    y[0].hypot(y[1])
                })
                .fold(0.0, f64::max);
            let allowed = AUTO_START_GAP_FRACTION * scenario.min_gap_m().max(0.0);
            let scale = if max_radius > allowed {
                allowed / max_radius
            } else {
                1.0
            };
            plant.scaled_linear_steady_state(scale)
        }
    }
}

fn check_friction(f: &Friction) -> Result<(), RubError> {
    check("friction.coefficient", f.coefficient, 0.0, 10.0)?;
    check(
        "friction.regularisation_m_per_s",
        f.regularisation_m_per_s,
        0.0,
        10.0,
    )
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
                }
            }
            if self.window.is_none() && t_s >= self.max_duration_s - self.window_s() {
                self.window = Some((index, self.max_duration_s));
            }
        }
        matches!(self.window, Some((_, end)) if t_s >= end - 1e-12)
    }

    pub(crate) fn finish(&self, len: usize) -> (usize, bool) {
        (
            self.window.map_or(0, |w| w.0).min(len.saturating_sub(1)),
            self.steady,
        )
    }
}
