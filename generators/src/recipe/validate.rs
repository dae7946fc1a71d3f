//! [`Recipe::validate`]: every rule a recipe must meet before any work, each
//! refusal naming the key, the value, the allowed range and the reason.

use super::{AdcSpec, Balance, ChannelNoiseSpec, Recipe};
use crate::antialias::ALIAS_FREE_FRACTION;
use crate::categories::CasingQuantity;
use crate::defaults::REGIME_CLASSES;
use crate::distribution::Distribution;
use crate::error::Problem;
use serde::Serialize;

/// Orders of the highest speed the output must resolve: the rub signatures
/// of DESIGN.md section 3 reach 4X on the casing, and combination tones
/// (2X − f_a, 1X + f_a with f_a ≈ 1.1X) sit between 2X and 3X; 5X keeps
/// one order of headroom. With the anti-alias filter's alias-free band
/// (0.4 · fs) this gives fs ≥ 5 · max speed / 0.4 = 12.5 · max speed
/// (1375 Hz at 110 Hz), well above the bare Nyquist rule fs > 2 · speed.
pub const ALIAS_FREE_ORDERS: f64 = 5.0;
/// Analysis windows must span at least this many revolutions at the lowest
/// speed, so that 1X is resolved from its neighbours (the order spectrum's
/// bin width is 1/revolutions of 1X).
pub const MIN_WINDOW_REVOLUTIONS: f64 = 4.0;
/// Integration steps per revolution at the highest speed, at least: the
/// solver's dt convergence check (V8) is made at 100 per revolution at
/// 100 Hz; below 50 the 1X amplitude error grows past ~1 %.
pub const MIN_STEPS_PER_REVOLUTION: f64 = 50.0;
/// The longest simulated duration a scenario may ask for, s: the one bound,
/// which the solver reads too (`rubgen::solve::rub::MAX_DURATION_S`; this
/// crate cannot depend on the solver).
pub const MAX_SIMULATED_S: f64 = 600.0;
/// Scenario count limit (ids stay exact in int64 and f64 columns).
pub const MAX_SCENARIOS: u64 = 1 << 40;
/// Relative tolerance for "integer" ratios (decimation factor, window
/// samples) and for the split fractions' sum.
const RATIO_TOL: f64 = 1e-9;

/// An interval with open/closed ends, shown as e.g. `(0, ∞)` or `[0, 1)`.
#[derive(Debug, Clone, Copy)]
struct Range {
    lo: f64,
    lo_closed: bool,
    hi: f64,
    hi_closed: bool,
}

const POSITIVE: Range = Range {
    lo: 0.0,
    lo_closed: false,
    hi: f64::INFINITY,
    hi_closed: false,
};
const NON_NEGATIVE: Range = Range {
    lo: 0.0,
    lo_closed: true,
    hi: f64::INFINITY,
    hi_closed: false,
};
const ANY: Range = Range {
    lo: f64::NEG_INFINITY,
    lo_closed: false,
    hi: f64::INFINITY,
    hi_closed: false,
};

impl Range {
    fn contains(&self, x: f64) -> bool {
        let above = if self.lo_closed {
            x >= self.lo
        } else {
            x > self.lo
        };
        let below = if self.hi_closed {
            x <= self.hi
        } else {
            x < self.hi
        };
        x.is_finite() && above && below
    }

    fn show(&self) -> String {
        let num = |x: f64| {
            if x.is_infinite() {
                if x > 0.0 {
                    "∞".into()
                } else {
                    "−∞".into()
                }
            } else {
                format!("{x}")
            }
        };
        format!(
            "{}{}, {}{} (finite)",
            if self.lo_closed { "[" } else { "(" },
            num(self.lo),
            num(self.hi),
            if self.hi_closed { "]" } else { ")" }
        )
    }
}

fn range(lo: f64, lo_closed: bool, hi: f64, hi_closed: bool) -> Range {
    Range {
        lo,
        lo_closed,
        hi,
        hi_closed,
    }
}

/// TOML text of a value (for messages).
fn show<T: Serialize + ?Sized>(v: &T) -> String {
    toml::Value::try_from(v).map_or_else(|_| "?".to_string(), |v| v.to_string())
}

