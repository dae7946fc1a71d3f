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
    FlexibleCasing, FrameLoad, History, Integration, RubScenario, Start, Stator, simulate,
};
use std::f64::consts::TAU;
use std::sync::Arc;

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

/// A run of `rotor` against `stator` (radial clearance `clearance_m`) from
/// rest at `speed_hz` for exactly `duration_s`, the last second its
/// analysis window.
fn from_rest(
    rotor: Rotor,
    stator: Stator,
    clearance_m: f64,
    speed_hz: f64,
    duration_s: f64,
) -> rubgen::solve::rub::RubScenarioBuilder {
    RubScenario::builder(rotor, stator, speed_hz)
        .clearance_m(clearance_m)
        .integration(Integration {
            start: Start::Rest,
            min_settle_s: duration_s,
            max_duration_s: duration_s,
            analysis_revolutions: speed_hz as usize,
            ..Integration::default()
        })
}

/// The rigid ring 1 m away: a stator the disk never reaches.
fn far_ring() -> Stator {
    Stator::RigidRing(RigidRing {
        stiffness_n_per_m: 1e7,
        clearance_m: 1.0,
        friction: Friction::coulomb(0.1),
        geometry: ClearanceGeometry::concentric(),
    })
}

/// A contact-free run of `rotor` against `stator` from rest at `speed_hz`
/// for 3 s; the last 20 revolutions of its history.
fn linear_run(rotor: Rotor, stator: Stator, clearance_m: f64, speed_hz: f64) -> History {
    let sc = from_rest(rotor, stator, clearance_m, speed_hz, 3.0)
        .unbalance_kgm(UNBALANCE.magnitude_kgm)
        .unbalance_phase_rad(UNBALANCE.phase_rad)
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
    let ring = far_ring();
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
    let modal = kept_modes_base_response(&params, probe, cutoff_hz, accel, w);
    let n = reduced.n_dofs();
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

/// The x displacement of ring node `probe` of the casing `params` relative
/// to its flange, from each kept mode's (natural frequency up to
/// `cutoff_hz`) closed-form response to the harmonic flange acceleration
/// `accel` (x, y phasors) at ω = `w`: η_k = −Γ_k·a / (ω_k² − ω² +
/// iω(α + βω_k²)), Γ_k = φ_kᵀ L the mode's participation in a rigid
/// translation (`ReducedCasing::base_load`), φ_k mass-normalised.
fn kept_modes_base_response(
    params: &CasingParams,
    probe: usize,
    cutoff_hz: f64,
    accel: [c64; 2],
    w: f64,
) -> c64 {
    let reduced = reduced_casing(params).unwrap();
    let x_dof = reduced.ring_dof_x(probe);
    let load =
        |i: usize| accel[0] * reduced.base_load[(i, 0)] + accel[1] * reduced.base_load[(i, 1)];
    let (lambda, phi) =
        sym_generalized_eigen(reduced.stiffness.as_ref(), reduced.mass.as_ref()).unwrap();
    let n = reduced.n_dofs();
    let (alpha, beta) = (reduced.rayleigh_alpha_per_s, reduced.rayleigh_beta_s);
    (0..lambda.len())
        .filter(|&k| lambda[k] > 0.0 && lambda[k].sqrt() <= TAU * cutoff_hz)
        .map(|k| {
            let gamma_a: c64 = (0..n).map(|i| load(i) * phi[(i, k)]).sum();
            let denom = c64::new(lambda[k] - w * w, w * (alpha + beta * lambda[k]));
            -gamma_a / denom * phi[(x_dof, k)]
        })
        .sum()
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

/// The frame load's response (the ambient vibration's path,
/// `solve::rub::frame_load_response`): a sinusoidal force of 2 kN at
/// 138 Hz on the frame along x, no unbalance, out of contact. The disk
/// relative to the frame, the frame and the first housing have the phasors
/// of the harmonic solution [K − ω²M + iω(C + ΩG)] Q = F e_frame,x at the
/// load's ω (spinning at Ω), within V5's 0.5 %; the flexible casing's
/// motion relative to its flange has its kept modes' base-excited response
/// to the frame's acceleration −ω² Q_frame (as in the test above), within
/// 0.5 %. The response starts from rest three slowest decay times before the
/// analysis window; the phasors are taken over its last 69 load periods.
/// What remains is measured at 6.3e-4 on every row alike: the force the
/// solver applies is the linear interpolant of the samples (the plant's
/// first-order hold), whose fundamental is the sampled sinusoid's times
/// sinc²(f·dt) = 1 − 6.27e-4 at 138 Hz and dt = 0.1 ms.
#[test]
fn v13_frame_load_response_matches_its_harmonic_solution() {
    let (speed_hz, load_hz, amp_n) = (40.0, 138.0, 2000.0);
    let params = CasingParams::default();
    let casing =
        FlexibleCasing::with_defaults(params.clone(), 0.1, ClearanceGeometry::concentric());
    let (probe, cutoff_hz) = (casing.probe_node, casing.solver_cutoff_hz);
    let ring = far_ring();
    for (stator, clearance_m, payload_kg) in [
        (ring, 1.0, 0.0),
        (Stator::FlexibleCasing(casing), 0.05, params.shell_mass_kg()),
    ] {
        let flexible = matches!(stator, Stator::FlexibleCasing(_));
        let rotor = machine_on_frame();
        let duration_s = 2.0;
        let dt_s = Integration::default().dt_s;
        let samples: Vec<[f64; 2]> = (0..=(duration_s / dt_s) as usize + 1)
            .map(|k| [amp_n * (TAU * load_hz * k as f64 * dt_s).cos(), 0.0])
            .collect();
        let sc = from_rest(rotor.clone(), stator, clearance_m, speed_hz, duration_s)
            .unbalance_kgm(0.0)
            .frame_load(Some(Arc::new(FrameLoad::from_samples(dt_s, samples))))
            .build();
        let run = simulate(&sc).unwrap();
        let r = run
            .frame_load_response
            .as_ref()
            .expect("a frame load's response");
        let n = run.history.len();
        let s = n - (0.5 / dt_s).round() as usize;
        let t = &run.history.time_s[s..];
        let p = |x: &[f64]| phasor_of(t, &x[s..], load_hz);
        // The harmonic solution of the loaded assembly at the load's
        // frequency.
        let loaded = rotor.with_frame_payload_kg(payload_kg);
        let m = loaded.matrices();
        let (w, spin) = (TAU * load_hz, TAU * speed_hz);
        let size = m.size();
        let d = Mat::<c64>::from_fn(size, size, |i, j| {
            c64::new(
                m.stiffness[(i, j)] - w * w * m.mass[(i, j)],
                w * (m.damping[(i, j)] + spin * m.gyroscopic[(i, j)]),
            )
        });
        let f = loaded.frame_x_dof().unwrap();
        let rhs = Mat::<c64>::from_fn(size, 1, |i, _| {
            c64::new(if m.dofs[i] == f { amp_n } else { 0.0 }, 0.0)
        });
        let sol = d.partial_piv_lu().solve(&rhs);
        let mut q = vec![c64::new(0.0, 0.0); loaded.dof_count()];
        for (i, &dof) in m.dofs.iter().enumerate() {
            q[dof] = sol[(i, 0)];
        }
        let what = if flexible { "flexible" } else { "rigid ring" };
        assert_phasor(&format!("{what}: frame"), p(&r.frame_m[0]), q[f], 5e-3);
        assert_phasor(
            &format!("{what}: disk − frame"),
            p(&r.disk[0]),
            q[0] - q[f],
            5e-3,
        );
        assert_phasor(
            &format!("{what}: housing 1"),
            p(&r.housing_m[0][0]),
            q[loaded.pedestal_x_dof(0)],
            5e-3,
        );
        if !flexible {
            continue;
        }
        let accel = [q[f] * (-w * w), q[f + 1] * (-w * w)];
        let modal = kept_modes_base_response(&params, probe, cutoff_hz, accel, w);
        let relative: Vec<f64> = r.casing_m[0]
            .iter()
            .zip(&r.frame_m[0])
            .map(|(c, f)| c - f)
            .collect();
        assert_phasor(
            "flexible: casing − frame (kept modes)",
            p(&relative),
            modal,
            5e-3,
        );
    }
}

/// The frame load reaches the sensors only: the run's own history and its
/// ground truth are those of the same run without it (the contact is solved
/// without the ambient motion, docs/design.md "Ambient vibration"), and the
/// sensed history is the history plus the response.
#[test]
fn frame_load_leaves_the_history_and_truth_and_adds_to_the_sensed_signals() {
    let ring = Stator::RigidRing(RigidRing {
        stiffness_n_per_m: 1e7,
        clearance_m: 1e-3,
        friction: Friction::coulomb(0.1),
        geometry: ClearanceGeometry::concentric(),
    });
    let dt_s = Integration::default().dt_s;
    let samples: Vec<[f64; 2]> = (0..12_000)
        .map(|k| {
            let t = k as f64 * dt_s;
            [
                300.0 * (TAU * 211.0 * t).sin(),
                200.0 * (TAU * 97.0 * t).cos(),
            ]
        })
        .collect();
    let build = |load: Option<Arc<FrameLoad>>| {
        RubScenario::builder(machine_on_frame(), ring.clone(), 45.0)
            .unbalance_kgm(0.05)
            .frame_load(load)
            .integration(Integration::up_to(1.0))
            .build()
    };
    let plain = simulate(&build(None)).unwrap();
    let loaded = simulate(&build(Some(Arc::new(FrameLoad::from_samples(
        dt_s, samples,
    )))))
    .unwrap();
    assert_eq!(plain.history, loaded.history);
    assert_eq!(plain.truth, loaded.truth);
    assert!(plain.frame_load_response.is_none());
    let r = loaded.frame_load_response.as_ref().unwrap();
    let sensed = loaded.sensed_history();
    let k = loaded.history.len() - 1;
    assert_eq!(
        sensed.frame_x_m[k],
        loaded.history.frame_x_m[k] + r.frame_m[0][k]
    );
    assert!(r.frame_m[0][k] != 0.0);
}
