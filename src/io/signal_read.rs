//! Signal files given to `rubgen features`: an x/y probe pair (and
//! optionally a keyphasor column) from a CSV or Parquet file.
//!
//! * CSV with a header row naming the columns; `x` and `y` are required, a
//!   leading `t` (or any other column) is ignored unless named as the
//!   keyphasor column.
//! * Parquet with float64 or float32 columns `x` and `y` (no nulls).
//!
//! The format is chosen by extension (`.csv`, `.parquet`/`.pq`), else by
//! the Parquet magic bytes.

use super::parquet_read::{ParquetFile, ParquetReadError};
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

/// The columns read from a signal file.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    /// The `x` probe.
    pub x: Vec<f64>,
    /// The `y` probe.
    pub y: Vec<f64>,
    /// The keyphasor column, when one was asked for.
    pub keyphasor: Option<Vec<f64>>,
}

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

/// Reads `x`, `y` and the column `keyphasor` (if given) from `path`.
pub fn read_signals(path: &Path, keyphasor: Option<&str>) -> Result<Signals, SignalReadError> {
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
        read_parquet(path, keyphasor)
    } else {
        read_csv(path, &bytes, keyphasor)
    }
}

fn read_csv(
    path: &Path,
    bytes: &[u8],
    keyphasor: Option<&str>,
) -> Result<Signals, SignalReadError> {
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
    let find = |name: &str| {
        cols.iter().position(|c| c == name).ok_or_else(|| {
            invalid(format!(
                "{p}: no column `{name}` in header [{}]; required columns: x, y",
                cols.join(", ")
            ))
        })
    };
    let ix = find("x")?;
    let iy = find("y")?;
    let ik = keyphasor.map(find).transpose()?;
    let mut wanted = vec![(ix, Vec::new()), (iy, Vec::new())];
    if let Some(ik) = ik {
        wanted.push((ik, Vec::new()));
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
    Ok(signals(wanted.into_iter().map(|(_, v)| v).collect()))
}

/// `[x, y, keyphasor?]` as [`Signals`].
fn signals(columns: Vec<Vec<f64>>) -> Signals {
    let mut it = columns.into_iter();
    let x = it.next().unwrap_or_default();
    let y = it.next().unwrap_or_default();
    Signals {
        x,
        y,
        keyphasor: it.next(),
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

fn read_parquet(path: &Path, keyphasor: Option<&str>) -> Result<Signals, SignalReadError> {
    let p = path.display().to_string();
    let batches = ParquetFile::open(path)
        .and_then(ParquetFile::batches)
        .map_err(|e| parquet_error(e, &p))?;
    let mut names = vec!["x", "y"];
    if let Some(k) = keyphasor {
        names.push(k);
    }
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for batch in batches {
        let batch = batch.map_err(|e| parquet_error(e, &p))?;
        for (name, out) in names.iter().zip(cols.iter_mut()) {
            append_floats(&p, &batch, name, out)?;
        }
    }
    Ok(signals(cols))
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
            "{p}: no column `{name}`; required float columns: x, y (found: {})",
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
        let s = Signals {
            x: vec![],
            y: vec![],
            keyphasor: Some(vec![0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 2.0, 2.0]),
        };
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
        let ok = read_csv(p, b"t,x,y\n0,1,2\n1,3,4\n", None).unwrap();
        assert_eq!(
            (ok.x, ok.y, ok.keyphasor),
            (vec![1.0, 3.0], vec![2.0, 4.0], None)
        );
        let e = read_csv(p, b"0,1\n", None).unwrap_err();
        assert!(e.is_invalid_input());
        assert!(e.to_string().contains("a header row is required"), "{e}");
        let e = read_csv(p, b"t,x\n0,1\n", None).unwrap_err();
        assert_eq!(
            e.to_string(),
            "s.csv: no column `y` in header [t, x]; required columns: x, y"
        );
    }
}
