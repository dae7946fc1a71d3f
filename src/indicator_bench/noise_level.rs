//! Noise levels: which rows share a measurement-noise setting.
//!
//! An indicator is computed from one sensor, the disk probes (`disk_a_…`,
//! `disk_b_…`, `disk_…`) or a casing sensor (`casing_nodeNN_…`), so its
//! noise level is that sensor's. The generator adds white and pink noise
//! independently, each at an SNR relative to the clean signal's AC RMS
//! (`generators::ChannelNoise::apply`), so their powers add and the
//! sensor's additive-noise SNR is
//!
//! ```text
//! SNR = −10 log10(10^(−white/10) + 10^(−pink/10))   dB   (+∞ = no noise)
//! ```
//!
//! The other measurement settings (ADC, runout, speed fluctuation) are
//! fixed per recipe in the recipe schema, so within a dataset the SNR is
//! what varies. The absolute noise floor (`…_floor_rms_…`) is left out of
//! the level: it does not scale with the signal. Rows are grouped by the distinct SNR values when there are
//! at most [`MAX_DISCRETE_LEVELS`] of them (a recipe's fixed value or
//! `choice`), otherwise into bins `[k w, (k+1) w)` of width `w` dB (a
//! continuous distribution); noise off is a level of its own.

use serde::Serialize;

/// A sensor an indicator is computed from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sensor {
    /// The disk's displacement probes (columns `disk_…`).
    Disk,
    /// A casing sensor (columns `casing_…`).
    Casing,
    /// A bearing-housing accelerometer (columns `housing1_…`, `housing2_…`).
    Housing,
}

impl Sensor {
    /// `disk`, `casing` or `housing`: the prefix of its columns and noise
    /// settings.
    pub fn as_str(self) -> &'static str {
        match self {
            Sensor::Disk => "disk",
            Sensor::Casing => "casing",
            Sensor::Housing => "housing",
        }
    }

    /// The sensor of an indicator column, from its prefix.
    pub fn of_column(name: &str) -> Option<Sensor> {
        if name.starts_with("disk_") {
            Some(Sensor::Disk)
        } else if name.starts_with("casing_") {
            Some(Sensor::Casing)
        } else if name.starts_with("housing") {
            Some(Sensor::Housing)
        } else {
            None
        }
    }
}

/// At most this many distinct SNR values are levels of their own; more
/// are binned.
pub const MAX_DISCRETE_LEVELS: usize = 8;

/// Default SNR bin width, dB.
pub const DEFAULT_SNR_BIN_DB: f64 = 10.0;

/// The SNR of white and pink noise added together, dB (+∞ for none). With
/// one of them off it is the other exactly.
pub fn combined_snr_db(white_snr_db: f64, pink_snr_db: f64) -> f64 {
    if white_snr_db == f64::INFINITY {
        return pink_snr_db;
    }
    if pink_snr_db == f64::INFINITY {
        return white_snr_db;
    }
    let power = |snr_db: f64| 10f64.powf(-snr_db / 10.0);
    -10.0 * (power(white_snr_db) + power(pink_snr_db)).log10()
}

/// One noise level.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NoiseLevel {
    /// `30 dB`, `[20, 30) dB`, `noise off` or `unknown`.
    pub label: String,
    /// The level's SNR (the bin centre when binned), dB; +∞ for noise
    /// off, NaN for unknown.
    pub snr_db: f64,
    /// Lowest SNR of the level, dB.
    pub low_db: f64,
    /// Highest SNR of the level (exclusive when binned), dB.
    pub high_db: f64,
}

/// The noise levels of one sensor over the rows.
#[derive(Debug, Clone, PartialEq)]
pub struct NoiseLevels {
    /// The levels, ascending SNR, noise off then unknown last.
    pub levels: Vec<NoiseLevel>,
    /// Level index of each row.
    pub of_row: Vec<usize>,
}

fn db_text(x: f64) -> String {
    let s = format!("{x:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Level key of a finite SNR: the value itself, or its bin's lower edge.
fn key(snr_db: f64, bin_db: Option<f64>) -> f64 {
    match bin_db {
        Some(w) => (snr_db / w).floor() * w,
        None => snr_db,
    }
}

/// Groups the rows' SNRs (dB) into levels; `bin_db` (> 0) is the bin
/// width used when there are more than [`MAX_DISCRETE_LEVELS`] distinct
/// finite values.
pub fn noise_levels(snr_db: &[f64], bin_db: f64) -> NoiseLevels {
    let mut finite: Vec<f64> = snr_db.iter().copied().filter(|x| x.is_finite()).collect();
    finite.sort_by(f64::total_cmp);
    finite.dedup();
    let bin = (finite.len() > MAX_DISCRETE_LEVELS).then_some(bin_db);
    let mut keys: Vec<f64> = finite.iter().map(|&x| key(x, bin)).collect();
    keys.dedup();
    let mut levels: Vec<NoiseLevel> = keys
        .iter()
        .map(|&k| match bin {
            Some(w) => NoiseLevel {
                label: format!("[{}, {}) dB", db_text(k), db_text(k + w)),
                snr_db: k + w / 2.0,
                low_db: k,
                high_db: k + w,
            },
            None => NoiseLevel {
                label: format!("{} dB", db_text(k)),
                snr_db: k,
                low_db: k,
                high_db: k,
            },
        })
        .collect();
    let off = levels.len();
    let has_off = snr_db.contains(&f64::INFINITY);
    if has_off {
        levels.push(NoiseLevel {
            label: "noise off".into(),
            snr_db: f64::INFINITY,
            low_db: f64::INFINITY,
            high_db: f64::INFINITY,
        });
    }
    let unknown = levels.len();
    let has_unknown = snr_db.iter().any(|x| !x.is_finite() && *x != f64::INFINITY);
    if has_unknown {
        levels.push(NoiseLevel {
            label: "unknown".into(),
            snr_db: f64::NAN,
            low_db: f64::NAN,
            high_db: f64::NAN,
        });
    }
    let of_row = snr_db
        .iter()
        .map(|&x| {
            if x == f64::INFINITY {
                off
            } else if !x.is_finite() {
                unknown
            } else {
                let k = key(x, bin);
                keys.partition_point(|&e| e < k)
            }
        })
        .collect();
    NoiseLevels { levels, of_row }
}
