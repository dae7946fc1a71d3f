//! Shard manifests (one per finished shard) and the combined
//! `manifest.json`: recipe, seed, counts, class balance achieved, file
//! checksums, failures. No timestamps: the same (recipe, seed) on the same
//! build gives the same manifest.

use super::chunks::SlotSummary;
use super::error::PipelineError;
use super::failure_log::StreamedFailures;
use super::failures::Failure;
use super::layout::{Layout, ShardId};
use crate::io::{AtomicFile, sha256_file};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::Path;

/// One output file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FileEntry {
    /// Path relative to the dataset directory.
    pub path: String,
    /// Hex SHA-256.
    pub sha256: String,
    /// Hex SHA-256 of a Parquet file's data alone (column names, types and
    /// values; not the footer's version and git hash, nor the encoding:
    /// [`crate::io::data_checksum`]); the file's SHA-256 for other files.
    /// What a fixture pin compares. Empty in manifests of rubgen versions
    /// before it.
    #[serde(default)]
    pub data_sha256: String,
    /// Size, bytes.
    pub bytes: u64,
    /// Rows.
    pub rows: usize,
}

/// Counts over a set of slots.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Counts {
    /// Scenario slots.
    pub scenarios: u64,
    /// Slots with rows.
    pub scenarios_with_rows: u64,
    /// Slots without rows (every candidate failed).
    pub scenarios_failed: u64,
    /// Candidates simulated (> scenarios under rejection balancing).
    pub candidates: u64,
    /// Failed candidates.
    pub failed_candidates: u64,
    /// Feature rows.
    pub rows: u64,
    /// Scenarios per regime (of the kept candidate's analysis window).
    pub class_counts: BTreeMap<String, u64>,
    /// Scenarios per split and regime.
    pub class_counts_by_split: BTreeMap<String, BTreeMap<String, u64>>,
    /// Rejection balancing: slots whose kept candidate hit its target class.
    pub rejection_targets_met: u64,
    /// Rejection balancing: slots that spent their attempts and kept a miss.
    pub rejection_targets_missed: u64,
}

impl Counts {
    /// Adds slots and failures.
    pub fn add_slots(&mut self, slots: &[SlotSummary], failures: usize) {
        for s in slots {
            self.scenarios += 1;
            self.candidates += u64::from(s.candidates);
            self.rows += s.rows as u64;
            match &s.regime {
                Some(r) if s.rows > 0 => {
                    self.scenarios_with_rows += 1;
                    *self.class_counts.entry(r.clone()).or_default() += 1;
                    *self
                        .class_counts_by_split
                        .entry(s.split.as_str().into())
                        .or_default()
                        .entry(r.clone())
                        .or_default() += 1;
                }
                _ => self.scenarios_failed += 1,
            }
            match s.target_met {
                Some(true) => self.rejection_targets_met += 1,
                Some(false) => self.rejection_targets_missed += 1,
                None => {}
            }
        }
        self.failed_candidates += failures as u64;
    }

    /// Adds another set of counts.
    pub fn merge(&mut self, o: &Counts) {
        self.scenarios += o.scenarios;
        self.scenarios_with_rows += o.scenarios_with_rows;
        self.scenarios_failed += o.scenarios_failed;
        self.candidates += o.candidates;
        self.failed_candidates += o.failed_candidates;
        self.rows += o.rows;
        for (k, v) in &o.class_counts {
            *self.class_counts.entry(k.clone()).or_default() += v;
        }
        for (s, m) in &o.class_counts_by_split {
            let e = self.class_counts_by_split.entry(s.clone()).or_default();
            for (k, v) in m {
                *e.entry(k.clone()).or_default() += v;
            }
        }
        self.rejection_targets_met += o.rejection_targets_met;
        self.rejection_targets_missed += o.rejection_targets_missed;
    }
}

/// The manifest of one finished shard.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardManifest {
    /// Recipe name.
    pub recipe: String,
    /// The recipe as TOML (defaults written out, overrides applied).
    pub recipe_toml: String,
    /// Master seed.
    pub seed: u64,
    /// Scenario slots of the whole recipe.
    pub scenarios: u64,
    /// Which shard.
    pub shard: ShardId,
    /// Its scenario indices.
    pub range: Range<u64>,
    /// Features-table layout version.
    pub schema_version: String,
    /// rubgen version.
    pub rubgen_version: String,
    /// Files written, with checksums.
    pub files: Vec<FileEntry>,
    /// Counts and class balance.
    pub counts: Counts,
    /// The shard's failed candidates, one JSON object per line (`rows` is
    /// their number); `manifest.json` lists them all.
    pub failure_log: FileEntry,
}

