//! Reading the columns the benchmark needs from a dataset directory: the
//! features files listed in `manifest.json` (all splits or one), the
//! window label `regime`, the SNR settings of both sensors, `speed_hz`
//! (the operating-point reference), and every indicator column named in
//! the footer's `rubgen.feature_definitions`, with its unit. Only these
//! columns are decoded (a Parquet projection).

use super::error::BenchError;
use super::noise_level::{Sensor, combined_snr_db};
use crate::io::{IoError, ParquetFile, ParquetReadError};
use crate::pipeline::labels::REGIME_VALUES;
use crate::pipeline::manifest::FileEntry;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, Float64Type, Int32Type, Int64Type};
use arrow_array::{Array, RecordBatch};
use arrow_schema::DataType;
use std::path::{Path, PathBuf};

/// Footer key holding the indicator definitions (JSON).
pub const DEFINITIONS_KEY: &str = "rubgen.feature_definitions";
/// The label column.
pub const REGIME_COLUMN: &str = "regime";
/// The operating-point reference column.
pub const SPEED_COLUMN: &str = "speed_hz";
/// Split names a features file can carry.
pub const SPLITS: [&str; 3] = ["train", "validation", "test"];

/// One indicator column.
#[derive(Debug, Clone, PartialEq)]
pub struct IndicatorColumn {
    /// Column name (unit in it, e.g. `disk_a_amp_1x_m`).
    pub name: String,
    /// Unit from the footer definitions (`m`, `Hz`, `1`, …).
    pub unit: String,
    /// The sensor it is computed from (which SNR applies).
    pub sensor: Sensor,
    /// One value per row (null where the feature stage refused the window).
    pub values: Vec<Option<f64>>,
}

/// The benchmark's view of a dataset: one entry per features row.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchData {
    /// The dataset directory.
    pub dir: PathBuf,
    /// Recipe name (manifest).
    pub recipe: String,
    /// Master seed (manifest).
    pub seed: u64,
    /// The split read, or `None` for all.
    pub split: Option<String>,
    /// The features files read, relative to `dir`.
    pub files: Vec<String>,
    /// Regime of each row: an index into [`REGIME_VALUES`].
    pub regime: Vec<usize>,
    /// Scenario of each row (windows of one scenario are correlated).
    pub scenario_id: Vec<i64>,
    /// Spin speed of each row, Hz.
    pub speed_hz: Vec<Option<f64>>,
    /// Combined white + pink SNR of the disk probes per row, dB (+∞ = off).
    pub disk_snr_db: Vec<f64>,
    /// Combined white + pink SNR of the casing sensors per row, dB.
    pub casing_snr_db: Vec<f64>,
    /// Combined white + pink SNR of the housing accelerometers per row, dB
    /// (empty when the dataset has none).
    pub housing_snr_db: Vec<f64>,
    /// Every indicator column, in table order.
    pub indicators: Vec<IndicatorColumn>,
}

impl BenchData {
    /// Rows.
    pub fn rows(&self) -> usize {
        self.regime.len()
    }

    /// The SNR of `sensor` per row, dB.
    pub fn snr_db(&self, sensor: Sensor) -> &[f64] {
        match sensor {
            Sensor::Disk => &self.disk_snr_db,
            Sensor::Casing => &self.casing_snr_db,
            Sensor::Housing => &self.housing_snr_db,
        }
    }

    /// The sensors of the indicator columns, disk and casing always.
    fn sensors(&self) -> Vec<Sensor> {
        let mut v = vec![Sensor::Disk, Sensor::Casing];
        if self.indicators.iter().any(|c| c.sensor == Sensor::Housing) {
            v.push(Sensor::Housing);
        }
        v
    }
}

/// The subset of `manifest.json` the benchmark reads.
#[derive(Debug, serde::Deserialize)]
struct ManifestHead {
    recipe: String,
    seed: u64,
    files: Vec<FileEntry>,
}

fn not_a_dataset(path: &Path, what: impl Into<String>) -> BenchError {
    BenchError::NotADataset {
        path: path.display().to_string(),
        what: what.into(),
    }
}

fn bad_file(path: &Path, what: impl Into<String>) -> BenchError {
    BenchError::BadFile {
        path: path.display().to_string(),
        what: what.into(),
    }
}

