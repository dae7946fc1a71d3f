//! The sensors (positions, quantities) and their noise: per-channel
//! floors, signal-to-noise ratios, ADC ranges, runout and speed fluctuation.

use super::rules::{ANY, NON_NEGATIVE, POSITIVE, check, dist, problem, range, scalar, show};
use crate::categories::CasingQuantity;
use crate::error::Problem;
use crate::recipe::{AdcSpec, ChannelNoiseSpec, Recipe};

impl Recipe {
    pub(super) fn validate_sensors(&self) -> Result<(), Problem> {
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

    pub(super) fn validate_noise(&self) -> Result<(), Problem> {
        let n = &self.noise;
        let fs = self.output.sample_rate_hz;
        channel_noise("noise.disk", &n.disk, fs, CasingQuantity::Displacement)?;
        channel_noise("noise.casing", &n.casing, fs, self.sensors.casing_quantity)?;
        channel_noise(
            "noise.housing",
            &n.housing,
            fs,
            CasingQuantity::Acceleration,
        )?;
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
