//! V12 (README, "Validation"): the paper's eq. 8 two-tone orbit,
//! `P = γ1 e^{iω1 t} + γ2 e^{iω2 t}` with `γ1/γ2 = 3` (Liu, Lu, Feng 2026,
//! section 3.3.2). Reference: exact by construction — the frequencies `f1`,
//! `f2` and the amplitude ratio `γ2/γ1 = 1/3` are the inputs.
//! Targets (V12, docs/validation.md): frequencies to 0.1 %, amplitude ratio to 0.5 %,
//! orbit classified lobed; `ω2 = −ω1` → the full spectrum shows reverse whirl.

mod common;
use common::{Noise, add_noise, eq8, rel, times};
use features::peaks::{local_maxima, refine_peak};
use features::{AngleReference, FeatureValues, Window, amplitude_spectrum, compute_features};

const FS_HZ: f64 = 10_000.0;
const G1: f64 = 3.0e-3;
const G2: f64 = 1.0e-3;

/// `(f1 = rotation, f2 = rub frequency, duration s)`: ω2/ω1 below and above
/// 1, including the paper's 78.7/70 and 80.7/100. Tones closer than ~4
/// resolution bins need a longer window (82.4/80 → 2 s).
const CASES: &[(f64, f64, f64)] = &[
    (70.0, 78.7, 1.0),
    (100.0, 80.7, 1.0),
    (80.0, 82.4, 2.0),
    (90.0, 81.0, 1.0),
    (70.0, 42.0, 1.0),
    (50.0, 64.5, 1.0),
    (60.0, 97.3, 1.0),
];

fn features_of(f1: f64, f2: f64, dur: f64) -> FeatureValues {
    let t = times((dur * FS_HZ) as usize, FS_HZ);
    let (x, y) = eq8(&t, G1, f1, G2, f2);
    compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: f1 }).unwrap()
}

#[test]
fn v12_feature_set_recovers_frequencies_ratio_and_lobed_orbit() {
    for &(f1, f2, dur) in CASES {
        let f = features_of(f1, f2, dur);
        let g = |n: &str| f.get(n).unwrap();
        for ch in ["x_", "y_"] {
            let e_f1 = rel(g(&format!("{ch}freq_1x_hz")), f1);
            let e_f2 = rel(g(&format!("{ch}freq_async_hz")), f2);
            let e_ratio = rel(g(&format!("{ch}ratio_async_1x")), G2 / G1);
            eprintln!(
                "V12 {f1}/{f2} {ch}: rel err f1 {e_f1:.2e}, f2 {e_f2:.2e}, ratio {e_ratio:.2e}"
            );
            assert!(e_f1 < 1e-3, "{f1}/{f2} {ch} f1 err {e_f1}");
            assert!(e_f2 < 1e-3, "{f1}/{f2} {ch} f2 err {e_f2}");
            assert!(e_ratio < 5e-3, "{f1}/{f2} {ch} ratio err {e_ratio}");
        }
        // Both tones whirl forward: the full spectrum sees f2 at +f2.
        let e_whirl = rel(g("freq_async_whirl_hz"), f2);
        assert!(e_whirl < 1e-3, "{f1}/{f2} whirl freq err {e_whirl}");
        assert!(rel(g("amp_fwd_async") / g("amp_fwd_1x"), G2 / G1) < 5e-3);
        // Lobed (paper: petal orbit whenever ω2 ≠ ω1), with the radius
        // modulated at |f2 − f1| (exact for eq. 8: |P|² = γ1² + γ2² + 2γ1γ2 cos(Δω t)).
        assert_eq!(g("orbit_shape_code"), 2.0, "{f1}/{f2}");
        let lobes = (f2 - f1).abs() / f1;
        let e_lobes = rel(g("orbit_lobes_per_rev"), lobes);
        eprintln!(
            "V12 {f1}/{f2}: lobes/rev {} (exact {lobes:.4}), err {e_lobes:.2e}",
            g("orbit_lobes_per_rev")
        );
        // r(t) = |P| is not a pure cosine (its harmonics are ~γ2/γ1 smaller),
        // the fundamental sits exactly at Δf; 1 % covers the Hann estimator's
        // leakage from those harmonics.
        assert!(e_lobes < 1e-2, "{f1}/{f2} lobes err {e_lobes}");
        assert_eq!(g("whirl_dir_code"), 1.0);
    }
}

/// The same recovery without using the speed: Hann spectrum of x, the two
/// largest peaks refined by the exact three-bin estimator.
#[test]
fn v12_plain_spectrum_recovers_both_tones_without_speed() {
    for &(f1, f2, dur) in CASES {
        let t = times((dur * FS_HZ) as usize, FS_HZ);
        let (x, _) = eq8(&t, G1, f1, G2, f2);
        let s = amplitude_spectrum(&x, FS_HZ, Window::Hann).unwrap();
        let a = s.amplitudes();
        let mut peaks: Vec<_> = local_maxima(&a, 2, a.len() - 1)
            .into_iter()
            .map(|k| refine_peak(&s, k))
            .collect();
        peaks.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
        let (p1, p2) = (peaks[0], peaks[1]);
        let (e1, e2) = (rel(p1.freq, f1), rel(p2.freq, f2));
        let e_ratio = rel(p2.amplitude / p1.amplitude, G2 / G1);
        eprintln!("V12 spectrum {f1}/{f2}: rel err f1 {e1:.2e}, f2 {e2:.2e}, ratio {e_ratio:.2e}");
        assert!(e1 < 1e-3 && e2 < 1e-3, "{f1}/{f2}: {} {}", p1.freq, p2.freq);
        assert!(e_ratio < 5e-3, "{f1}/{f2}: ratio err {e_ratio}");
    }
}

