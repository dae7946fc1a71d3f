//! `rubgen features`: compute the rub indicators of an x/y probe pair read
//! from a CSV or Parquet file, or from rubgen's own files (a `simulate
//! --out` history, a dataset's waveforms table; formats:
//! [`rubgen::io::signal_read`]). The sample rate comes from `--fs-hz` or
//! the file's time column, the speed from `--speed-hz` or the file; when
//! both are there they must agree.
//!
//! Every problem with the input (missing file, missing column, unparsable
//! value, too short or constant signal, bad `--fs-hz` / `--speed-hz`) is a
//! [`BadInput`] error: exit code 2, with a message naming the file, the
//! column or flag, the value and what is allowed.

use crate::cli::BadInput;
use anyhow::Result;
use features::{AngleReference, FeatureExtractor, expanded_features};
use rubgen::io::signal_read::{ChannelChoice, SignalFileKind, Signals};
use rubgen::io::{SignalReadError, read_signals};
use std::path::PathBuf;

/// Arguments of `rubgen features`.
#[derive(Debug, clap::Args)]
pub struct FeaturesArgs {
    /// Signal file: CSV with a header (columns `x,y` or `t,x,y`) or Parquet
    /// with float columns `x`, `y` (and optionally a time column `t` or
    /// `time_s`, s); or a `rubgen simulate --out` file (disk probes, speed
    /// and the run's analysis window from the file) or a dataset's
    /// waveforms table (one window per row, see --row). Format chosen by
    /// extension (`.csv`, `.parquet`/`.pq`), else by the Parquet magic bytes.
    #[arg(long)]
    pub input: PathBuf,
    /// Sample rate of the signals, Hz (> 0). Optional when the file has a
    /// time column or states it; if both are given they must agree to 0.1 %.
    #[arg(long = "fs-hz")]
    pub fs_hz: Option<f64>,
    /// Rotation speed, Hz (> 0 and <= fs/10). Optional for rubgen's own
    /// files, which state it. With --keyphasor-col the pulses define the
    /// shaft angle and the speed reported is their mean rate.
    #[arg(long = "speed-hz")]
    pub speed_hz: Option<f64>,
    /// Column of the x channel (default `x`; rubgen's files: the disk probes).
    #[arg(long = "x-col", value_name = "NAME")]
    pub x_col: Option<String>,
    /// Column of the y channel (default `y`).
    #[arg(long = "y-col", value_name = "NAME")]
    pub y_col: Option<String>,
    /// Row of a waveforms table (one analysis window per row; default 0).
    #[arg(long, value_name = "N")]
    pub row: Option<usize>,
    /// For a `simulate --out` file: use every sample, not only the run's
    /// analysis window (the steady state its summary was computed on).
    #[arg(long)]
    pub whole_file: bool,
    /// Print one JSON object `{name: value}` instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Column holding a keyphasor pulse train: one pulse per revolution, at
    /// each rising crossing of half-way between its minimum and maximum.
    /// Phases are then relative to the pulses.
    #[arg(long = "keyphasor-col")]
    pub keyphasor_col: Option<String>,
}

fn bad(msg: String) -> anyhow::Error {
    anyhow::Error::new(BadInput(msg))
}

/// A reading error as an anyhow error; input errors are marked for exit 2.
fn read_error(e: SignalReadError) -> anyhow::Error {
    if e.is_invalid_input() {
        bad(e.to_string())
    } else {
        anyhow::Error::new(e)
    }
}

/// Relative disagreement allowed between a flag and what the file says.
const AGREEMENT: f64 = 1e-3;

/// Largest spread of a time column's steps, relative to their mean, that
/// still counts as uniform sampling (CSV times printed with 6 digits jitter
/// by well under 1 %).
const UNIFORM_STEP: f64 = 0.01;

/// The sample rate from the time column (None without one).
fn time_column_rate(signals: &Signals, path: &std::path::Path) -> Result<Option<f64>> {
    let Some(t) = signals.time_s.as_deref().filter(|t| t.len() >= 2) else {
        return Ok(None);
    };
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let worst = t
        .windows(2)
        .map(|w| ((w[1] - w[0]) - dt).abs())
        .fold(0.0f64, f64::max);
    if dt.is_nan() || dt <= 0.0 || worst > UNIFORM_STEP * dt {
        return Err(bad(format!(
            "{}: the time column is not uniformly sampled (mean step {dt:e} s, a step differs by {worst:e} s; allowed: {} %)",
            path.display(),
            UNIFORM_STEP * 100.0
        )));
    }
    Ok(Some(1.0 / dt))
}

