//! The speeds of a sweep: `from + i·step` up to `to` (included when on the
//! grid), refused when malformed.

use super::SweepError;

/// Most speeds in one sweep.
pub const MAX_SPEEDS: usize = 10_000;

/// The speeds from `from_hz` to `to_hz` in steps of `step_hz`, Hz; `to_hz`
/// is included when it lies on the grid (within a relative 1e-12).
pub fn speed_grid(from_hz: f64, to_hz: f64, step_hz: f64) -> Result<Vec<f64>, SweepError> {
    let finite = from_hz.is_finite() && to_hz.is_finite() && step_hz.is_finite();
    if !finite || from_hz <= 0.0 {
        return Err(SweepError::Range(format!(
            "--from-hz {from_hz}, --to-hz {to_hz}, --step-hz {step_hz}: expected finite values and --from-hz > 0"
        )));
    }
    if to_hz < from_hz {
        return Err(SweepError::Range(format!(
            "--to-hz {to_hz} is below --from-hz {from_hz}: the range is reversed"
        )));
    }
    if step_hz <= 0.0 {
        return Err(SweepError::Range(format!(
            "--step-hz {step_hz}: expected a value > 0"
        )));
    }
    let n = ((to_hz - from_hz) / step_hz * (1.0 + 1e-12)).floor() + 1.0;
    if n > MAX_SPEEDS as f64 {
        return Err(SweepError::Range(format!(
            "the range gives {n} speeds: at most {MAX_SPEEDS} are allowed (widen --step-hz)"
        )));
    }
    Ok((0..n as usize)
        .map(|i| from_hz + i as f64 * step_hz)
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_includes_the_end_and_refuses_bad_ranges() {
        let g = speed_grid(40.0, 110.0, 5.0).unwrap();
        assert_eq!(g.len(), 15);
        assert_eq!(g[14], 110.0);
        assert_eq!(speed_grid(0.1, 0.3, 0.1).unwrap().len(), 3);
        assert!(speed_grid(110.0, 40.0, 5.0).is_err());
        assert!(speed_grid(40.0, 110.0, 0.0).is_err());
        assert!(speed_grid(40.0, 110.0, -1.0).is_err());
        assert!(speed_grid(40.0, f64::NAN, 1.0).is_err());
        assert!(speed_grid(1.0, 1e4, 0.1).is_err());
    }

    #[test]
    fn range_errors_are_bad_input() {
        let e = speed_grid(110.0, 40.0, 5.0).unwrap_err();
        assert!(e.is_invalid_input());
        assert_eq!(
            e.to_string(),
            "--to-hz 40 is below --from-hz 110: the range is reversed"
        );
    }
}
