//! V7 (docs/validation.md): energy balance over whole steady-state periods.
//!
//! **Which balance.** The spin is imposed (constant ω), so the rotor's
//! energy equation is the one of its *translational* motion. Dotting the
//! equations of motion M ẍ + (C + ωG) ẋ + K x = F_unb + F_rub with ẋ and
//! integrating over [t₀, t₁] gives, since ẋᵀG ẋ = 0 (G skew-symmetric),
//!
//!   ∫ F_unb·v dt + ∫ F_rub·v dt − ∫ ẋᵀ C ẋ dt = ΔE_mech,
//!
//! with v the disk-centre velocity (both forces act there). Split the rub
//! force into its normal part −F_n n̂ (n̂ from the ring centre to the disk
//! centre) and its friction part. The normal part derives from the
//! potential ½ k_s (|p − c| − r0)²₊ of the elastic ring support, so its work
//! over a closed orbit is zero; over whole periods of a periodic state
//! ΔE_mech = 0 as well, leaving
//!
//!   unbalance work = damping dissipation + friction dissipation on the
//!                    translation, D_f = −∫ F_fric·v dt.
//!
//! D_f is only the part of the contact's total friction loss ∫ μF_n |v_rel|
//! that the whirl pays; the rest, ∫ μF_n sgn(v_rel) ω R dt, is paid by the
//! torque that keeps the spin constant (it is printed, not balanced). The
//! test checks the full relation W_unb + W_n + W_f − W_c = ΔE_mech (ΔE_mech
//! computed exactly for the Jeffcott rotor), and the V7 form with the
//! normal work separately ≈ 0, each to 1 % of the unbalance work (the V7
//! tolerance). The left side is what the integrator produced; the relation is
//! exact for the continuous system, so the residual measures the
//! integrator's energy error (contact onsets between steps, force variation
//! within a step) plus the trapezoidal quadrature error of the power, which
//! over whole periods of a periodic signal is O((Ω dt)²) at the contact
//! kinks and spectrally small elsewhere. Sensitivity (measured): pairing
//! each recorded rub force with the disk velocity one step later — what a
//! force lagged by one step does — moves the balance by 7.6 % (full rub)
//! and 1.6 % (partial rub) of the unbalance work, so the 1 % tolerance
//! catches a force paired with the wrong step's velocity; the measured residuals are
//! ≈ 5e-6.
//!
//! Cases: the Jeffcott rotor (the only damper is at the disk, so the
//! dissipation is C|v|², read from the recorded disk velocity) in
//! synchronous full annular rub on a concentric ring, and in partial
//! (once-per-revolution) rub on an eccentric ring; and the default rotor
//! without contact, where the dissipation sits in the two bearings (their
//! velocities are outputs of the same exact modal propagator the solver
//! uses, built here with extra outputs).

use crate::common;
use common::jeffcott::{C, DISK_RADIUS_M, K, M, jeffcott};
use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::rotor::{DOFS_PER_NODE, Rotor};
use rubgen::solve::modal::{Measured, rotor_first_order};
use rubgen::solve::propagator::Propagator;
use rubgen::solve::rub::{History, Integration, Periodicity, RubScenario, Start, Stator, simulate};
use std::f64::consts::PI;

/// Tolerance of V7 (docs/validation.md; relative to the unbalance work).
const V7_TOLERANCE: f64 = 0.01;

/// Work terms over an interval, J.
#[derive(Debug, Default)]
struct Balance {
    unbalance_j: f64,
    damping_j: f64,
    normal_j: f64,
    friction_j: f64,
    delta_mech_j: f64,
    spin_drive_friction_j: f64,
}

/// Trapezoidal integral of `p(i)` over samples `s..=e` spaced `dt`.
fn trapezoid(s: usize, e: usize, dt: f64, p: impl Fn(usize) -> f64) -> f64 {
    (s..e).map(|i| 0.5 * dt * (p(i) + p(i + 1))).sum()
}

