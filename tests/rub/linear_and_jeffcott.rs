//! V5 and V6 (docs/validation.md).
//!
//! V5: the linear (contact-free) unbalance steady state reached by time
//! integration from rest equals the frequency-domain solution
//! [K − Ω²M + iΩ(C + ΩG)] Q = F (0.5 % amplitude, 1° phase).
//!
//! V6: a Jeffcott rotor in synchronous full annular rub against the rigid
//! ring matches the closed-form steady state. In the frame whirling with the
//! disk at Ω, a circular orbit of radius r with the unbalance leading by β
//! balances (Black 1968, J. Mech. Eng. Sci. 10, 1–12; Choy & Padovan 1987,
//! J. Sound Vib. 113, 529–545):
//!   radial:      (k − mΩ²) r + k_s (r − r0)          = UΩ² cos β
//!   tangential:  cΩ r + μ k_s (r − r0)               = UΩ² sin β
//! so (a r − k_s r0)² + (b r − μ k_s r0)² = (UΩ²)² with a = k + k_s − mΩ²,
//! b = cΩ + μ k_s: a quadratic in r.

use crate::common;
use common::*;
use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::rotor::Rotor;
use rubgen::solve::rub::{Integration, RubScenario, Start, Stator, simulate};
use rubgen::solve::{Unbalance, unbalance_response};
use std::f64::consts::PI;

fn far_ring() -> Stator {
    Stator::RigidRing(RigidRing {
        stiffness_n_per_m: 1e7,
        clearance_m: 1.0, // never reached: a linear run
        friction: Friction::coulomb(0.1),
        geometry: ClearanceGeometry::concentric(),
    })
}

fn linear_run(start: Start, speed_hz: f64, duration_s: f64) -> (Vec<f64>, Vec<f64>) {
    linear_run_of(Rotor::paper_default(), start, speed_hz, duration_s)
}

fn linear_run_of(
    rotor: Rotor,
    start: Start,
    speed_hz: f64,
    duration_s: f64,
) -> (Vec<f64>, Vec<f64>) {
    let sc = RubScenario::builder(rotor, far_ring(), speed_hz)
        .unbalance_kgm(UNBALANCE.magnitude_kgm)
        .unbalance_phase_rad(UNBALANCE.phase_rad)
        .integration(Integration {
            start,
            min_settle_s: duration_s,
            max_duration_s: duration_s,
            analysis_revolutions: speed_hz as usize, // ≈ the last second
            ..Integration::default()
        })
        .build();
    let run = simulate(&sc).unwrap();
    let h = &run.history;
    // Whole revolutions at the end of the run.
    let per_rev = (1.0 / (speed_hz * sc.integration.dt_s)).round() as usize;
    assert!(
        (per_rev as f64 * speed_hz * sc.integration.dt_s - 1.0).abs() < 1e-9,
        "speeds chosen for an integer sample count per revolution"
    );
    let n = 20 * per_rev;
    let s = h.len() - n;
    (h.time_s[s..].to_vec(), h.disk_x_m[s..].to_vec())
}

/// The unbalance of the linear runs (`linear_run_of`).
const UNBALANCE: Unbalance = Unbalance {
    node: 0,
    magnitude_kgm: 0.01,
    phase_rad: 0.4,
};

/// V5's check: `rotor` run from rest for `duration_s` at `speed_hz` has
/// the 1X amplitude of the harmonic solution within 0.5 % and its phase
/// within 1°. Returns the harmonic amplitude, m.
fn from_rest_matches_harmonic(rotor: &Rotor, speed_hz: f64, duration_s: f64) -> f64 {
    let (t, x) = linear_run_of(rotor.clone(), Start::Rest, speed_hz, duration_s);
    let (amp, phase) = one_x(&t, &x, speed_hz);
    let exact = unbalance_response(rotor, &UNBALANCE, 0, &[speed_hz]).unwrap()[0];
    let dphase = (phase - exact.x_phase_rad + PI).rem_euclid(2.0 * PI) - PI;
    eprintln!(
        "V5 {speed_hz} Hz: amplitude error {:.2e}, phase error {:.2e} deg",
        rel(amp, exact.x_amp_m),
        dphase.to_degrees()
    );
    assert!(
        rel(amp, exact.x_amp_m) < 5e-3,
        "{speed_hz} Hz: amplitude {amp} vs {}",
        exact.x_amp_m
    );
    assert!(
        dphase.abs().to_degrees() < 1.0,
        "{speed_hz} Hz: phase off by {:.3}°",
        dphase.to_degrees()
    );
    exact.x_amp_m
}

