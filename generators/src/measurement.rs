//! The measurement settings of one scenario: sensors plus the noise models
//! with their per-scenario (sampled) SNRs and floors, ready to apply and to
//! record.

use crate::categories::CasingQuantity;
use crate::columns::{Columns, col};
use crate::noise::{Adc, NoiseFloor, PinkNoise, Runout, SpeedFluctuation, WhiteNoise};
use crate::recipe::{AdcSpec, ChannelNoiseSpec};
use crate::sampling::{Sampler, Slot};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// Noise chain of one channel: white, then pink, then the absolute floor,
/// then the ADC.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ChannelNoise {
    /// What the channel measures (the unit of the floor and ADC values).
    pub quantity: CasingQuantity,
    /// White Gaussian noise, if any.
    pub white: Option<WhiteNoise>,
    /// Pink noise, if any.
    pub pink: Option<PinkNoise>,
    /// Absolute noise floor, if any.
    pub floor: Option<NoiseFloor>,
    /// Quantisation, if any.
    pub adc: Option<Adc>,
}

impl ChannelNoise {
    /// Applies the chain in place to a signal at `fs_hz` (the white and
    /// pink levels refer to the clean signal's AC RMS; the floor is
    /// absolute); returns the number of clipped samples. Use the channel's
    /// own streams: `rng` = `seeding::stream(seed, Purpose::Noise(code),
    /// index)` for white and pink, `floor_rng` = the same with
    /// `Purpose::NoiseFloor(code)` (`code` = `channel.code()`). The floor
    /// is added to the signal after the relative noise, so with it off the
    /// result is what it was before the floor existed, bit for bit.
    pub fn apply(
        &self,
        signal: &mut [f64],
        fs_hz: f64,
        rng: &mut impl Rng,
        floor_rng: &mut impl Rng,
    ) -> usize {
        let clean = crate::noise::ac_rms(signal);
        let mut noise = vec![0.0; signal.len()];
        if let Some(w) = &self.white {
            let sigma = crate::noise::noise_rms_for_snr(clean, w.snr_db);
            for e in noise.iter_mut() {
                let z: f64 = rng.sample(rand_distr::StandardNormal);
                *e += sigma * z;
            }
        }
        if let Some(p) = &self.pink {
            let rms = crate::noise::noise_rms_for_snr(clean, p.snr_db);
            for (e, q) in noise
                .iter_mut()
                .zip(p.generate(rms, signal.len(), fs_hz, rng))
            {
                *e += q;
            }
        }
        signal.iter_mut().zip(&noise).for_each(|(x, e)| *x += e);
        if let Some(f) = &self.floor {
            f.apply(signal, floor_rng);
        }
        self.adc.map_or(0, |a| a.apply(signal))
    }
}

impl Columns for ChannelNoise {
    /// `white_snr_db` and `pink_snr_db` are +∞ when off (no noise is an
    /// infinite SNR); `floor_rms_m` or `floor_rms_m_per_s2` (after
    /// [`ChannelNoise::quantity`]) is 0 when off; `adc_bits` = 0,
    /// `adc_full_scale_peak` = +∞ and `adc_lsb` = 0 when there is no
    /// quantisation. The column set is the same for every row of a recipe.
    fn columns(&self, prefix: &str) -> Vec<(String, f64)> {
        let off = f64::INFINITY;
        vec![
            col(prefix, "white_snr_db", self.white.map_or(off, |w| w.snr_db)),
            col(prefix, "pink_snr_db", self.pink.map_or(off, |p| p.snr_db)),
            col(prefix, "pink_low_hz", self.pink.map_or(0.0, |p| p.low_hz)),
            col(
                prefix,
                &format!("floor_rms_{}", self.quantity.unit()),
                self.floor.map_or(0.0, |f| f.rms),
            ),
            col(
                prefix,
                "adc_bits",
                self.adc.map_or(0.0, |a| f64::from(a.bits)),
            ),
            col(
                prefix,
                "adc_full_scale_peak",
                self.adc.map_or(off, |a| a.full_scale_peak),
            ),
            col(prefix, "adc_lsb", self.adc.map_or(0.0, |a| a.lsb())),
        ]
    }
}

