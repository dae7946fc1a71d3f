//! The `fixtures` recipe's data, pinned: other projects' tests may rely on
//! it (README, "Fixtures for other projects' tests"), so a change of any
//! value in any fixture file must be deliberate.
//!
//! This is a reproducibility guard, not a physics check: the pins in
//! `tests/data/fixtures.pins.json` are the data checksums
//! (`rubgen::io::data_checksum`: column names, types and every cell's bits,
//! not the footer's version or git hash) of the files the built-in
//! `fixtures` recipe writes. When a change of the physics, the noise or the
//! features changes them on purpose, add a `CHANGELOG.md` entry saying
//! what changed for fixture users and rewrite the pins with
//! `RUBGEN_UPDATE_FIXTURE_PINS=1 cargo test --release --workspace --test generate fixture_pins`.
//!
//! The bits are those of x86-64 builds; another architecture (or a CPU
//! whose SIMD level makes the linear-algebra kernels take another path)
//! may round differently in the last bits.

use crate::common_generate::{rubgen_ok, scratch};
use std::path::Path;

#[test]
fn fixture_data_matches_its_pins() {
    let pins_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fixtures.pins.json");
    let pins: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&pins_path).unwrap()).unwrap();
    let out = scratch("fixture-pins");
    // The built-in recipe, as a downstream user runs it (no --recipes).
    rubgen_ok(&["generate", "fixtures", "--out", out.to_str().unwrap()]);
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    let files = manifest["files"].as_array().unwrap();
    let now: serde_json::Map<String, serde_json::Value> = files
        .iter()
        .map(|f| {
            (
                f["path"].as_str().unwrap().to_string(),
                f["data_sha256"].clone(),
            )
        })
        .collect();
    if std::env::var_os("RUBGEN_UPDATE_FIXTURE_PINS").is_some() {
        let updated = serde_json::json!({
            "recipe": "fixtures",
            "seed": manifest["seed"],
            "scenarios": manifest["scenarios"],
            "files": now,
        });
        let text = serde_json::to_string_pretty(&updated).unwrap() + "\n";
        std::fs::write(&pins_path, text).unwrap();
        return;
    }
    assert_eq!(manifest["seed"], pins["seed"]);
    assert_eq!(manifest["scenarios"], pins["scenarios"]);
    let pinned = pins["files"].as_object().unwrap();
    let changed: Vec<String> = pinned
        .iter()
        .filter(|(path, sha)| now.get(*path) != Some(sha))
        .map(|(path, sha)| {
            format!(
                "{path}: pinned {sha}, now {}",
                now.get(path).unwrap_or(&"missing".into())
            )
        })
        .collect();
    assert!(
        changed.is_empty() && pinned.len() == now.len(),
        "fixture data changed (see this file's doc for what to do):\n{}\nfiles now: {:?}",
        changed.join("\n"),
        now.keys().collect::<Vec<_>>()
    );
    let _ = std::fs::remove_dir_all(out);
}
