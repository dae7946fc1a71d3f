//! `rubgen bench-indicators` end to end on a small generated dataset: the
//! files written, the indicators and regimes they name (checked against
//! the Parquet footer and label column), one AUC recomputed from the
//! Parquet data by brute force, the per-noise-level counts; and bad input
//! (exit code 2, the path and what is missing named, nothing written).

use crate::common_bench;
use crate::common_generate;
use arrow_array::Array;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float64Type, Int32Type};
use common_bench::brute_auc;
use common_generate::*;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn recipes() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bench_indicators.toml")
}

/// A dataset of `recipe` generated once per test process.
fn generated(recipe: &str) -> PathBuf {
    let d = scratch(&format!("benchind-{recipe}")).join("data");
    generate_ok(&recipes(), recipe, &d);
    d
}

fn two_levels() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    D.get_or_init(|| generated("two-levels"))
}

/// A copy of the two-levels dataset (for tests that write into it or
/// damage it).
fn copy_of_dataset(name: &str) -> PathBuf {
    let d = scratch(&format!("benchind-copy-{name}")).join("data");
    let src = two_levels();
    for rel in tree(src) {
        let to = d.join(&rel);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(src.join(&rel), to).unwrap();
    }
    d
}

/// The CSV as a header and rows of cells (no quoting occurs in ours).
fn read_csv(path: &Path) -> (Vec<String>, Vec<BTreeMap<String, String>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            assert_eq!(cells.len(), header.len(), "{l}");
            header
                .iter()
                .cloned()
                .zip(cells.iter().map(|c| c.to_string()))
                .collect()
        })
        .collect();
    (header, rows)
}

/// Indicator columns and units from a features file's footer.
fn footer_indicators(path: &Path) -> BTreeMap<String, String> {
    let b = ParquetRecordBatchReaderBuilder::try_new(std::fs::File::open(path).unwrap()).unwrap();
    let kv = b.metadata().file_metadata().key_value_metadata().unwrap();
    let text = kv
        .iter()
        .find(|k| k.key == "rubgen.feature_definitions")
        .and_then(|k| k.value.clone())
        .unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["features"]
        .as_object()
        .unwrap()
        .iter()
        .map(|(k, v)| (k.clone(), v["unit"].as_str().unwrap().to_string()))
        .collect()
}

/// Every features file's (regime, value of `column`) pairs.
fn labelled_values(dir: &Path, column: &str) -> Vec<(String, Option<f64>)> {
    let mut out = Vec::new();
    for split in ["train", "validation", "test"] {
        for f in split_files(dir, split) {
            for b in batches(&f) {
                let r = b
                    .column_by_name("regime")
                    .unwrap()
                    .as_dictionary::<Int32Type>();
                let names = r.values().as_string::<i32>();
                let v = b
                    .column_by_name(column)
                    .unwrap()
                    .as_primitive::<Float64Type>();
                for i in 0..b.num_rows() {
                    let regime = names.value(r.keys().value(i) as usize).to_string();
                    let x = (!v.is_null(i)).then(|| v.value(i));
                    out.push((regime, x));
                }
            }
        }
    }
    out
}

/// The AUC of `regime` vs rest by pair counting, over the finite values.
fn pair_auc(pairs: &[(String, Option<f64>)], regime: &str) -> f64 {
    let (scores, labels): (Vec<f64>, Vec<bool>) = pairs
        .iter()
        .filter_map(|(r, x)| x.filter(|x| x.is_finite()).map(|x| (x, r == regime)))
        .unzip();
    brute_auc(&scores, &labels)
}

