//! V8 (docs/validation.md): time-step convergence. Halving the step
//! (1e-4 s, the default, to 5e-5 s) must move the 1X amplitude of the
//! disk's y displacement by < 0.5 % and the dominant asynchronous frequency
//! by < 0.2 Hz, for the 70 Hz and 100 Hz concentric cases.
//!
//! The cases are the bounded rubbing states the current (provisional,
//! docs/design.md, section 3) defaults give at those speeds on the default rotor
//! in the flexible casing (10 x 64 shell, k_c = 1e7 N/m per node), started
//! from the linear steady state: with the paper's μ = 0.1 both speeds end in
//! dry-whip casing breach, so μ = 0.02 (now also the provisional default);
//! at 100 Hz the default 0.25 kg·m stays inside the clearance (7.6 mm
//! linear orbit), so 0.35 kg·m. Both are in continuous, rub-dominated
//! forward contact; the asynchronous component sits near 160 Hz (70 Hz
//! case, ≈ 1 % of 1X) and 185 Hz (100 Hz case, ≈ 0.05 % of 1X). These are
//! not yet the paper's 70/100 Hz regimes (that is the calibration's job);
//! the test pins the integrator's step error on them.
//!
//! What the asynchronous peaks are (measured with examples/v8_flexible.rs,
//! `--settle 4`): at 100 Hz the 185 Hz component is gone by t = 4 s — it is
//! the decaying free vibration of the contact-constrained mode, still
//! present in the window the steady-state detector accepts at 1 s; at 70 Hz
//! the 160 Hz component *grows* from 1.3e-4 m (window at 1 s) to 3.4e-4 m
//! (window at 4 s) while the detector already called the run steady, and
//! then holds: started from rest with the detector held off, 0.38 mm at
//! 4 s, 0.42 mm at 10 and at 20 s, locked at 160.0 Hz = 16/7 of 1X
//! (measured 2026-12-17). In
//! both cases its frequency is that of a contact-constrained mode, which is
//! what the step must resolve, so the V8 frequency criterion is meaningful
//! for the integrator; the amplitude of these components is not compared
//! (it depends on the transient's history and is not a steady quantity).
//! V8 also holds in the 4 s windows (70 Hz: 1X 1.7e-4, async 0.023 Hz).
//!
//! Runtime: the flexible-casing cases cost ≈ 4 s each in the dev profile
//! (measured after main's faster propagator; they were ≈ 15 s before).
//! `examples/v8_flexible.rs` prints the figures at three steps.
//!
//! Spectra: the feature stage's Hann spectrum with between-bin refinement
//! (`rubgen::pipeline::spectral_peaks`) over the 30-revolution analysis
//! window (1X falls on a bin). Both runs stop at the same simulated times
//! (the window starts when steady state is detected, after ≥ 1 s).

use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::pipeline::{SpectralPeak, spectral_peaks};
use rubgen::solve::rub::{
    FlexibleCasing, Integration, RubScenario, Start, Stator, defaults, simulate,
};

/// V8 limits (docs/validation.md).
const MAX_1X_CHANGE: f64 = 5e-3;
const MAX_ASYNC_SHIFT_HZ: f64 = 0.2;
/// A peak within this distance of a multiple of the spin frequency counts
/// as a synchronous harmonic. The refinement puts harmonics within ≈ 0.01 Hz
/// of k·f; the rigid ring's 70 Hz async peak sits 0.93 Hz below 3X (its
/// partner at 2X + f_a, 0.93 Hz below 5X, shows it is not 3X), so the band
/// must be well under 1 Hz: an eighth of the 2.3–3.3 Hz bin.
const HARMONIC_BAND_HZ: f64 = 0.3;

fn flexible_case(speed_hz: f64, unbalance_kgm: f64, friction: f64, dt_s: f64) -> RubScenario {
    let casing = Stator::FlexibleCasing(FlexibleCasing::with_defaults(
        CasingParams::default(),
        friction,
        ClearanceGeometry::concentric(),
    ));
    case(casing, speed_hz, unbalance_kgm, dt_s)
}

/// The default rotor on `stator`: step `dt_s`, from the linear steady
/// state, at most 4 s.
fn case(stator: Stator, speed_hz: f64, unbalance_kgm: f64, dt_s: f64) -> RubScenario {
    RubScenario::builder(Rotor::paper_default(), stator, speed_hz)
        .unbalance_kgm(unbalance_kgm)
        .integration(Integration {
            dt_s,
            max_duration_s: 4.0,
            start: Start::LinearSteadyState,
            ..Integration::default()
        })
        .build()
}

/// (1X amplitude, dominant asynchronous peak) of the disk y signal.
fn signature(sc: &RubScenario) -> (f64, SpectralPeak, f64) {
    let run = simulate(sc).unwrap();
    assert!(
        run.steady_state_reached,
        "{} Hz: no steady state",
        sc.speed_hz
    );
    assert!(
        run.truth.contact_fraction > 0.0,
        "{} Hz: no rub",
        sc.speed_hz
    );
    let w = run.window_start;
    let peaks = spectral_peaks(
        &run.history.disk_y_m[w..],
        1.0 / sc.integration.dt_s,
        2.0,
        16,
    );
    let f = sc.speed_hz;
    let harmonic = |p: &SpectralPeak| {
        let k = (p.freq_hz / f).round();
        k >= 1.0 && (p.freq_hz - k * f).abs() < HARMONIC_BAND_HZ
    };
    let one_x = peaks
        .iter()
        .find(|p| (p.freq_hz - f).abs() < HARMONIC_BAND_HZ)
        .unwrap_or_else(|| panic!("{f} Hz: no 1X peak in {peaks:?}"));
    let asynchronous = *peaks
        .iter()
        .find(|p| !harmonic(p))
        .unwrap_or_else(|| panic!("{f} Hz: no asynchronous peak in {peaks:?}"));
    (one_x.amp_m, asynchronous, run.truth.contact_fraction)
}

