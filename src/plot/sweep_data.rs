//! A `rubgen sweep` output as the sweep plots read it: the bifurcation
//! points, the per-speed status and regime, and (for waterfalls) the
//! per-speed spectra, from the sweep's files (`crate::pipeline::sweep::files`).

use super::PlotError;
use super::run_data::fmt_hz;
use crate::io::{Table, read_table};
use crate::pipeline::sweep::files::{points, spectra, summary};
use crate::pipeline::sweep::{
    SPECTRA_PART, SUMMARY_PART, SWEEP_FOOTER_KEY, sweep_companion, sweep_points_path,
};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// One once-per-revolution disk position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint {
    /// Spin speed, Hz.
    pub speed_hz: f64,
    /// Distance of the disk centre from the bearing axis, m.
    pub radius_m: f64,
}

/// One speed of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpeed {
    /// Spin speed, Hz.
    pub speed_hz: f64,
    /// Why the speed failed (casing breach, divergence); `None` when ok.
    pub failure: Option<String>,
    /// Regime label when ok.
    pub regime: Option<String>,
}

/// The steady-state amplitude spectra of one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedSpectrum {
    /// Spin speed, Hz.
    pub speed_hz: f64,
    /// Bin frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// Disk y amplitude per bin, m.
    pub rotor_amp_m: Vec<f64>,
    /// Casing probe y amplitude per bin, m.
    pub casing_amp_m: Vec<f64>,
}

/// A sweep ready to plot.
#[derive(Debug, Clone)]
pub struct SweepData {
    /// Bifurcation points of every speed that succeeded.
    pub points: Vec<SweepPoint>,
    /// Every speed in order, failed ones included.
    pub speeds: Vec<SweepSpeed>,
    /// The per-speed spectra (`None` for sweeps written without them).
    pub spectra: Option<Vec<SpeedSpectrum>>,
    /// Radial clearance, m.
    pub clearance_m: f64,
    /// Casing offset from the bearing axis, m.
    pub eccentricity_m: f64,
    /// Stator model label.
    pub model: String,
    /// The points file, for messages.
    pub source: String,
    spectra_path: PathBuf,
}

impl SweepData {
    /// Read the sweep that `path` (the points file or a companion) belongs to.
    pub fn open(path: &Path) -> Result<SweepData, PlotError> {
        let points_path = sweep_points_path(path);
        let points_table = read_table(&points_path)?;
        let meta = sweep_meta(&points_table)?;
        let summary = read_table(&sweep_companion(&points_path, SUMMARY_PART))?;
        let spectra_path = sweep_companion(&points_path, SPECTRA_PART);
        let spectra = if spectra_path.exists() {
            Some(spectra_of(&read_table(&spectra_path)?)?)
        } else {
            None
        };
        let scenario = &meta["scenario"];
        Ok(SweepData {
            points: points_of(&points_table)?,
            speeds: speeds_of(&summary)?,
            spectra,
            clearance_m: scenario["clearance_m"].as_f64().unwrap_or(f64::NAN),
            eccentricity_m: scenario["eccentricity_m"].as_f64().unwrap_or(0.0),
            model: scenario["model"].as_str().unwrap_or("?").to_string(),
            source: points_path.display().to_string(),
            spectra_path,
        })
    }

    /// The spectra, or the error naming what a `kind` plot misses.
    pub fn spectra_for(&self, kind: &str) -> Result<&[SpeedSpectrum], PlotError> {
        match &self.spectra {
            Some(s) if !s.is_empty() => Ok(s),
            _ => Err(PlotError::MissingData {
                kind: kind.into(),
                path: self.source.clone(),
                missing: format!(
                    "it needs the per-speed spectra in {}, which this sweep does not have \
                     (sweeps written before the spectra table existed, or every speed failed): \
                     re-run `rubgen sweep`",
                    self.spectra_path.display()
                ),
            }),
        }
    }

    /// "40-110 Hz, flexible casing, concentric" and the like.
    pub fn description(&self) -> String {
        let (lo, hi) = self
            .speeds
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.speed_hz), hi.max(s.speed_hz))
            });
        let stator = if self.model == "rigid-ring" {
            "rigid ring"
        } else {
            "flexible casing"
        };
        let geometry = if self.eccentricity_m > 0.0 {
            format!("eccentric {:.1} mm", 1e3 * self.eccentricity_m)
        } else {
            "concentric".into()
        };
        format!(
            "{}-{} Hz, {} speeds, {stator}, {geometry}",
            fmt_hz(lo),
            fmt_hz(hi),
            self.speeds.len()
        )
    }
}

fn sweep_meta(t: &Table) -> Result<Value, PlotError> {
    let path = t.path().display().to_string();
    let raw = t
        .metadata
        .get(SWEEP_FOOTER_KEY)
        .ok_or_else(|| PlotError::NotRubgenOutput {
            path: path.clone(),
            reason: format!("its footer has no `{SWEEP_FOOTER_KEY}`"),
        })?;
    serde_json::from_str(raw).map_err(|e| PlotError::NotRubgenOutput {
        path,
        reason: format!("footer `{SWEEP_FOOTER_KEY}` is not JSON: {e}"),
    })
}

fn points_of(t: &Table) -> Result<Vec<SweepPoint>, PlotError> {
    let speed = t.f64s(points::SPEED_HZ)?;
    let radius = t.f64s(points::RADIUS_M)?;
    Ok(speed
        .iter()
        .zip(radius)
        .map(|(&speed_hz, &radius_m)| SweepPoint { speed_hz, radius_m })
        .collect())
}

fn speeds_of(t: &Table) -> Result<Vec<SweepSpeed>, PlotError> {
    let speed = t.f64s(summary::SPEED_HZ)?;
    let status = t.strs(summary::STATUS)?;
    let failure = t.strs(summary::FAILURE)?;
    let regime = t.strs(summary::REGIME)?;
    Ok((0..speed.len())
        .map(|i| SweepSpeed {
            speed_hz: speed[i],
            failure: match status[i].as_deref() {
                Some(summary::STATUS_OK) => None,
                _ => Some(
                    failure[i]
                        .clone()
                        .unwrap_or_else(|| summary::STATUS_FAILED.into()),
                ),
            },
            regime: regime[i].clone(),
        })
        .collect())
}

/// Rows grouped by speed (the writer emits each speed's bins contiguously).
fn spectra_of(t: &Table) -> Result<Vec<SpeedSpectrum>, PlotError> {
    let speed = t.f64s(spectra::SPEED_HZ)?;
    let freq = t.f64s(spectra::FREQ_HZ)?;
    let rotor = t.f64s(spectra::ROTOR_AMP_M)?;
    let casing = t.f64s(spectra::CASING_AMP_M)?;
    let mut out: Vec<SpeedSpectrum> = Vec::new();
    for i in 0..speed.len() {
        if out.last().is_none_or(|s| s.speed_hz != speed[i]) {
            out.push(SpeedSpectrum {
                speed_hz: speed[i],
                freq_hz: Vec::new(),
                rotor_amp_m: Vec::new(),
                casing_amp_m: Vec::new(),
            });
        }
        if let Some(s) = out.last_mut() {
            s.freq_hz.push(freq[i]);
            s.rotor_amp_m.push(rotor[i]);
            s.casing_amp_m.push(casing[i]);
        }
    }
    Ok(out)
}
