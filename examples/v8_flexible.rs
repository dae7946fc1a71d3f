//! V8 figures for the flexible casing (the assertions are in
//! `tests/rub/time_step.rs`): 1X amplitude and dominant asynchronous peak of the disk's
//! y displacement at dt = 1e-4, 5e-5 and 2.5e-5 s, for the 70 Hz and
//! 100 Hz concentric rubbing states of the test.
//!
//! `cargo run --release --example v8_flexible [-- --settle S] [--dts A,B,..]`:
//! `--settle` sets the minimum settling time before the analysis window
//! (default 1 s), to see whether the asynchronous component is sustained or
//! a decaying transient; `--dts` lists the steps to compare (default
//! 1e-4,5e-5,2.5e-5 s).

use rubgen::contact::ClearanceGeometry;
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::pipeline::{SpectralPeak, spectral_peaks};
use rubgen::solve::rub::{
    FlexibleCasing, Integration, RubScenario, Start, Stator, defaults, simulate,
};
use std::time::Instant;

fn case(speed_hz: f64, unbalance_kgm: f64, dt_s: f64, settle_s: f64) -> RubScenario {
    let casing = Stator::FlexibleCasing(FlexibleCasing::with_defaults(
        CasingParams::default(),
        0.02,
        ClearanceGeometry::concentric(),
    ));
    RubScenario::builder(Rotor::paper_default(), casing, speed_hz)
        .unbalance_kgm(unbalance_kgm)
        .integration(Integration {
            dt_s,
            min_settle_s: settle_s,
            max_duration_s: settle_s + 4.0,
            start: Start::LinearSteadyState,
            ..Integration::default()
        })
        .build()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let settle_s = args
        .iter()
        .position(|a| a == "--settle")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let dts: Vec<f64> = args
        .iter()
        .position(|a| a == "--dts")
        .and_then(|i| args.get(i + 1))
        .map(|s| s.split(',').filter_map(|v| v.parse().ok()).collect())
        .unwrap_or_else(|| vec![1e-4, 5e-5, 2.5e-5]);
    for (speed_hz, unbalance_kgm) in [(70.0, defaults::UNBALANCE_KGM), (100.0, 0.35)] {
        for &dt in &dts {
            let sc = case(speed_hz, unbalance_kgm, dt, settle_s);
            let t0 = Instant::now();
            let run = match simulate(&sc) {
                Ok(r) => r,
                Err(e) => {
                    println!("{speed_hz} Hz dt {dt:.1e}: {e}");
                    continue;
                }
            };
            let wall = t0.elapsed().as_secs_f64();
            let w = run.window_start;
            let peaks = spectral_peaks(&run.history.disk_y_m[w..], 1.0 / dt, 2.0, 16);
            let harmonic = |p: &SpectralPeak| {
                let k = (p.freq_hz / speed_hz).round();
                k >= 1.0 && (p.freq_hz - k * speed_hz).abs() < 0.3
            };
            let one_x = peaks.iter().find(|p| (p.freq_hz - speed_hz).abs() < 0.3);
            let asynchronous = peaks.iter().find(|p| !harmonic(p));
            println!(
                "{speed_hz} Hz U {unbalance_kgm} dt {dt:.1e} settle {settle_s} s: window {:.3}-{:.3} s, steady {}, contact {:.3}, \
                 1X {:?} m, async {:?}, {:.2} s wall ({:.2} sim s / wall s)",
                run.history.time_s[w],
                run.history.time_s[run.history.len() - 1],
                run.steady_state_reached,
                run.truth.contact_fraction,
                one_x.map(|p| p.amp_m),
                asynchronous.map(|p| (p.freq_hz, p.amp_m)),
                wall,
                run.stats.simulated_s / wall
            );
        }
    }
}
