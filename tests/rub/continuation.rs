//! Continuing a run from where another ended (`simulate_from`), the step of
//! a branch-following speed sweep.
//!
//! The reference is the solver itself without the hand-over: a run of
//! T₁ + T₂ seconds must be reproduced by a run of T₁ followed by a run of
//! T₂ that continues from its end at the same speed. The hand-over goes
//! through the rotor's own state (W η, then W⁻¹ z in the continuing plant),
//! the unbalance angle and, for the flexible casing, its modal state and
//! contact forces; each is exact, so the two trajectories agree to
//! rounding (measured: 1.2e-13 m on the rigid ring, 9.4e-13 m on the
//! flexible casing, over orbits of 10–15 mm). The tolerance, 1e-9 m, is far
//! above rounding and far below what a missing piece of state gives:
//! starting the continued flexible run with the casing at rest (its
//! contacts kept) departs by 6.6e-4 m.

use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::solve::rub::{
    FlexibleCasing, Integration, RubError, RubScenario, Start, Stator, defaults, simulate,
    simulate_from,
};

/// Friction of these cases: μ = 0.02, a bounded synchronous rub on the
/// paper's rotor (the hand-over is what is tested, not the defaults).
const FRICTION: f64 = 0.02;

/// The paper's rotor at `speed_hz` for exactly `duration_s`, from the
/// default start. At 70 Hz that start ramps the unbalance up over its first
/// 0.3 s (`AUTO_START_RAMP_S`), so every split below falls after the ramp:
/// a run continued from an end inside the ramp runs under the full
/// unbalance, and so departs from the long run by design.
fn scenario(stator: Stator, speed_hz: f64, duration_s: f64) -> RubScenario {
    RubScenario::builder(Rotor::paper_default(), stator, speed_hz)
        .unbalance_phase_rad(0.3)
        .integration(Integration {
            // exactly `duration_s`: no steady state may end the run early
            max_duration_s: duration_s,
            min_settle_s: duration_s,
            start: Start::Auto,
            ..Integration::default()
        })
        .breach_penetration_m(0.010)
        .build()
}

/// The ring of `rubgen bench` (1e8 N/m: the paper's 1e7 N/m support
/// deflects past the 10 mm breach bound at 70 Hz, see the V11 test).
fn rigid_ring() -> Stator {
    Stator::RigidRing(RigidRing {
        stiffness_n_per_m: 1e8,
        clearance_m: defaults::CLEARANCE_M,
        friction: Friction::coulomb(FRICTION),
        geometry: ClearanceGeometry::concentric(),
    })
}

fn flexible_casing() -> Stator {
    Stator::FlexibleCasing(FlexibleCasing::with_defaults(
        CasingParams::default(),
        FRICTION,
        ClearanceGeometry::concentric(),
    ))
}

/// Largest difference of the disk and casing-probe positions between the
/// continued run and the second part of the long one, m; and the long
/// run's largest rub force over that part, N (to show it rubs).
fn split_run_gap(stator: Stator, first_s: f64, second_s: f64) -> (f64, f64) {
    let speed_hz = 70.0;
    let long = simulate(&scenario(stator.clone(), speed_hz, first_s + second_s)).unwrap();
    let first = simulate(&scenario(stator.clone(), speed_hz, first_s)).unwrap();
    let second = simulate_from(&scenario(stator, speed_hz, second_s), &first.end).unwrap();
    let offset = first.history.len() - 1; // the continued run's sample 0 is the first's last
    let (l, c) = (&long.history, &second.history);
    assert_eq!(
        c.len() + offset,
        l.len(),
        "the two parts cover the long run"
    );
    let mut gap = 0.0f64;
    let mut rub = 0.0f64;
    for i in 0..c.len() {
        let j = offset + i;
        for (a, b) in [
            (c.disk_x_m[i], l.disk_x_m[j]),
            (c.disk_y_m[i], l.disk_y_m[j]),
            (c.casing_x_m[i], l.casing_x_m[j]),
            (c.casing_y_m[i], l.casing_y_m[j]),
        ] {
            gap = gap.max((a - b).abs());
        }
        rub = rub.max(l.rub_fx_n[j].hypot(l.rub_fy_n[j]));
    }
    (gap, rub)
}

