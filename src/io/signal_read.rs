//! Signal files given to `rubgen features`: an x/y probe pair (and
//! optionally a keyphasor column) from a CSV or Parquet file, with what the
//! file itself says about its sampling.
//!
//! * CSV with a header row naming the columns; `x` and `y` unless other
//!   names are asked for; a time column (`t` or `time_s`, seconds) gives
//!   the sample rate.
//! * Parquet with float64 or float32 columns, `x` and `y` unless other
//!   names are asked for (no nulls); a `t` or `time_s` column as for CSV.
//! * rubgen's own files, recognised by their columns:
//!   * a `rubgen simulate --out` time history (`time_s`, `disk_x_m`,
//!     `disk_y_m`): the disk probes, the speed from the footer's
//!     parameters and the analysis window from its summary;
//!   * a dataset's waveforms table (list columns `disk_a_m`, `disk_b_m`,
//!     one analysis window per row): the window of row `--row`, with its
//!     `fs_hz` and `speed_hz`.
//!
//! The format is chosen by extension (`.csv`, `.parquet`/`.pq`), else by
//! the Parquet magic bytes.

use super::parquet_read::{ParquetFile, ParquetReadError};
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, Float64Type};
use arrow_array::{Array, Float32Array, Float64Array, RecordBatch};
use std::path::Path;

/// Why a signal file could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SignalReadError {
    /// The file is missing, malformed or lacks what is required (bad
    /// input); the message names the file, the column or line, and what
    /// is allowed.
    #[error("{0}")]
    Invalid(String),
    /// The Parquet batch reader could not be set up.
    #[error("opening Parquet reader for {path}: {message}")]
    Reader {
        /// The file.
        path: String,
        /// The decoder's message.
        message: String,
    },
}

impl SignalReadError {
    /// True when the input file is at fault (exit code 2).
    pub fn is_invalid_input(&self) -> bool {
        matches!(self, SignalReadError::Invalid(_))
    }
}

fn invalid(msg: String) -> SignalReadError {
    SignalReadError::Invalid(msg)
}

/// Which columns (or row) of a signal file to read.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ChannelChoice<'a> {
    /// The x channel's column (default `x`, or the file kind's own).
    pub x: Option<&'a str>,
    /// The y channel's column (default `y`, or the file kind's own).
    pub y: Option<&'a str>,
    /// A keyphasor column.
    pub keyphasor: Option<&'a str>,
    /// The row of a waveforms table (default 0).
    pub row: Option<usize>,
}

/// What kind of file the signals came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignalFileKind {
    /// A plain table of samples (CSV or Parquet).
    Plain,
    /// A `rubgen simulate --out` time history.
    SimulateHistory,
    /// A row of a dataset's waveforms table.
    Waveforms,
}

/// The columns read from a signal file, and what the file says about them.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    /// The x probe.
    pub x: Vec<f64>,
    /// The y probe.
    pub y: Vec<f64>,
    /// The keyphasor column, when one was asked for.
    pub keyphasor: Option<Vec<f64>>,
    /// The time column, s, when the file has one.
    pub time_s: Option<Vec<f64>>,
    /// The kind of file.
    pub kind: SignalFileKind,
    /// The names of the x and y channels read.
    pub channels: [String; 2],
    /// The sample rate the file states (a waveforms row's `fs_hz`), Hz.
    pub stated_fs_hz: Option<f64>,
    /// The rotation speed the file states, Hz.
    pub stated_speed_hz: Option<f64>,
    /// The analysis window the file states (a simulation's steady-state
    /// window), s.
    pub analysis_window_s: Option<[f64; 2]>,
    /// Keyphasor pulse positions, samples, that the file lists (a
    /// waveforms row's `keyphasor_samples`).
    pub stated_pulses: Option<Vec<f64>>,
}

/// Names of a time column, seconds.
const TIME_COLUMNS: [&str; 2] = ["time_s", "t"];

impl Signals {
    /// The keyphasor pulses: fractional sample positions of the rising
    /// crossings of half-way between the column's minimum and maximum
    /// (none without a keyphasor column or for a constant one).
    pub fn keyphasor_pulses(&self) -> Option<Vec<f64>> {
        self.keyphasor.as_deref().map(rising_edges)
    }
}