/// The features files of `dir` (relative paths from its manifest), those
/// of `split` only if given. Checks that `dir` is a finished dataset and
/// that every listed file exists.
pub fn features_files(
    dir: &Path,
    split: Option<&str>,
) -> Result<(ManifestInfo, Vec<String>), BenchError> {
    if !dir.is_dir() {
        return Err(not_a_dataset(dir, "no such directory"));
    }
    let manifest = dir.join("manifest.json");
    if !manifest.is_file() {
        return Err(not_a_dataset(
            dir,
            "no manifest.json (a sharded run needs `rubgen finalize DIR` first)",
        ));
    }
    let text = std::fs::read_to_string(&manifest).map_err(|e| {
        BenchError::Io(IoError::File {
            path: manifest.display().to_string(),
            message: e.to_string(),
        })
    })?;
    let head: ManifestHead = serde_json::from_str(&text)
        .map_err(|e| not_a_dataset(&manifest, format!("not a rubgen manifest ({e})")))?;
    let files: Vec<String> = head
        .files
        .iter()
        .map(|f| f.path.clone())
        .filter(|p| p.starts_with("features/") && p.ends_with(".parquet"))
        .filter(|p| split.is_none_or(|s| p.starts_with(&format!("features/{s}-"))))
        .collect();
    if files.is_empty() {
        let what = match split {
            Some(s) => format!(
                "manifest.json lists no features file of split `{s}` (features/{s}-*.parquet)"
            ),
            None => "manifest.json lists no features files (features/*.parquet)".to_string(),
        };
        return Err(not_a_dataset(dir, what));
    }
    for f in &files {
        if !dir.join(f).is_file() {
            return Err(not_a_dataset(
                dir,
                format!("{f}, listed in manifest.json, is missing"),
            ));
        }
    }
    Ok((
        ManifestInfo {
            recipe: head.recipe,
            seed: head.seed,
        },
        files,
    ))
}

/// Recipe and seed of a dataset.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ManifestInfo {
    /// Recipe name.
    pub recipe: String,
    /// Master seed.
    pub seed: u64,
}

/// Indicator names and units from a footer's feature definitions, in the
/// order of the file's columns.
fn indicator_defs(path: &Path, file: &ParquetFile) -> Result<Vec<(String, String)>, BenchError> {
    let text = file.footer_value(DEFINITIONS_KEY).ok_or_else(|| {
        bad_file(
            path,
            format!("no footer key `{DEFINITIONS_KEY}` (not a rubgen features file)"),
        )
    })?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| bad_file(path, format!("footer `{DEFINITIONS_KEY}`: {e}")))?;
    let map = json
        .get("features")
        .and_then(|f| f.as_object())
        .ok_or_else(|| {
            bad_file(
                path,
                format!("footer `{DEFINITIONS_KEY}` has no `features` object"),
            )
        })?;
    Ok(file
        .schema()
        .fields()
        .iter()
        .filter_map(|f| {
            let unit = map.get(f.name())?.get("unit")?.as_str()?;
            Some((f.name().clone(), unit.to_string()))
        })
        .collect())
}

fn floats(path: &Path, name: &str, a: &dyn Array) -> Result<Vec<Option<f64>>, BenchError> {
    let out = match a.data_type() {
        DataType::Float64 => a.as_primitive::<Float64Type>().iter().collect(),
        DataType::Float32 => a
            .as_primitive::<Float32Type>()
            .iter()
            .map(|v| v.map(f64::from))
            .collect(),
        DataType::Int64 => a
            .as_primitive::<Int64Type>()
            .iter()
            .map(|v| v.map(|x| x as f64))
            .collect(),
        other => {
            return Err(bad_file(
                path,
                format!("column `{name}` is {other}, expected a number"),
            ));
        }
    };
    Ok(out)
}

fn regimes(path: &Path, a: &dyn Array) -> Result<Vec<usize>, BenchError> {
    let label = |s: Option<&str>| -> Result<usize, BenchError> {
        let s =
            s.ok_or_else(|| bad_file(path, format!("column `{REGIME_COLUMN}` has a null label")))?;
        REGIME_VALUES.iter().position(|r| *r == s).ok_or_else(|| {
            bad_file(
                path,
                format!(
                    "column `{REGIME_COLUMN}`: unknown regime `{s}`; allowed: {}",
                    REGIME_VALUES.join(", ")
                ),
            )
        })
    };
    match a.data_type() {
        DataType::Dictionary(k, v) if **k == DataType::Int32 && **v == DataType::Utf8 => {
            let d = a.as_dictionary::<Int32Type>();
            let values = d.values().as_string::<i32>();
            d.keys()
                .iter()
                .map(|k| label(k.map(|k| values.value(k as usize))))
                .collect()
        }
        DataType::Utf8 => a.as_string::<i32>().iter().map(label).collect(),
        other => Err(bad_file(
            path,
            format!("column `{REGIME_COLUMN}` is {other}, expected a dictionary of strings"),
        )),
    }
}