/// Sensors and noise of one scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    /// Output sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Disk probe A angle, rad (B at +90°).
    pub disk_probe_angle_rad: f64,
    /// Casing sensor ring nodes.
    pub casing_nodes: Vec<usize>,
    /// Casing sensor quantity.
    pub casing_quantity: CasingQuantity,
    /// Keyphasor recorded.
    pub keyphasor: bool,
    /// Keyphasor mark angle, rad.
    pub keyphasor_mark_angle_rad: f64,
    /// Disk-probe noise.
    pub disk: ChannelNoise,
    /// Casing-sensor noise.
    pub casing: ChannelNoise,
    /// Bearing-housing accelerometers' noise, when they are recorded
    /// (`sensors.housing_accelerometers`).
    #[serde(default)]
    pub housing: Option<ChannelNoise>,
    /// Disk-probe runout.
    pub runout: Runout,
    /// Speed fluctuation.
    pub speed_fluctuation: SpeedFluctuation,
}

impl Columns for Measurement {
    /// The probe angle, `disk_…`, `casing_…` (and `housing_…`) noise columns, runout
    /// (`disk_runout_…`) and speed fluctuation. `fs_hz` is left out: it is
    /// one of the row identifiers (docs/dataset.md, "Features table columns").
    fn columns(&self, prefix: &str) -> Vec<(String, f64)> {
        let mut out = vec![col(
            prefix,
            "disk_probe_angle_rad",
            self.disk_probe_angle_rad,
        )];
        out.extend(self.disk.columns(&format!("{prefix}disk_")));
        out.extend(self.casing.columns(&format!("{prefix}casing_")));
        if let Some(h) = &self.housing {
            out.extend(h.columns(&format!("{prefix}housing_")));
        }
        out.extend(self.runout.columns(&format!("{prefix}disk_")));
        out.extend(self.speed_fluctuation.columns(prefix));
        out
    }
}

/// The probability levels of one channel group's sampled settings.
struct ChannelLevels {
    white: f64,
    pink: f64,
    floor: f64,
}

fn channel(spec: &ChannelNoiseSpec, u: ChannelLevels, quantity: CasingQuantity) -> ChannelNoise {
    let floor_rms = spec.floor_rms(quantity).quantile(u.floor);
    ChannelNoise {
        quantity,
        white: spec.white_snr_db.as_ref().map(|d| WhiteNoise {
            snr_db: d.quantile(u.white),
        }),
        pink: spec.pink_snr_db.as_ref().map(|d| PinkNoise {
            snr_db: d.quantile(u.pink),
            low_hz: spec.pink_low_hz,
        }),
        floor: (floor_rms > 0.0).then_some(NoiseFloor { rms: floor_rms }),
        adc: spec.adc.map(|a| adc(a, quantity)),
    }
}

fn adc(a: AdcSpec, quantity: CasingQuantity) -> Adc {
    let full_scale_peak = match quantity {
        CasingQuantity::Displacement => a.full_scale_m,
        CasingQuantity::Acceleration => a.full_scale_m_per_s2,
    };
    Adc {
        bits: a.bits,
        full_scale_peak: full_scale_peak.unwrap_or(f64::INFINITY),
    }
}

impl Sampler<'_> {
    /// The measurement settings of slot `index`, candidate `attempt` (the
    /// SNRs are sampled in the same levels as the physical parameters).
    pub fn measurement(&self, index: u64, attempt: u32) -> Measurement {
        let r = self.recipe();
        let u = self.levels(index, attempt);
        let s = &r.sensors;
        Measurement {
            sample_rate_hz: r.output.sample_rate_hz,
            disk_probe_angle_rad: s.disk_probe_angle_rad,
            casing_nodes: s.casing_nodes.clone(),
            casing_quantity: s.casing_quantity,
            keyphasor: s.keyphasor,
            keyphasor_mark_angle_rad: s.keyphasor_mark_angle_rad,
            disk: channel(
                &r.noise.disk,
                ChannelLevels {
                    white: u.get(Slot::DiskWhiteSnr),
                    pink: u.get(Slot::DiskPinkSnr),
                    floor: u.get(Slot::DiskNoiseFloor),
                },
                CasingQuantity::Displacement,
            ),
            casing: channel(
                &r.noise.casing,
                ChannelLevels {
                    white: u.get(Slot::CasingWhiteSnr),
                    pink: u.get(Slot::CasingPinkSnr),
                    floor: u.get(Slot::CasingNoiseFloor),
                },
                s.casing_quantity,
            ),
            housing: s.housing_accelerometers.then(|| {
                channel(
                    &r.noise.housing,
                    ChannelLevels {
                        white: u.get(Slot::HousingWhiteSnr),
                        pink: u.get(Slot::HousingPinkSnr),
                        floor: u.get(Slot::HousingNoiseFloor),
                    },
                    CasingQuantity::Acceleration,
                )
            }),
            runout: r.noise.runout.clone(),
            speed_fluctuation: r.noise.speed_fluctuation,
        }
    }
}
