//! The benchmark: every indicator against every regime present
//! (one-vs-rest), over all selected rows and per noise level of the
//! indicator's sensor, ranked per regime by |AUC − 0.5|.

use super::dataset::{BenchData, SPEED_COLUMN};
use super::error::BenchError;
use super::metrics::Metrics;
use super::noise_level::{NoiseLevel, NoiseLevels, Sensor, noise_levels};
use super::notes::{Notes, notes};
use super::scores::SortedScores;
use crate::pipeline::labels::REGIME_VALUES;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BTreeSet;

/// How the ranking is ordered (printed with every table).
pub const RANKING: &str = "per regime, by |AUC − 0.5| (largest first; ties by balanced accuracy, then name; undefined last)";

/// Settings of a benchmark run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BenchOptions {
    /// Width of the SNR bins when a sensor's SNR takes many values, dB.
    pub snr_bin_db: f64,
}

impl Default for BenchOptions {
    fn default() -> Self {
        BenchOptions {
            snr_bin_db: super::noise_level::DEFAULT_SNR_BIN_DB,
        }
    }
}

/// One score's metrics for one regime over all selected rows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Entry {
    /// The positive class (the rest are negatives).
    pub regime: String,
    /// 1-based place in the regime's ranking (0 for a reference score).
    pub rank: usize,
    /// The column.
    pub indicator: String,
    /// Its unit (the threshold's unit).
    pub unit: String,
    /// Its sensor (`None` for a reference score).
    pub sensor: Option<Sensor>,
    /// The metrics.
    pub metrics: Metrics,
}

/// One indicator's metrics for one regime at one noise level.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LevelEntry {
    /// The positive class.
    pub regime: String,
    /// The indicator column.
    pub indicator: String,
    /// Its unit.
    pub unit: String,
    /// Its sensor (whose SNR defines the level).
    pub sensor: Sensor,
    /// The noise level.
    pub level: NoiseLevel,
    /// The metrics over the level's rows.
    pub metrics: Metrics,
}

/// Row and scenario counts of one regime.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ClassCount {
    /// The regime.
    pub regime: String,
    /// Feature rows (analysis windows).
    pub windows: u64,
    /// Distinct scenarios among them.
    pub scenarios: u64,
}

/// What was benchmarked.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DatasetSummary {
    /// The dataset directory.
    pub dir: String,
    /// Recipe name.
    pub recipe: String,
    /// Master seed.
    pub seed: u64,
    /// The split read (`None`: all).
    pub split: Option<String>,
    /// The features files read, relative to `dir`.
    pub files: Vec<String>,
    /// Rows read.
    pub rows: u64,
    /// Windows and scenarios per regime, in code order (absent ones too).
    pub classes: Vec<ClassCount>,
}

/// The whole result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Benchmark {
    /// What was read.
    pub dataset: DatasetSummary,
    /// The ranking rule.
    pub ranking: &'static str,
    /// Regimes benchmarked (present in the rows), code order.
    pub regimes: Vec<String>,
    /// Regimes without rows (not benchmarked).
    pub absent_regimes: Vec<String>,
    /// Every indicator × regime, by regime then rank.
    pub overall: Vec<Entry>,
    /// The operating-point reference `speed_hz` per regime: what the speed
    /// alone separates (not an indicator).
    pub reference: Vec<Entry>,
    /// Every indicator × regime × noise level, by regime, indicator (in
    /// table order), level.
    pub by_noise: Vec<LevelEntry>,
    /// Data oddities found on the way.
    pub notes: Notes,
}

/// One score column's finite values sorted, with their row's class and
/// noise level; non-finite rows counted per level.
struct Column {
    sorted: Vec<(f64, usize, usize)>,
    excluded_per_level: Vec<u64>,
}

fn sort_column(values: &[Option<f64>], classes: &[usize], levels: Option<&NoiseLevels>) -> Column {
    let level = |i: usize| levels.map_or(0, |l| l.of_row[i]);
    let n_levels = levels.map_or(1, |l| l.levels.len());
    let mut excluded_per_level = vec![0u64; n_levels];
    let mut sorted = Vec::with_capacity(values.len());
    for (i, v) in values.iter().enumerate() {
        match v {
            Some(x) if x.is_finite() => sorted.push((*x, classes[i], level(i))),
            _ => excluded_per_level[level(i)] += 1,
        }
    }
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    Column {
        sorted,
        excluded_per_level,
    }
}

impl Column {
    /// Metrics for `regime` over the rows of `level` (all rows if `None`).
    fn metrics(&self, regime: usize, level: Option<usize>) -> Metrics {
        let values: Vec<(f64, bool)> = self
            .sorted
            .iter()
            .filter(|v| level.is_none_or(|l| v.2 == l))
            .map(|v| (v.0, v.1 == regime))
            .collect();
        let excluded = match level {
            Some(l) => self.excluded_per_level[l],
            None => self.excluded_per_level.iter().sum(),
        };
        Metrics::of_sorted(&SortedScores::from_sorted(values, excluded))
    }
}

