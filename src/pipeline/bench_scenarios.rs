//! The two scenarios `rubgen bench` times: one rigid ring and one flexible
//! casing, both at 70 Hz in a rubbing state, integrating a fixed duration.
//!
//! Both use the default rotor, concentric, 0.25 kg·m, a start from the
//! linear steady state, and a fixed simulated duration (the steady-state
//! stop is disabled, so both runs integrate exactly the duration asked):
//!
//! * rigid ring: k = 1e8 N/m, r0 = 10 mm, μ = 0.02. With the paper's
//!   k = 1e7 N/m every 70 Hz start jumps to the contact-stiffened branch
//!   and breaches (its constrained mode sits above 70 Hz); at 1e8 N/m the
//!   run stays in continuous synchronous rub at ≈ 11 mm.
//! * flexible casing: the default 10 × 64 shell, k_c = 1e7 N/m per node,
//!   μ = 0.02 (μ = 0.1 whips into a breach at 70 Hz): continuous
//!   rub-dominated contact.

use crate::contact::{ClearanceGeometry, Friction, RigidRing};
use crate::model::casing::CasingParams;
use crate::model::rotor::Rotor;
use crate::solve::rub::{FlexibleCasing, Integration, RubScenario, Start, Stator, defaults};

/// Benchmark speed, Hz.
pub const BENCH_SPEED_HZ: f64 = 70.0;
/// Friction coefficient of both bench scenarios.
pub const BENCH_FRICTION: f64 = 0.02;
/// Rigid-ring support stiffness of the bench scenario, N/m.
pub const BENCH_RING_STIFFNESS_N_PER_M: f64 = 1e8;

/// The rigid-ring bench scenario: `duration_s` simulated with step `dt_s`.
pub fn rigid_ring(duration_s: f64, dt_s: f64) -> RubScenario {
    let ring = Stator::RigidRing(RigidRing {
        stiffness_n_per_m: BENCH_RING_STIFFNESS_N_PER_M,
        clearance_m: defaults::CLEARANCE_M,
        friction: Friction::coulomb(BENCH_FRICTION),
        geometry: ClearanceGeometry::concentric(),
    });
    scenario(ring, duration_s, dt_s)
}

/// The flexible-casing bench scenario on the casing `params`.
pub fn flexible(params: &CasingParams, duration_s: f64, dt_s: f64) -> RubScenario {
    let casing = Stator::FlexibleCasing(FlexibleCasing::with_defaults(
        params.clone(),
        BENCH_FRICTION,
        ClearanceGeometry::concentric(),
    ));
    scenario(casing, duration_s, dt_s)
}

fn scenario(stator: Stator, duration_s: f64, dt_s: f64) -> RubScenario {
    RubScenario::builder(Rotor::paper_default(), stator, BENCH_SPEED_HZ)
        .integration(Integration {
            dt_s,
            min_settle_s: duration_s,
            max_duration_s: duration_s,
            start: Start::LinearSteadyState,
            ..Integration::default()
        })
        .build()
}
