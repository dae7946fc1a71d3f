//! The generate driver: one shard of a recipe, chunk by chunk (see
//! [`super::chunks`]), scenarios in parallel on a local rayon pool, rows
//! written in scenario order; then the shard's split files, failures table
//! and shard manifest. Every file appears under its final name only when
//! complete.

use super::chunks::{ChunkRecord, SlotSummary, chunk_file, chunk_key, chunk_record, chunks_of};
use super::error::PipelineError;
use super::failure_log::FailureLog;
use super::failures::{failure_row, failures_schema};
use super::footer::footer;
use super::layout::{Layout, ShardId};
use super::manifest::{Counts, FileEntry, ShardManifest};
use super::out_dir_guard::{DatasetIdentity, check_out_dir};
use super::rows::{FEATURES_SCHEMA_VERSION, features_schema};
use super::run_scenario::{RunContext, SlotResult};
use super::slot_pool::run_chunks;
use super::table::{Row, TableSchema};
use super::waveforms::waveforms_schema;
use crate::io::{
    DatasetWriter, ROW_GROUP_ROWS, data_sha256, read_batches, sha256_file, write_batch,
    write_text_atomic,
};
use arrow_array::RecordBatch;
use generators::{Recipe, Split, shard_indices};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Default scenarios per resumable chunk.
pub const DEFAULT_CHUNK_SCENARIOS: u64 = 32;

/// Slots in flight or waiting for the rest of their chunk, in chunks: enough
/// that a slow slot does not stall the pool, few enough that the results
/// held stay small (see [`run_chunks`]).
const SLOT_WINDOW_CHUNKS: u64 = 3;

/// What to generate.
#[derive(Debug, Clone)]
pub struct Job<'a> {
    /// Recipe name.
    pub name: &'a str,
    /// The validated recipe (overrides applied).
    pub recipe: &'a Recipe,
    /// Its TOML (footer, manifest, resume check).
    pub recipe_toml: String,
}

/// How to generate it.
#[derive(Debug, Clone)]
pub struct GenerateOptions {
    /// Dataset directory.
    pub out_dir: PathBuf,
    /// Which shard.
    pub shard: ShardId,
    /// Worker threads (None: rayon's default, one per core).
    pub threads: Option<usize>,
    /// Keep finished chunks of an interrupted run.
    pub resume: bool,
    /// Scenarios per chunk (does not change the data; rounded up to a
    /// multiple of the recipe's groups of slots filled together,
    /// [`GenerateOptions::chunk_size`]).
    pub chunk_scenarios: u64,
    /// Write the waveform table (also on when the recipe asks for it).
    pub waveforms: bool,
    /// Remove another dataset found in `out_dir` instead of refusing it
    /// ([`super::out_dir_guard`]).
    pub overwrite: bool,
}

impl GenerateOptions {
    /// The chunk size used for `recipe`: `chunk_scenarios` rounded up to a
    /// multiple of the slots its rejection balancing fills together
    /// ([`generators::Balance::group_slots`]), so that no group spans two
    /// chunks.
    pub fn chunk_size(&self, recipe: &Recipe) -> u64 {
        let g = recipe.balance.group_slots().max(1);
        self.chunk_scenarios.max(1).div_ceil(g) * g
    }

    /// Whether the waveform table is written for `recipe`.
    pub fn waveforms_on(&self, recipe: &Recipe) -> bool {
        self.waveforms || recipe.output.waveforms
    }
}

/// The tables of a run: name and layout.
fn tables(recipe: &Recipe, waveforms: bool) -> Vec<(&'static str, TableSchema)> {
    let mut t = vec![("features", features_schema(recipe))];
    if waveforms {
        t.push(("waveforms", waveforms_schema(recipe)));
    }
    t
}

/// The resume state of a shard: a resume must match it exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct WorkState {
    recipe: String,
    recipe_toml: String,
    shard: ShardId,
    chunk_scenarios: u64,
    waveforms: bool,
    schema_version: String,
}

/// Creates the output directories (refusing an unusable directory before
/// any work) and checks that a file can be written there. The probe file
/// is named after the shard and the process, so shards running on several
/// machines against one shared directory cannot trip over each other.
pub fn prepare_output(
    layout: &Layout,
    shard: ShardId,
    waveforms: bool,
) -> Result<(), PipelineError> {
    let bad = |p: &Path, e: std::io::Error| {
        PipelineError::BadOutput(format!(
            "--out {}: cannot write to {}: {e}",
            layout.root.display(),
            p.display()
        ))
    };
    for d in layout.dirs(waveforms) {
        std::fs::create_dir_all(&d).map_err(|e| bad(&d, e))?;
        remove_stale_temporaries(&d, &shard.tag());
    }
    let probe = layout.root.join(format!(
        ".write-test-{}-{}",
        shard.tag(),
        std::process::id()
    ));
    std::fs::write(&probe, b"").map_err(|e| bad(&probe, e))?;
    std::fs::remove_file(&probe).map_err(|e| bad(&probe, e))?;
    Ok(())
}

