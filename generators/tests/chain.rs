//! The whole measurement chain on a synthetic orbit: exact where no noise is
//! configured, deterministic where it is.

use generators::chain::{Motion, Recorded, margin_samples, record};
use generators::{Recipe, Sampler};
use std::f64::consts::TAU;

const RECIPE: &str = r#"
description = "chain"
scenarios = 4
seed = 5
model = "rigid-ring"
[operation]
speed_hz = 50.0
[simulation]
record_s = 1.0
[output]
sample_rate_hz = 2500.0
window_s = 0.5
[sensors]
disk_probe_angle_rad = 0.5
casing_nodes = [0, 16]
casing_quantity = "displacement"
keyphasor_mark_angle_rad = 3.204424506661589  # 2π · 0.51
"#;

struct Orbit {
    x: Vec<f64>,
    y: Vec<f64>,
    ring: Vec<f64>,
    zero: Vec<f64>,
}

/// Forward circular whirl of radius 1 mm at 50 Hz, phase 0.3, sampled at
/// 10 kHz over 1 s plus the margins; the ring moves 10 µm in x at 100 Hz.
fn orbit(margin: usize) -> (Orbit, f64) {
    let fs = 10_000.0;
    let n = 10_000 + 2 * margin;
    let t0 = 2.0 - margin as f64 / fs;
    let t = |i: usize| t0 + i as f64 / fs;
    let o = Orbit {
        x: (0..n)
            .map(|i| 1e-3 * (TAU * 50.0 * t(i) + 0.3).cos())
            .collect(),
        y: (0..n)
            .map(|i| 1e-3 * (TAU * 50.0 * t(i) + 0.3).sin())
            .collect(),
        ring: (0..n).map(|i| 1e-5 * (TAU * 100.0 * t(i)).cos()).collect(),
        zero: vec![0.0; n],
    };
    (o, t0)
}

#[test]
fn a_noiseless_chain_reads_the_exact_projections_and_keyphasor() {
    let rec = run_on_orbit(&format!("{RECIPE}{FLOORS_OFF}"), &[(1, 0)]).remove(0);
    let plan = Recipe::from_toml_str(RECIPE).unwrap().output_plan();
    assert_eq!(rec.disk_a_m.len(), plan.record_samples);
    // Record starts at t = 2 s; probe A at α = 0.5 reads r cos(ωt + 0.3 − α).
    for (k, (a, b)) in rec.disk_a_m.iter().zip(&rec.disk_b_m).enumerate() {
        let t = 2.0 + k as f64 / 2500.0;
        let ph = TAU * 50.0 * t + 0.3 - 0.5;
        // Filter gain within 2.1e-4 of 1 at 50 Hz: 1e-3 · 3e-4 bound.
        assert!((a - 1e-3 * ph.cos()).abs() < 3e-7, "{k}");
        assert!((b - 1e-3 * (ph - TAU / 4.0).cos()).abs() < 3e-7, "{k}");
    }
    // Node 0 (+x) sees the ring's x motion radially; node 16 of 64 (+y)
    // sees none of it.
    assert!((rec.casing[0][0] - 1e-5 * (TAU * 100.0 * 2.0f64).cos()).abs() < 1e-8);
    assert!(rec.casing[1].iter().all(|v| v.abs() < 1e-15));
    // Keyphasor: the shaft angle 2π·50·t passes the mark (2π · 0.51) at
    // t = 2 + (j + 0.51)/50, i.e. output sample 50 j + 25.5, so the pulse is
    // sample 50 j + 26 (the mark is placed between samples: a crossing
    // exactly on a sample would be decided by rounding).
    let want: Vec<usize> = (0..50).map(|j| 50 * j + 26).collect();
    assert_eq!(rec.keyphasor, want);
    assert_eq!(rec.clipped_samples, 0);
}

/// [`RECIPE`] with both noise floors off (they are on by default).
const FLOORS_OFF: &str = "[noise.disk]\nfloor_rms_m = 0.0\n[noise.casing]\nfloor_rms_m = 0.0\n";

