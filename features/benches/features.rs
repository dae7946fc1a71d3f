//! Benchmark: every indicator for 1 s of 4 channels at 10 kHz
//! (two x/y probe pairs, e.g. disk and casing). Target: under 2 ms.
//!
//! Run: `cargo bench -p rubgen-features --bench features`.

use criterion::{Criterion, criterion_group, criterion_main};
use features::{AngleReference, FeatureExtractor};
use std::f64::consts::PI;
use std::hint::black_box;

const FS_HZ: f64 = 10_000.0;
const SPEED_HZ: f64 = 70.0;

/// Rub-like signals: 1X, 2X, an asynchronous 78.7 Hz component, a 1/3X
/// component and a little deterministic pseudo-noise.
fn channel(phase: f64, scale: f64) -> Vec<f64> {
    let mut s: u64 = 0x2545_F491_4F6C_DD1D ^ phase.to_bits();
    (0..10_000)
        .map(|n| {
            let t = n as f64 / FS_HZ;
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let noise = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            scale
                * ((2.0 * PI * SPEED_HZ * t + phase).cos()
                    + 0.3 * (4.0 * PI * SPEED_HZ * t + 2.0 * phase).cos()
                    + 0.4 * (2.0 * PI * 78.7 * t + phase).cos()
                    + 0.1 * (2.0 * PI * SPEED_HZ / 3.0 * t).cos()
                    + 0.05 * noise)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let pairs = [
        (channel(0.0, 1e-3), channel(-PI / 2.0, 1e-3)),
        (channel(0.3, 2e-5), channel(0.3 - PI / 2.0, 2e-5)),
    ];
    let reference = AngleReference::Speed { speed_hz: SPEED_HZ };
    let mut ex = FeatureExtractor::new();
    c.bench_function("features 4 ch x 1 s @ 10 kHz (2 probe pairs)", |b| {
        b.iter(|| {
            for (x, y) in &pairs {
                black_box(
                    ex.compute(black_box(x), black_box(y), FS_HZ, reference)
                        .unwrap(),
                );
            }
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
