//! The gentle start of [`super::Start::Auto`]: the unbalance grows from a
//! fraction of its value to the full value over a fixed time, while the
//! rotor starts on the exact steady orbit of that fraction.
//!
//! A rotor started on a scaled-down orbit (or from rest) under the *full*
//! unbalance is far from equilibrium: at 120 Hz and 0.36 kg·m the
//! unbalance accelerates a 38 kg disk at ≈ 5 800 m/s², and the disk crosses
//! a 10 mm clearance in a few milliseconds, an impact no running machine
//! sees (its unbalance grows with speed over a run-up, or slowly with a
//! thermal bow or erosion). Ramping the unbalance instead lets the orbit
//! grow into the casing over several decay times of the first mode, so the
//! run reaches the rub state the steady conditions select, not the wreck
//! of an impulsive start. The ramp ends long before the analysis window
//! (the settling time is at least [`AUTO_START_RAMP_S`] / 0.3).

/// Duration of the unbalance ramp, s: five decay times 1/(ζ₁ω₁) of the
/// default machine's first mode (ζ₁ = 5.4 % at 47.6 Hz: 0.062 s), and about
/// one of the paper rotor on its bearings alone (ζ₁ = 1.1 %).
pub const AUTO_START_RAMP_S: f64 = 0.3;

/// The unbalance scale s(t), from `start_scale` at t = 0 to 1 at
/// `duration_s`, along a raised cosine (no jump in the force's rate at
/// either end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnbalanceRamp {
    /// s(0), in [0, 1).
    pub start_scale: f64,
    /// Time at which s reaches 1, s.
    pub duration_s: f64,
}

impl UnbalanceRamp {
    /// s(t): the share of the full unbalance acting at `t_s`.
    pub fn scale(&self, t_s: f64) -> f64 {
        if t_s >= self.duration_s {
            return 1.0;
        }
        let u = (t_s / self.duration_s).max(0.0);
        let rise = 0.5 * (1.0 - (std::f64::consts::PI * u).cos());
        self.start_scale + (1.0 - self.start_scale) * rise
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_rises_monotonically_from_its_start_to_one() {
        let r = UnbalanceRamp {
            start_scale: 0.4,
            duration_s: 0.3,
        };
        assert_eq!(r.scale(0.0), 0.4);
        assert!((r.scale(0.15) - 0.7).abs() < 1e-12);
        assert_eq!(r.scale(0.3), 1.0);
        assert_eq!(r.scale(5.0), 1.0);
        let mut last = 0.0;
        for k in 0..=300 {
            let s = r.scale(k as f64 * 1e-3);
            assert!(s >= last);
            last = s;
        }
    }
}