/// From rest, after 6 s (18 decay times of the ≈1 %-damped first mode at
/// 48 Hz: the transient is down to e⁻¹⁸ ≈ 1e-8), at 40, 50 and 100 Hz
/// (below, at and above the first critical speed).
#[test]
fn v5_time_integration_from_rest_matches_harmonic_solution() {
    for speed_hz in [40.0, 50.0, 100.0] {
        from_rest_matches_harmonic(&Rotor::paper_default(), speed_hz, 6.0);
    }
}

/// V5 on the default machine (shaft damping β = 1.2e-3 s): the damping the
/// defaults add enters the time integration exactly as in the harmonic
/// solution. From rest, 2 s at 50 Hz (32 decay times of its 5.4 %-damped
/// first mode), the same tolerances.
#[test]
fn v5_default_machine_from_rest_matches_harmonic_solution() {
    let speed_hz = 50.0;
    let exact = from_rest_matches_harmonic(&Rotor::default_machine(), speed_hz, 2.0);
    // The case tests the damping: it changes the response far beyond the
    // tolerance.
    let undamped =
        unbalance_response(&Rotor::paper_default(), &UNBALANCE, 0, &[speed_hz]).unwrap()[0].x_amp_m;
    assert!(rel(undamped, exact) > 0.1);
}

/// Started on the modal steady state, the run is on the harmonic solution
/// from the first revolution (two independent computations of it).
#[test]
fn v5_modal_steady_state_start_matches_harmonic_solution() {
    let (t, x) = linear_run(Start::LinearSteadyState, 50.0, 0.5);
    let (amp, _) = one_x(&t, &x, 50.0);
    let exact = unbalance_response(&Rotor::paper_default(), &UNBALANCE, 0, &[50.0]).unwrap()[0];
    assert!(
        rel(amp, exact.x_amp_m) < 1e-6,
        "amplitude {amp} vs {}",
        exact.x_amp_m
    );
}

use common::jeffcott::{C, K, M, jeffcott};

const U: f64 = 1e-3;
const R0: f64 = 2e-4;
const KS: f64 = 2e6;
const MU: f64 = 0.05;

fn closed_form_radius(omega: f64) -> f64 {
    let f = U * omega * omega;
    let a = K + KS - M * omega * omega;
    let b = C * omega + MU * KS;
    let qa = a * a + b * b;
    let qb = -2.0 * KS * R0 * (a + MU * b);
    let qc = KS * KS * R0 * R0 * (1.0 + MU * MU) - f * f;
    (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa)
}

/// Above the natural frequency (ω_n = 316 rad/s ≈ 50.3 Hz) the free orbit
/// (≈ 0.32 mm at 1.2 ω_n) exceeds the 0.2 mm clearance; with ζ = 5 % and
/// μ = 0.05 the synchronous full rub is stable. Tolerance 1 % (V6, docs/validation.md);
/// the step's error is O((Ωh)²) ≈ 1e-3 relative in the force history.
#[test]
fn v6_jeffcott_full_annular_rub_matches_closed_form() {
    for ratio in [1.1, 1.3] {
        let omega = ratio * (K / M).sqrt();
        let speed_hz = omega / (2.0 * PI);
        let ring = Stator::RigidRing(RigidRing {
            stiffness_n_per_m: KS,
            clearance_m: R0,
            friction: Friction::coulomb(MU),
            geometry: ClearanceGeometry::concentric(),
        });
        let sc = RubScenario::builder(jeffcott(), ring, speed_hz)
            .disk_node(1)
            .unbalance_kgm(U)
            .integration(Integration {
                dt_s: 5e-5,
                max_duration_s: 4.0,
                ..Integration::default()
            })
            .breach_penetration_m(10.0 * R0)
            .build();
        let run = simulate(&sc).unwrap();
        let g = &run.truth;
        let r = closed_form_radius(omega);
        assert!(r > R0, "test case must be in contact");
        eprintln!(
            "V6 {ratio} wn: r = {:.6e} m, closed form {r:.6e} m, error {:.2e}",
            g.mean_whirl_radius_m,
            rel(g.mean_whirl_radius_m, r)
        );
        assert!(
            g.contact_fraction > 0.999,
            "{ratio}: contact fraction {}",
            g.contact_fraction
        );
        assert!(
            rel(g.mean_whirl_radius_m, r) < 0.01,
            "{ratio}: r = {} vs closed form {r}",
            g.mean_whirl_radius_m
        );
        assert!(
            rel(g.max_whirl_radius_m, r) < 0.01,
            "{ratio}: orbit not circular: max {}",
            g.max_whirl_radius_m
        );
        assert_eq!(
            g.whirl_direction,
            rubgen::solve::rub::WhirlDirection::Forward
        );
    }
}