#[test]
fn ranks_real_indicators_and_regimes_and_writes_the_reports() {
    let d = copy_of_dataset("main");
    let out = rubgen(&["bench-indicators", d.to_str().unwrap(), "--top", "3"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    for f in [
        "indicator-benchmark.md",
        "indicator-benchmark.csv",
        "indicator-benchmark-by-snr.csv",
    ] {
        assert!(d.join(f).is_file(), "{f} not written: {:?}", tree(&d));
    }
    // No temporary file left behind.
    assert!(
        tree(&d).iter().all(|f| !f.contains(".tmp-")),
        "{:?}",
        tree(&d)
    );

    let defs = footer_indicators(&split_files(&d, "train")[0]);
    let pairs = labelled_values(&d, "speed_hz");
    let regimes: BTreeSet<String> = pairs.iter().map(|p| p.0.clone()).collect();
    assert!(
        regimes.len() >= 2,
        "the test recipe must give two regimes: {regimes:?}"
    );

    // The full table: every footer indicator once per regime present, with
    // its unit, ranks 1..n per regime, ordered by |AUC − 0.5|.
    let (header, rows) = read_csv(&d.join("indicator-benchmark.csv"));
    assert_eq!(&header[..3], ["regime", "rank", "indicator"]);
    let ind: Vec<&BTreeMap<String, String>> =
        rows.iter().filter(|r| r["kind"] == "indicator").collect();
    assert_eq!(ind.len(), defs.len() * regimes.len());
    let csv_regimes: BTreeSet<String> = ind.iter().map(|r| r["regime"].clone()).collect();
    assert_eq!(csv_regimes, regimes);
    for r in &ind {
        assert_eq!(defs.get(&r["indicator"]), Some(&r["unit"]), "{r:?}");
    }
    for regime in &regimes {
        let mine: Vec<_> = ind.iter().filter(|r| &r["regime"] == regime).collect();
        let ranks: Vec<usize> = mine.iter().map(|r| r["rank"].parse().unwrap()).collect();
        assert_eq!(ranks, (1..=defs.len()).collect::<Vec<_>>());
        let dist: Vec<f64> = mine
            .iter()
            .map(|r| r["auc"].parse::<f64>().map_or(-1.0, |a| (a - 0.5).abs()))
            .collect();
        assert!(
            dist.windows(2).all(|w| w[0] >= w[1]),
            "{regime}: not ranked: {dist:?}"
        );
        // Printed: the regime's header and its best indicator.
        assert!(stdout.contains(&format!("`{regime}` vs rest")), "{stdout}");
        assert!(stdout.contains(&mine[0]["indicator"]), "{stdout}");
    }
    assert!(
        stdout.contains("|AUC − 0.5|"),
        "ranking rule not stated: {stdout}"
    );

    // AUCs recomputed by brute force from the Parquet rows: an indicator
    // without nulls, one with (the casing of the rigid ring out of
    // contact, its noise floor off in the test recipe), and the reference
    // speed_hz.
    for column in ["disk_a_amp_1x_m", "casing_node00_kurtosis"] {
        let values = labelled_values(&d, column);
        let nulls = values.iter().filter(|p| p.1.is_none()).count();
        for regime in &regimes {
            let row = ind
                .iter()
                .find(|r| r["indicator"] == column && &r["regime"] == regime)
                .unwrap();
            let n_pos = values
                .iter()
                .filter(|p| &p.0 == regime && p.1.is_some())
                .count();
            assert_eq!(row["n_pos"], n_pos.to_string());
            assert_eq!(row["n_excluded"], nulls.to_string());
            if n_pos == 0 {
                // Every window of the class is null: reported, not NaN.
                assert_eq!(
                    (row["auc"].as_str(), row["undefined"].as_str()),
                    ("", "no_positives")
                );
            } else {
                let auc: f64 = row["auc"].parse().unwrap();
                let expected = pair_auc(&values, regime);
                assert!(
                    (auc - expected).abs() < 1e-12,
                    "{column} {regime}: {auc} vs {expected}"
                );
            }
        }
    }
    assert!(
        labelled_values(&d, "casing_node00_kurtosis")
            .iter()
            .any(|p| p.1.is_none()),
        "the test recipe should leave some casing windows null"
    );
    for regime in &regimes {
        let speed = rows
            .iter()
            .find(|r| r["kind"] == "reference" && &r["regime"] == regime)
            .unwrap();
        let auc: f64 = speed["auc"].parse().unwrap();
        assert!((auc - pair_auc(&pairs, regime)).abs() < 1e-12);
    }

    // Per noise level: the disk indicators at 15 and 35 dB, the casing at
    // 30 dB; the levels' counts add up to the overall ones.
    let (_, by) = read_csv(&d.join("indicator-benchmark-by-snr.csv"));
    let disk_levels: BTreeSet<&str> = by
        .iter()
        .filter(|r| r["sensor"] == "disk")
        .map(|r| r["snr_level"].as_str())
        .collect();
    assert_eq!(disk_levels, BTreeSet::from(["15 dB", "35 dB"]));
    let casing_levels: BTreeSet<&str> = by
        .iter()
        .filter(|r| r["sensor"] == "casing")
        .map(|r| r["snr_level"].as_str())
        .collect();
    assert_eq!(casing_levels, BTreeSet::from(["30 dB"]));
    for r in &ind {
        let total = |rows: &mut dyn Iterator<Item = &BTreeMap<String, String>>, k: &str| -> u64 {
            rows.map(|x| x[k].parse::<u64>().unwrap()).sum()
        };
        for k in ["n_pos", "n_neg", "n_excluded"] {
            let levels = total(
                &mut by
                    .iter()
                    .filter(|b| b["indicator"] == r["indicator"] && b["regime"] == r["regime"]),
                k,
            );
            assert_eq!(
                levels,
                r[k].parse::<u64>().unwrap(),
                "{} {k}",
                r["indicator"]
            );
        }
    }

    // The Markdown report names the regimes and the files.
    let md = std::fs::read_to_string(d.join("indicator-benchmark.md")).unwrap();
    for regime in &regimes {
        assert!(
            md.contains(&format!("## {regime}")),
            "{regime} missing from the report"
        );
    }
    assert!(md.contains("features/train-00000-of-00001.parquet"));
}

#[test]
fn one_split_into_another_directory_and_json() {
    let d = two_levels();
    let before = tree(d);
    let out_dir = scratch("benchind-outdir").join("reports");
    let out = rubgen(&[
        "bench-indicators",
        d.to_str().unwrap(),
        "--split",
        "train",
        "--out-dir",
        out_dir.to_str().unwrap(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(tree(d), before, "the dataset directory was written into");
    assert_eq!(
        tree(&out_dir),
        [
            "indicator-benchmark-train-by-snr.csv",
            "indicator-benchmark-train.csv",
            "indicator-benchmark-train.md"
        ]
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["dataset"]["split"], "train");
    assert_eq!(
        json["dataset"]["files"],
        serde_json::json!(["features/train-00000-of-00001.parquet"])
    );
    let train_rows: usize = split_files(d, "train")
        .iter()
        .flat_map(|f| batches(f))
        .map(|b| b.num_rows())
        .sum();
    assert_eq!(json["dataset"]["rows"], train_rows);
    assert!(json["overall"].as_array().unwrap().len() > 100);
}

/// Exit code 2, every piece in the message, no report file anywhere in `dir`.
fn refused(args: &[&str], dir: &Path, pieces: &[&str]) {
    let before = tree(dir);
    let out = rubgen(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    for p in pieces {
        assert!(err.contains(p), "`{p}` missing from: {err}");
    }
    assert_eq!(tree(dir), before, "{args:?} wrote files");
    assert!(out.stdout.is_empty());
}

/// `base/name`, created (with `manifest` as its manifest.json if given)
/// unless `name` is `nowhere`, refused with `pieces` and its path named.
fn refused_dir(base: &Path, name: &str, manifest: Option<&str>, pieces: &[&str]) {
    let dir = base.join(name);
    if name != "nowhere" {
        std::fs::create_dir_all(&dir).unwrap();
    }
    if let Some(text) = manifest {
        std::fs::write(dir.join("manifest.json"), text).unwrap();
    }
    let path = dir.to_str().unwrap();
    let mut all = vec![path];
    all.extend(pieces);
    refused(&["bench-indicators", path], base, &all);
}

#[test]
fn refuses_a_directory_that_is_not_a_dataset() {
    let base = scratch("benchind-bad");
    refused_dir(&base, "nowhere", None, &["no such directory"]);
    refused_dir(
        &base,
        "empty",
        None,
        &["not a rubgen dataset", "no manifest.json"],
    );
    refused_dir(
        &base,
        "junk",
        Some("{\"hello\": 1}"),
        &["manifest.json", "not a rubgen manifest"],
    );
    refused_dir(
        &base,
        "nofeatures",
        Some("{\"recipe\": \"x\", \"seed\": 1, \"files\": []}"),
        &["no features files", "features/*.parquet"],
    );
}

#[test]
fn refuses_a_dataset_with_a_missing_features_file() {
    let d = copy_of_dataset("damaged");
    std::fs::remove_file(d.join("features/test-00000-of-00001.parquet")).unwrap();
    refused(
        &["bench-indicators", d.to_str().unwrap()],
        &d,
        &[
            d.to_str().unwrap(),
            "features/test-00000-of-00001.parquet",
            "missing",
        ],
    );
    // The other splits alone are fine.
    let out = rubgen(&["bench-indicators", d.to_str().unwrap(), "--split", "train"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn refuses_a_single_class_dataset() {
    let d = generated("no-rub");
    let regimes: BTreeSet<String> = labelled_values(&d, "speed_hz")
        .into_iter()
        .map(|p| p.0)
        .collect();
    assert_eq!(regimes, BTreeSet::from(["no_rub".to_string()]));
    refused(
        &["bench-indicators", d.to_str().unwrap()],
        &d,
        &[d.to_str().unwrap(), "no_rub", "at least two regimes"],
    );
}

#[test]
fn refuses_bad_options() {
    let d = two_levels();
    let s = d.to_str().unwrap();
    refused(
        &["bench-indicators", s, "--top", "0"],
        d,
        &["--top 0", "N ≥ 1"],
    );
    refused(
        &["bench-indicators", s, "--snr-bin-db", "0"],
        d,
        &["--snr-bin-db 0", "> 0 dB"],
    );
    refused(
        &["bench-indicators", s, "--split", "dev"],
        d,
        &["dev", "train"],
    );
}
