//! The whole measurement chain of one scenario, from the solver's motion at
//! the simulation rate to the recorded channels at the output rate:
//! speed-fluctuation time warp → probe projection → runout → casing radial
//! component (→ acceleration), housing acceleration → anti-alias
//! decimation → noise (relative, then the absolute floor) → ADC.
//!
//! The random streams are those of [`crate::seeding`]:
//! `(seed, SpeedFluctuation, index)` for the warp,
//! `(seed, Noise(channel.code()), index)` per channel for the white and
//! pink noise and `(seed, NoiseFloor(channel.code()), index)` for its
//! absolute floor, so every channel's noise is independent of the others
//! and of the order of processing.

use crate::antialias::AntiAlias;
use crate::categories::CasingQuantity;
use crate::measurement::Measurement;
use crate::noise::resample;
use crate::scenario::ScenarioParams;
use crate::seeding::{Purpose, stream_for_attempt};
use crate::sensors::{
    Channel, acceleration_from_displacement, keyphasor_indices, probe_pair, radial_component,
    ring_node_angle_rad, shaft_angle_rad,
};
use std::f64::consts::TAU;

/// The solver's output over the record, at the simulation rate, with
/// [`margin_samples`] extra samples at each end (dropped after filtering).
#[derive(Debug, Clone, Copy)]
pub struct Motion<'a> {
    /// Simulation rate, Hz.
    pub fs_hz: f64,
    /// Simulated time of the first sample (margin included), s: the shaft
    /// angle is `2π · speed · t` from the run's start, so the keyphasor and
    /// runout phases are those of the absolute shaft angle.
    pub start_time_s: f64,
    /// Disk centre x, m.
    pub disk_x_m: &'a [f64],
    /// Disk centre y, m.
    pub disk_y_m: &'a [f64],
    /// `(ux, uy)` of each casing sensor node, in the order of
    /// [`Measurement::casing_nodes`], m.
    pub casing_xy_m: &'a [(&'a [f64], &'a [f64])],
    /// Horizontal (x) absolute displacement of each bearing housing with an
    /// accelerometer (bearings 1, 2, ...), m; empty when none is recorded.
    pub housing_x_m: &'a [&'a [f64]],
}

/// What the sensors recorded, at the output rate.
#[derive(Debug, Clone, PartialEq)]
pub struct Recorded {
    /// Disk probe A (at the probe angle), m.
    pub disk_a_m: Vec<f64>,
    /// Disk probe B (at the probe angle + 90°), m.
    pub disk_b_m: Vec<f64>,
    /// One radial signal per casing node, m or m/s² (see
    /// [`Measurement::casing_quantity`]).
    pub casing: Vec<Vec<f64>>,
    /// One horizontal acceleration per bearing housing, m/s² (empty when
    /// the recipe records none).
    pub housing: Vec<Vec<f64>>,
    /// Keyphasor pulse sample indices (empty if the keyphasor is off).
    pub keyphasor: Vec<usize>,
    /// Samples clipped by the ADCs, all channels.
    pub clipped_samples: usize,
}

/// Samples to simulate beyond each end of the record for decimation
/// factor `factor`: half the anti-alias filter, rounded up to a whole
/// number of output samples.
pub fn margin_samples(factor: usize) -> usize {
    let half = AntiAlias::new(factor).edge_samples_in();
    half.div_ceil(factor.max(1)) * factor.max(1)
}

/// Runs the chain for scenario `params` (candidate `params.attempt`) of a
/// recipe with master seed `seed`, decimating by `factor`. The motion
/// arrays must be equally long, `margin_samples(factor)` longer than the
/// record at each end; the returned channels cover the record only.
pub fn record(
    measurement: &Measurement,
    params: &ScenarioParams,
    seed: u64,
    factor: usize,
    motion: &Motion,
) -> Recorded {
    let n = motion.disk_x_m.len();
    let fs = motion.fs_hz;
    let (index, attempt) = (params.scenario_index, params.attempt);
    let warp = {
        let mut rng = stream_for_attempt(seed, Purpose::SpeedFluctuation, index, attempt);
        measurement.speed_fluctuation.time_warp_s(n, fs, &mut rng)
    };
    let warped = |x: &[f64]| {
        if measurement.speed_fluctuation.is_off() {
            x.to_vec()
        } else {
            resample(x, fs, &warp)
        }
    };
    let absolute: Vec<f64> = warp.iter().map(|t| t + motion.start_time_s).collect();
    let theta = shaft_angle_rad(params.speed_hz, 0.0, &absolute);
    let filter = AntiAlias::new(factor);
    let drop = margin_samples(factor) / factor.max(1);
    let finish = |x: Vec<f64>| -> Vec<f64> {
        let y = filter.decimate(&x);
        let end = y.len().saturating_sub(drop);
        y[drop.min(end)..end].to_vec()
    };
    let (x, y) = (warped(motion.disk_x_m), warped(motion.disk_y_m));
    let alpha = measurement.disk_probe_angle_rad;
    let (mut a, mut b) = probe_pair(&x, &y, alpha);
    measurement.runout.apply(&mut a, &theta, alpha);
    measurement.runout.apply(&mut b, &theta, alpha + TAU / 4.0);
    let noisy = |signal: Vec<f64>, channel: Channel, noise: &crate::measurement::ChannelNoise| {
        let mut s = finish(signal);
        let code = channel.code();
        let mut rng = stream_for_attempt(seed, Purpose::Noise(code), index, attempt);
        let mut floor_rng = stream_for_attempt(seed, Purpose::NoiseFloor(code), index, attempt);
        let clipped = noise.apply(&mut s, measurement.sample_rate_hz, &mut rng, &mut floor_rng);
        (s, clipped)
    };
    let (disk_a_m, c1) = noisy(a, Channel::DiskA, &measurement.disk);
    let (disk_b_m, c2) = noisy(b, Channel::DiskB, &measurement.disk);
    let mut clipped_samples = c1 + c2;
    let mut casing = Vec::with_capacity(motion.casing_xy_m.len());
    for (&node, (ux, uy)) in measurement.casing_nodes.iter().zip(motion.casing_xy_m) {
        let angle = ring_node_angle_rad(node, params.casing_circumferential_elements);
        let mut r = radial_component(&warped(ux), &warped(uy), angle);
        if measurement.casing_quantity == CasingQuantity::Acceleration {
            r = acceleration_from_displacement(&r, fs);
        }
        let channel = Channel::Casing { node: node as u32 };
        let (s, c) = noisy(r, channel, &measurement.casing);
        clipped_samples += c;
        casing.push(s);
    }
    let mut housing = Vec::new();
    if let Some(noise) = &measurement.housing {
        for (b, x) in motion.housing_x_m.iter().enumerate() {
            let a = acceleration_from_displacement(&warped(x), fs);
            let channel = Channel::Housing {
                bearing: b as u32 + 1,
            };
            let (s, c) = noisy(a, channel, noise);
            clipped_samples += c;
            housing.push(s);
        }
    }
    let keyphasor = if measurement.keyphasor {
        let step = factor.max(1);
        let out_theta: Vec<f64> = theta
            .iter()
            .step_by(step)
            .skip(drop)
            .take(disk_a_m.len())
            .copied()
            .collect();
        keyphasor_indices(&out_theta, measurement.keyphasor_mark_angle_rad)
    } else {
        Vec::new()
    };
    Recorded {
        disk_a_m,
        disk_b_m,
        casing,
        housing,
        keyphasor,
        clipped_samples,
    }
}
