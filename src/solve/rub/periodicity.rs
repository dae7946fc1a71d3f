//! Ground-truth periodicity from once-per-revolution (Poincaré) samples of
//! the noise-free disk orbit.
//!
//! The orbit is sampled at t_k = t₀ + k/f by linear interpolation between
//! steps. It is period-n (n = 1..=[`MAX_PERIOD`]) for the smallest n with
//! max_k |P_{k+n} − P_k| ≤ [`PERIOD_TOLERANCE`] × the orbit's mean radius
//! about its centre. Otherwise the points are sorted by angle about their
//! centroid: if their radius varies smoothly with angle (mean second
//! difference ≤ [`QUASI_ROUGHNESS`] of the mean radius) they lie on a closed
//! curve — quasi-periodic; else irregular.

use super::history::History;
use serde::Serialize;

/// Largest period tested, revolutions.
pub const MAX_PERIOD: usize = 8;
/// Relative mismatch accepted between points n revolutions apart. The
/// solution is noise-free, so a periodic orbit repeats to the residual
/// transient the steady-state detector tolerates (0.2 % of the radius, see
/// [`super::steady::SteadySettings`]); a looser tolerance would call a weak
/// incommensurate component (a 2 % side tone at 70 Hz, for example) a long
/// period.
pub const PERIOD_TOLERANCE: f64 = 2e-3;
/// Largest angle-sorted roughness still called quasi-periodic.
pub const QUASI_ROUGHNESS: f64 = 0.2;

/// Periodicity class of the orbit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Periodicity {
    /// Repeats every n revolutions.
    Period(u32),
    /// Once-per-revolution points on a closed curve.
    QuasiPeriodic,
    /// Neither.
    Irregular,
}

impl Periodicity {
    /// Label string: `period-n`, `quasi-periodic` or `irregular`.
    pub fn label(self) -> String {
        match self {
            Periodicity::Period(n) => format!("period-{n}"),
            Periodicity::QuasiPeriodic => "quasi-periodic".into(),
            Periodicity::Irregular => "irregular".into(),
        }
    }
}

/// Once-per-revolution disk positions in `history[start..]`.
pub fn poincare_points(h: &History, start: usize, speed_hz: f64) -> Vec<[f64; 2]> {
    let (t0, t1) = (h.time_s[start], h.time_s[h.len() - 1]);
    let period = 1.0 / speed_hz;
    let mut out = Vec::new();
    let mut i = start;
    let mut k = 0usize;
    loop {
        let t = t0 + k as f64 * period;
        if t > t1 {
            break;
        }
        while i + 1 < h.len() && h.time_s[i + 1] < t {
            i += 1;
        }
        let j = (i + 1).min(h.len() - 1);
        let span = h.time_s[j] - h.time_s[i];
        let w = if span > 0.0 {
            ((t - h.time_s[i]) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push([
            h.disk_x_m[i] + w * (h.disk_x_m[j] - h.disk_x_m[i]),
            h.disk_y_m[i] + w * (h.disk_y_m[j] - h.disk_y_m[i]),
        ]);
        k += 1;
    }
    out
}

/// Classify the orbit of `history[start..]` at `speed_hz`.
pub fn classify(h: &History, start: usize, speed_hz: f64) -> Periodicity {
    let p = poincare_points(h, start, speed_hz);
    let range = start..h.len();
    let n = range.len().max(1) as f64;
    let cx = range.clone().map(|i| h.disk_x_m[i]).sum::<f64>() / n;
    let cy = range.clone().map(|i| h.disk_y_m[i]).sum::<f64>() / n;
    let radius = range
        .map(|i| (h.disk_x_m[i] - cx).hypot(h.disk_y_m[i] - cy))
        .sum::<f64>()
        / n;
    let tol = PERIOD_TOLERANCE * radius.max(1e-12);
    for period in 1..=MAX_PERIOD {
        if p.len() < 2 * period + 1 {
            break;
        }
        let worst = (0..p.len() - period)
            .map(|k| (p[k + period][0] - p[k][0]).hypot(p[k + period][1] - p[k][1]))
            .fold(0.0, f64::max);
        if worst <= tol {
            return Periodicity::Period(period as u32);
        }
    }
    if roughness(&p) <= QUASI_ROUGHNESS {
        Periodicity::QuasiPeriodic
    } else {
        Periodicity::Irregular
    }
}

/// Mean |ρ_i − (ρ_{i−1} + ρ_{i+1})/2| / mean ρ of the angle-sorted points.
fn roughness(p: &[[f64; 2]]) -> f64 {
    if p.len() < 8 {
        return f64::INFINITY;
    }
    let n = p.len() as f64;
    let cx = p.iter().map(|q| q[0]).sum::<f64>() / n;
    let cy = p.iter().map(|q| q[1]).sum::<f64>() / n;
    let mut polar: Vec<(f64, f64)> = p
        .iter()
        .map(|q| ((q[1] - cy).atan2(q[0] - cx), (q[0] - cx).hypot(q[1] - cy)))
        .collect();
    polar.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mean = polar.iter().map(|q| q.1).sum::<f64>() / n;
    if mean <= 0.0 {
        return f64::INFINITY;
    }
    let m = polar.len();
    let total: f64 = (0..m)
        .map(|i| (polar[i].1 - 0.5 * (polar[(i + m - 1) % m].1 + polar[(i + 1) % m].1)).abs())
        .sum();
    total / n / mean
}
