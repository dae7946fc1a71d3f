//! An extractor's results must not depend on what it computed before: the
//! dataset generator gives each worker thread one extractor for all the
//! slots it happens to run, so any dependence on that history would make
//! datasets depend on the thread count and the scheduling.
//!
//! Reference: a fresh extractor's values, compared bit for bit, over 60
//! speeds from 30 to 130 Hz (so 60 different analysis lengths). Before the
//! extractor renewed its FFT planners per analysis shape, 3 of these 60
//! differed in the last digits after the earlier ones had been computed.

use features::{AngleReference, FeatureExtractor};
use std::f64::consts::PI;

const FS_HZ: f64 = 2500.0;

/// One second of a forward orbit with a sub-synchronous and a 2X tone.
fn orbit(speed_hz: f64) -> (Vec<f64>, Vec<f64>) {
    let t = |i: usize| i as f64 / FS_HZ;
    let w = 2.0 * PI * speed_hz;
    let x = (0..2500)
        .map(|i| (w * t(i)).cos() + 0.1 * (0.43 * w * t(i)).cos())
        .collect();
    let y = (0..2500)
        .map(|i| (w * t(i)).sin() + 0.05 * (2.0 * w * t(i)).sin())
        .collect();
    (x, y)
}

#[test]
fn results_do_not_depend_on_earlier_work() {
    // Speeds spread over 30..130 Hz by the golden ratio (no RNG needed).
    let speeds = (0..60).map(|i| 30.0 + 100.0 * (f64::from(i) * 0.618_033_988_7).fract());
    let mut shared = FeatureExtractor::new();
    for speed_hz in speeds {
        let (x, y) = orbit(speed_hz);
        let reference = AngleReference::Speed { speed_hz };
        let fresh = FeatureExtractor::new()
            .compute(&x, &y, FS_HZ, reference)
            .expect("a valid orbit");
        let reused = shared
            .compute(&x, &y, FS_HZ, AngleReference::Speed { speed_hz })
            .expect("a valid orbit");
        for ((name, a), (_, b)) in reused.entries.iter().zip(&fresh.entries) {
            assert!(
                a.to_bits() == b.to_bits(),
                "{speed_hz} Hz, {name}: {a} after earlier work, {b} fresh"
            );
        }
    }
}