/// Checks `path`'s writability without creating anything: the nearest
/// existing ancestor must be a writable directory. For the pre-flight
/// check before any scenario runs.
pub fn check_output(root: &Path) -> Result<(), PipelineError> {
    let mut p = root.to_path_buf();
    loop {
        if p.exists() {
            let md = std::fs::metadata(&p).map_err(|e| PipelineError::io(&p, e))?;
            if !md.is_dir() || md.permissions().readonly() {
                return Err(PipelineError::BadOutput(format!(
                    "--out {}: {} is not a writable directory",
                    root.display(),
                    p.display()
                )));
            }
            return Ok(());
        }
        if !p.pop() || p.as_os_str().is_empty() {
            return Ok(());
        }
    }
}

fn work_state(job: &Job, o: &GenerateOptions) -> WorkState {
    WorkState {
        recipe: job.name.into(),
        recipe_toml: job.recipe_toml.clone(),
        shard: o.shard,
        chunk_scenarios: o.chunk_size(job.recipe),
        waveforms: o.waveforms_on(job.recipe),
        schema_version: FEATURES_SCHEMA_VERSION.into(),
    }
}

fn read_json<T: for<'de> Deserialize<'de>>(p: &Path) -> Option<T> {
    serde_json::from_str(&std::fs::read_to_string(p).ok()?).ok()
}

fn write_json<T: Serialize>(p: &Path, v: &T) -> Result<(), PipelineError> {
    let text = serde_json::to_string_pretty(v).map_err(PipelineError::json)?;
    Ok(write_text_atomic(p, &text)?)
}

/// Sets up the work directory: kept on `--resume` when it matches this job,
/// otherwise cleared.
fn open_work(work: &Path, state: &WorkState, resume: bool) -> Result<(), PipelineError> {
    let state_path = work.join("state.json");
    if resume && state_path.exists() {
        match read_json::<WorkState>(&state_path) {
            Some(s) if s == *state => {}
            None => {
                return Err(PipelineError::Resume(format!(
                    "--resume: cannot read {} (from another rubgen version?); remove {} or drop --resume",
                    state_path.display(),
                    work.display()
                )));
            }
            Some(s) => {
                return Err(PipelineError::Resume(format!(
                    "--resume: {} holds an unfinished run of recipe `{}` (a different recipe, seed, shard or chunk size); remove it or drop --resume",
                    work.display(),
                    s.recipe
                )));
            }
        }
    } else if work.exists() {
        std::fs::remove_dir_all(work).map_err(|e| PipelineError::io(work, e))?;
    }
    std::fs::create_dir_all(work).map_err(|e| PipelineError::io(work, e))?;
    remove_stale_temporaries(work, "");
    if !state_path.exists() {
        write_json(&state_path, state)?;
    }
    Ok(())
}

/// Temporary files (`.NAME.tmp-PID`) of a killed process whose NAME holds
/// `tag`: only this shard's, since other shards may be writing into the
/// same directory right now.
fn remove_stale_temporaries(dir: &Path, tag: &str) {
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') && name.contains(".tmp-") && name.contains(tag) {
                let _ = std::fs::remove_file(e.path());
            }
        }
    }
}

/// The record of chunk `c` if it is complete and its files are intact.
fn finished_chunk(work: &Path, c: u64, tables: &[&str]) -> Option<ChunkRecord> {
    let rec: ChunkRecord = read_json(&chunk_record(work, c))?;
    let expected = tables.iter().flat_map(|t| Split::ALL.map(|s| (*t, s)));
    let mut n = 0;
    for (t, s) in expected {
        n += 1;
        let (sha, _) = sha256_file(&chunk_file(work, c, t, s)).ok()?;
        if rec.sha256.get(&chunk_key(t, s)) != Some(&sha) {
            return None;
        }
    }
    (n == rec.sha256.len()).then_some(rec)
}

