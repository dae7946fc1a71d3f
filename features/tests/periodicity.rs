//! Periodicity from Poincaré samples (a 1/3X signal as at the
//! paper's eccentric 55 Hz reports period-3) and the paper's section 3.4
//! frequency clustering as a number.
//!
//! Reference: the signals are built with known commensurability, so the
//! period is exact by construction (a sum of orders j/3 repeats every 3
//! revolutions and no sooner when 1/3X is present).

mod common;
use common::{Noise, add_noise, eq8, rel, times};
use features::{AngleReference, compute_features};
use std::f64::consts::PI;

const FS_HZ: f64 = 10_000.0;

/// Forward-whirl components `(order, amplitude, phase)`.
fn whirl(t: &[f64], speed_hz: f64, comps: &[(f64, f64, f64)]) -> (Vec<f64>, Vec<f64>) {
    let z = |t: f64, f: fn(f64) -> f64| {
        comps
            .iter()
            .map(|(o, a, p)| a * f(2.0 * PI * o * speed_hz * t + p))
            .sum::<f64>()
    };
    (
        t.iter().map(|&t| z(t, f64::cos)).collect(),
        t.iter().map(|&t| z(t, f64::sin)).collect(),
    )
}

/// Paper, section 3.4.1 (eccentric, 55 Hz): 18.3, 36.7, 55, 73.3, 91.7 Hz.
const ECCENTRIC_55: [(f64, f64, f64); 5] = [
    (1.0 / 3.0, 1.0, 0.3),
    (2.0 / 3.0, 0.7, 1.9),
    (1.0, 0.5, -0.4),
    (4.0 / 3.0, 0.4, 2.5),
    (5.0 / 3.0, 0.3, -1.2),
];

#[test]
fn eccentric_55hz_family_is_period_3_and_clustered() {
    let t = times(20_000, FS_HZ);
    for (seed, snr_db) in [(0u64, f64::INFINITY), (5, 40.0), (6, 30.0), (7, 20.0)] {
        let (mut x, mut y) = whirl(&t, 55.0, &ECCENTRIC_55);
        if snr_db.is_finite() {
            let mut noise = Noise::new(seed);
            add_noise(&mut x, snr_db, &mut noise);
            add_noise(&mut y, snr_db, &mut noise);
        }
        let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 55.0 }).unwrap();
        let g = |n: &str| f.get(n).unwrap();
        eprintln!(
            "55 Hz SNR {snr_db} dB: period {} spread {:.3} mismatch {:.3} spacing {:.3} Hz count {}",
            g("period_n"),
            g("poincare_spread"),
            g("poincare_mismatch"),
            g("x_sideband_spacing_hz"),
            g("x_sideband_count")
        );
        assert_eq!(g("period_n"), 3.0, "SNR {snr_db}");
        assert_eq!(g("periodicity_code"), 0.0);
        // The dominant non-synchronous peak is 1/3X = 18.33 Hz.
        assert!(rel(g("x_freq_async_hz"), 55.0 / 3.0) < 1e-3);
        // Clustering: members 1/3, 2/3, 1, 4/3, 5/3 are spaced exactly f/3.
        assert!(rel(g("x_sideband_spacing_hz"), 55.0 / 3.0) < 1e-3);
        // Present combinations |m ± n/3|: 2/3, 4/3, 5/3 (1/3 is f_a itself, 1 is 1X).
        assert_eq!(g("x_sideband_count"), 3.0);
        // Family amplitude: √(1 + 0.49 + 0.16 + 0.09) on x (exact bins); 1 %
        // covers the 20 dB noise (σ_A ≈ 0.1 % of the family sum here).
        assert!(rel(g("x_amp_family_third"), (1.74f64).sqrt()) < 1e-2);
    }
}

/// A circular 1X orbit under 20 dB noise is still circular and period-1:
/// the band-limited orbit keeps 10 of 71 orders of the noise, so its radius
/// scatter (≈ 0.1·√(10/71) ≈ 0.04 of the radius) stays below the 0.1 limits.
#[test]
fn circular_orbit_at_20db_is_circular_and_period_1() {
    let t = times(10_000, FS_HZ);
    let (mut x, mut y) = whirl(&t, 70.0, &[(1.0, 1.0, 0.4)]);
    let mut noise = Noise::new(21);
    add_noise(&mut x, 20.0, &mut noise);
    add_noise(&mut y, 20.0, &mut noise);
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    let g = |n: &str| f.get(n).unwrap();
    eprintln!(
        "circular 20 dB: modulation {:.3} spread {:.3}",
        g("orbit_radius_modulation"),
        g("poincare_spread")
    );
    assert_eq!(g("orbit_shape_code"), 0.0);
    assert_eq!(g("period_n"), 1.0);
    assert_eq!(g("whirl_dir_code"), 1.0);
}

