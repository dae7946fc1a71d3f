//! The simulation's timing: step, settling, duration, output sampling and
//! analysis windows, each tied to the speeds the recipe spans.

use super::limits::{
    ALIAS_FREE_ORDERS, MAX_SIMULATED_S, MIN_STEPS_PER_REVOLUTION, MIN_WINDOW_REVOLUTIONS,
};
use super::rules::{NON_NEGATIVE, POSITIVE, RATIO_TOL, check, problem, range, scalar, show};
use crate::antialias::ALIAS_FREE_FRACTION;
use crate::error::Problem;
use crate::recipe::Recipe;

impl Recipe {
    pub(super) fn validate_timing(&self) -> Result<(), Problem> {
        let s = &self.simulation;
        scalar(
            "simulation.dt_s",
            s.dt_s,
            range(0.0, false, 1e-3, true),
            "the solver's step; 1 ms is already only 10 steps per revolution at 100 Hz",
        )?;
        scalar(
            "simulation.settle_s",
            s.settle_s,
            NON_NEGATIVE,
            "a duration",
        )?;
        scalar("simulation.record_s", s.record_s, POSITIVE, "a duration")?;
        scalar(
            "simulation.max_duration_s",
            s.max_duration_s,
            range(0.0, false, MAX_SIMULATED_S, true),
            "the solver's limit",
        )?;
        check(s.settle_s + s.record_s <= s.max_duration_s, || {
            problem(
                "simulation.max_duration_s",
                show(&s.max_duration_s),
                format!("≥ settle_s + record_s = {}", s.settle_s + s.record_s),
                "settling and the record must fit in the run",
            )
        })?;
        let (speed_min, speed_max) = self.operation.speed_hz.support();
        let steps = 1.0 / (s.dt_s * speed_max);
        check(steps >= MIN_STEPS_PER_REVOLUTION, || {
            problem(
                "simulation.dt_s",
                show(&s.dt_s),
                format!(
                    "≤ {} at {speed_max} Hz",
                    1.0 / (MIN_STEPS_PER_REVOLUTION * speed_max)
                ),
                format!(
                    "{steps:.1} steps per revolution at the highest speed; at least {MIN_STEPS_PER_REVOLUTION} keep the integration converged"
                ),
            )
        })?;
        let o = &self.output;
        let sim_rate = self.simulation_rate_hz();
        let fs_min = ALIAS_FREE_ORDERS * speed_max / ALIAS_FREE_FRACTION;
        check(
            o.sample_rate_hz.is_finite()
                && o.sample_rate_hz >= fs_min
                && o.sample_rate_hz <= sim_rate,
            || {
                problem(
                    "output.sample_rate_hz",
                    show(&o.sample_rate_hz),
                    format!("[{fs_min}, {sim_rate}] Hz"),
                    format!(
                        "{ALIAS_FREE_ORDERS}X of the highest speed ({speed_max} Hz) must lie in the anti-alias filter's flat band (0.4 · fs), and the rate cannot exceed the simulation rate 1/dt"
                    ),
                )
            },
        )?;
        let factor = sim_rate / o.sample_rate_hz;
        check(
            (factor - factor.round()).abs() <= RATIO_TOL * factor,
            || {
                problem(
                    "output.sample_rate_hz",
                    show(&o.sample_rate_hz),
                    format!("{sim_rate} Hz / an integer"),
                    format!(
                        "decimation from the simulation rate needs an integer factor (got {factor})"
                    ),
                )
            },
        )?;
        let samples = o.window_s * o.sample_rate_hz;
        check(
            o.window_s.is_finite()
                && o.window_s > 0.0
                && (samples - samples.round()).abs() <= 1e-6 * samples.max(1.0),
            || {
                problem(
                    "output.window_s",
                    show(&o.window_s),
                    "> 0, a whole number of samples",
                    format!("{samples} samples at {} Hz", o.sample_rate_hz),
                )
            },
        )?;
        check(o.windows_per_scenario >= 1, || {
            problem(
                "output.windows_per_scenario",
                o.windows_per_scenario.to_string(),
                "≥ 1",
                "each scenario gives at least one row",
            )
        })?;
        let needed = o.window_s * o.windows_per_scenario as f64;
        check(needed <= s.record_s * (1.0 + RATIO_TOL), || {
            problem(
                "output.window_s",
                show(&o.window_s),
                format!(
                    "≤ record_s / windows_per_scenario = {}",
                    s.record_s / o.windows_per_scenario as f64
                ),
                format!(
                    "{} windows of {} s need {needed} s, the record is {} s",
                    o.windows_per_scenario, o.window_s, s.record_s
                ),
            )
        })?;
        let revs = o.window_s * speed_min;
        check(revs >= MIN_WINDOW_REVOLUTIONS, || {
            problem(
                "output.window_s",
                show(&o.window_s),
                format!(
                    "≥ {} s at {speed_min} Hz",
                    MIN_WINDOW_REVOLUTIONS / speed_min
                ),
                format!(
                    "{revs} revolutions at the lowest speed; at least {MIN_WINDOW_REVOLUTIONS} resolve 1X from its neighbours"
                ),
            )
        })
    }
}
