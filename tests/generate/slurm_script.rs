//! `deploy/slurm/generate.sbatch` run by bash with the environment a Slurm
//! job array gives its tasks (`SLURM_ARRAY_TASK_ID`, `_MIN`, `_MAX`,
//! `_COUNT`, `SLURM_CPUS_PER_TASK`), without Slurm itself: every task of a
//! 0..N−1 array writes its shard, the finalize step combines them into the
//! dataset an unsharded run gives, and a task resubmitted on its own
//! without `SHARDS` is refused (exit 2, naming `SHARDS`).

use crate::common_generate;
use common_generate::*;
use std::path::Path;
use std::process::{Command, Output};

const SCRIPT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/deploy/slurm/generate.sbatch");

/// Run the script as array task `task` of the array `min..=max`, with the
/// recipe `small` of the test recipes into `out`, plus `extra` variables.
fn task(out: &Path, task: u32, min: u32, max: u32, extra: &[(&str, &str)]) -> Output {
    let mut c = Command::new("bash");
    c.arg(SCRIPT)
        .env("RECIPE", "small")
        .env("RECIPES", small_recipes())
        .env("OUT", out)
        .env("RUBGEN", env!("CARGO_BIN_EXE_rubgen"))
        .env("SLURM_ARRAY_TASK_ID", task.to_string())
        .env("SLURM_ARRAY_TASK_MIN", min.to_string())
        .env("SLURM_ARRAY_TASK_MAX", max.to_string())
        .env("SLURM_ARRAY_TASK_COUNT", (max - min + 1).to_string())
        .env("SLURM_CPUS_PER_TASK", "1")
        .env_remove("SHARDS")
        .env_remove("STEP");
    for (k, v) in extra {
        c.env(k, v);
    }
    c.output().unwrap()
}

fn ok(o: Output) -> Output {
    succeeded(o, "generate.sbatch")
}

#[test]
fn array_tasks_then_finalize_give_the_unsharded_dataset() {
    let d = scratch("slurm-script");
    let (sharded, whole) = (d.join("sharded"), d.join("whole"));
    for k in 0..3 {
        ok(task(&sharded, k, 0, 2, &[]));
    }
    ok(task(&sharded, 0, 0, 0, &[("STEP", "finalize")]));
    let r = small_recipes();
    rubgen_ok(&[
        "generate",
        "small",
        "--recipes",
        r.to_str().unwrap(),
        "--out",
        whole.to_str().unwrap(),
    ]);
    let counts = |dir: &Path| -> serde_json::Value {
        let m: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap())
                .unwrap();
        m["counts"].clone()
    };
    assert_eq!(counts(&sharded)["scenarios"], counts(&whole)["scenarios"]);
    assert_eq!(
        counts(&sharded)["class_counts"],
        counts(&whole)["class_counts"]
    );
    assert_eq!(counts(&sharded)["rows"], counts(&whole)["rows"]);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_task_resubmitted_alone_needs_shards() {
    let d = scratch("slurm-alone");
    let out = d.join("ds");
    let o = task(&out, 1, 1, 1, &[]);
    assert_eq!(o.status.code(), Some(2));
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(said.contains("SHARDS=N"), "{said}");
    assert!(!out.exists(), "nothing written");
    // With SHARDS it runs its shard.
    ok(task(&out, 1, 1, 1, &[("SHARDS", "3")]));
    assert!(out.join("shards/shard-00001-of-00003.json").exists());
    std::fs::remove_dir_all(&d).unwrap();
}
