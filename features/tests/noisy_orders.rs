//! Known multi-tone signals with white Gaussian noise at 20 dB SNR:
//! 1X/2X amplitudes within 2 %, phases within 2°.
//!
//! Reference: the tone amplitudes and phases are the inputs (exact by
//! construction). Expected scatter: Hann bin noise has standard deviation
//! `σ_A ≈ σ·√(2·ENBW/N)` with ENBW = 1.5 and `N` the samples in the M
//! analysed revolutions. Here signal power 0.695, σ = √(0.695/100) = 0.083,
//! N ≈ 9 900 → σ_A ≈ 1.5e-3: 0.15 % of A1 = 1 and 0.3 % of A2 = 0.5, and a
//! phase scatter σ_A/A ≤ 0.17°. The 2 % / 2° targets are thus ≥ 6σ for
//! every seed: a genuine bias of > 1 % (e.g. scalloping, leakage, a wrong
//! window correction) would fail.

mod common;
use common::{Noise, add_noise, rel, times, wrap};
use features::{AngleReference, compute_features};
use std::f64::consts::PI;

const FS_HZ: f64 = 10_000.0;
const SPEED_HZ: f64 = 73.3;
// (order, amplitude, phase rad) on x; y carries the same orders at other phases.
const TONES_X: [(f64, f64, f64); 3] = [(1.0, 1.0, 0.6), (2.0, 0.5, -2.1), (3.0, 0.2, 1.3)];
const TONES_Y: [(f64, f64, f64); 3] = [(1.0, 0.8, -0.9), (2.0, 0.3, 2.8), (3.0, 0.1, 0.0)];
// A non-synchronous tone too, so the leakage correction is exercised.
const ASYNC: (f64, f64) = (81.7, 0.3);

fn synth(t: &[f64], tones: &[(f64, f64, f64)], t0: f64) -> Vec<f64> {
    t.iter()
        .map(|t| {
            tones
                .iter()
                .map(|(k, a, p)| a * (2.0 * PI * k * SPEED_HZ * (t - t0) + p).cos())
                .sum::<f64>()
                + ASYNC.1 * (2.0 * PI * ASYNC.0 * t).cos()
        })
        .collect()
}

fn check(f: &features::FeatureValues, ch: &str, tones: &[(f64, f64, f64)], seed: u64) {
    for (k, a, p) in tones.iter().take(2) {
        let kk = *k as usize;
        let amp = f.get(&format!("{ch}amp_{kk}x")).unwrap();
        let ph = f.get(&format!("{ch}phase_{kk}x_rad")).unwrap();
        let e_amp = rel(amp, *a);
        let e_ph = wrap(ph - p).abs().to_degrees();
        eprintln!(
            "20 dB seed {seed} {ch}{kk}X: amp err {:.3} %, phase err {e_ph:.3} deg",
            100.0 * e_amp
        );
        assert!(e_amp < 0.02, "seed {seed} {ch}{kk}X amp {amp} vs {a}");
        assert!(e_ph < 2.0, "seed {seed} {ch}{kk}X phase {ph} vs {p}");
    }
}

#[test]
fn orders_at_20db_snr_with_known_speed() {
    let t = times(10_000, FS_HZ);
    for seed in 1..=8 {
        let mut noise = Noise::new(seed);
        let mut x = synth(&t, &TONES_X, 0.0);
        let mut y = synth(&t, &TONES_Y, 0.0);
        add_noise(&mut x, 20.0, &mut noise);
        add_noise(&mut y, 20.0, &mut noise);
        let f =
            compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: SPEED_HZ }).unwrap();
        check(&f, "x_", &TONES_X, seed);
        check(&f, "y_", &TONES_Y, seed);
    }
}

/// Phase relative to the keyphasor: tones written as `cos(kθ + φ)` with
/// `θ = 2π f (t − t0)` and pulses at `t0 + r/f`, so the reference phases
/// are exactly `φ`.
#[test]
fn orders_at_20db_snr_with_keyphasor() {
    let t = times(10_000, FS_HZ);
    let t0 = 0.004321;
    let pulses: Vec<f64> = (0..72)
        .map(|r| (t0 + r as f64 / SPEED_HZ) * FS_HZ)
        .filter(|p| *p <= 9_999.0)
        .collect();
    for seed in 11..=14 {
        let mut noise = Noise::new(seed);
        let mut x = synth(&t, &TONES_X, t0);
        let mut y = synth(&t, &TONES_Y, t0);
        add_noise(&mut x, 20.0, &mut noise);
        add_noise(&mut y, 20.0, &mut noise);
        let f = compute_features(
            &x,
            &y,
            FS_HZ,
            AngleReference::Keyphasor {
                pulse_samples: &pulses,
            },
        )
        .unwrap();
        assert!(rel(f.get("speed_mean_hz").unwrap(), SPEED_HZ) < 1e-9);
        check(&f, "x_", &TONES_X, seed);
        check(&f, "y_", &TONES_Y, seed);
    }
}

/// The asynchronous tone at 81.7 Hz is found under the same noise
/// (frequency noise of the estimator ~ σ_A/A · bin ≈ 5e-3 · 1 Hz; 0.1 % = 0.08 Hz).
#[test]
fn async_tone_found_at_20db_snr() {
    let t = times(10_000, FS_HZ);
    let mut noise = Noise::new(99);
    let mut x = synth(&t, &TONES_X, 0.0);
    add_noise(&mut x, 20.0, &mut noise);
    let y: Vec<f64> = x.iter().rev().copied().collect();
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: SPEED_HZ }).unwrap();
    let fa = f.get("x_freq_async_hz").unwrap();
    assert!(rel(fa, ASYNC.0) < 1e-3, "{fa}");
    assert!(rel(f.get("x_amp_async").unwrap(), ASYNC.1) < 0.02);
}