fn check(name: &str, case: impl Fn(f64) -> RubScenario) {
    let dt = defaults_dt();
    let (coarse, fine) = (case(dt), case(0.5 * dt));
    let speed_hz = coarse.speed_hz;
    let (a1, p1, c1) = signature(&coarse);
    let (a2, p2, c2) = signature(&fine);
    let change = (a2 - a1).abs() / a2;
    let shift = (p2.freq_hz - p1.freq_hz).abs();
    eprintln!(
        "V8 {name} {speed_hz} Hz, dt {dt:.1e} -> {:.1e} s: contact {c1:.3}/{c2:.3}; \
         1X {a1:.6e} -> {a2:.6e} m ({change:.2e}); async {:.3} Hz ({:.2e} m) -> {:.3} Hz ({:.2e} m), shift {shift:.3} Hz",
        0.5 * dt,
        p1.freq_hz,
        p1.amp_m,
        p2.freq_hz,
        p2.amp_m
    );
    assert!(change < MAX_1X_CHANGE, "{speed_hz} Hz: 1X moved {change}");
    assert!(
        shift < MAX_ASYNC_SHIFT_HZ,
        "{speed_hz} Hz: async moved {shift} Hz"
    );
}

fn defaults_dt() -> f64 {
    Integration::default().dt_s
}

fn rigid_ring_case(
    speed_hz: f64,
    unbalance_kgm: f64,
    ring_stiffness_n_per_m: f64,
    dt_s: f64,
) -> RubScenario {
    let ring = Stator::RigidRing(RigidRing {
        stiffness_n_per_m: ring_stiffness_n_per_m,
        clearance_m: defaults::CLEARANCE_M,
        friction: Friction::coulomb(0.02),
        geometry: ClearanceGeometry::concentric(),
    });
    case(ring, speed_hz, unbalance_kgm, dt_s)
}

/// U = 0.25 kg·m, μ = 0.02 (measured: continuous rub-dominated forward
/// contact, async ≈ 160 Hz at ≈ 1 % of 1X).
#[test]
fn v8_concentric_70_hz_flexible_casing() {
    check("flexible", |dt| {
        flexible_case(70.0, defaults::UNBALANCE_KGM, 0.02, dt)
    });
}

/// U = 0.35 kg·m, μ = 0.02 (measured: continuous rub-dominated forward
/// contact, async ≈ 185 Hz at ≈ 0.05 % of 1X).
#[test]
fn v8_concentric_100_hz_flexible_casing() {
    check("flexible", |dt| flexible_case(100.0, 0.35, 0.02, dt));
}

/// The rigid ring (paper eqs. 9–10) at the same speeds, cheap enough to
/// run in every `cargo test`. 70 Hz: k = 1e8 N/m (with the paper's 1e7 N/m
/// every 70 Hz start jumps to the contact-stiffened branch, whose mode is
/// above 70 Hz, and breaches), synchronous full rub at ≈ 11 mm, async
/// ≈ 209 Hz. 100 Hz: k = 1e7 N/m, U = 0.35 kg·m, full annular rub with an
/// asynchronous component near 75 Hz (≈ 1 % of 1X, period-4 Poincaré).
#[test]
fn v8_concentric_rigid_ring() {
    check("rigid ring", |dt| {
        rigid_ring_case(70.0, defaults::UNBALANCE_KGM, 1e8, dt)
    });
    check("rigid ring", |dt| rigid_ring_case(100.0, 0.35, 1e7, dt));
}

/// V8 on the defaults' 70 Hz row (V9: the default machine, μ = 0.1, the
/// `auto` start, 4 s): intermittent contact with an 81 Hz backward whirl,
/// quasi-periodic, so the steady-state detector never fires and both runs
/// analyse the same last 30 revolutions of the 4 s. Compared: the forward
/// 1X radius and the frequency of the largest asynchronous component, both
/// from the full spectrum of the disk motion (the ground truth's
/// `sync_1x_amp_m` and `async_freq_hz`). Measured 2026-12-21: 1X
/// 4.618 → 4.626 mm (1.7e-3), f_a 81.24 → 81.27 Hz.
#[test]
fn v8_default_70_hz_row() {
    let case = |dt_s: f64| {
        let mut s =
            crate::common_regimes::flexible(70.0, ClearanceGeometry::concentric(), Start::Auto);
        s.integration.dt_s = dt_s;
        simulate(&s).unwrap().truth
    };
    let dt = defaults_dt();
    let (coarse, fine) = (case(dt), case(0.5 * dt));
    let (a, b) = (&coarse.async_component, &fine.async_component);
    let change = (b.sync_amp_m - a.sync_amp_m).abs() / b.sync_amp_m;
    let (fa, fb) = (a.freq_hz.unwrap(), b.freq_hz.unwrap());
    eprintln!(
        "V8 default 70 Hz row: 1X {:.6e} -> {:.6e} m ({change:.2e}); f_a {fa:.3} -> {fb:.3} Hz",
        a.sync_amp_m, b.sync_amp_m
    );
    assert!(change < MAX_1X_CHANGE, "1X moved {change}");
    assert!(
        (fb - fa).abs() < MAX_ASYNC_SHIFT_HZ,
        "f_a moved {fa} -> {fb}"
    );
    assert_eq!(a.direction, b.direction);
}