/// Translational work terms of the Jeffcott disk over `s..=e`, ring centre
/// `centre`, spin `omega` (rad/s), friction coefficient `mu`.
fn jeffcott_balance(
    h: &History,
    s: usize,
    e: usize,
    dt: f64,
    centre: [f64; 2],
    omega: f64,
) -> Balance {
    let v = |i: usize| [h.disk_vx_m_per_s[i], h.disk_vy_m_per_s[i]];
    let normal_power = |i: usize| {
        let (dx, dy) = (h.disk_x_m[i] - centre[0], h.disk_y_m[i] - centre[1]);
        let r = dx.hypot(dy);
        if h.normal_force_n[i] == 0.0 || r == 0.0 {
            return 0.0;
        }
        let [vx, vy] = v(i);
        -h.normal_force_n[i] * (dx * vx + dy * vy) / r
    };
    let rub_power = |i: usize| h.rub_fx_n[i] * v(i)[0] + h.rub_fy_n[i] * v(i)[1];
    let energy = |i: usize| {
        let [vx, vy] = v(i);
        0.5 * M * (vx * vx + vy * vy) + 0.5 * K * (h.disk_x_m[i].powi(2) + h.disk_y_m[i].powi(2))
    };
    // Friction force on the disk, its tangential component along t̂ = ẑ × n̂
    // (with the sign it has): F_t = F_rub·t̂; the drive pays −F_t ω R.
    let drive_power = |i: usize| {
        let (dx, dy) = (h.disk_x_m[i] - centre[0], h.disk_y_m[i] - centre[1]);
        let r = dx.hypot(dy);
        if r == 0.0 {
            return 0.0;
        }
        let t = [-dy / r, dx / r];
        -(h.rub_fx_n[i] * t[0] + h.rub_fy_n[i] * t[1]) * omega * DISK_RADIUS_M
    };
    let normal_j = trapezoid(s, e, dt, normal_power);
    Balance {
        unbalance_j: trapezoid(s, e, dt, |i| {
            h.unbalance_fx_n[i] * v(i)[0] + h.unbalance_fy_n[i] * v(i)[1]
        }),
        damping_j: trapezoid(s, e, dt, |i| {
            let [vx, vy] = v(i);
            C * (vx * vx + vy * vy)
        }),
        normal_j,
        friction_j: trapezoid(s, e, dt, rub_power) - normal_j,
        delta_mech_j: energy(e) - energy(s),
        spin_drive_friction_j: trapezoid(s, e, dt, drive_power),
    }
}

/// The Jeffcott runs' integration: step `dt`, at most 4 s.
fn jeffcott_integration(dt: f64) -> Integration {
    Integration {
        dt_s: dt,
        max_duration_s: 4.0,
        // The measured states start on the linear steady state (above
        // ω_n the rubbing and free branches coexist; the start decides).
        start: Start::LinearSteadyState,
        ..Integration::default()
    }
}

/// A Jeffcott scenario at `steps_per_rev` steps of `dt` per revolution
/// (an integer, so that the quadrature spans whole periods exactly).
fn jeffcott_case(steps_per_rev: usize, dt: f64, ring: RigidRing) -> (RubScenario, f64) {
    let speed_hz = 1.0 / (steps_per_rev as f64 * dt);
    let breach_m = 10.0 * ring.clearance_m;
    let sc = RubScenario::builder(jeffcott(), Stator::RigidRing(ring), speed_hz)
        .disk_node(1)
        .unbalance_kgm(1e-3)
        .breach_penetration_m(breach_m)
        .integration(jeffcott_integration(dt))
        .build();
    (sc, speed_hz)
}

fn ring(eccentricity_m: f64) -> RigidRing {
    RigidRing {
        stiffness_n_per_m: 2e6,
        clearance_m: 2e-4,
        friction: Friction::coulomb(0.05),
        geometry: ClearanceGeometry::eccentric(eccentricity_m, 0.3),
    }
}

fn check_jeffcott(name: &str, steps_per_rev: usize, eccentricity_m: f64, full_rub: bool) {
    let dt = 5e-5;
    let r = ring(eccentricity_m);
    let (sc, speed_hz) = jeffcott_case(steps_per_rev, dt, r);
    let run = simulate(&sc).unwrap();
    let g = &run.truth;
    assert!(run.steady_state_reached, "{name}: no steady state");
    assert_eq!(
        g.periodicity,
        Periodicity::Period(1),
        "{name}: not period-1"
    );
    if full_rub {
        assert!(g.contact_fraction > 0.999, "{name}: {}", g.contact_fraction);
    } else {
        assert!(
            g.contact_fraction > 0.05 && g.contact_fraction < 0.95,
            "{name}: contact fraction {} is not partial rub",
            g.contact_fraction
        );
    }
    let h = &run.history;
    let revs = 20;
    let e = h.len() - 1;
    let s = e - revs * steps_per_rev;
    let omega = 2.0 * PI * speed_hz;
    let b = jeffcott_balance(h, s, e, dt, r.geometry.centre_m(), omega);
    let full_residual =
        (b.unbalance_j + b.normal_j + b.friction_j - b.damping_j - b.delta_mech_j) / b.unbalance_j;
    let dissipation = b.damping_j - b.friction_j;
    let v7 = (b.unbalance_j - dissipation) / b.unbalance_j;
    eprintln!(
        "V7 {name} ({speed_hz:.3} Hz, contact {:.3}, {revs} revs): W_unb {:.6e} J, \
         damping {:.6e} J, friction on translation {:.6e} J, normal {:.2e} J, \
         dE {:.2e} J, spin-drive friction {:.4e} J; V7 error {v7:.2e}, full residual {full_residual:.2e}",
        g.contact_fraction,
        b.unbalance_j,
        b.damping_j,
        -b.friction_j,
        b.normal_j,
        b.delta_mech_j,
        b.spin_drive_friction_j,
    );
    assert!(
        -b.friction_j > 0.01 * b.unbalance_j,
        "{name}: friction must take a real share of the input for the case to test it"
    );
    assert!(
        full_residual.abs() < V7_TOLERANCE,
        "{name}: {full_residual}"
    );
    assert!(v7.abs() < V7_TOLERANCE, "{name}: V7 error {v7}");
    assert!(
        (b.normal_j / b.unbalance_j).abs() < V7_TOLERANCE,
        "{name}: normal work {} J is not ≈ 0",
        b.normal_j
    );
}