fn write_chunk(
    work: &Path,
    c: u64,
    range: std::ops::Range<u64>,
    results: Vec<SlotResult>,
    tables: &[(&'static str, TableSchema)],
) -> Result<ChunkRecord, PipelineError> {
    let mut by_split: BTreeMap<(&str, Split), Vec<Row>> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut slots = Vec::new();
    for r in results {
        slots.push(SlotSummary {
            index: r.index,
            split: r.split,
            regime: r.regime.map(str::to_string),
            candidates: r.candidates,
            target_met: r.target_met,
            rows: r.rows.len(),
        });
        failures.extend(r.failures);
        by_split
            .entry(("features", r.split))
            .or_default()
            .extend(r.rows);
        by_split
            .entry(("waveforms", r.split))
            .or_default()
            .extend(r.waveform_rows);
    }
    let mut sha256 = BTreeMap::new();
    for (t, schema) in tables {
        for s in Split::ALL {
            let rows = by_split.remove(&(*t, s)).unwrap_or_default();
            let path = chunk_file(work, c, t, s);
            write_batch(&path, &schema.batch(&rows)?, &[])?;
            sha256.insert(chunk_key(t, s), sha256_file(&path)?.0);
        }
    }
    let rec = ChunkRecord {
        chunk: c,
        range,
        sha256,
        failures,
        slots,
    };
    write_json(&chunk_record(work, c), &rec)?;
    Ok(rec)
}

fn entry(layout: &Layout, rel: String, rows: usize) -> Result<FileEntry, PipelineError> {
    let path = layout.path(&rel);
    let (sha256, bytes) = sha256_file(&path)?;
    let data_sha256 = if rel.ends_with(".parquet") {
        data_sha256(&path)?
    } else {
        sha256.clone()
    };
    Ok(FileEntry {
        path: rel,
        sha256,
        data_sha256,
        bytes,
        rows,
    })
}

/// Concatenates the chunks' split files of `table` into the shard's split files.
#[allow(clippy::too_many_arguments)]
fn assemble(
    job: &Job,
    layout: &Layout,
    shard: ShardId,
    work: &Path,
    chunks: &[u64],
    table: &str,
    schema: &TableSchema,
) -> Result<Vec<FileEntry>, PipelineError> {
    let arrow = schema.arrow();
    let mut files = Vec::new();
    for s in Split::ALL {
        let rel = Layout::table_rel(table, s, shard);
        let meta = footer(job.name, job.recipe, &job.recipe_toml, table, &shard.tag());
        let mut w = DatasetWriter::create(&layout.path(&rel), arrow.clone(), &meta)?;
        for &c in chunks {
            for b in read_batches(&chunk_file(work, c, table, s))? {
                let b = RecordBatch::try_new(arrow.clone(), b.columns().to_vec())
                    .map_err(|e| PipelineError::Table(e.into()))?;
                w.write(&b)?;
            }
        }
        let rows = w.finish()?;
        files.push(entry(layout, rel, rows)?);
    }
    Ok(files)
}

/// Writes the shard's failures table and failure log from the chunk records
/// (read back one chunk at a time, so memory does not grow with the number
/// of failures); returns their file entries (table, log).
fn write_failures(
    job: &Job,
    layout: &Layout,
    shard: ShardId,
    work: &Path,
    chunks: &[u64],
) -> Result<(FileEntry, FileEntry), PipelineError> {
    let rel = Layout::failures_rel(shard);
    let log_rel = Layout::failure_log_rel(shard);
    let schema = failures_schema();
    let meta = footer(
        job.name,
        job.recipe,
        &job.recipe_toml,
        "failures",
        &shard.tag(),
    );
    let mut w = DatasetWriter::create(&layout.path(&rel), schema.arrow(), &meta)?;
    let mut log = FailureLog::create(&layout.path(&log_rel))?;
    // Row groups of ROW_GROUP_ROWS rows, as the other tables.
    let mut rows: Vec<Row> = Vec::with_capacity(ROW_GROUP_ROWS);
    let mut logged = 0;
    for &c in chunks {
        let path = chunk_record(work, c);
        let rec: ChunkRecord = read_json(&path).ok_or_else(|| {
            PipelineError::Resume(format!("{}: chunk record unreadable", path.display()))
        })?;
        for f in &rec.failures {
            log.push(f)?;
            logged += 1;
            rows.push(failure_row(f));
            if rows.len() == ROW_GROUP_ROWS {
                w.write(&schema.batch(&rows)?)?;
                rows.clear();
            }
        }
    }
    if !rows.is_empty() {
        w.write(&schema.batch(&rows)?)?;
    }
    let n = w.finish()?;
    log.commit()?;
    Ok((entry(layout, rel, n)?, entry(layout, log_rel, logged)?))
}

/// The shard's manifest if it is already complete for this job.
fn completed_shard(layout: &Layout, job: &Job, shard: ShardId) -> Option<ShardManifest> {
    let m: ShardManifest = read_json(&layout.path(&Layout::shard_manifest_rel(shard)))?;
    let intact = m.files.iter().chain([&m.failure_log]).all(|f| {
        sha256_file(&layout.path(&f.path))
            .map(|(sha, _)| sha == f.sha256)
            .unwrap_or(false)
    });
    (m.recipe_toml == job.recipe_toml && m.recipe == job.name && intact).then_some(m)
}

/// What `--resume` found to keep in a shard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Resumed {
    /// Nothing kept: a fresh run, or a resume that found no finished chunk.
    Fresh,
    /// `kept` of the shard's `chunks` chunks (`kept_scenarios` scenarios)
    /// were finished and intact; only the others were simulated.
    Chunks {
        /// Chunks kept.
        kept: usize,
        /// Chunks of the shard.
        chunks: usize,
        /// Scenarios in the kept chunks.
        kept_scenarios: u64,
    },
    /// The shard was already complete: nothing was simulated.
    Complete,
}

/// A generated shard: its manifest and what a resume kept.
#[derive(Debug, Clone)]
pub struct Generated {
    /// The shard's manifest (as written).
    pub manifest: ShardManifest,
    /// What `--resume` kept.
    pub resumed: Resumed,
}

/// Generates one shard; `progress(n)` is called as slots finish.
pub fn generate(
    job: &Job,
    o: &GenerateOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<Generated, PipelineError> {
    let layout = Layout::new(&o.out_dir);
    let range = shard_indices(job.recipe.scenarios, o.shard.index, o.shard.of)
        .map_err(|e| PipelineError::BadOutput(e.to_string()))?;
    let waveforms = o.waveforms_on(job.recipe);
    let identity = DatasetIdentity {
        recipe: job.name.into(),
        recipe_toml: job.recipe_toml.clone(),
        shards: o.shard.of,
    };
    check_out_dir(&layout, &identity, o.overwrite)?;
    prepare_output(&layout, o.shard, waveforms)?;
    if o.resume {
        if let Some(m) = completed_shard(&layout, job, o.shard) {
            progress(range.end - range.start);
            return Ok(Generated {
                manifest: m,
                resumed: Resumed::Complete,
            });
        }
    }
    let work = layout.work_dir(o.shard);
    open_work(&work, &work_state(job, o), o.resume)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(o.threads.unwrap_or(0))
        .build()
        .map_err(|e| PipelineError::Threads(e.to_string()))?;
    let mut ctx = RunContext::new(job.recipe);
    ctx.waveforms = waveforms;
    let tables = tables(job.recipe, waveforms);
    let names: Vec<&str> = tables.iter().map(|(t, _)| *t).collect();
    let chunk_scenarios = o.chunk_size(job.recipe);
    let plan = chunks_of(range.clone(), chunk_scenarios);
    // Only the counts are kept per chunk: the failures stay in the chunk
    // records on disk until they are written out.
    let mut counts = Counts::default();
    let mut todo = Vec::new();
    let (mut kept, mut kept_scenarios) = (0, 0);
    for (c, r) in &plan {
        match finished_chunk(&work, *c, &names) {
            Some(rec) => {
                progress(r.end - r.start);
                counts.add_slots(&rec.slots, rec.failures.len());
                kept += 1;
                kept_scenarios += r.end - r.start;
            }
            None => todo.push((*c, r.clone())),
        }
    }
    let resumed = if kept > 0 {
        Resumed::Chunks {
            kept,
            chunks: plan.len(),
            kept_scenarios,
        }
    } else {
        Resumed::Fresh
    };
    let window = (SLOT_WINDOW_CHUNKS * chunk_scenarios) as usize;
    run_chunks(&ctx, &pool, &todo, window, progress, |c, r, results| {
        let rec = write_chunk(&work, c, r, results, &tables)?;
        counts.add_slots(&rec.slots, rec.failures.len());
        Ok::<(), PipelineError>(())
    })?;
    let chunk_ids: Vec<u64> = plan.iter().map(|(c, _)| *c).collect();
    let mut files = Vec::new();
    for (t, schema) in &tables {
        files.extend(assemble(
            job, &layout, o.shard, &work, &chunk_ids, t, schema,
        )?);
    }
    let (failures_table, failure_log) = write_failures(job, &layout, o.shard, &work, &chunk_ids)?;
    files.push(failures_table);
    let manifest = ShardManifest {
        recipe: job.name.into(),
        recipe_toml: job.recipe_toml.clone(),
        seed: job.recipe.seed,
        scenarios: job.recipe.scenarios,
        shard: o.shard,
        range,
        schema_version: FEATURES_SCHEMA_VERSION.into(),
        rubgen_version: env!("CARGO_PKG_VERSION").into(),
        files,
        counts,
        failure_log,
    };
    write_json(
        &layout.path(&Layout::shard_manifest_rel(o.shard)),
        &manifest,
    )?;
    std::fs::remove_dir_all(&work).map_err(|e| PipelineError::io(&work, e))?;
    if let Some(parent) = work.parent() {
        let _ = std::fs::remove_dir(parent);
    }
    Ok(Generated { manifest, resumed })
}