/// The columns every features file must have besides the indicators: the
/// label, the scenario, the speed and the SNRs of `sensors`.
fn required_columns(sensors: &[Sensor]) -> Vec<String> {
    let mut v = vec![
        REGIME_COLUMN.to_string(),
        "scenario_id".into(),
        SPEED_COLUMN.into(),
    ];
    for s in sensors {
        v.push(format!("{}_white_snr_db", s.as_str()));
        v.push(format!("{}_pink_snr_db", s.as_str()));
    }
    v
}

fn column<'a>(path: &Path, b: &'a RecordBatch, name: &str) -> Result<&'a dyn Array, BenchError> {
    b.column_by_name(name)
        .map(|c| c.as_ref())
        .ok_or_else(|| bad_file(path, format!("no column `{name}`")))
}

/// Appends the rows of one features file to `data` (`data.indicators`
/// empty: taken from this file's footer).
fn read_file(path: &Path, data: &mut BenchData) -> Result<(), BenchError> {
    let parquet = |e: ParquetReadError| match e {
        ParquetReadError::Open { path, message } => BenchError::Io(IoError::File { path, message }),
        other => bad_file(path, format!("cannot decode Parquet: {}", other.message())),
    };
    let file = ParquetFile::open(path).map_err(parquet)?;
    let defs = indicator_defs(path, &file)?;
    if data.indicators.is_empty() {
        for (name, unit) in &defs {
            let sensor = Sensor::of_column(name).ok_or_else(|| {
                bad_file(
                    path,
                    format!("indicator `{name}`: no sensor prefix (disk_, casing_ or housing)"),
                )
            })?;
            data.indicators.push(IndicatorColumn {
                name: name.clone(),
                unit: unit.clone(),
                sensor,
                values: Vec::new(),
            });
        }
        if data.indicators.is_empty() {
            return Err(bad_file(
                path,
                format!("footer `{DEFINITIONS_KEY}` names no column of the file"),
            ));
        }
    }
    let sensors = data.sensors();
    let needed: Vec<String> = required_columns(&sensors)
        .into_iter()
        .chain(data.indicators.iter().map(|c| c.name.clone()))
        .collect();
    let schema = file.schema().clone();
    let roots = needed
        .iter()
        .map(|n| {
            schema
                .index_of(n)
                .map_err(|_| bad_file(path, format!("no column `{n}`")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    for batch in file.batches_of(roots).map_err(parquet)? {
        let b = batch.map_err(parquet)?;
        data.regime
            .extend(regimes(path, column(path, &b, REGIME_COLUMN)?)?);
        let ids = floats(path, "scenario_id", column(path, &b, "scenario_id")?)?;
        data.scenario_id
            .extend(ids.iter().map(|v| v.map_or(-1, |x| x as i64)));
        data.speed_hz
            .extend(floats(path, SPEED_COLUMN, column(path, &b, SPEED_COLUMN)?)?);
        for &s in &sensors {
            let get = |kind: &str| {
                let name = format!("{}_{kind}_snr_db", s.as_str());
                floats(path, &name, column(path, &b, &name)?)
            };
            let (white, pink) = (get("white")?, get("pink")?);
            let off = f64::INFINITY;
            let snr = white
                .iter()
                .zip(&pink)
                .map(|(w, p)| combined_snr_db(w.unwrap_or(off), p.unwrap_or(off)));
            match s {
                Sensor::Disk => data.disk_snr_db.extend(snr),
                Sensor::Casing => data.casing_snr_db.extend(snr),
                Sensor::Housing => data.housing_snr_db.extend(snr),
            }
        }
        for c in &mut data.indicators {
            c.values
                .extend(floats(path, &c.name, column(path, &b, &c.name)?)?);
        }
    }
    Ok(())
}

/// Reads the benchmark's columns from every features file of `dir` (of
/// `split` only, if given: `train`, `validation` or `test`).
pub fn read_dataset(dir: &Path, split: Option<&str>) -> Result<BenchData, BenchError> {
    let (info, files) = features_files(dir, split)?;
    let mut data = BenchData {
        dir: dir.to_path_buf(),
        recipe: info.recipe,
        seed: info.seed,
        split: split.map(str::to_string),
        files: files.clone(),
        regime: Vec::new(),
        scenario_id: Vec::new(),
        speed_hz: Vec::new(),
        disk_snr_db: Vec::new(),
        casing_snr_db: Vec::new(),
        housing_snr_db: Vec::new(),
        indicators: Vec::new(),
    };
    for f in &files {
        read_file(&dir.join(f), &mut data)?;
    }
    Ok(data)
}
