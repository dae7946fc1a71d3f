//! docs/design.md, section 4.3: the same (recipe, seed) gives the same data on any
//! thread count and any sharding.

use crate::common_generate;
use common_generate::*;
use std::path::Path;

/// `rubgen generate RECIPE` from the shipped recipes into `out` on
/// `threads` threads, with `extra` arguments.
fn generate_on_threads(recipe: &str, out: &Path, threads: &str, extra: &[&str]) {
    generate_on(&datasets_toml(), recipe, out, threads, extra);
}

/// `fixtures` (rigid ring and flexible casing, every noise model on) with 1
/// and with 2 threads: byte-identical files (the manifest lists their
/// SHA-256, so equal manifests mean equal bytes), and the files are what
/// the manifest says.
#[test]
fn one_and_two_threads_give_identical_files() {
    let d = scratch("threads");
    let (a, b) = (d.join("t1"), d.join("t2"));
    for (out, threads) in [(&a, "1"), (&b, "2")] {
        generate_on_threads("fixtures", out, threads, &[]);
    }
    let ma = std::fs::read_to_string(a.join("manifest.json")).unwrap();
    let mb = std::fs::read_to_string(b.join("manifest.json")).unwrap();
    assert_eq!(ma, mb);
    for split in ["train", "validation", "test"] {
        let (fa, fb) = (split_files(&a, split), split_files(&b, split));
        assert_eq!(
            std::fs::read(&fa[0]).unwrap(),
            std::fs::read(&fb[0]).unwrap()
        );
    }
    let m: serde_json::Value = serde_json::from_str(&ma).unwrap();
    assert_eq!(m["scenarios"], 8);
    assert_eq!(
        m["counts"]["scenarios"].as_u64().unwrap(),
        8,
        "every slot is accounted for"
    );
    let rows: u64 = m["files"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["path"].as_str().unwrap().starts_with("features/"))
        .map(|f| f["rows"].as_u64().unwrap())
        .sum();
    assert_eq!(rows, m["counts"]["rows"].as_u64().unwrap());
    // Slots with rows + slots without = all; failures recorded, not dropped.
    let c = &m["counts"];
    assert_eq!(
        c["scenarios_with_rows"].as_u64().unwrap() + c["scenarios_failed"].as_u64().unwrap(),
        8
    );
    let failures = m["failures"].as_array().unwrap();
    assert!(failures.len() as u64 >= c["scenarios_failed"].as_u64().unwrap());
    // Every failed candidate is listed, in the manifest (streamed from the
    // shard's failure log) as in the failures table.
    assert_eq!(
        failures.len() as u64,
        c["failed_candidates"].as_u64().unwrap()
    );
    let table = m["files"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["path"].as_str().unwrap().starts_with("failures/"))
        .expect("failures table listed");
    assert_eq!(table["rows"].as_u64().unwrap(), failures.len() as u64);
    std::fs::remove_dir_all(&d).unwrap();
}

/// Shards 0/3, 1/3, 2/3 written into one directory, then finalized: per
/// split, the shards' rows concatenated in shard order equal the unsharded
/// run's rows, cell for cell (floats compared by bits); the combined
/// manifest's counts equal the unsharded ones. Finalize refuses (exit 2)
/// while a shard is missing.
#[test]
fn shards_together_equal_the_unsharded_run() {
    shards_match_the_whole("small", &[]);
}

/// The same under rejection balancing with misses kept for other slots
/// (`keep-any`, cut to 40 slots): its groups of 16 slots are filled
/// together, and the shard boundaries (slots 13 and 26) cut the first two
/// groups, which each shard then simulates whole to keep its own slots.
#[test]
fn shards_of_a_keep_any_recipe_equal_the_unsharded_run() {
    shards_match_the_whole("keep-any", &["--scenarios", "40"]);
}

/// `recipe` of `small_recipes()` generated whole (2 threads) and in three
/// shards (1 thread, chunks of 5): identical rows, counts and failures,
/// and finalize refuses while a shard is missing.
fn shards_match_the_whole(recipe: &str, extra: &[&str]) {
    let d = scratch(&format!("shards-{recipe}"));
    let (whole, sharded) = (d.join("whole"), d.join("sharded"));
    let recipes = small_recipes();
    let r = recipes.to_str().unwrap();
    let whole_args = [
        "generate",
        recipe,
        "--recipes",
        r,
        "--out",
        whole.to_str().unwrap(),
        "--threads",
        "2",
    ];
    rubgen_ok(&[&whole_args[..], extra].concat());
    for k in 0..3 {
        let shard = format!("{k}/3");
        let shard_args = [
            "generate",
            recipe,
            "--recipes",
            r,
            "--out",
            sharded.to_str().unwrap(),
            "--shard",
            &shard,
            "--threads",
            "1",
            "--chunk-scenarios",
            "5",
        ];
        rubgen_ok(&[&shard_args[..], extra].concat());
        if k == 1 {
            let out = rubgen(&["finalize", sharded.to_str().unwrap()]);
            assert_eq!(
                out.status.code(),
                Some(2),
                "finalize with shard 2/3 missing"
            );
            assert!(String::from_utf8_lossy(&out.stderr).contains("shards 2 of 3"));
        }
    }
    rubgen_ok(&["finalize", sharded.to_str().unwrap()]);
    let mut total_rows = 0;
    for split in ["train", "validation", "test"] {
        let shard_files = split_files(&sharded, split);
        assert_eq!(shard_files.len(), 3, "{split}: one file per shard");
        let (names_a, rows_a) = decoded(&split_files(&whole, split));
        let (names_b, rows_b) = decoded(&shard_files);
        assert_eq!(names_a, names_b);
        assert_eq!(rows_a, rows_b, "{split}");
        total_rows += rows_a.len();
    }
    let ma: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(whole.join("manifest.json")).unwrap())
            .unwrap();
    let mb: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sharded.join("manifest.json")).unwrap())
            .unwrap();
    assert_eq!(ma["counts"], mb["counts"]);
    assert_eq!(ma["failures"], mb["failures"]);
    assert_eq!(mb["shards"], 3);
    assert_eq!(ma["counts"]["rows"].as_u64().unwrap() as usize, total_rows);
    assert!(total_rows > 0);
    std::fs::remove_dir_all(&d).unwrap();
}

/// The first 64 slots of `quickstart` with 1 and with 2 threads: identical
/// manifests (so byte-identical files). The 8 `fixtures` slots above did
/// not catch a difference here: the spectral features of these slots used
/// to move in the 16th digit with the thread count, because an extractor's
/// FFT plans depended on the lengths it had transformed before (see
/// `features/tests/extractor_history.rs`).
#[test]
fn quickstart_slots_do_not_depend_on_the_thread_count() {
    let d = scratch("threads-quickstart");
    let manifests: Vec<String> = ["1", "2"]
        .iter()
        .map(|threads| {
            let out = d.join(format!("t{threads}"));
            generate_on_threads("quickstart", &out, threads, &["--scenarios", "64"]);
            std::fs::read_to_string(out.join("manifest.json")).unwrap()
        })
        .collect();
    assert_eq!(manifests[0], manifests[1]);
    std::fs::remove_dir_all(&d).unwrap();
}
