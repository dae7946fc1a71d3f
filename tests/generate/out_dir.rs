//! One dataset per output directory, and the recipes built into the
//! binary.
//!
//! A directory that holds a dataset of another recipe, seed, scenario count
//! or shard count is refused (exit code 2) with nothing changed: the old
//! manifest stays byte for byte and no file appears or goes. `--overwrite`
//! removes the old dataset's files first. Before this check, a second run
//! with another shard count left both shard counts' files beside a stale
//! manifest, and a reader of `features/` got every scenario twice.

use crate::common_generate::{rubgen, scratch, small_recipes};
use std::collections::BTreeMap;
use std::path::Path;

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// `rubgen ARGS` run in directory `dir`.
fn rubgen_in(dir: &Path, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_rubgen"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("rubgen runs")
}

/// `rubgen generate small --scenarios 4 --out OUT` with `extra`.
fn generate(out: &Path, extra: &[&str]) -> std::process::Output {
    let recipes = small_recipes();
    let mut args = vec![
        "generate",
        "small",
        "--recipes",
        recipes.to_str().unwrap(),
        "--scenarios",
        "4",
        "--threads",
        "2",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    rubgen(&args)
}

fn assert_refused(out: &Path, extra: &[&str], before: &BTreeMap<String, Vec<u8>>) {
    let o = generate(out, extra);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{extra:?} not refused: {stderr}");
    assert!(
        stderr.contains("another dataset") && stderr.contains("--overwrite"),
        "{extra:?}: {stderr}"
    );
    assert!(
        snapshot(out) == *before,
        "{extra:?}: the directory changed although the run was refused"
    );
}

#[test]
fn another_dataset_is_refused_and_overwrite_replaces_it() {
    let out = scratch("out-dir-mix");
    let o = generate(&out, &["--seed", "5"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let before = snapshot(&out);
    assert!(before.contains_key("manifest.json"));

    // Another shard count, seed, scenario count; a resume of another seed.
    assert_refused(&out, &["--seed", "5", "--shard", "0/2"], &before);
    assert_refused(&out, &["--seed", "6"], &before);
    assert_refused(&out, &["--seed", "6", "--resume"], &before);
    let o = rubgen(&[
        "generate",
        "small",
        "--recipes",
        small_recipes().to_str().unwrap(),
        "--scenarios",
        "3",
        "--seed",
        "5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "another scenario count");
    assert!(snapshot(&out) == before);

    // The same dataset again is fine (regenerated in place).
    let o = generate(&out, &["--seed", "5"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        snapshot(&out).keys().collect::<Vec<_>>(),
        before.keys().collect::<Vec<_>>()
    );

    // --overwrite removes the old dataset, then writes the new one: only
    // the new shard count's files remain, with the new seed in the shard
    // manifest.
    let o = generate(&out, &["--seed", "6", "--shard", "0/2", "--overwrite"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let after = snapshot(&out);
    assert!(
        !after.contains_key("manifest.json"),
        "the old manifest is gone"
    );
    let of_one: Vec<_> = after.keys().filter(|k| k.contains("-of-00001")).collect();
    assert!(of_one.is_empty(), "old shard files left: {of_one:?}");
    let shard = String::from_utf8_lossy(&after["shards/shard-00000-of-00002.json"]).into_owned();
    assert!(shard.contains("\"seed\": 6"), "{shard}");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn files_that_are_not_rubgens_are_kept_by_overwrite() {
    let out = scratch("out-dir-own-files");
    let o = generate(&out, &["--seed", "5"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::write(out.join("notes.txt"), b"mine").unwrap();
    std::fs::write(out.join("features").join("README"), b"mine too").unwrap();
    let o = generate(&out, &["--seed", "6", "--overwrite"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(out.join("notes.txt")).unwrap(), b"mine");
    assert_eq!(
        std::fs::read(out.join("features/README")).unwrap(),
        b"mine too"
    );
    let _ = std::fs::remove_dir_all(&out);
}

/// `rubgen list` and `generate` work from a directory without a recipe
/// file (the built-in recipes), and a user's file is laid over them, each
/// recipe listed with its source.
#[test]
fn built_in_recipes_work_from_any_directory() {
    let dir = scratch("built-in-recipes");
    let list = rubgen_in(&dir, &["list"]);
    let text = String::from_utf8_lossy(&list.stdout);
    assert!(
        list.status.success(),
        "{}",
        String::from_utf8_lossy(&list.stderr)
    );
    for name in ["quickstart", "train-10k", "fixtures"] {
        let line = text.lines().find(|l| l.starts_with(name)).unwrap_or("");
        assert!(line.contains("built-in"), "{name}: {text}");
    }
    // A user's file adds `small` and replaces `fixtures`.
    let own = dir.join("mine.toml");
    let small = std::fs::read_to_string(small_recipes()).unwrap();
    std::fs::write(&own, small.replace("[recipes.small", "[recipes.fixtures")).unwrap();
    let list = rubgen_in(&dir, &["list", "--recipes", "mine.toml"]);
    let text = String::from_utf8_lossy(&list.stdout);
    let fixtures = text
        .lines()
        .find(|l| l.starts_with("fixtures"))
        .unwrap_or("");
    assert!(fixtures.contains("mine.toml"), "{text}");
    let quick = text
        .lines()
        .find(|l| l.starts_with("quickstart"))
        .unwrap_or("");
    assert!(quick.contains("built-in"), "{text}");
    // A misspelt name is refused with a suggestion; a missing file says
    // where it was looked for.
    let o = rubgen_in(&dir, &["generate", "quickstrat", "--out", "q"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(err.contains("did you mean `quickstart`"), "{err}");
    let o = rubgen_in(&dir, &["list", "--recipes", "absent.toml"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    let looked = dir.join("absent.toml");
    assert!(err.contains(&looked.display().to_string()), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