/// `ω2 = −ω1`: the paper's ellipse. The reverse component γ2 at −1X must be
/// reported by the full spectrum: amp_rev_1x = γ2, amp_fwd_1x = γ1,
/// reverse-energy fraction γ2²/(γ1² + γ2²) = 0.1, directivity (γ1 − γ2)/(γ1 + γ2) = 0.5.
#[test]
fn v12_counter_rotating_tone_is_reported_as_reverse_whirl() {
    for &f1 in &[70.0, 100.0] {
        let t = times(10_000, FS_HZ);
        let (x, y) = eq8(&t, G1, f1, G2, -f1);
        let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: f1 }).unwrap();
        let g = |n: &str| f.get(n).unwrap();
        // Both components sit on exact bins of the order spectrum: only
        // interpolation error (~1e-5) remains; 0.5 % is the V12 ratio target.
        assert!(rel(g("amp_rev_1x"), G2) < 5e-3, "{}", g("amp_rev_1x"));
        assert!(rel(g("amp_fwd_1x"), G1) < 5e-3, "{}", g("amp_fwd_1x"));
        assert!((g("frac_energy_reverse") - 0.1).abs() < 1e-3);
        assert!((g("dir_index_1x") - 0.5).abs() < 2e-3);
        assert_eq!(g("orbit_shape_code"), 1.0, "ellipse");
        // Radius of an ellipse peaks twice per revolution.
        assert!((g("orbit_lobes_per_rev") - 2.0).abs() < 1e-3);
    }
}

/// Pure backward whirl and backward asynchronous whirl are signed negative.
#[test]
fn backward_whirl_is_detected() {
    let t = times(10_000, FS_HZ);
    // Synchronous backward whirl with a small forward part.
    let (x, y) = eq8(&t, G2, 70.0, G1, -70.0);
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    assert_eq!(f.get("whirl_dir_code"), Some(-1.0));
    assert!((f.get("dir_index_1x").unwrap() + 0.5).abs() < 2e-3);
    // Dry-whip-like: 1X forward plus a dominant reverse whirl at 80.7 Hz.
    let (x, y) = eq8(&t, G2, 100.0, G1, -80.7);
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 100.0 }).unwrap();
    let fa = f.get("freq_async_whirl_hz").unwrap();
    assert!(rel(fa, -80.7) < 1e-3, "{fa}");
    assert!(rel(f.get("amp_rev_async").unwrap(), G1) < 5e-3);
    assert!(f.get("dir_index_async").unwrap() < -0.99);
    assert_eq!(f.get("whirl_dir_code"), Some(-1.0));
}

/// V12 under measurement noise (40 dB SNR, 8 seeds). Expected scatter: per
/// channel power (γ1² + γ2²)/2 = 5e-6, σ = 2.2e-5, N ≈ 9 400 samples analysed
/// → amplitude noise σ_A ≈ σ·√(3/N) ≈ 4e-7 = 0.04 % of γ2; the ratio error
/// is of order 0.05 % (1σ) and the frequency error ≈ 0.04 % of a 1 Hz bin.
/// Measured worst over the 16 runs: ratio 0.11 %, frequency 1e-5; the V12
/// targets (0.1 % frequency, 0.5 % ratio) stay ≥ 4× the worst case.
#[test]
fn v12_holds_at_40db_snr() {
    let mut worst = (0.0f64, 0.0f64);
    for seed in 1..=8u64 {
        for &(f1, f2, dur) in &CASES[..2] {
            let t = times((dur * FS_HZ) as usize, FS_HZ);
            let (mut x, mut y) = eq8(&t, G1, f1, G2, f2);
            let mut n = Noise::new(seed);
            add_noise(&mut x, 40.0, &mut n);
            add_noise(&mut y, 40.0, &mut n);
            let f =
                compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: f1 }).unwrap();
            let g = |n: &str| f.get(n).unwrap();
            let e_f2 = rel(g("x_freq_async_hz"), f2);
            let e_ratio = rel(g("x_ratio_async_1x"), G2 / G1);
            worst = (worst.0.max(e_f2), worst.1.max(e_ratio));
            assert!(e_f2 < 1e-3, "seed {seed} {f1}/{f2}: f2 err {e_f2}");
            assert!(e_ratio < 5e-3, "seed {seed} {f1}/{f2}: ratio err {e_ratio}");
            assert_eq!(g("orbit_shape_code"), 2.0);
        }
    }
    eprintln!(
        "V12 40 dB worst: f2 rel err {:.2e}, ratio rel err {:.2e}",
        worst.0, worst.1
    );
}
