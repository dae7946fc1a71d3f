//! The coupled run on a foundation (docs/validation.md, V13): the
//! contact-free time integration of a rotor whose bearings sit in pedestals
//! on a frame, and of a flexible casing mounted on that frame, against
//! direct frequency-domain solves of the same linear systems.

use crate::common::one_x;
use faer::linalg::solvers::Solve;
use faer::{Mat, c64};
use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::casing::linalg::sym_generalized_eigen;
use rubgen::model::casing::{CasingParams, reduced_casing};
use rubgen::model::rotor::{Rotor, SupportMass};
use rubgen::solve::Unbalance;
use rubgen::solve::harmonic::unbalance_response_dofs;
use rubgen::solve::rub::{
    FlexibleCasing, History, Integration, RubScenario, Start, Stator, simulate,
};
use std::f64::consts::TAU;

/// The default machine with each bearing in a pedestal (40 kg, its own mode
/// at 260 Hz) and both pedestals on a frame (150 kg, 110 Hz), 5 % damping
/// each: a foundation of the kind the dataset recipes sample.
fn machine_on_frame() -> Rotor {
    let mut r = Rotor::default_machine();
    r.pedestals = vec![SupportMass::tuned(40.0, 260.0, 0.05); 2];
    for (i, b) in r.bearings.iter_mut().enumerate() {
        b.pedestal = Some(i);
    }
    r.frame = Some(SupportMass::tuned(150.0, 110.0, 0.05));
    r
}

const UNBALANCE: Unbalance = Unbalance {
    node: 0,
    magnitude_kgm: 0.01,
    phase_rad: 0.4,
};

/// A contact-free run of `rotor` against `stator` from rest at `speed_hz`
/// for `duration_s`; the last 20 revolutions of its history.
fn linear_run(rotor: Rotor, stator: Stator, clearance_m: f64, speed_hz: f64) -> History {
    let duration_s = 3.0;
    let sc = RubScenario::builder(rotor, stator, speed_hz)
        .unbalance_kgm(UNBALANCE.magnitude_kgm)
        .unbalance_phase_rad(UNBALANCE.phase_rad)
        .clearance_m(clearance_m)
        .integration(Integration {
            start: Start::Rest,
            min_settle_s: duration_s,
            max_duration_s: duration_s,
            analysis_revolutions: speed_hz as usize,
            ..Integration::default()
        })
        .build();
    let run = simulate(&sc).unwrap();
    assert_eq!(run.truth.max_nodes_in_contact, 0, "a contact-free run");
    let per_rev = (1.0 / (speed_hz * sc.integration.dt_s)).round() as usize;
    let s = run.history.len() - 20 * per_rev;
    rubgen::pipeline::labels::slice_history(&run.history, s..run.history.len())
}

/// The phasor of `x(t)` = amp cos(Ωt + phase) as a complex number.
fn phasor_of(t: &[f64], x: &[f64], speed_hz: f64) -> c64 {
    let (amp, phase) = one_x(t, x, speed_hz);
    c64::from_polar(amp, phase)
}

/// `measured` against `exact` within `tol` of |exact| (amplitude and phase
/// at once: the error phasor's modulus).
fn assert_phasor(what: &str, measured: c64, exact: c64, tol: f64) {
    let err = (measured - exact).norm() / exact.norm();
    eprintln!(
        "{what}: |X| {:.4e} vs {:.4e}, phase {:.2}° vs {:.2}°, error {err:.2e}",
        measured.norm(),
        exact.norm(),
        measured.arg().to_degrees(),
        exact.arg().to_degrees()
    );
    assert!(err < tol, "{what}: error {err:.2e} above {tol:.0e}");
}

/// V5 on the frame: from rest, 3 s (the slowest mode, the first bending
/// at ζ ≈ 5 %, has decayed by e⁻⁴⁰), the disk relative to the frame, the
/// frame itself and the first bearing's housing have the 1X phasors of the
/// harmonic solution [K − Ω²M + iΩ(C + ΩG)] Q = F of the whole assembly,
/// within 0.5 % (V5's tolerance; the propagation is exact, so what remains
/// is the decayed transient and the window's leakage).
#[test]
fn v13_rotor_on_a_frame_matches_its_harmonic_solution() {
    let rotor = machine_on_frame();
    let speed_hz = 40.0;
    let ring = Stator::RigidRing(RigidRing {
        stiffness_n_per_m: 1e7,
        clearance_m: 1.0,
        friction: Friction::coulomb(0.1),
        geometry: ClearanceGeometry::concentric(),
    });
    let h = linear_run(rotor.clone(), ring, 1.0, speed_hz);
    let q = unbalance_response_dofs(&rotor, &rotor.matrices(), &UNBALANCE, speed_hz).unwrap();
    let frame = rotor.frame_x_dof().unwrap();
    let p = |x: &[f64]| phasor_of(&h.time_s, x, speed_hz);
    assert_phasor("disk − frame", p(&h.disk_x_m), q[0] - q[frame], 5e-3);
    assert_phasor("frame", p(&h.frame_x_m), q[frame], 5e-3);
    assert_phasor(
        "housing 1",
        p(&h.housing_m[0][0]),
        q[rotor.pedestal_x_dof(0)],
        5e-3,
    );
}

