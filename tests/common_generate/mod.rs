//! Helpers of the `generate_*` tests: run the binary, decode the output.

#![allow(dead_code)]

use arrow_array::cast::AsArray;
use arrow_array::types::{Float64Type, Int32Type, Int64Type};
use arrow_array::{Array, RecordBatch};
use arrow_schema::DataType;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The test recipe file.
pub fn small_recipes() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/generate_small.toml")
}

/// The project's recipe file.
pub fn datasets_toml() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("datasets.toml")
}

/// A fresh, empty scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rubgen-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `rubgen ARGS`.
pub fn rubgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rubgen"))
        .args(args)
        .output()
        .expect("rubgen runs")
}

/// `rubgen ARGS`, which must succeed.
pub fn rubgen_ok(args: &[&str]) {
    stderr_ok(args);
}

/// Run rubgen, require success, and return what it wrote to stderr.
pub fn stderr_ok(args: &[&str]) -> String {
    let out = succeeded(rubgen(args), &format!("rubgen {args:?}"));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `out`, checked to be a success (the failure names `what` and shows its
/// stderr).
pub fn succeeded(out: Output, what: &str) -> Output {
    assert!(
        out.status.success(),
        "{what} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// `rubgen generate RECIPE --recipes FILE --out OUT --threads 2`, which
/// must succeed.
pub fn generate_ok(recipes: &Path, recipe: &str, out: &Path) {
    generate_on(recipes, recipe, out, "2", &[]);
}

/// `rubgen generate RECIPE --recipes FILE --out OUT --threads N` with
/// `extra` arguments, which must succeed.
pub fn generate_on(recipes: &Path, recipe: &str, out: &Path, threads: &str, extra: &[&str]) {
    let mut args = vec![
        "generate",
        recipe,
        "--recipes",
        recipes.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
    ];
    args.extend_from_slice(extra);
    rubgen_ok(&args);
}

/// Every batch of a Parquet file.
pub fn batches(path: &Path) -> Vec<RecordBatch> {
    let f = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    ParquetRecordBatchReaderBuilder::try_new(f)
        .unwrap()
        .build()
        .unwrap()
        .map(|b| b.unwrap())
        .collect()
}

/// One cell as text (floats by their bits, so equality is exact).
fn cell(a: &dyn Array, i: usize) -> String {
    if a.is_null(i) {
        return "null".into();
    }
    match a.data_type() {
        DataType::Int64 => a.as_primitive::<Int64Type>().value(i).to_string(),
        DataType::Float64 => format!("{:x}", a.as_primitive::<Float64Type>().value(i).to_bits()),
        DataType::Boolean => a.as_boolean().value(i).to_string(),
        DataType::Utf8 => a.as_string::<i32>().value(i).to_string(),
        DataType::Dictionary(_, _) => {
            let d = a.as_dictionary::<Int32Type>();
            let k = d.keys().value(i) as usize;
            d.values().as_string::<i32>().value(k).to_string()
        }
        other => panic!("unexpected column type {other}"),
    }
}

/// Decoded rows of some Parquet files, in file order: the column names
/// and each row as text cells.
pub fn decoded(paths: &[PathBuf]) -> (Vec<String>, Vec<Vec<String>>) {
    let mut names = Vec::new();
    let mut rows = Vec::new();
    for p in paths {
        for b in batches(p) {
            names = b
                .schema()
                .fields()
                .iter()
                .map(|f| f.name().clone())
                .collect();
            for i in 0..b.num_rows() {
                rows.push(b.columns().iter().map(|c| cell(c.as_ref(), i)).collect());
            }
        }
    }
    (names, rows)
}

/// The features files of `split` in `dir`, sorted by name (= shard order).
pub fn split_files(dir: &Path, split: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir.join("features"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with(&format!("{split}-"))
        })
        .collect();
    v.sort();
    v
}

/// Every file under `dir` (relative paths), sorted.
pub fn tree(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, d: &Path, out: &mut Vec<String>) {
        if let Ok(rd) = std::fs::read_dir(d) {
            for e in rd.flatten() {
                let p = e.path();
                if p.is_dir() {
                    walk(root, &p, out);
                } else {
                    out.push(p.strip_prefix(root).unwrap().display().to_string());
                }
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}
