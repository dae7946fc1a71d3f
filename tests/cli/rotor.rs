//! The rotor commands as a user runs them: JSON contract, exit codes.

use std::process::Command;

fn rubgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rubgen"))
        .args(args)
        .output()
        .expect("run rubgen")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = rubgen(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// `modes --json` carries the documented keys; the forward critical speeds
/// are the paper's 48.1 and 151.9 Hz within 0.5 % (same reference as
/// tests/rotor/default_modes.rs), ascending. The paper's rotor: the default
/// machine without its shaft damping (`--rotor-beta-s 0`), since the paper
/// reports the criticals of its rotor on bearings.
#[test]
fn modes_json_contract() {
    let v = json(&["modes", "--json", "--rotor-beta-s", "0"]);
    let forward = numbers(&v["critical_speeds_hz"]["forward"]);
    let backward = numbers(&v["critical_speeds_hz"]["backward"]);
    assert!(forward.windows(2).all(|w| w[0] < w[1]) && backward.windows(2).all(|w| w[0] < w[1]));
    for (ours, paper) in forward.iter().zip([48.1, 151.9]) {
        assert!((ours - paper).abs() / paper < 5e-3, "{ours} vs {paper}");
    }
    let standstill = numbers(&v["standstill_hz"]);
    assert!(standstill.len() >= 4 && standstill.windows(2).all(|w| w[0] <= w[1]));
    assert_eq!(v["rotor"]["disks"][0]["mass_kg"].as_f64(), Some(38.5));
}

/// On pedestals on a frame (`examples/rotors/on_frame.toml`) `modes` lists
/// support modes: some standstill mode carries most of its kinetic energy
/// in the foundation, and the first (the disk's pitching mode) stays a
/// shaft mode. On rigid ground every share is zero.
#[test]
fn modes_lists_the_support_modes_of_a_rotor_on_a_frame() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/rotors/on_frame.toml");
    let v = json(&["modes", "--json", "--rotor", path]);
    let share = numbers(&v["standstill_foundation_energy_share"]);
    assert!(share[0] < 0.1, "{share:?}");
    assert!(share.iter().any(|s| *s > 0.5), "{share:?}");
    let ground = json(&["modes", "--json"]);
    assert!(
        numbers(&ground["standstill_foundation_energy_share"])
            .iter()
            .all(|s| *s == 0.0)
    );
    let table = rubgen(&["modes", "--rotor", path]);
    assert!(String::from_utf8_lossy(&table.stdout).contains("support mode"));
}

/// The same rotor given as a file gives the same critical speeds.
#[test]
fn rotor_file_swaps_in() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/rotors/paper_default.toml"
    );
    let a = json(&["modes", "--json", "--rotor-beta-s", "0"]);
    let b = json(&["modes", "--json", "--rotor", path]);
    assert_eq!(a["critical_speeds_hz"], b["critical_speeds_hz"]);
}

#[test]
fn campbell_json_has_tracked_branches() {
    let v = json(&["campbell", "--from-hz", "0", "--to-hz", "200", "--json"]);
    let speeds = numbers(&v["speeds_hz"]);
    assert_eq!(speeds.len(), 41); // 0..200 in the default 5 Hz steps
    let branches = v["branches"].as_array().unwrap();
    assert_eq!(branches.len(), 6); // 3 forward + 3 backward by default
    for b in branches {
        assert_eq!(numbers(&b["freq_hz"]).len(), speeds.len());
        assert!(["forward", "backward"].contains(&b["whirl"].as_str().unwrap()));
    }
}

