//! The friction law's regularisation ε does not move the results.
//!
//! Coulomb friction uses sgn_ε(v) = v/√(v² + ε²) (`src/contact/friction.rs`)
//! with ε = 0.01 m/s. While the rim slides at ωR (56 m/s at 47 Hz on the
//! 0.19 m rim) it differs from sgn(v) by ε²/(2v²) ≈ 1.6e-8, so halving ε
//! should change the friction force, and through it the response, by about
//! 1e-8 relative. The check: the default rotor in continuous rub at 47 Hz
//! (rigid ring and flexible casing, the paper's weak full annular rub, from
//! the default start, from rest here) with ε = 0.01 and 0.005 m/s gives the same 1X
//! amplitude, rub-to-unbalance force ratio and contact fraction to 1e-6
//! relative. Friction is μ = 0.02 of the normal force, so the expected
//! change is about 1e-8 × 0.02 ≈ 2e-10 (measured 2026-12-21: 7e-13 to
//! 9e-12); 1e-6 leaves room for the steady-state detector stopping a step
//! apart, and sits far below V8's 5e-3 step criterion.

use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::solve::rub::{FlexibleCasing, Integration, RubScenario, Stator, defaults, simulate};

const TOLERANCE: f64 = 1e-6;
/// μ = 0.02: the bounded, steady full rub of the paper's rotor at 47 Hz (a
/// steady state compares to 1e-6; the defaults' μ = 0.1 on the default
/// machine gives an intermittent, quasi-periodic rub there, which does not).
const FRICTION: f64 = 0.02;

fn friction(eps: f64) -> Friction {
    Friction {
        coefficient: FRICTION,
        regularisation_m_per_s: eps,
    }
}

fn scenario(stator: Stator) -> RubScenario {
    RubScenario::builder(Rotor::paper_default(), stator, 47.0)
        .integration(Integration {
            max_duration_s: 4.0,
            ..Integration::default()
        })
        .build()
}

/// (sync 1X radius, force ratio, contact fraction) of a run.
fn outcome(sc: &RubScenario) -> [f64; 3] {
    let run = simulate(sc).unwrap();
    let t = &run.truth;
    assert!(
        t.contact_fraction > 0.9,
        "not in continuous rub: {}",
        t.contact_fraction
    );
    [
        t.async_component.sync_amp_m,
        t.rub_to_unbalance_force_ratio,
        t.contact_fraction,
    ]
}

fn compare(name: &str, stator: impl Fn(Friction) -> Stator) {
    let a = outcome(&scenario(stator(friction(0.01))));
    let b = outcome(&scenario(stator(friction(0.005))));
    for (q, (x, y)) in ["1X radius", "force ratio", "contact fraction"]
        .iter()
        .zip(a.iter().zip(&b))
    {
        let rel = (x - y).abs() / x.abs();
        eprintln!("{name} {q}: ε 0.01 → {x:.9e}, ε 0.005 → {y:.9e} ({rel:.1e})");
        assert!(rel <= TOLERANCE, "{name}: {q} moved {rel:e} with ε halved");
    }
}

#[test]
fn halving_epsilon_does_not_move_the_rigid_ring_rub() {
    compare("rigid ring", |f| {
        Stator::RigidRing(RigidRing {
            stiffness_n_per_m: defaults::RING_STIFFNESS_N_PER_M,
            clearance_m: defaults::CLEARANCE_M,
            friction: f,
            geometry: ClearanceGeometry::concentric(),
        })
    });
}

#[test]
fn halving_epsilon_does_not_move_the_flexible_casing_rub() {
    compare("flexible casing", |f| {
        let mut c = FlexibleCasing::with_defaults(
            CasingParams::default(),
            f.coefficient,
            ClearanceGeometry::concentric(),
        );
        c.friction = f;
        Stator::FlexibleCasing(c)
    });
}