/// Synchronous full annular rub at 1.10 ω_n (the V6 case; speed rounded to
/// 360 steps of 50 µs per revolution, 55.56 Hz).
#[test]
fn v7_jeffcott_full_annular_rub() {
    check_jeffcott("full annular rub", 360, 0.0, true);
}

/// Partial rub: at 1.50 ω_n (265 steps per revolution, 75.47 Hz) the free
/// orbit (≈ 0.18 mm) touches a ring offset by 0.05 mm (gap 0.15–0.25 mm)
/// over ≈ 40 % of each revolution, one impact per revolution, period-1;
/// the impacts make this the demanding case for the step. (At 1.3 ω_n the
/// same ring locks into full annular rub on the contact-stiffened branch
/// at twice the free radius, so it would not test impacts.)
#[test]
fn v7_jeffcott_partial_rub_eccentric_ring() {
    check_jeffcott("partial rub", 265, 5e-5, false);
}

/// The default rotor without contact: unbalance work at the disk = Σ over
/// the two bearings of c|v_b|², from the exact linear steady state (so the
/// interval is periodic). The modal model is the solver's (massless DOFs
/// condensed, undamped modal basis, exact propagation); this checks that
/// its damping and gyroscopic terms are energetically what the rotor says.
#[test]
fn v7_default_rotor_linear_bearing_dissipation() {
    let rotor = Rotor::paper_default();
    let disk = rotor.disks[0].node;
    let dt = 1e-4;
    for speed_hz in [40.0_f64, 50.0, 100.0] {
        let steps_per_rev = (1.0 / (speed_hz * dt)).round() as usize;
        let mut outputs = vec![
            (DOFS_PER_NODE * disk, Measured::Velocity),
            (DOFS_PER_NODE * disk + 1, Measured::Velocity),
        ];
        for b in &rotor.bearings {
            outputs.push((DOFS_PER_NODE * b.node, Measured::Velocity));
            outputs.push((DOFS_PER_NODE * b.node + 1, Measured::Velocity));
        }
        let inputs = [DOFS_PER_NODE * disk, DOFS_PER_NODE * disk + 1];
        let sys = rotor_first_order(&rotor.matrices(), speed_hz, &inputs, &outputs).unwrap();
        let p = Propagator::new(&sys.a, &sys.b, &sys.c, dt).unwrap();
        let (u, phase) = (0.01, 0.4);
        let omega = 2.0 * PI * speed_hz;
        let f = faer::c64::from_polar(u * omega * omega, phase);
        let drive = p.sinusoid(&[f, f * faer::c64::new(0.0, -1.0)], omega);
        let mut state = p.sinusoid_steady_state(&drive, 0.0);
        let n = 10 * steps_per_rev;
        let (mut input_power, mut loss_power) = (Vec::new(), Vec::new());
        let mut y = vec![0.0; outputs.len()];
        for k in 0..=n {
            let t = k as f64 * dt;
            if k > 0 {
                p.step(&mut state, &[], &[0.0, 0.0], &[0.0, 0.0]);
                p.step_sinusoid(&mut state, &drive, t - dt);
            }
            p.outputs(&state, &mut y);
            let a = omega * t + phase;
            input_power.push(u * omega * omega * (a.cos() * y[0] + a.sin() * y[1]));
            let loss: f64 = rotor
                .bearings
                .iter()
                .enumerate()
                .map(|(j, b)| {
                    let (vx, vy) = (y[2 + 2 * j], y[3 + 2 * j]);
                    vx * (b.cxx_ns_per_m * vx + b.cxy_ns_per_m * vy)
                        + vy * (b.cyx_ns_per_m * vx + b.cyy_ns_per_m * vy)
                })
                .sum();
            loss_power.push(loss);
        }
        let w_in = trapezoid(0, n, dt, |i| input_power[i]);
        let w_loss = trapezoid(0, n, dt, |i| loss_power[i]);
        let err = (w_in - w_loss) / w_in;
        eprintln!(
            "V7 linear default rotor {speed_hz} Hz: unbalance work {w_in:.6e} J, bearing dissipation {w_loss:.6e} J, error {err:.2e}"
        );
        // Exact periodic steady state and exact propagation: the trapezoid
        // of a constant-plus-2X power over whole periods with ≥ 100 samples
        // per period is exact, so only rounding remains (measured ≈ 1e-13).
        assert!(err.abs() < 1e-9, "{speed_hz} Hz: {err}");
    }
}