fn write_temp(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rubgen-cli-rotor-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Bad input: exit code 2 and a message naming the file, the key and the range.
#[test]
fn bad_rotor_file_exits_2_with_a_clear_message() {
    let good = include_str!("../../examples/rotors/paper_default.toml");
    let cases = [
        (
            "negative_length.toml",
            good.replacen("length_m = 0.2", "length_m = -0.2", 1),
            "elements[0].length_m",
        ),
        (
            "zero_diameter.toml",
            good.replacen("outer_diameter_m = 0.06", "outer_diameter_m = 0", 1),
            "elements[1].outer_diameter_m",
        ),
        (
            "unknown_key.toml",
            good.replacen("mass_kg = 38.5", "mass_kg = 38.5\ncolour = 3", 1),
            "colour",
        ),
        (
            "missing_node.toml",
            good.replace("node = 3\n", "node = 9\n"),
            "bearings[1].node",
        ),
        (
            "missing_pedestal.toml",
            good.replacen(
                "cyy_ns_per_m = 1000.0",
                "cyy_ns_per_m = 1000.0\npedestal = 0",
                1,
            ),
            "bearings[0].pedestal",
        ),
    ];
    for (name, text, key) in cases {
        let path = write_temp(name, &text);
        let out = rubgen(&["modes", "--rotor", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(name) && err.contains(key), "{name}: {err}");
        assert!(
            out.stdout.is_empty(),
            "{name}: printed results despite the error"
        );
    }
    let out = rubgen(&["modes", "--rotor", "/nonexistent/rotor.toml"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn bad_speed_range_exits_2() {
    let out = rubgen(&["campbell", "--from-hz", "100", "--to-hz", "50"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--to-hz"));
    let out = rubgen(&["modes", "--max-speed-hz", "-5"]);
    assert_eq!(out.status.code(), Some(2));
}

/// `--help` of the tool and of every subcommand describes every option.
#[test]
fn help_is_complete() {
    let top = String::from_utf8(rubgen(&["--help"]).stdout).unwrap();
    for sub in ["modes", "campbell", "unbalance", "features"] {
        assert!(top.contains(sub), "top-level help lacks {sub}");
    }
    let modes = String::from_utf8(rubgen(&["modes", "--help"]).stdout).unwrap();
    for flag in ["--rotor", "--json", "--max-speed-hz", "--casing"] {
        assert!(modes.contains(flag), "modes --help lacks {flag}");
    }
    let campbell = String::from_utf8(rubgen(&["campbell", "--help"]).stdout).unwrap();
    for flag in [
        "--from-hz",
        "--to-hz",
        "--step-hz",
        "--modes",
        "--json",
        "--rotor",
    ] {
        assert!(campbell.contains(flag), "campbell --help lacks {flag}");
    }
}

/// `--rotor-beta-s` sets the shaft's Rayleigh damping: `modes` reports a
/// higher damping ratio for the first standstill mode than the bearings'
/// alone (`--rotor-beta-s 0`, the paper's rotor), and the default machine's
/// β = 1.2e-3 s more still; an out-of-range value is bad input (exit 2)
/// naming the key.
#[test]
fn structural_damping_flags() {
    let plain = json(&["modes", "--json", "--rotor-beta-s", "0"]);
    let machine = json(&["modes", "--json"]);
    let damped = json(&["modes", "--json", "--rotor-beta-s", "1e-4"]);
    let z0 = numbers(&plain["standstill_damping_ratio"]);
    let z1 = numbers(&damped["standstill_damping_ratio"]);
    assert!(z1[0] > z0[0], "{z1:?} vs {z0:?}");
    let zm = numbers(&machine["standstill_damping_ratio"]);
    assert!(zm[0] > z1[0], "{zm:?} vs {z1:?}");
    assert_eq!(
        machine["rotor"]["structural_damping"]["beta_s"].as_f64(),
        Some(1.2e-3)
    );
    assert_eq!(
        damped["rotor"]["structural_damping"]["beta_s"].as_f64(),
        Some(1e-4)
    );
    assert!(plain["rotor"].get("structural_damping").is_none());
    let out = rubgen(&["modes", "--rotor-beta-s", "-1"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("structural_damping.beta_s"), "{err}");
}

/// `--rotor-modal-damping-ratio` gives every standstill mode at least that
/// ratio (the bearings add theirs), and a ratio above 1 is bad input.
#[test]
fn modal_damping_flag() {
    let damped = json(&["modes", "--json", "--rotor-modal-damping-ratio", "0.05"]);
    let z = numbers(&damped["standstill_damping_ratio"]);
    assert!(z.iter().all(|z| *z > 0.05), "{z:?}");
    assert_eq!(
        damped["rotor"]["structural_damping"]["modal_ratio"].as_f64(),
        Some(0.05)
    );
    let out = rubgen(&["modes", "--rotor-modal-damping-ratio", "1.5"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("structural_damping.modal_ratio"), "{err}");
}