fn problem(
    key: &str,
    value: String,
    allowed: impl Into<String>,
    reason: impl Into<String>,
) -> Problem {
    Problem {
        key: key.to_string(),
        value,
        allowed: allowed.into(),
        reason: reason.into(),
    }
}

fn check(ok: bool, p: impl FnOnce() -> Problem) -> Result<(), Problem> {
    if ok { Ok(()) } else { Err(p()) }
}

/// A scalar in a range.
fn scalar(key: &str, x: f64, r: Range, reason: &str) -> Result<(), Problem> {
    check(r.contains(x), || problem(key, show(&x), r.show(), reason))
}

/// A distribution: well-formed, and its whole support inside `r`.
fn dist(key: &str, d: &Distribution, r: Range, reason: &str) -> Result<(), Problem> {
    if let Some((what, allowed)) = d.shape_problem() {
        return Err(problem(key, show(d), allowed, what));
    }
    let (lo, hi) = d.support();
    check(r.contains(lo) && r.contains(hi), || {
        problem(
            key,
            show(d),
            r.show(),
            if lo == hi {
                format!("outside the allowed range: {reason}")
            } else {
                format!("the support [{lo}, {hi}] leaves the allowed range: {reason}")
            },
        )
    })
}

impl Recipe {
    /// Checks every rule; the first problem found is returned.
    pub fn validate(&self) -> Result<(), Problem> {
        self.validate_header()?;
        self.validate_parameters()?;
        self.validate_geometry()?;
        self.validate_timing()?;
        self.validate_sensors()?;
        self.validate_noise()?;
        self.validate_balance()
    }

    fn validate_header(&self) -> Result<(), Problem> {
        check(
            !self.description.trim().is_empty() && !self.description.contains('\n'),
            || {
                problem(
                    "description",
                    show(&self.description),
                    "one non-empty line",
                    "shown by `rubgen list`",
                )
            },
        )?;
        check((1..=MAX_SCENARIOS).contains(&self.scenarios), || {
            problem(
                "scenarios",
                self.scenarios.to_string(),
                format!("1 ..= {MAX_SCENARIOS}"),
                "a dataset needs at least one scenario",
            )
        })?;
        let s = self.splits;
        for (key, f) in [
            ("splits.train", s.train),
            ("splits.validation", s.validation),
            ("splits.test", s.test),
        ] {
            scalar(key, f, range(0.0, true, 1.0, true), "a fraction")?;
        }
        let sum = s.train + s.validation + s.test;
        check((sum - 1.0).abs() <= RATIO_TOL, || {
            problem(
                "splits",
                show(&s),
                "fractions summing to 1",
                format!("they sum to {sum}"),
            )
        })?;
        check(self.model.shape_problem().is_none(), || {
            let (what, allowed) = self.model.shape_problem().unwrap_or_default();
            problem("model", show(&self.model), allowed, what)
        })
    }