/// The casing on the frame, out of contact: its motion relative to the
/// flange (the probe's displacement less the frame's) is the base-excited
/// response of its modes to the frame's 1X acceleration a = −Ω² X_f (X_f
/// from the harmonic solution of the rotor with the shell's mass on its
/// frame). Each kept mode k (mass-normalised φ_k, Rayleigh damping
/// α + βω_k²) answers η_k = −Γ_k·a / (ω_k² − Ω² + iΩ(α + βω_k²)), with
/// Γ_k = φ_kᵀ L the participation in a rigid translation: the solver's
/// own truncation, so the time integration must reproduce it within 0.5 %
/// (V5's tolerance). The direct solve of the whole reduced casing,
/// (K − Ω²M + iΩC) q = −L a, adds the static response of the modes above
/// the solver's cut-off, which the solver leaves out (docs/design.md, "The
/// machine's foundation"): measured 6 % of the elastic part, so within
/// 10 %; the absolute casing motion (frame plus elastic part) then agrees
/// with it within 0.5 %.
#[test]
fn v13_casing_on_the_frame_follows_its_base_excited_harmonic_solution() {
    let rotor = machine_on_frame();
    let speed_hz = 50.0;
    let params = CasingParams::default();
    let casing =
        FlexibleCasing::with_defaults(params.clone(), 0.1, ClearanceGeometry::concentric());
    let (probe, cutoff_hz) = (casing.probe_node, casing.solver_cutoff_hz);
    let h = linear_run(
        rotor.clone(),
        Stator::FlexibleCasing(casing),
        0.05, // far from the casing
        speed_hz,
    );
    let loaded = rotor.with_frame_payload_kg(params.shell_mass_kg());
    let q = unbalance_response_dofs(&loaded, &loaded.matrices(), &UNBALANCE, speed_hz).unwrap();
    let f = loaded.frame_x_dof().unwrap();
    let w = TAU * speed_hz;
    let accel = [q[f] * (-w * w), q[f + 1] * (-w * w)];
    let reduced = reduced_casing(&params).unwrap();
    let x_dof = reduced.ring_dof_x(probe);
    let load =
        |i: usize| accel[0] * reduced.base_load[(i, 0)] + accel[1] * reduced.base_load[(i, 1)];
    // The kept modes' response.
    let (lambda, phi) =
        sym_generalized_eigen(reduced.stiffness.as_ref(), reduced.mass.as_ref()).unwrap();
    let n = reduced.n_dofs();
    let (alpha, beta) = (reduced.rayleigh_alpha_per_s, reduced.rayleigh_beta_s);
    let modal: c64 = (0..lambda.len())
        .filter(|&k| lambda[k] > 0.0 && lambda[k].sqrt() <= TAU * cutoff_hz)
        .map(|k| {
            let gamma_a: c64 = (0..n).map(|i| load(i) * phi[(i, k)]).sum();
            let denom = c64::new(lambda[k] - w * w, w * (alpha + beta * lambda[k]));
            -gamma_a / denom * phi[(x_dof, k)]
        })
        .sum();
    // The whole reduced casing's response.
    let d = Mat::<c64>::from_fn(n, n, |i, j| {
        c64::new(
            reduced.stiffness[(i, j)] - w * w * reduced.mass[(i, j)],
            w * reduced.damping[(i, j)],
        )
    });
    let rhs = Mat::<c64>::from_fn(n, 1, |i, _| -load(i));
    let full = d.partial_piv_lu().solve(&rhs)[(x_dof, 0)];
    let relative: Vec<f64> = h
        .casing_x_m
        .iter()
        .zip(&h.frame_x_m)
        .map(|(c, f)| c - f)
        .collect();
    let p = |x: &[f64]| phasor_of(&h.time_s, x, speed_hz);
    assert_phasor("frame", p(&h.frame_x_m), q[f], 5e-3);
    assert_phasor("casing − frame (kept modes)", p(&relative), modal, 5e-3);
    assert_phasor("casing − frame (whole reduction)", p(&relative), full, 0.1);
    assert_phasor("casing (absolute)", p(&h.casing_x_m), q[f] + full, 5e-3);
}

/// The shell's translating mass in the reduction (rᵀ M r over the free
/// DOFs of the consistent mass matrix) against the closed form
/// ρ · 2πR · t · L: the same mass less the clamped end line's share, about
/// half of one of the 10 axial elements, so between 90 % and 100 %.
#[test]
fn casing_translating_mass_matches_the_shell_closed_form() {
    let params = CasingParams::default();
    let reduced = reduced_casing(&params).unwrap();
    let ratio = reduced.translating_mass_kg / params.shell_mass_kg();
    eprintln!(
        "translating mass {:.3} kg of {:.3} kg ({ratio:.4})",
        reduced.translating_mass_kg,
        params.shell_mass_kg()
    );
    assert!((0.9..1.0).contains(&ratio), "ratio {ratio}");
}