/// Fractional sample positions of the rising crossings of the mid level.
fn rising_edges(k: &[f64]) -> Vec<f64> {
    let (lo, hi) = k
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return Vec::new();
    }
    let mid = 0.5 * (lo + hi);
    (1..k.len())
        .filter(|&i| k[i - 1] < mid && k[i] >= mid)
        .map(|i| (i - 1) as f64 + (mid - k[i - 1]) / (k[i] - k[i - 1]))
        .collect()
}

/// Reads the chosen channels (and keyphasor, time column and what the file
/// states) from `path`.
pub fn read_signals(path: &Path, choice: ChannelChoice) -> Result<Signals, SignalReadError> {
    let bytes = std::fs::read(path)
        .map_err(|e| invalid(format!("cannot read --input {}: {e}", path.display())))?;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let is_parquet = match ext.as_deref() {
        Some("parquet") | Some("pq") => true,
        Some("csv") => false,
        _ => bytes.starts_with(b"PAR1"),
    };
    if is_parquet {
        read_parquet(path, choice)
    } else {
        read_csv(path, &bytes, choice)
    }
}

fn read_csv(path: &Path, bytes: &[u8], choice: ChannelChoice) -> Result<Signals, SignalReadError> {
    let p = path.display();
    let text = std::str::from_utf8(bytes)
        .map_err(|e| invalid(format!("{p}: not UTF-8 text ({e}); expected CSV")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| {
        invalid(format!(
            "{p}: empty file; expected a CSV header `x,y` or `t,x,y`"
        ))
    })?;
    let cols: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
    if cols.iter().all(|c| c.parse::<f64>().is_ok()) {
        return Err(invalid(format!(
            "{p}: line 1 is data, but a header row is required (columns `x,y` or `t,x,y`)"
        )));
    }
    let (x_name, y_name) = (choice.x.unwrap_or("x"), choice.y.unwrap_or("y"));
    let find = |name: &str| {
        cols.iter().position(|c| c == name).ok_or_else(|| {
            invalid(format!(
                "{p}: no column `{name}` in header [{}]; required columns: {x_name}, {y_name} (--x-col, --y-col choose others)",
                cols.join(", ")
            ))
        })
    };
    let ix = find(x_name)?;
    let iy = find(y_name)?;
    let ik = choice.keyphasor.map(find).transpose()?;
    let it = TIME_COLUMNS
        .iter()
        .find_map(|t| cols.iter().position(|c| c == t));
    let mut wanted = vec![(ix, Vec::new()), (iy, Vec::new())];
    if let Some(ik) = ik {
        wanted.push((ik, Vec::new()));
    }
    if let Some(it) = it {
        wanted.push((it, Vec::new()));
    }
    for (lineno, line) in lines {
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != cols.len() {
            return Err(invalid(format!(
                "{p}: line {} has {} fields; the header has {}",
                lineno + 1,
                fields.len(),
                cols.len()
            )));
        }
        for (col, out) in wanted.iter_mut() {
            let raw = fields[*col].trim();
            let v: f64 = raw.parse().map_err(|_| {
                invalid(format!(
                    "{p}: line {}, column `{}`: `{raw}` is not a number",
                    lineno + 1,
                    cols[*col]
                ))
            })?;
            out.push(v);
        }
    }
    let mut columns = wanted.into_iter().map(|(_, v)| v);
    let (x, y) = (
        columns.next().unwrap_or_default(),
        columns.next().unwrap_or_default(),
    );
    let keyphasor = ik.and_then(|_| columns.next());
    let time_s = it.and_then(|_| columns.next());
    Ok(plain(x, y, keyphasor, time_s, [x_name, y_name]))
}

/// Signals of a plain table.
fn plain(
    x: Vec<f64>,
    y: Vec<f64>,
    keyphasor: Option<Vec<f64>>,
    time_s: Option<Vec<f64>>,
    names: [&str; 2],
) -> Signals {
    Signals {
        x,
        y,
        keyphasor,
        time_s,
        kind: SignalFileKind::Plain,
        channels: names.map(str::to_string),
        stated_fs_hz: None,
        stated_speed_hz: None,
        analysis_window_s: None,
        stated_pulses: None,
    }
}

/// The Parquet reader's error with the messages of `rubgen features`.
fn parquet_error(e: ParquetReadError, p: &str) -> SignalReadError {
    match e {
        ParquetReadError::Open { message, .. } => {
            invalid(format!("cannot read --input {p}: {message}"))
        }
        ParquetReadError::NotParquet { message, .. } => {
            invalid(format!("{p}: not a readable Parquet file: {message}"))
        }
        ParquetReadError::Reader { path, message } => SignalReadError::Reader { path, message },
        ParquetReadError::Decode { message, .. } => {
            invalid(format!("{p}: cannot decode Parquet data: {message}"))
        }
    }
}

fn read_parquet(path: &Path, choice: ChannelChoice) -> Result<Signals, SignalReadError> {
    let p = path.display().to_string();
    let file = ParquetFile::open(path).map_err(|e| parquet_error(e, &p))?;
    let has = |name: &str| file.schema().field_with_name(name).is_ok();
    let own_names = choice.x.is_none() && choice.y.is_none() && !has("x");
    if own_names && has("disk_a_m") && has("disk_b_m") {
        return read_waveforms_row(file, &p, choice);
    }
    let history = own_names && has("disk_x_m") && has("disk_y_m") && has("time_s");
    let (x_name, y_name) = if history {
        ("disk_x_m", "disk_y_m")
    } else {
        (choice.x.unwrap_or("x"), choice.y.unwrap_or("y"))
    };
    let time = TIME_COLUMNS.iter().copied().find(|t| has(t));
    let footer_summary = file.footer_value("rubgen.summary");
    let footer_parameters = file.footer_value("rubgen.parameters");
    let mut names = vec![x_name, y_name];
    names.extend(choice.keyphasor);
    names.extend(time);
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for batch in file.batches().map_err(|e| parquet_error(e, &p))? {
        let batch = batch.map_err(|e| parquet_error(e, &p))?;
        for (name, out) in names.iter().zip(cols.iter_mut()) {
            append_floats(&p, &batch, name, out)?;
        }
    }
    let mut columns = cols.into_iter();
    let (x, y) = (
        columns.next().unwrap_or_default(),
        columns.next().unwrap_or_default(),
    );
    let keyphasor = choice.keyphasor.and_then(|_| columns.next());
    let time_s = time.and_then(|_| columns.next());
    let mut s = plain(x, y, keyphasor, time_s, [x_name, y_name]);
    if history {
        s.kind = SignalFileKind::SimulateHistory;
        s.analysis_window_s = footer_summary.as_deref().and_then(summary_window);
        s.stated_speed_hz = footer_parameters.as_deref().and_then(parameters_speed);
    }
    Ok(s)
}

/// `window_s` of a simulation summary (footer `rubgen.summary`).
fn summary_window(json: &str) -> Option<[f64; 2]> {
    let v: serde_json::Value = serde_json::from_str(json).ok()?;
    let w = v.get("window_s")?.as_array()?;
    Some([w.first()?.as_f64()?, w.get(1)?.as_f64()?])
}

/// `speed_hz` of a simulation's parameters (footer `rubgen.parameters`).
fn parameters_speed(json: &str) -> Option<f64> {
    let v: serde_json::Value = serde_json::from_str(json).ok()?;
    v.get("speed_hz")?.as_f64()
}

/// Row `choice.row` (default 0) of a waveforms table: the disk probes of
/// one analysis window, its sample rate and speed.
fn read_waveforms_row(
    file: ParquetFile,
    p: &str,
    choice: ChannelChoice,
) -> Result<Signals, SignalReadError> {
    let row = choice.row.unwrap_or(0);
    let mut seen = 0;
    for batch in file.batches().map_err(|e| parquet_error(e, p))? {
        let batch = batch.map_err(|e| parquet_error(e, p))?;
        if row >= seen + batch.num_rows() {
            seen += batch.num_rows();
            continue;
        }
        let i = row - seen;
        let list = |name: &str| -> Result<Vec<f64>, SignalReadError> {
            let col = batch
                .column_by_name(name)
                .ok_or_else(|| invalid(format!("{p}: no column `{name}`")))?;
            let values = match (col.as_fixed_size_list_opt(), col.as_list_opt::<i32>()) {
                (Some(l), _) => l.value(i),
                (None, Some(l)) => l.value(i),
                (None, None) => {
                    return Err(invalid(format!("{p}: column `{name}` is not a list")));
                }
            };
            if let Some(v) = values.as_primitive_opt::<Float32Type>() {
                Ok(v.values().iter().map(|&x| f64::from(x)).collect())
            } else if let Some(v) = values.as_primitive_opt::<Float64Type>() {
                Ok(v.values().to_vec())
            } else {
                Err(invalid(format!(
                    "{p}: column `{name}` is not a list of floats"
                )))
            }
        };
        let scalar = |name: &str| {
            batch
                .column_by_name(name)
                .and_then(|c| c.as_primitive_opt::<Float64Type>().map(|a| a.value(i)))
        };
        let pulses = batch.column_by_name("keyphasor_samples").and_then(|c| {
            let l = c.as_list_opt::<i32>()?.value(i);
            let v = l.as_primitive_opt::<arrow_array::types::Int32Type>()?;
            Some(v.values().iter().map(|&k| f64::from(k)).collect())
        });
        let (a, b) = ("disk_a_m", "disk_b_m");
        return Ok(Signals {
            x: list(a)?,
            y: list(b)?,
            keyphasor: None,
            time_s: None,
            kind: SignalFileKind::Waveforms,
            channels: [a.into(), b.into()],
            stated_fs_hz: scalar("fs_hz"),
            stated_speed_hz: scalar("speed_hz"),
            analysis_window_s: None,
            stated_pulses: pulses,
        });
    }
    Err(invalid(format!(
        "{p}: --row {row}: the waveforms table has {seen} rows; allowed: 0 ..= {}",
        seen.saturating_sub(1)
    )))
}

/// Appends the float column `name` of `batch` (of file `p`) to `out`.
fn append_floats(
    p: &str,
    batch: &RecordBatch,
    name: &str,
    out: &mut Vec<f64>,
) -> Result<(), SignalReadError> {
    let arr = batch.column_by_name(name).ok_or_else(|| {
        invalid(format!(
            "{p}: no column `{name}` (--x-col, --y-col choose the channels; found: {})",
            batch
                .schema()
                .fields()
                .iter()
                .map(|f| f.name().as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ))
    })?;
    if arr.null_count() > 0 {
        return Err(invalid(format!(
            "{p}: column `{name}` has {} null values; nulls are not allowed",
            arr.null_count()
        )));
    }
    if let Some(a) = arr.as_any().downcast_ref::<Float64Array>() {
        out.extend_from_slice(a.values());
    } else if let Some(a) = arr.as_any().downcast_ref::<Float32Array>() {
        out.extend(a.values().iter().map(|&v| f64::from(v)));
    } else {
        return Err(invalid(format!(
            "{p}: column `{name}` has type {}; allowed: float64, float32",
            arr.data_type()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pulses_are_the_rising_mid_level_crossings() {
        let s = plain(
            vec![],
            vec![],
            Some(vec![0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 2.0, 2.0]),
            None,
            ["x", "y"],
        );
        // Mid level 1.0: reached at sample 2, then crossed at 5.5.
        assert_eq!(s.keyphasor_pulses(), Some(vec![2.0, 5.5]));
        let constant = Signals {
            keyphasor: Some(vec![1.0; 4]),
            ..s.clone()
        };
        assert_eq!(constant.keyphasor_pulses(), Some(vec![]));
        let none = Signals {
            keyphasor: None,
            ..s
        };
        assert_eq!(none.keyphasor_pulses(), None);
    }

    #[test]
    fn csv_needs_a_header_with_x_and_y() {
        let p = Path::new("s.csv");
        let none = ChannelChoice::default();
        let ok = read_csv(p, b"t,x,y\n0,1,2\n1,3,4\n", none).unwrap();
        assert_eq!(
            (ok.x, ok.y, ok.keyphasor, ok.time_s),
            (vec![1.0, 3.0], vec![2.0, 4.0], None, Some(vec![0.0, 1.0]))
        );
        let e = read_csv(p, b"0,1\n", none).unwrap_err();
        assert!(e.is_invalid_input());
        assert!(e.to_string().contains("a header row is required"), "{e}");
        let e = read_csv(p, b"t,x\n0,1\n", none).unwrap_err();
        assert_eq!(
            e.to_string(),
            "s.csv: no column `y` in header [t, x]; required columns: x, y (--x-col, --y-col choose others)"
        );
        let named = ChannelChoice {
            x: Some("a"),
            y: Some("b"),
            ..none
        };
        let ok = read_csv(p, b"a,b,k\n1,2,0\n3,4,1\n", named).unwrap();
        assert_eq!(
            (ok.x, ok.y, ok.time_s),
            (vec![1.0, 3.0], vec![2.0, 4.0], None)
        );
    }
}