    fn validate_parameters(&self) -> Result<(), Problem> {
        let r = &self.rotor;
        dist(
            "rotor.disk_mass_kg",
            &r.disk_mass_kg,
            POSITIVE,
            "a mass is positive",
        )?;
        dist(
            "rotor.disk_diametral_inertia_kgm2",
            &r.disk_diametral_inertia_kgm2,
            POSITIVE,
            "an inertia is positive",
        )?;
        dist(
            "rotor.disk_polar_inertia_kgm2",
            &r.disk_polar_inertia_kgm2,
            POSITIVE,
            "an inertia is positive",
        )?;
        dist(
            "rotor.shaft_diameter_scale",
            &r.shaft_diameter_scale,
            range(0.25, true, 4.0, true),
            "the rotor mesh and the disk fit are made for Table 1's shaft; beyond 4x either way the model is another machine",
        )?;
        dist(
            "rotor.bearing_stiffness_n_per_m",
            &r.bearing_stiffness_n_per_m,
            POSITIVE,
            "a bearing stiffness is positive",
        )?;
        dist(
            "rotor.bearing_damping_ns_per_m",
            &r.bearing_damping_ns_per_m,
            NON_NEGATIVE,
            "damping cannot be negative",
        )?;
        let c = &self.casing;
        dist(
            "casing.inner_radius_m",
            &c.inner_radius_m,
            range(0.05, true, 1.0, true),
            "the casing mesh and the contact search are made for a bore of the paper's size (0.2 m); beyond 0.05-1 m the model is another machine",
        )?;
        dist(
            "casing.thickness_m",
            &c.thickness_m,
            range(0.0, false, 0.05, true),
            "a thin shell: thickness at most a quarter of the 0.2 m inner radius",
        )?;
        dist(
            "casing.length_m",
            &c.length_m,
            POSITIVE,
            "a length is positive",
        )?;
        dist(
            "casing.damping_ratio",
            &c.damping_ratio,
            range(0.0, true, 1.0, false),
            "an underdamped structure",
        )?;
        check(c.boundary_condition.shape_problem().is_none(), || {
            let (what, allowed) = c.boundary_condition.shape_problem().unwrap_or_default();
            problem(
                "casing.boundary_condition",
                show(&c.boundary_condition),
                allowed,
                what,
            )
        })?;
        check(c.circumferential_elements >= 8, || {
            problem(
                "casing.circumferential_elements",
                c.circumferential_elements.to_string(),
                "≥ 8",
                "the ring must resolve at least the n = 4 lobe shape",
            )
        })?;
        let k = &self.contact;
        let smallest_bore_m = c.inner_radius_m.support().0;
        dist(
            "contact.clearance_m",
            &k.clearance_m,
            range(0.0, false, 0.5 * smallest_bore_m, true),
            &format!(
                "a clearance is positive, and the disk rim radius (casing.inner_radius_m - clearance_m) at least half the smallest bore, {smallest_bore_m} m"
            ),
        )?;
        dist(
            "contact.eccentricity_m",
            &k.eccentricity_m,
            NON_NEGATIVE,
            "an offset magnitude (set its direction with eccentricity_angle_rad)",
        )?;
        dist(
            "contact.eccentricity_angle_rad",
            &k.eccentricity_angle_rad,
            ANY,
            "an angle",
        )?;
        dist(
            "contact.friction_coefficient",
            &k.friction_coefficient,
            range(0.0, true, 1.0, true),
            "dry metal-on-metal friction is 0.1–0.8; beyond 1 the Coulomb law is not a rub model",
        )?;
        dist(
            "contact.contact_stiffness_n_per_m",
            &k.contact_stiffness_n_per_m,
            POSITIVE,
            "a stiffness is positive",
        )?;
        let o = &self.operation;
        dist(
            "operation.speed_hz",
            &o.speed_hz,
            POSITIVE,
            "a spin speed is positive (constant-speed runs)",
        )?;
        dist(
            "operation.unbalance_kgm",
            &o.unbalance_kgm,
            NON_NEGATIVE,
            "an unbalance magnitude (set its angle with unbalance_phase_rad)",
        )?;
        dist(
            "operation.unbalance_phase_rad",
            &o.unbalance_phase_rad,
            ANY,
            "an angle",
        )
    }

    /// Eccentricity against clearance over the sampled supports: the
    /// narrowest gap, clearance − eccentricity, must stay positive for every
    /// combination, so max eccentricity < min clearance.
    fn validate_geometry(&self) -> Result<(), Problem> {
        let (c_min, _) = self.contact.clearance_m.support();
        let (_, e_max) = self.contact.eccentricity_m.support();
        check(e_max < c_min, || {
            problem(
                "contact.eccentricity_m",
                show(&self.contact.eccentricity_m),
                format!("[0, {c_min}) (below the smallest clearance_m)"),
                format!(
                    "an offset of {e_max} m would put the casing wall on or inside the disk at a clearance of {c_min} m"
                ),
            )
        })
    }

