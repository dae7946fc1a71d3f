//! `rubgen features`: compute the rub indicators of an x/y probe pair read
//! from a CSV or Parquet file (formats: [`rubgen::io::signal_read`]).
//!
//! Every problem with the input (missing file, missing column, unparsable
//! value, too short or constant signal, bad `--fs-hz` / `--speed-hz`) is a
//! [`BadInput`] error: exit code 2, with a message naming the file, the
//! column or flag, the value and what is allowed.

use crate::cli::BadInput;
use anyhow::Result;
use features::{AngleReference, FeatureExtractor, expanded_features};
use rubgen::io::{SignalReadError, read_signals};
use std::path::PathBuf;

/// Arguments of `rubgen features`.
#[derive(Debug, clap::Args)]
pub struct FeaturesArgs {
    /// Signal file: CSV with a header (columns `x,y` or `t,x,y`) or Parquet
    /// with float columns `x`, `y`. Format chosen by extension (`.csv`,
    /// `.parquet`/`.pq`), else by the Parquet magic bytes.
    #[arg(long)]
    pub input: PathBuf,
    /// Sample rate of the signals, Hz (> 0).
    #[arg(long = "fs-hz")]
    pub fs_hz: f64,
    /// Rotation speed, Hz (> 0 and <= fs/10). With --keyphasor-col the
    /// pulses define the shaft angle and the speed reported is their mean rate.
    #[arg(long = "speed-hz")]
    pub speed_hz: f64,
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

/// Run `rubgen features`.
pub fn run(args: &FeaturesArgs) -> Result<()> {
    let path = &args.input;
    let signals = read_signals(path, args.keyphasor_col.as_deref()).map_err(read_error)?;
    let pulses = match (signals.keyphasor_pulses(), &args.keyphasor_col) {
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
        _ => None,
    };
    let reference = match &pulses {
        Some(p) => AngleReference::Keyphasor { pulse_samples: p },
        None => AngleReference::Speed {
            speed_hz: args.speed_hz,
        },
    };
    if pulses.is_some() && !(args.speed_hz.is_finite() && args.speed_hz > 0.0) {
        return Err(bad(format!(
            "--speed-hz {} is not allowed; it must be finite and > 0",
            args.speed_hz
        )));
    }
    let values = FeatureExtractor::new()
        .compute(&signals.x, &signals.y, args.fs_hz, reference)
        .map_err(|e| {
            bad(format!(
                "{} (--fs-hz {}, --speed-hz {}): {e}",
                path.display(),
                args.fs_hz,
                args.speed_hz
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