/// Descending |AUC − 0.5|, then balanced accuracy, then name; undefined last.
fn rank_order(a: &Entry, b: &Entry) -> std::cmp::Ordering {
    let key = |e: &Entry| {
        (
            e.metrics.distance_from_chance().unwrap_or(-1.0),
            e.metrics
                .balanced_accuracy
                .map_or(-1.0, |x| x.balanced_accuracy),
        )
    };
    let (ka, kb) = (key(a), key(b));
    kb.0.total_cmp(&ka.0)
        .then(kb.1.total_cmp(&ka.1))
        .then_with(|| a.indicator.cmp(&b.indicator))
}

fn class_counts(data: &BenchData) -> Vec<ClassCount> {
    REGIME_VALUES
        .iter()
        .enumerate()
        .map(|(r, name)| {
            let rows: Vec<usize> = (0..data.rows()).filter(|&i| data.regime[i] == r).collect();
            let scenarios: BTreeSet<i64> = rows.iter().map(|&i| data.scenario_id[i]).collect();
            ClassCount {
                regime: name.to_string(),
                windows: rows.len() as u64,
                scenarios: scenarios.len() as u64,
            }
        })
        .collect()
}

/// Runs the benchmark on `data`. Refuses (as bad input) a selection
/// without rows or with a single regime.
pub fn run_benchmark(data: &BenchData, options: &BenchOptions) -> Result<Benchmark, BenchError> {
    let classes = class_counts(data);
    let present: Vec<usize> = (0..REGIME_VALUES.len())
        .filter(|&r| classes[r].windows > 0)
        .collect();
    let selection = match &data.split {
        Some(s) => format!("split `{s}`"),
        None => "all splits".to_string(),
    };
    if data.rows() == 0 {
        return Err(BenchError::NotBenchmarkable {
            path: data.dir.display().to_string(),
            what: format!("the features files of {selection} hold no rows"),
        });
    }
    if present.len() < 2 {
        return Err(BenchError::NotBenchmarkable {
            path: data.dir.display().to_string(),
            what: format!(
                "every one of the {} windows of {selection} is `{}`; one-vs-rest needs at least two regimes",
                data.rows(),
                REGIME_VALUES[present[0]]
            ),
        });
    }
    let levels_of = |s: Sensor| noise_levels(data.snr_db(s), options.snr_bin_db);
    let (disk_levels, casing_levels, housing_levels) = (
        levels_of(Sensor::Disk),
        levels_of(Sensor::Casing),
        levels_of(Sensor::Housing),
    );
    let sensor_levels = |s: Sensor| match s {
        Sensor::Disk => &disk_levels,
        Sensor::Casing => &casing_levels,
        Sensor::Housing => &housing_levels,
    };
    let per_indicator: Vec<(Vec<Entry>, Vec<LevelEntry>)> = data
        .indicators
        .par_iter()
        .map(|c| {
            let levels = sensor_levels(c.sensor);
            let col = sort_column(&c.values, &data.regime, Some(levels));
            let mut overall = Vec::new();
            let mut by_level = Vec::new();
            for &r in &present {
                overall.push(Entry {
                    regime: REGIME_VALUES[r].to_string(),
                    rank: 0,
                    indicator: c.name.clone(),
                    unit: c.unit.clone(),
                    sensor: Some(c.sensor),
                    metrics: col.metrics(r, None),
                });
                for (l, level) in levels.levels.iter().enumerate() {
                    by_level.push(LevelEntry {
                        regime: REGIME_VALUES[r].to_string(),
                        indicator: c.name.clone(),
                        unit: c.unit.clone(),
                        sensor: c.sensor,
                        level: level.clone(),
                        metrics: col.metrics(r, Some(l)),
                    });
                }
            }
            (overall, by_level)
        })
        .collect();
    let mut overall = Vec::new();
    let mut by_noise = Vec::new();
    for &r in &present {
        let name = REGIME_VALUES[r];
        let mut entries: Vec<Entry> = per_indicator
            .iter()
            .flat_map(|(o, _)| o.iter().filter(|e| e.regime == name).cloned())
            .collect();
        entries.sort_by(rank_order);
        for (k, e) in entries.iter_mut().enumerate() {
            e.rank = k + 1;
        }
        overall.extend(entries);
        by_noise.extend(
            per_indicator
                .iter()
                .flat_map(|(_, l)| l.iter().filter(|e| e.regime == name).cloned()),
        );
    }
    let speed = sort_column(&data.speed_hz, &data.regime, None);
    let reference = present
        .iter()
        .map(|&r| Entry {
            regime: REGIME_VALUES[r].to_string(),
            rank: 0,
            indicator: SPEED_COLUMN.to_string(),
            unit: "Hz".to_string(),
            sensor: None,
            metrics: speed.metrics(r, None),
        })
        .collect();
    let notes = notes(data, &classes, &overall);
    Ok(Benchmark {
        dataset: DatasetSummary {
            dir: data.dir.display().to_string(),
            recipe: data.recipe.clone(),
            seed: data.seed,
            split: data.split.clone(),
            files: data.files.clone(),
            rows: data.rows() as u64,
            classes,
        },
        ranking: RANKING,
        regimes: present
            .iter()
            .map(|&r| REGIME_VALUES[r].to_string())
            .collect(),
        absent_regimes: (0..REGIME_VALUES.len())
            .filter(|r| !present.contains(r))
            .map(|r| REGIME_VALUES[r].to_string())
            .collect(),
        overall,
        reference,
        by_noise,
        notes,
    })
}