/// [`RECIPE`] with every noise model on, `floor` the extra line of both
/// `noise.disk` and `noise.casing` (empty: the default floors).
fn noisy_recipe(floor: &str) -> String {
    format!(
        "{RECIPE}[noise.disk]\nwhite_snr_db = 20.0\npink_snr_db = 30.0\nadc = {{ bits = 12, full_scale_m = 0.004 }}\n{floor}\n\
         [noise.casing]\nwhite_snr_db = 10.0\n{floor}\n[noise.speed_fluctuation]\nsinusoid_fraction = 0.003\nsinusoid_hz = 1.0\n\
         [noise.runout]\nharmonics = [{{ order = 1, amplitude_m = 1e-5, phase_rad = 0.0 }}]\n"
    )
}

/// Runs the chain of `recipe` (validated) on the synthetic orbit, both
/// casing sensors seeing the ring, for each `(scenario, attempt)`.
fn run_on_orbit(recipe: &str, picks: &[(u64, u32)]) -> Vec<Recorded> {
    let r = Recipe::from_toml_str(recipe).unwrap();
    r.validate().unwrap();
    let plan = r.output_plan();
    let s = Sampler::new(&r);
    let (o, t0) = orbit(margin_samples(plan.decimation_factor));
    let casing = [(&o.ring[..], &o.zero[..]), (&o.ring[..], &o.zero[..])];
    let motion = Motion {
        fs_hz: 10_000.0,
        start_time_s: t0,
        disk_x_m: &o.x,
        disk_y_m: &o.y,
        casing_xy_m: &casing,
        housing_x_m: &[],
    };
    picks
        .iter()
        .map(|&(i, attempt)| {
            let p = s.sample_attempt(i, attempt);
            let m = s.measurement(i, attempt);
            record(&m, &p, r.seed, plan.decimation_factor, &motion)
        })
        .collect()
}

#[test]
fn a_noisy_chain_is_deterministic_per_scenario_and_attempt() {
    let runs = run_on_orbit(&noisy_recipe(""), &[(2, 0), (2, 0), (3, 0), (2, 1)]);
    let first = &runs[0];
    assert_eq!(first, &runs[1]);
    assert_ne!(first.disk_a_m, runs[2].disk_a_m);
    assert_ne!(first.disk_a_m, runs[3].disk_a_m);
    // Two casing channels with identical motion get independent noise.
    assert_ne!(first.casing[0], first.casing[1]);
    // 50 revolutions still give 50 pulses under a 0.3 % speed wobble (the
    // warp moves them by at most 0.003/(2π · 1 Hz) s = 1.2 samples, and the
    // first and last pulses sit 25 samples from the ends).
    assert_eq!(first.keyphasor.len(), 50);
}

/// FNV-1a over the bits of every recorded sample, the pulse indices and
/// the clip count: a fingerprint that changes if any value changes.
fn digest(rec: &Recorded) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |w: u64| {
        for b in w.to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    let channels = [&rec.disk_a_m, &rec.disk_b_m]
        .into_iter()
        .chain(rec.casing.iter());
    for x in channels.flatten() {
        eat(x.to_bits());
    }
    rec.keyphasor.iter().for_each(|&i| eat(i as u64));
    eat(rec.clipped_samples as u64);
    h
}

/// The noisy chain's output bits as they were before the absolute noise
/// floor existed (commit af1f2fe): with the floor off, adding it must not
/// move the numbers of the other models.
#[test]
fn with_the_floor_off_the_noisy_chain_output_is_as_before() {
    let runs = run_on_orbit(&noisy_recipe("floor_rms_m = 0.0"), &[(2, 0), (3, 1)]);
    let digests: Vec<u64> = runs.iter().map(digest).collect();
    assert_eq!(digests, [0x36e6_9df5_386f_9e26, 0x7e56_9a5f_ba4c_8006]);
}
