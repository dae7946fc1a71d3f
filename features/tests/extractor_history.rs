//! An extractor's results must not depend on what it computed before: the
//! dataset generator gives each worker thread one extractor (plan caches)
//! for all the slots it happens to run, so any dependence on that history
//! would make datasets depend on the thread count and the scheduling.
//! Reference: a fresh extractor's values, compared bit for bit.

use features::{AngleReference, FeatureExtractor, FeatureValues};
use std::f64::consts::PI;

/// A two-tone orbit of `n` samples at 2500 Hz (the generator's output rate).
fn orbit(n: usize, speed_hz: f64) -> (Vec<f64>, Vec<f64>) {
    let t = |i: usize| i as f64 / 2500.0;
    let x = (0..n)
        .map(|i| (2.0 * PI * speed_hz * t(i)).cos() + 0.2 * (2.0 * PI * 37.3 * t(i) + 0.4).cos())
        .collect();
    let y = (0..n)
        .map(|i| (2.0 * PI * speed_hz * t(i)).sin() + 0.1 * (2.0 * PI * 91.7 * t(i)).sin())
        .collect();
    (x, y)
}

fn values(ex: &mut FeatureExtractor, n: usize, speed_hz: f64) -> FeatureValues {
    let (x, y) = orbit(n, speed_hz);
    ex.compute(&x, &y, 2500.0, AngleReference::Speed { speed_hz })
        .expect("a valid orbit")
}

#[test]
fn results_do_not_depend_on_earlier_work() {
    let cases = [(2500, 70.0), (2048, 55.5), (3001, 101.0), (2500, 43.2)];
    let fresh: Vec<FeatureValues> = cases
        .iter()
        .map(|&(n, s)| values(&mut FeatureExtractor::new(), n, s))
        .collect();
    // One extractor, the cases in two different orders, twice over.
    for order in [[0, 1, 2, 3], [3, 2, 1, 0]] {
        let mut ex = FeatureExtractor::new();
        for _ in 0..2 {
            for &k in &order {
                let (n, s) = cases[k];
                let v = values(&mut ex, n, s);
                for ((name, a), (_, b)) in v.entries.iter().zip(&fresh[k].entries) {
                    assert!(
                        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                        "case {k}, {name}: {a} after earlier work, {b} fresh"
                    );
                }
            }
        }
    }
}