/// `flag`, or the file's `stated` value, or an error; both must agree.
fn agreed(
    name: &str,
    flag: Option<f64>,
    stated: Option<(f64, &str)>,
    path: &std::path::Path,
) -> Result<f64> {
    match (flag, stated) {
        (Some(f), Some((v, from))) if (f - v).abs() > AGREEMENT * v.abs() => Err(bad(format!(
            "--{name} {f}: {} says {v} ({from}); they must agree to {} % (drop the flag to use the file's)",
            path.display(),
            AGREEMENT * 100.0
        ))),
        (Some(f), _) => Ok(f),
        (None, Some((v, _))) => Ok(v),
        (None, None) => Err(bad(format!(
            "--{name} is required: {} does not state it (no time column `t`/`time_s`, not a rubgen file)",
            path.display()
        ))),
    }
}

/// Keeps the samples of `window` (a simulation's analysis window).
fn keep_window(signals: &mut Signals, window: [f64; 2]) {
    let Some(t) = signals.time_s.as_ref() else {
        return;
    };
    let keep: Vec<bool> = t
        .iter()
        .map(|&v| v >= window[0] - 1e-12 && v <= window[1] + 1e-12)
        .collect();
    let filter = |v: &mut Vec<f64>| {
        let mut k = keep.iter();
        v.retain(|_| *k.next().unwrap_or(&false));
    };
    filter(&mut signals.x);
    filter(&mut signals.y);
    if let Some(kp) = signals.keyphasor.as_mut() {
        filter(kp);
    }
    if let Some(t) = signals.time_s.as_mut() {
        filter(t);
    }
}

/// Run `rubgen features`.
pub fn run(args: &FeaturesArgs) -> Result<()> {
    let path = &args.input;
    let choice = ChannelChoice {
        x: args.x_col.as_deref(),
        y: args.y_col.as_deref(),
        keyphasor: args.keyphasor_col.as_deref(),
        row: args.row,
    };
    let mut signals = read_signals(path, choice).map_err(read_error)?;
    let file_fs = match time_column_rate(&signals, path)? {
        Some(fs) => Some((fs, "its time column")),
        None => signals.stated_fs_hz.map(|fs| (fs, "the row's fs_hz")),
    };
    let fs_hz = agreed("fs-hz", args.fs_hz, file_fs, path)?;
    let speed_hz = agreed(
        "speed-hz",
        args.speed_hz,
        signals.stated_speed_hz.map(|v| (v, "the file's speed_hz")),
        path,
    )?;
    let window = match (signals.kind, signals.analysis_window_s) {
        (SignalFileKind::SimulateHistory, Some(w)) if !args.whole_file => {
            keep_window(&mut signals, w);
            format!(", the run's analysis window {:.3}–{:.3} s", w[0], w[1])
        }
        _ => String::new(),
    };
    eprintln!(
        "{}: channels {} and {}, {} samples at {fs_hz} Hz, speed {speed_hz} Hz{window}",
        path.display(),
        signals.channels[0],
        signals.channels[1],
        signals.x.len()
    );
    let pulses = match (
        signals.keyphasor_pulses().or(signals.stated_pulses.clone()),
        &args.keyphasor_col,
    ) {
        (Some(p), Some(name)) => {
            if p.len() < 2 {
                return Err(bad(format!(
                    "{}: keyphasor column `{name}` has {} pulses; need at least 13 (one per revolution, 12 revolutions)",
                    path.display(),
                    p.len()
                )));
            }
            Some(p)
        }
        // A waveforms row's own pulses: the reference the dataset used.
        (Some(p), None) if p.len() >= 2 => Some(p),
        _ => None,
    };
    let reference = match &pulses {
        Some(p) => AngleReference::Keyphasor { pulse_samples: p },
        None => AngleReference::Speed { speed_hz },
    };
    if pulses.is_some() && !(speed_hz.is_finite() && speed_hz > 0.0) {
        return Err(bad(format!(
            "--speed-hz {speed_hz} is not allowed; it must be finite and > 0"
        )));
    }
    let values = FeatureExtractor::new()
        .compute(&signals.x, &signals.y, fs_hz, reference)
        .map_err(|e| {
            bad(format!(
                "{} (--fs-hz {fs_hz}, --speed-hz {speed_hz}): {e}",
                path.display()
            ))
        })?;
    let defs = expanded_features();
    if args.json {
        let mut map = serde_json::Map::new();
        for (name, v) in &values.entries {
            map.insert(name.clone(), serde_json::json!(v));
        }
        println!("{}", serde_json::Value::Object(map));
    } else {
        let width = defs.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
        println!("{:width$}  {:>14}  unit", "indicator", "value");
        for ((name, v), (_, def)) in values.entries.iter().zip(&defs) {
            println!("{name:width$}  {v:>14.6e}  {}", def.unit);
        }
    }
    Ok(())
}