/// The Jeffcott disk (rim radius set 0.2 mm inside the default casing's
/// inner radius) in synchronous full rub against the flexible casing
/// (default 10 x 64 shell, k_c = 2e6 N/m per node, μ = 0.05, 55.56 Hz;
/// measured ≈ 8.6 ring nodes in contact at once). The casing now moves, so
/// the normal force does work on it and the V7 split does not apply on the
/// disk side alone; what holds exactly is the disk's balance
/// W_unb + W_rub − W_c = ΔE_mech with W_rub the net work of the recorded
/// total rub force. It checks that the implicit multi-node step integrates
/// the rotor consistently with the force it reports (a force lagged by a
/// step would show here as a spurious energy source of order k·dt).
#[test]
fn v7_jeffcott_flexible_casing_disk_balance() {
    use rubgen::model::casing::CasingParams;
    use rubgen::solve::rub::FlexibleCasing;
    let params = CasingParams::default();
    let mut rotor = jeffcott();
    rotor.disks[0].radius_m = params.inner_radius_m - 2e-4;
    let (steps_per_rev, dt) = (360usize, 5e-5);
    let speed_hz = 1.0 / (steps_per_rev as f64 * dt);
    let mut casing = FlexibleCasing::with_defaults(params, 0.05, ClearanceGeometry::concentric());
    casing.contact_stiffness_n_per_m = 2e6;
    let sc = RubScenario::builder(rotor, Stator::FlexibleCasing(casing), speed_hz)
        .disk_node(1)
        .unbalance_kgm(1e-3)
        .breach_penetration_m(2e-3)
        .integration(jeffcott_integration(dt))
        .build();
    let run = simulate(&sc).unwrap();
    assert!(run.steady_state_reached);
    assert!(
        run.truth.contact_fraction > 0.999,
        "{}",
        run.truth.contact_fraction
    );
    assert!(
        run.truth.mean_nodes_in_contact > 2.0,
        "a multi-node contact"
    );
    let h = &run.history;
    let e = h.len() - 1;
    let s = e - 20 * steps_per_rev;
    let b = jeffcott_balance(h, s, e, dt, [0.0, 0.0], 2.0 * PI * speed_hz);
    let rub_j = b.normal_j + b.friction_j;
    let residual = (b.unbalance_j + rub_j - b.damping_j - b.delta_mech_j) / b.unbalance_j;
    eprintln!(
        "V7 flexible casing ({speed_hz:.3} Hz, {:.2} nodes in contact): W_unb {:.6e} J, damping {:.6e} J, \
         rub work on the disk {rub_j:.6e} J, dE {:.2e} J; residual {residual:.2e}",
        run.truth.mean_nodes_in_contact, b.unbalance_j, b.damping_j, b.delta_mech_j
    );
    assert!(
        -rub_j > 0.05 * b.unbalance_j,
        "the rub must take a real share"
    );
    assert!(residual.abs() < V7_TOLERANCE, "residual {residual}");
}