/// The combined `manifest.json`. Read it as `DatasetManifest` (the failures
/// as a vector); [`finalize`] writes it with the failures streamed from the
/// shards' logs (`F` = [`StreamedFailures`]), so that they are never all in
/// memory at once.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DatasetManifest<F = Vec<Failure>> {
    /// Recipe name.
    pub recipe: String,
    /// The recipe as TOML.
    pub recipe_toml: String,
    /// Master seed.
    pub seed: u64,
    /// Scenario slots.
    pub scenarios: u64,
    /// Shards the dataset was written in.
    pub shards: u64,
    /// Features-table layout version.
    pub schema_version: String,
    /// rubgen version.
    pub rubgen_version: String,
    /// Git commit of the build, if known.
    pub git_hash: String,
    /// Counts and the class balance achieved.
    pub counts: Counts,
    /// Every file with its checksum.
    pub files: Vec<FileEntry>,
    /// Every failed candidate.
    pub failures: F,
}

/// Reads every shard manifest of `layout`, checks that shards 0..N of one
/// recipe and seed are all there and that every file matches its
/// checksum, and writes `manifest.json`.
pub fn finalize(layout: &Layout) -> Result<DatasetManifest<StreamedFailures>, PipelineError> {
    let dir = layout.root.join("shards");
    let mut shards: Vec<ShardManifest> = Vec::new();
    let entries = std::fs::read_dir(&dir).map_err(|e| {
        PipelineError::Incomplete(format!("{}: no shard manifests ({e})", dir.display()))
    })?;
    let mut names: Vec<_> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    names.sort();
    for p in names {
        let text = std::fs::read_to_string(&p).map_err(|e| PipelineError::io(&p, e))?;
        let m: ShardManifest = serde_json::from_str(&text)
            .map_err(|e| PipelineError::Incomplete(format!("{}: {e}", p.display())))?;
        shards.push(m);
    }
    let first = shards.first().cloned().ok_or_else(|| {
        PipelineError::Incomplete(format!("{}: no shard manifests", dir.display()))
    })?;
    let of = first.shard.of;
    for m in &shards {
        if m.recipe_toml != first.recipe_toml || m.seed != first.seed || m.shard.of != of {
            return Err(PipelineError::Incomplete(format!(
                "shard {} was made with recipe `{}` seed {} of {} shards; shard {} with `{}` seed {} of {}",
                first.shard.tag(),
                first.recipe,
                first.seed,
                of,
                m.shard.tag(),
                m.recipe,
                m.seed,
                m.shard.of
            )));
        }
    }
    let have: Vec<u64> = shards.iter().map(|m| m.shard.index).collect();
    let missing: Vec<String> = (0..of)
        .filter(|k| !have.contains(k))
        .map(|k| k.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(PipelineError::Incomplete(format!(
            "{}: shards {} of {of} are not finished",
            layout.root.display(),
            missing.join(", ")
        )));
    }
    shards.sort_by_key(|m| m.shard.index);
    let mut counts = Counts::default();
    let mut files = Vec::new();
    let mut logs = Vec::new();
    for m in &shards {
        for f in m.files.iter().chain([&m.failure_log]) {
            let (sha, _) = sha256_file(&layout.path(&f.path))?;
            if sha != f.sha256 {
                return Err(PipelineError::Incomplete(format!(
                    "{}: checksum {sha} differs from the shard manifest's {}",
                    f.path, f.sha256
                )));
            }
        }
        counts.merge(&m.counts);
        files.extend(m.files.iter().cloned());
        logs.push(layout.path(&m.failure_log.path));
    }
    files.sort_by(|a, b| a.path.cmp(&b.path));
    let manifest = DatasetManifest {
        recipe: first.recipe.clone(),
        recipe_toml: first.recipe_toml.clone(),
        seed: first.seed,
        scenarios: first.scenarios,
        shards: of,
        schema_version: first.schema_version.clone(),
        rubgen_version: first.rubgen_version.clone(),
        git_hash: super::footer::git_hash().to_string(),
        counts,
        files,
        failures: StreamedFailures(logs),
    };
    write_json_streaming(&layout.manifest(), &manifest)?;
    Ok(manifest)
}

/// Writes `value` as pretty JSON to `path` atomically, serialised straight
/// into the file (never as one string in memory).
fn write_json_streaming<T: Serialize>(path: &Path, value: &T) -> Result<(), PipelineError> {
    let (atomic, file) = AtomicFile::create(path)?;
    let mut out = std::io::BufWriter::new(file);
    serde_json::to_writer_pretty(&mut out, value).map_err(PipelineError::json)?;
    let file = out
        .into_inner()
        .map_err(|e| PipelineError::io(path, e.into_error()))?;
    file.sync_all().map_err(|e| PipelineError::io(path, e))?;
    Ok(atomic.commit()?)
}