#[test]
fn a_continued_rigid_ring_run_is_the_rest_of_the_long_run() {
    let (gap, rub) = split_run_gap(rigid_ring(), 0.4, 0.2);
    assert!(rub > 1e3, "the runs rub ({rub} N peak)");
    assert!(gap <= 1e-9, "continued run departs by {gap} m");
}

#[test]
fn a_continued_flexible_casing_run_is_the_rest_of_the_long_run() {
    let (gap, rub) = split_run_gap(flexible_casing(), 0.35, 0.1);
    assert!(rub > 1e3, "the runs rub ({rub} N peak)");
    assert!(gap <= 1e-9, "continued run departs by {gap} m");
}

/// A run cannot continue into another stator model, another rotor or
/// another casing (their states would mean nothing there): a typed error
/// naming what differs, not a panic or a silent restart.
#[test]
fn continuing_into_another_model_is_refused() {
    let refused = |err: RubError, what: &str| {
        let name = format!("continuation.{what}");
        assert!(
            matches!(&err, RubError::InvalidParameter { name: n, .. } if *n == name),
            "{err}"
        );
        assert!(err.is_invalid_input());
    };
    let ring = simulate(&scenario(rigid_ring(), 30.0, 0.05)).unwrap();
    let casing = simulate(&scenario(flexible_casing(), 30.0, 0.05)).unwrap();
    let err = simulate_from(&scenario(flexible_casing(), 30.0, 0.05), &ring.end).unwrap_err();
    refused(err, "stator");
    let mut heavier = scenario(rigid_ring(), 30.0, 0.05);
    heavier.rotor.disks[0].mass_kg *= 1.1;
    refused(simulate_from(&heavier, &ring.end).unwrap_err(), "rotor");
    let mut thicker = scenario(flexible_casing(), 30.0, 0.05);
    if let Stator::FlexibleCasing(c) = &mut thicker.stator {
        c.params.thickness_m *= 1.2;
    }
    refused(simulate_from(&thicker, &casing.end).unwrap_err(), "casing");
}

/// Handing over to another speed keeps the disk where it was, moving as it
/// was: the rotor's own state is in the undamped modal coordinates of the
/// non-rotating rotor, which do not depend on the spin speed, so the
/// continued run's first sample (70 → 75 Hz here, rubbing) repeats the
/// ended run's last one — position to 1e-12 m and velocity to 1e-9 m/s
/// (rounding of the two modal maps; measured 1e-17 m and 6e-15 m/s on an
/// 11 mm orbit) — and the unbalance force keeps its direction to 1e-9 rad
/// (measured 6e-16 rad; its magnitude changes with Ω²).
#[test]
fn the_hand_over_to_another_speed_is_continuous() {
    let first = simulate(&scenario(rigid_ring(), 70.0, 0.2)).unwrap();
    let second = simulate_from(&scenario(rigid_ring(), 75.0, 0.05), &first.end).unwrap();
    let (a, b) = (&first.history, &second.history);
    let last = a.len() - 1;
    assert!(a.rub_fx_n[last].hypot(a.rub_fy_n[last]) > 1e3, "in contact");
    for (x, y, tol) in [
        (a.disk_x_m[last], b.disk_x_m[0], 1e-12),
        (a.disk_y_m[last], b.disk_y_m[0], 1e-12),
        (a.disk_vx_m_per_s[last], b.disk_vx_m_per_s[0], 1e-9),
        (a.disk_vy_m_per_s[last], b.disk_vy_m_per_s[0], 1e-9),
    ] {
        assert!((x - y).abs() <= tol, "{x} then {y}");
    }
    // the angle between the two force directions, free of the ±π wrap
    let (f0, f1) = (
        [a.unbalance_fx_n[last], a.unbalance_fy_n[last]],
        [b.unbalance_fx_n[0], b.unbalance_fy_n[0]],
    );
    let turn = (f0[0] * f1[1] - f0[1] * f1[0]).atan2(f0[0] * f1[0] + f0[1] * f1[1]);
    assert!(
        turn.abs() <= 1e-9,
        "the unbalance force turns by {turn} rad"
    );
}
