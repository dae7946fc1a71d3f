//! Shared pieces of the paper-regime tables (V9–V11: `rub_paper_regimes.rs`,
//! `rub_eccentric_regimes.rs`): the default flexible-casing scenario, the
//! run summary, and reading spectral peaks.
#![allow(dead_code)]

use rubgen::contact::ClearanceGeometry;
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::pipeline::{RunSummary, SpectralPeak};
use rubgen::solve::rub::{
    FlexibleCasing, Integration, RubScenario, Start, Stator, defaults, simulate,
};

/// Largest amplitude among the peaks within 0.5 Hz of `freq_hz` (0 when
/// none is).
pub fn amplitude_near(peaks: &[SpectralPeak], freq_hz: f64) -> f64 {
    peaks
        .iter()
        .filter(|p| (p.freq_hz - freq_hz).abs() < 0.5)
        .map(|p| p.amp_m)
        .fold(0.0, f64::max)
}

/// True when `freq_hz` is within 0.5 Hz of a multiple k ≥ 1 of `speed_hz`.
pub fn is_synchronous(freq_hz: f64, speed_hz: f64) -> bool {
    let k = (freq_hz / speed_hz).round();
    k >= 1.0 && (freq_hz - k * speed_hz).abs() < 0.5
}

/// The largest peak that is not a multiple of `speed_hz` (within 0.5 Hz).
pub fn largest_asynchronous(peaks: &[SpectralPeak], speed_hz: f64) -> SpectralPeak {
    *peaks
        .iter()
        .filter(|p| !is_synchronous(p.freq_hz, speed_hz))
        .max_by(|a, b| a.amp_m.total_cmp(&b.amp_m))
        .expect("a non-synchronous peak")
}

/// The default flexible-casing scenario at `speed_hz` (default machine,
/// 10 x 64 shell, the rub defaults of `src/solve/rub/defaults.rs`) with the
/// clearance `geometry`, a 4 s bound and the breach bound at the 10 mm
/// clearance.
pub fn flexible(speed_hz: f64, geometry: ClearanceGeometry, start: Start) -> RubScenario {
    let casing = FlexibleCasing::with_defaults(
        CasingParams::default(),
        defaults::FRICTION_COEFFICIENT,
        geometry,
    );
    RubScenario::builder(
        Rotor::default_machine(),
        Stator::FlexibleCasing(casing),
        speed_hz,
    )
    .integration(Integration {
        max_duration_s: 4.0,
        start,
        ..Integration::default()
    })
    .clearance_m(defaults::CLEARANCE_M)
    .build()
}

/// Set the contact stiffness per node of a flexible-casing scenario.
pub fn set_contact_stiffness(scenario: &mut RubScenario, n_per_m: f64) {
    match &mut scenario.stator {
        Stator::FlexibleCasing(c) => c.contact_stiffness_n_per_m = n_per_m,
        Stator::RigidRing(_) => panic!("not a flexible-casing scenario"),
    }
}

/// Run `scenario` and summarise its steady-state window.
pub fn summary(scenario: &RubScenario) -> RunSummary {
    let run = simulate(scenario).unwrap();
    RunSummary::of(&run, scenario.integration.dt_s)
}