    fn validate_timing(&self) -> Result<(), Problem> {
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

    fn validate_sensors(&self) -> Result<(), Problem> {
        let s = &self.sensors;
        scalar(
            "sensors.disk_probe_angle_rad",
            s.disk_probe_angle_rad,
            ANY,
            "an angle",
        )?;
        scalar(
            "sensors.keyphasor_mark_angle_rad",
            s.keyphasor_mark_angle_rad,
            ANY,
            "an angle",
        )?;
        let nodes = self.casing.circumferential_elements;
        for (i, &node) in s.casing_nodes.iter().enumerate() {
            check(node < nodes, || {
                problem(
                    &format!("sensors.casing_nodes[{i}]"),
                    node.to_string(),
                    format!(
                        "0 ..= {} (casing.circumferential_elements = {nodes})",
                        nodes - 1
                    ),
                    "the casing ring has no such node",
                )
            })?;
        }
        Ok(())
    }

    fn validate_noise(&self) -> Result<(), Problem> {
        let n = &self.noise;
        let fs = self.output.sample_rate_hz;
        channel_noise("noise.disk", &n.disk, fs, CasingQuantity::Displacement)?;
        channel_noise("noise.casing", &n.casing, fs, self.sensors.casing_quantity)?;
        for (i, h) in n.runout.harmonics.iter().enumerate() {
            let key = format!("noise.runout.harmonics[{i}]");
            check(h.order >= 1, || {
                problem(
                    &format!("{key}.order"),
                    h.order.to_string(),
                    "≥ 1",
                    "1 = once per revolution",
                )
            })?;
            scalar(
                &format!("{key}.amplitude_m"),
                h.amplitude_m,
                NON_NEGATIVE,
                "an amplitude",
            )?;
            scalar(&format!("{key}.phase_rad"), h.phase_rad, ANY, "an angle")?;
        }
        let sf = &n.speed_fluctuation;
        let small = range(0.0, true, 0.1, false);
        scalar(
            "noise.speed_fluctuation.sinusoid_fraction",
            sf.sinusoid_fraction,
            small,
            "a slow, small fluctuation (the time-warp model needs |ε| ≪ 1)",
        )?;
        scalar(
            "noise.speed_fluctuation.random_fraction_rms",
            sf.random_fraction_rms,
            small,
            "a slow, small fluctuation (the time-warp model needs |ε| ≪ 1)",
        )?;
        scalar(
            "noise.speed_fluctuation.sinusoid_hz",
            sf.sinusoid_hz,
            range(0.0, true, fs / 2.0, false),
            "a modulation below Nyquist",
        )?;
        if sf.random_fraction_rms > 0.0 {
            scalar(
                "noise.speed_fluctuation.random_correlation_s",
                sf.random_correlation_s,
                POSITIVE,
                "the random part needs a correlation time",
            )?;
        }
        Ok(())
    }

    fn validate_balance(&self) -> Result<(), Problem> {
        match &self.balance {
            Balance::None => Ok(()),
            Balance::StratifiedSpeedUnbalance {
                speed_bins,
                unbalance_bins,
            } => {
                for (key, bins, d) in [
                    ("balance.speed_bins", *speed_bins, &self.operation.speed_hz),
                    (
                        "balance.unbalance_bins",
                        *unbalance_bins,
                        &self.operation.unbalance_kgm,
                    ),
                ] {
                    check((1..=1000).contains(&bins), || {
                        problem(key, bins.to_string(), "1 ..= 1000", "bins per axis")
                    })?;
                    check(bins == 1 || !d.is_fixed(), || {
                        problem(
                            key,
                            bins.to_string(),
                            "1 for a fixed parameter",
                            "a fixed parameter cannot be stratified",
                        )
                    })?;
                }
                Ok(())
            }
            Balance::Rejection {
                classes,
                max_attempts,
                severity_bands,
                screen_draws,
                .. // proposals: validated as recipes of their own at load
            } => {
                for (class, band) in severity_bands {
                    let key = format!("balance.severity_bands.{class}");
                    check(classes.contains(class), || {
                        problem(
                            &key,
                            show(class),
                            format!("one of the target classes {classes:?}"),
                            "a band for a class the recipe does not aim at",
                        )
                    })?;
                    let [lo, hi] = *band;
                    check(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo < hi, || {
                        problem(
                            &key,
                            format!("[{lo}, {hi}]"),
                            "[low, high] with 0 <= low < high, finite",
                            "a band of the linear orbit-to-gap ratio",
                        )
                    })?;
                }
                check(*screen_draws <= 100_000, || {
                    problem(
                        "balance.screen_draws",
                        screen_draws.to_string(),
                        "0 ..= 100000",
                        "draws pre-screening may discard per slot",
                    )
                })?;
                check(!classes.is_empty(), || {
                    problem(
                        "balance.classes",
                        "[]".into(),
                        format!("{REGIME_CLASSES:?}"),
                        "at least one target class",
                    )
                })?;
                for (i, c) in classes.iter().enumerate() {
                    check(
                        REGIME_CLASSES.contains(&c.as_str()) && !classes[..i].contains(c),
                        || {
                            problem(
                                &format!("balance.classes[{i}]"),
                                show(c),
                                format!("distinct values of {REGIME_CLASSES:?}"),
                                "an unknown or repeated regime label",
                            )
                        },
                    )?;
                }
                check((1..=1000).contains(max_attempts), || {
                    problem(
                        "balance.max_attempts",
                        max_attempts.to_string(),
                        "1 ..= 1000",
                        "candidates per slot",
                    )
                })
            }
        }
    }
}

fn channel_noise(
    prefix: &str,
    c: &ChannelNoiseSpec,
    fs: f64,
    quantity: CasingQuantity,
) -> Result<(), Problem> {
    let snr = range(-40.0, true, 200.0, true);
    if let Some(d) = &c.white_snr_db {
        dist(&format!("{prefix}.white_snr_db"), d, snr, "an SNR in dB")?;
    }
    if let Some(d) = &c.pink_snr_db {
        dist(&format!("{prefix}.pink_snr_db"), d, snr, "an SNR in dB")?;
    }
    scalar(
        &format!("{prefix}.pink_low_hz"),
        c.pink_low_hz,
        range(0.0, false, fs / 2.0, false),
        "the pink corner lies between 0 and Nyquist",
    )?;
    floor(prefix, c, quantity)?;
    if let Some(adc) = &c.adc {
        adc_spec(&format!("{prefix}.adc"), adc, quantity)?;
    }
    Ok(())
}

/// The noise floor: only the key of the channel's unit, a non-negative
/// finite RMS (0 = off).
fn floor(prefix: &str, c: &ChannelNoiseSpec, quantity: CasingQuantity) -> Result<(), Problem> {
    let other = match quantity {
        CasingQuantity::Displacement => CasingQuantity::Acceleration,
        CasingQuantity::Acceleration => CasingQuantity::Displacement,
    };
    let (want, given) = c.floor_key(quantity);
    if let (wrong, Some(d)) = c.floor_key(other) {
        return Err(problem(
            &format!("{prefix}.{wrong}"),
            show(d),
            format!("`{want}` instead"),
            format!("this channel measures {quantity:?}; give its floor in that unit"),
        ));
    }
    match given {
        Some(d) => dist(
            &format!("{prefix}.{want}"),
            d,
            NON_NEGATIVE,
            "an RMS noise level in the channel's unit (0 = no floor)",
        ),
        None => Ok(()),
    }
}

fn adc_spec(key: &str, a: &AdcSpec, quantity: CasingQuantity) -> Result<(), Problem> {
    check((2..=32).contains(&a.bits), || {
        problem(
            &format!("{key}.bits"),
            a.bits.to_string(),
            "2 ..= 32",
            "converter resolution",
        )
    })?;
    let (want, wrong, value) = match quantity {
        CasingQuantity::Displacement => (
            "full_scale_m",
            a.full_scale_m_per_s2.is_some(),
            a.full_scale_m,
        ),
        CasingQuantity::Acceleration => (
            "full_scale_m_per_s2",
            a.full_scale_m.is_some(),
            a.full_scale_m_per_s2,
        ),
    };
    check(!wrong && value.is_some(), || {
        problem(
            key,
            show(a),
            format!("`{want}` only"),
            format!("this channel measures {quantity:?}; give its full scale in that unit"),
        )
    })?;
    scalar(
        &format!("{key}.{want}"),
        value.unwrap_or(f64::NAN),
        POSITIVE,
        "a full-scale range",
    )
}