/// V7 on a frame (V13): the Jeffcott rotor whose disk damper C links the
/// disk to a frame (mass m_f on k_f, c_f to the ground) that also carries
/// the ring, in synchronous full annular rub. The rub force acts on the
/// disk and its reaction on the frame, so the contact's work is
/// ∫ F_rub·(v − v_f) dt with the disk's velocity relative to the frame,
/// which the history records; the unbalance works on the absolute velocity
/// v + v_f, the damper C on the relative one and c_f on the frame's. The
/// frame's velocity is the central difference of its recorded displacement
/// (error (Ω dt)²/6 ≈ 2e-4 relative here). Over whole periods of the
/// periodic state:
///
///   ∫ F_unb·(v + v_f) = ∫ C|v|² + ∫ c_f|v_f|² − ∫ F_fric·v,
///
/// with the normal part's work ≈ 0 (a potential of the relative position),
/// to V7's 1 % of the unbalance work; the full relation with the change of
/// the mechanical energy (disk on the shaft to ground, frame on its spring)
/// likewise.
#[test]
fn v7_jeffcott_on_a_frame_full_annular_rub() {
    use rubgen::model::rotor::{Bearing, SupportMass};
    let (m_f, k_f, c_f) = (20.0, 1.2e7, 1.5e3);
    let mut rotor = jeffcott();
    rotor.bearings = vec![Bearing::isotropic(1, 0.0, C)];
    rotor.frame = Some(SupportMass::isotropic(m_f, k_f, c_f));
    let dt = 5e-5;
    let steps_per_rev = 360;
    let speed_hz = 1.0 / (steps_per_rev as f64 * dt);
    let r = ring(0.0);
    let sc = RubScenario::builder(rotor, Stator::RigidRing(r), speed_hz)
        .disk_node(1)
        .unbalance_kgm(1e-3)
        .breach_penetration_m(10.0 * r.clearance_m)
        .integration(jeffcott_integration(dt))
        .build();
    let run = simulate(&sc).unwrap();
    assert!(run.steady_state_reached, "no steady state");
    assert_eq!(run.truth.periodicity, Periodicity::Period(1));
    assert!(
        run.truth.contact_fraction > 0.999,
        "{}",
        run.truth.contact_fraction
    );
    let h = &run.history;
    let e = h.len() - 2;
    let s = e - 20 * steps_per_rev;
    let v = |i: usize| [h.disk_vx_m_per_s[i], h.disk_vy_m_per_s[i]];
    let vf = |i: usize| {
        [
            (h.frame_x_m[i + 1] - h.frame_x_m[i - 1]) / (2.0 * dt),
            (h.frame_y_m[i + 1] - h.frame_y_m[i - 1]) / (2.0 * dt),
        ]
    };
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let unbalance = trapezoid(s, e, dt, |i| {
        let (a, f) = (v(i), vf(i));
        dot(
            [h.unbalance_fx_n[i], h.unbalance_fy_n[i]],
            [a[0] + f[0], a[1] + f[1]],
        )
    });
    let damping = trapezoid(s, e, dt, |i| C * dot(v(i), v(i)) + c_f * dot(vf(i), vf(i)));
    let centre = r.geometry.centre_m();
    let normal = trapezoid(s, e, dt, |i| {
        let (dx, dy) = (h.disk_x_m[i] - centre[0], h.disk_y_m[i] - centre[1]);
        let rr = dx.hypot(dy);
        if h.normal_force_n[i] == 0.0 || rr == 0.0 {
            return 0.0;
        }
        -h.normal_force_n[i] * dot([dx, dy], v(i)) / rr
    });
    let rub = trapezoid(s, e, dt, |i| dot([h.rub_fx_n[i], h.rub_fy_n[i]], v(i)));
    let friction = rub - normal;
    let energy = |i: usize| {
        let (a, f) = (v(i), vf(i));
        let abs_v = [a[0] + f[0], a[1] + f[1]];
        let abs_x = [
            h.disk_x_m[i] + h.frame_x_m[i],
            h.disk_y_m[i] + h.frame_y_m[i],
        ];
        0.5 * M * dot(abs_v, abs_v)
            + 0.5 * K * dot(abs_x, abs_x)
            + 0.5 * m_f * dot(f, f)
            + 0.5 * k_f * (h.frame_x_m[i].powi(2) + h.frame_y_m[i].powi(2))
    };
    let delta = energy(e) - energy(s);
    let v7 = (unbalance - (damping - friction)) / unbalance;
    let full = (unbalance + rub - damping - delta) / unbalance;
    eprintln!(
        "V7 on a frame: W_unb {unbalance:.6e} J, damping {damping:.6e} J (frame share {:.3}), \
         friction {:.6e} J, normal {normal:.2e} J, dE {delta:.2e} J; V7 error {v7:.2e}, full {full:.2e}",
        trapezoid(s, e, dt, |i| c_f * dot(vf(i), vf(i))) / damping,
        -friction
    );
    assert!(
        -friction > 0.01 * unbalance,
        "friction must take a real share"
    );
    assert!(v7.abs() < V7_TOLERANCE, "V7 error {v7}");
    assert!(full.abs() < V7_TOLERANCE, "full residual {full}");
    assert!(
        (normal / unbalance).abs() < V7_TOLERANCE,
        "normal work {normal}"
    );
}
