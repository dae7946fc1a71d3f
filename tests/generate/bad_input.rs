//! docs/design.md, section 4.4: bad input is refused before any scenario runs,
//! with a message naming the file, the recipe, the key, the value and the
//! allowed range; exit code 2; nothing written.

use crate::common_generate;
use common_generate::*;

const BASE: &str = r#"
[recipes.bad]
description = "a recipe with one defect"
scenarios = 4
seed = 1
model = "rigid-ring"
"#;

/// Writes `BASE` + `extra` to a recipe file, runs `generate bad` into a
/// fresh directory and checks the refusal: exit 2, the expected pieces in
/// the message, and no output directory created.
fn refused(name: &str, extra: &str, expect: &[&str]) {
    let d = scratch(&format!("bad-{name}"));
    let file = d.join(format!("{name}.toml"));
    std::fs::write(&file, format!("{BASE}{extra}")).unwrap();
    let out_dir = d.join("out");
    let out = rubgen(&[
        "generate",
        "bad",
        "--recipes",
        file.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{name}: {err}");
    for piece in [file.to_str().unwrap(), "bad"].iter().chain(expect) {
        assert!(err.contains(piece), "{name}: `{piece}` missing from: {err}");
    }
    assert!(!out_dir.exists(), "{name}: output written");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn unknown_key() {
    refused(
        "unknown",
        "[recipes.bad.operation]\nspeed = 70.0\n",
        &["operation.speed", "speed_hz"],
    );
}

#[test]
fn reversed_range() {
    refused(
        "reversed",
        "[recipes.bad.operation]\nspeed_hz = { dist = \"uniform\", min = 110.0, max = 40.0 }\n",
        &["operation.speed_hz", "110", "allowed"],
    );
}

#[test]
fn negative_clearance() {
    refused(
        "negative",
        "[recipes.bad.contact]\nclearance_m = -0.01\n",
        &["contact.clearance_m", "-0.01", "allowed"],
    );
}

#[test]
fn eccentricity_beyond_clearance() {
    refused(
        "eccentric",
        "[recipes.bad.contact]\nclearance_m = 0.010\neccentricity_m = 0.012\n",
        &["eccentricity_m", "0.012", "allowed"],
    );
}

#[test]
fn probe_at_a_missing_node() {
    refused(
        "probe",
        "[recipes.bad.sensors]\ncasing_nodes = [0, 64]\n",
        &["sensors.casing_nodes", "64", "allowed"],
    );
}

#[test]
fn negative_noise_floor() {
    refused(
        "floor",
        "[recipes.bad.noise.casing]\nfloor_rms_m_per_s2 = -0.005\n",
        &[
            "noise.casing.floor_rms_m_per_s2",
            "-0.005",
            "allowed",
            "[0, ∞)",
        ],
    );
}

#[test]
fn non_finite_noise_floor() {
    refused(
        "floor-nan",
        "[recipes.bad.noise.disk]\nfloor_rms_m = nan\n",
        &["noise.disk.floor_rms_m", "nan", "allowed", "finite"],
    );
}

#[test]
fn noise_floor_in_the_wrong_unit() {
    refused(
        "floor-unit",
        "[recipes.bad.noise.disk]\nfloor_rms_m_per_s2 = 0.005\n",
        &[
            "noise.disk.floor_rms_m_per_s2",
            "allowed",
            "`floor_rms_m` instead",
        ],
    );
}

/// An output path below a regular file cannot be created.
#[test]
fn unwritable_output_directory() {
    let d = scratch("bad-out");
    let blocker = d.join("file");
    std::fs::write(&blocker, b"not a directory").unwrap();
    let out_dir = blocker.join("out");
    let recipes = small_recipes();
    let out = rubgen(&[
        "generate",
        "small",
        "--recipes",
        recipes.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains(out_dir.to_str().unwrap()), "{err}");
    assert_eq!(tree(&d), vec!["file".to_string()]);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn unknown_recipe_and_bad_shard() {
    let d = scratch("bad-args");
    let recipes = small_recipes();
    let r = recipes.to_str().unwrap();
    let out_dir = d.join("out");
    let o = out_dir.to_str().unwrap();
    for (args, piece) in [
        (
            vec!["generate", "nope", "--recipes", r, "--out", o],
            "small",
        ),
        (
            vec![
                "generate",
                "small",
                "--recipes",
                r,
                "--out",
                o,
                "--shard",
                "3/3",
            ],
            "3",
        ),
        (
            vec![
                "generate",
                "small",
                "--recipes",
                r,
                "--out",
                o,
                "--shard",
                "x",
            ],
            "K/N",
        ),
        (
            vec![
                "generate",
                "small",
                "--recipes",
                r,
                "--out",
                o,
                "--scenarios",
                "0",
            ],
            "scenarios",
        ),
    ] {
        let out = rubgen(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(piece), "{args:?}: {err}");
        assert!(!out_dir.exists(), "{args:?}: output written");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

/// `rubgen list` shows every recipe with its one-line description.
#[test]
fn list_shows_names_and_descriptions() {
    let out = rubgen(&["list", "--recipes", datasets_toml().to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for name in [
        "quickstart",
        "paper-concentric",
        "paper-eccentric",
        "train-10k",
        "fixtures",
    ] {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("{name} not listed: {text}"));
        assert!(
            line.len() > name.len() + 10,
            "{name}: no description: {line}"
        );
    }
}