/// 1X, 2X and a reverse 1X are all integer orders: the orbit repeats every
/// revolution exactly; 30 dB noise leaves the Poincaré spread near 0.01.
#[test]
fn synchronous_orbit_is_period_1() {
    let t = times(10_000, FS_HZ);
    let (mut x, mut y) = whirl(
        &t,
        70.0,
        &[(1.0, 1.0, 0.0), (2.0, 0.3, 1.0), (-1.0, 0.2, 0.5)],
    );
    let mut noise = Noise::new(3);
    add_noise(&mut x, 30.0, &mut noise);
    add_noise(&mut y, 30.0, &mut noise);
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    assert_eq!(f.get("period_n"), Some(1.0));
}

/// 1/2X + 1X repeats every 2 revolutions exactly. The 1/2X amplitude sits on
/// an exact bin (M is a multiple of 6); 1e-3 covers the cubic interpolation
/// error (~1e-5) with margin.
#[test]
fn half_order_orbit_is_period_2() {
    let t = times(10_000, FS_HZ);
    let (x, y) = whirl(&t, 70.0, &[(0.5, 1.0, 0.2), (1.0, 0.8, 0.0)]);
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    assert_eq!(f.get("period_n"), Some(2.0));
    assert!(rel(f.get("x_amp_0_5x").unwrap(), 1.0) < 1e-3);
}

/// Eq. 8 with an irrational ratio f2/f1 = √2 never closes: the Poincaré
/// points lie on a circle of radius γ2 (quasi-periodic, roughness ≈ 0).
#[test]
fn incommensurate_two_tone_is_quasi_periodic() {
    let t = times(20_000, FS_HZ);
    let (x, y) = eq8(&t, 3.0, 70.0, 1.0, 70.0 * 2f64.sqrt());
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    eprintln!(
        "sqrt2: period {} mismatch {:.3} roughness {:.3}",
        f.get("period_n").unwrap(),
        f.get("poincare_mismatch").unwrap(),
        f.get("poincare_roughness").unwrap()
    );
    assert_eq!(f.get("period_n"), Some(0.0));
    assert_eq!(f.get("periodicity_code"), Some(1.0));
}

/// White noise alone: Poincaré points scatter (irregular).
#[test]
fn white_noise_is_irregular() {
    let mut noise = Noise::new(42);
    let x: Vec<f64> = (0..10_000).map(|_| noise.normal()).collect();
    let y: Vec<f64> = (0..10_000).map(|_| noise.normal()).collect();
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    eprintln!(
        "noise: roughness {:.3}",
        f.get("poincare_roughness").unwrap()
    );
    assert_eq!(f.get("period_n"), Some(0.0));
    assert_eq!(f.get("periodicity_code"), Some(2.0));
}

/// The paper's 78.7/70 orbit is within 0.06 % of the ratio 9/8, so over 1 s
/// (66 revolutions) it is indistinguishable from period-8 at the e_n ≤ 0.1
/// tolerance; over 4 s the drift shows and it is quasi-periodic. This
/// documents the resolution limit rather than hiding it.
#[test]
fn paper_78_7_over_70_needs_a_long_window_to_be_quasi_periodic() {
    let t = times(10_000, FS_HZ);
    let (x, y) = eq8(&t, 3.0, 70.0, 1.0, 78.7);
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    eprintln!(
        "78.7/70 1 s: period {} mismatch {:.3}",
        f.get("period_n").unwrap(),
        f.get("poincare_mismatch").unwrap()
    );
    let t = times(40_000, FS_HZ);
    let (x, y) = eq8(&t, 3.0, 70.0, 1.0, 78.7);
    let f = compute_features(&x, &y, FS_HZ, AngleReference::Speed { speed_hz: 70.0 }).unwrap();
    eprintln!(
        "78.7/70 4 s: period {} mismatch {:.3}",
        f.get("period_n").unwrap(),
        f.get("poincare_mismatch").unwrap()
    );
    assert_eq!(f.get("periodicity_code"), Some(1.0));
}
