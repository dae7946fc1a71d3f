//! Sensors: what a displacement probe, a casing sensor and a keyphasor read
//! from the simulated motion. Pure functions on sample arrays.
//!
//! Conventions (the pipeline must feed the solver's arrays in them): x, y
//! are the fixed lateral axes; angles are measured from +x towards +y;
//! casing ring node `i` of `n` sits at angle `2π i / n`.

use std::f64::consts::{PI, TAU};

/// A measurement channel, for noise-stream derivation
/// ([`crate::seeding::Purpose::Noise`]): every channel of a scenario has its
/// own noise stream, so adding a channel never changes another's noise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Disk probe A (at the probe angle α).
    DiskA,
    /// Disk probe B (at α + 90°).
    DiskB,
    /// The casing sensor at ring node `node`.
    Casing {
        /// Ring node index.
        node: u32,
    },
    /// The accelerometer on bearing `bearing`'s housing (1 or 2).
    Housing {
        /// Bearing number, 1-based.
        bearing: u32,
    },
}

impl Channel {
    /// Stable code (enters the noise key). Never renumber.
    pub fn code(self) -> u32 {
        match self {
            Channel::DiskA => 0,
            Channel::DiskB => 1,
            Channel::Casing { node } => 1024 + node,
            Channel::Housing { bearing } => 4096 + bearing,
        }
    }
}

/// The reading of a displacement probe at `angle_rad`: the projection of the
/// disk displacement on the probe axis, `x cos α + y sin α`, m.
pub fn probe_reading(x_m: &[f64], y_m: &[f64], angle_rad: f64) -> Vec<f64> {
    let (s, c) = angle_rad.sin_cos();
    x_m.iter().zip(y_m).map(|(x, y)| c * x + s * y).collect()
}

/// The usual orthogonal probe pair at `angle_rad` and `angle_rad + π/2`
/// (A, B). At angle 0 they read x and y.
pub fn probe_pair(x_m: &[f64], y_m: &[f64], angle_rad: f64) -> (Vec<f64>, Vec<f64>) {
    (
        probe_reading(x_m, y_m, angle_rad),
        probe_reading(x_m, y_m, angle_rad + PI / 2.0),
    )
}

/// Angle of casing ring node `node` out of `nodes`, rad.
pub fn ring_node_angle_rad(node: usize, nodes: usize) -> f64 {
    TAU * node as f64 / nodes as f64
}

/// Radial component (outward positive) of a ring node's x/y motion at the
/// node angle: `ux cos θ + uy sin θ`.
pub fn radial_component(ux: &[f64], uy: &[f64], node_angle_rad: f64) -> Vec<f64> {
    probe_reading(ux, uy, node_angle_rad)
}

/// Acceleration from displacement by the central second difference
/// `(x[n+1] − 2x[n] + x[n−1]) · fs²`; the two end samples copy their
/// neighbours. For a sinusoid of frequency f it returns
/// `−(2 fs sin(π f / fs))² x` instead of `−(2πf)² x`: a relative
/// amplitude error of `(2πf/fs)²/12` to leading order (0.1 % at f = fs/90,
/// 1.2 % at 600 Hz with fs = 10 kHz), no phase error. Use it at the
/// simulation rate, before decimation; where the solver can give the
/// acceleration exactly (from its modal state), prefer that.
pub fn acceleration_from_displacement(x_m: &[f64], fs_hz: f64) -> Vec<f64> {
    let n = x_m.len();
    if n < 3 {
        return vec![0.0; n];
    }
    let fs2 = fs_hz * fs_hz;
    let mut a = vec![0.0; n];
    for i in 1..n - 1 {
        a[i] = (x_m[i + 1] - 2.0 * x_m[i] + x_m[i - 1]) * fs2;
    }
    a[0] = a[1];
    a[n - 1] = a[n - 2];
    a
}

/// Shaft angle per sample for a constant speed: `θ(t) = 2π f t + θ₀` at the
/// instants `t_s` (plain `n / fs`, or the warped instants of
/// [`crate::noise::SpeedFluctuation::time_warp_s`]).
pub fn shaft_angle_rad(speed_hz: f64, phase_rad: f64, t_s: &[f64]) -> Vec<f64> {
    t_s.iter().map(|t| TAU * speed_hz * t + phase_rad).collect()
}

/// Sample instants `n / fs`, s, for `n` samples.
pub fn sample_times_s(n: usize, fs_hz: f64) -> Vec<f64> {
    (0..n).map(|i| i as f64 / fs_hz).collect()
}

/// Keyphasor: the sample indices of the once-per-revolution pulses. The
/// mark at `mark_angle_rad` on the shaft passes the pickup whenever
/// `θ − mark` crosses a multiple of 2π upwards; the pulse is the first
/// sample at or after the crossing (`shaft_angle_rad` must be increasing).
pub fn keyphasor_indices(shaft_angle_rad: &[f64], mark_angle_rad: f64) -> Vec<usize> {
    let revs = |theta: f64| ((theta - mark_angle_rad) / TAU).floor();
    let mut out = Vec::new();
    let Some(&first) = shaft_angle_rad.first() else {
        return out;
    };
    // A pulse exactly at the first sample counts.
    if ((first - mark_angle_rad) / TAU).fract() == 0.0 {
        out.push(0);
    }
    for (i, pair) in shaft_angle_rad.windows(2).enumerate() {
        if revs(pair[1]) > revs(pair[0]) {
            out.push(i + 1);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn probe_at_45_degrees_reads_the_projection() {
        let (a, b) = probe_pair(&[1.0], &[0.0], PI / 4.0);
        assert!((a[0] - 0.5f64.sqrt()).abs() < 1e-15);
        assert!((b[0] + 0.5f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn keyphasor_counts_one_pulse_per_revolution() {
        // 10 Hz, fs 1 kHz, 1 s: mark at 0, θ₀ = 0 → pulses at 0, 100, ..., 900.
        let theta = shaft_angle_rad(10.0, 0.0, &sample_times_s(1000, 1000.0));
        let k = keyphasor_indices(&theta, 0.0);
        assert_eq!(k.len(), 10);
        for (j, &i) in k.iter().enumerate() {
            assert!(i.abs_diff(100 * j) <= 1, "{k:?}");
        }
    }
}
