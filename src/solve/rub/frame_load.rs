//! A known force history on the machine's frame (the ambient vibration of
//! its surroundings, `generators::ambient`): samples on a uniform time grid,
//! read between them by linear interpolation, the first-order hold with
//! which the rotor plant's known inputs enter its state
//! ([`crate::solve::propagator::Propagator::add_known_input`]), so on the
//! solver's own grid the input is exactly what the samples say.

/// Force (x, y) on the frame, N, sampled every `dt_s` from t = 0; zero
/// after the last sample.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameLoad {
    dt_s: f64,
    samples_n: Vec<[f64; 2]>,
}

impl FrameLoad {
    /// The load of `samples_n`, one every `dt_s` from t = 0.
    pub fn from_samples(dt_s: f64, samples_n: Vec<[f64; 2]>) -> Self {
        FrameLoad { dt_s, samples_n }
    }

    /// The sample spacing, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The time the samples cover, s.
    pub fn duration_s(&self) -> f64 {
        self.samples_n.len().saturating_sub(1) as f64 * self.dt_s
    }

    /// The force at `t_s`, N (linear between samples, zero outside them).
    pub fn at(&self, t_s: f64) -> [f64; 2] {
        let u = t_s / self.dt_s;
        if u.is_nan() || u < 0.0 {
            return [0.0; 2];
        }
        let i = u.floor() as usize;
        let w = u - i as f64;
        let get = |j: usize| self.samples_n.get(j).copied().unwrap_or([0.0; 2]);
        let (a, b) = (get(i), get(i + 1));
        if w < 1e-9 {
            return a;
        }
        [a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_samples_on_the_grid_and_interpolates_between() {
        let load = FrameLoad::from_samples(0.5, vec![[0.0, 2.0], [1.0, 4.0], [3.0, 0.0]]);
        assert_eq!(load.at(0.5), [1.0, 4.0]);
        assert_eq!(load.at(0.75), [2.0, 2.0]);
        assert_eq!(load.at(-0.1), [0.0; 2]);
        assert_eq!(load.at(1.0), [3.0, 0.0]);
        assert_eq!(load.at(2.0), [0.0; 2]);
        assert_eq!(load.duration_s(), 1.0);
    }
}
