//! One dataset per output directory.
//!
//! A dataset is identified by its recipe name, its recipe as TOML (which
//! carries the seed, the scenario count and every distribution) and its
//! shard count. Before a shard writes anything, every trace of a dataset
//! already in the directory is compared with the job's identity:
//! `manifest.json`, the shard manifests `shards/shard-*.json`, the resume
//! states `.work/shard-*/state.json` and the shard count in the names of
//! the table files. Shards of the same dataset share a directory; anything
//! else is refused, unless the caller asks to remove the old dataset first
//! (`rubgen generate --overwrite`). Files that are not rubgen's are never
//! touched.

use super::error::PipelineError;
use super::layout::Layout;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// What makes two shards parts of the same dataset.
#[derive(Debug, Clone, PartialEq)]
pub struct DatasetIdentity {
    /// Recipe name.
    pub recipe: String,
    /// The recipe as TOML, overrides applied (seed and scenario count in it).
    pub recipe_toml: String,
    /// Shard count N.
    pub shards: u64,
}

/// A dataset found in the directory, and the file that shows it.
#[derive(Debug, Clone)]
struct Found {
    /// Recipe name and TOML (None when only a file name was seen).
    recipe: Option<(String, String)>,
    shards: u64,
    evidence: PathBuf,
}

/// The fields the manifests and the resume state share (the rest ignored).
#[derive(Deserialize)]
struct Traces {
    recipe: String,
    recipe_toml: String,
    #[serde(default)]
    shards: Option<u64>,
    #[serde(default)]
    shard: Option<ShardOf>,
}

#[derive(Deserialize)]
struct ShardOf {
    of: u64,
}

/// The table directories whose file names carry the shard count.
const TABLE_DIRS: [&str; 3] = ["features", "waveforms", "failures"];

/// Refuses a directory holding another dataset than `identity`, or with
/// `overwrite` removes that dataset's files first. A directory holding
/// nothing of rubgen's, or shards of the same dataset, passes unchanged.
pub fn check_out_dir(
    layout: &Layout,
    identity: &DatasetIdentity,
    overwrite: bool,
) -> Result<(), PipelineError> {
    let Some(other) = found(&layout.root)
        .into_iter()
        .find(|f| !same_dataset(f, identity))
    else {
        return Ok(());
    };
    if overwrite {
        return remove_dataset(&layout.root);
    }
    Err(PipelineError::BadOutput(format!(
        "--out {}: it holds another dataset ({}, seen in {}); this run is {}. \
         Refusing to mix them: choose another --out, or pass --overwrite to remove the old dataset's files first",
        layout.root.display(),
        describe_found(&other),
        other.evidence.display(),
        describe(&identity.recipe, &identity.recipe_toml, identity.shards),
    )))
}

fn same_dataset(f: &Found, id: &DatasetIdentity) -> bool {
    let recipe_matches = match &f.recipe {
        Some((name, toml)) => *name == id.recipe && *toml == id.recipe_toml,
        None => true,
    };
    recipe_matches && f.shards == id.shards
}

/// Every trace of a dataset under `root`.
fn found(root: &Path) -> Vec<Found> {
    let mut out = Vec::new();
    let mut traces = |path: PathBuf| {
        let t: Option<Traces> = std::fs::read_to_string(&path)
            .ok()
            .and_then(|s| serde_json::from_str(&s).ok());
        if let Some(t) = t {
            let shards = t.shards.or(t.shard.map(|s| s.of)).unwrap_or(1);
            out.push(Found {
                recipe: Some((t.recipe, t.recipe_toml)),
                shards,
                evidence: path,
            });
        }
    };
    traces(root.join("manifest.json"));
    for p in files_in(&root.join("shards")) {
        if p.extension().is_some_and(|e| e == "json") {
            traces(p);
        }
    }
    for p in files_in(&root.join(".work")) {
        traces(p.join("state.json"));
    }
    for dir in TABLE_DIRS {
        for p in files_in(&root.join(dir)) {
            if let Some(shards) = shard_count_in_name(&p) {
                out.push(Found {
                    recipe: None,
                    shards,
                    evidence: p,
                });
            }
        }
    }
    out
}

fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    v.sort();
    v
}

/// N of a table file named `...-KKKKK-of-NNNNN.parquet`.
fn shard_count_in_name(p: &Path) -> Option<u64> {
    let name = p.file_name()?.to_str()?.strip_suffix(".parquet")?;
    let (_, n) = name.rsplit_once("-of-")?;
    n.parse().ok()
}

/// Removes rubgen's files of the dataset in `root`: the manifest, the
/// shard manifests and logs, the resume states, and the table files.
fn remove_dataset(root: &Path) -> Result<(), PipelineError> {
    let remove_file = |p: &Path| match std::fs::remove_file(p) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(PipelineError::io(p, e)),
        _ => Ok(()),
    };
    remove_file(&root.join("manifest.json"))?;
    for p in files_in(&root.join("shards")) {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if name.starts_with("shard-") {
            remove_file(&p)?;
        }
    }
    for dir in TABLE_DIRS {
        for p in files_in(&root.join(dir)) {
            if shard_count_in_name(&p).is_some() {
                remove_file(&p)?;
            }
        }
    }
    let work = root.join(".work");
    if work.exists() {
        std::fs::remove_dir_all(&work).map_err(|e| PipelineError::io(&work, e))?;
    }
    Ok(())
}

fn describe_found(f: &Found) -> String {
    match &f.recipe {
        Some((name, toml)) => describe(name, toml, f.shards),
        None => format!("files of a {}-shard dataset", f.shards),
    }
}

/// `recipe `NAME` (seed S, N scenarios, K shards)`, the seed and count read
/// from the recipe's TOML.
fn describe(name: &str, recipe_toml: &str, shards: u64) -> String {
    let table: Option<toml::Table> = recipe_toml.parse().ok();
    let key = |k: &str| {
        table
            .as_ref()
            .and_then(|t| t.get(k))
            .map(|v| v.to_string())
            .unwrap_or_else(|| "?".into())
    };
    let plural = if shards == 1 { "" } else { "s" };
    format!(
        "recipe `{name}` (seed {}, {} scenarios, {shards} shard{plural})",
        key("seed"),
        key("scenarios")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_count_comes_from_the_file_name() {
        let p = Path::new("x/features/train-00001-of-00004.parquet");
        assert_eq!(shard_count_in_name(p), Some(4));
        assert_eq!(shard_count_in_name(Path::new("x/features/notes.txt")), None);
        assert_eq!(
            shard_count_in_name(Path::new("x/features/mine.parquet")),
            None
        );
    }

    #[test]
    fn description_names_seed_count_and_shards() {
        let d = describe("fixtures", "seed = 5\nscenarios = 64\n", 2);
        assert_eq!(d, "recipe `fixtures` (seed 5, 64 scenarios, 2 shards)");
    }
}
