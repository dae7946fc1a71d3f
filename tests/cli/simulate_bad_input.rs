//! `rubgen simulate` refuses bad input before any work (docs/design.md,
//! section 4.4): negative speed, eccentricity beyond the clearance,
//! non-finite values, duration beyond the stated limit, an unwritable
//! `--out` → exit code 2, a message naming the parameter, and no output
//! file (nor temporary file) left behind.

use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rubgen-cli-simulate-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rubgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rubgen"))
        .args(args)
        .output()
        .expect("run rubgen")
}

/// Run with `args` plus `--out out`; expect exit 2, `needle` in the message
/// and an empty directory afterwards.
fn refused(dir: &Path, out: &Path, args: &[&str], needle: &str) {
    let mut all = vec!["simulate"];
    all.extend_from_slice(args);
    all.extend(["--out", out.to_str().unwrap()]);
    exits_2_naming(&all, needle);
    let left: Vec<_> = std::fs::read_dir(dir).unwrap().flatten().collect();
    assert!(left.is_empty(), "{args:?} left {left:?}");
}

/// Run rubgen with `args`; expect exit 2 and `needle` in the message.
fn exits_2_naming(args: &[&str], needle: &str) {
    let o = rubgen(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: message {err:?} lacks {needle:?}"
    );
}

#[test]
fn simulate_bad_input_exits_2_and_writes_nothing() {
    let d = tmp_dir("bad");
    let out = d.join("run.parquet");
    let cases: [(&[&str], &str); 15] = [
        (&["--speed-hz", "-5"], "speed_hz"),
        (&["--speed-hz", "0"], "speed_hz"),
        (&["--speed-hz", "nan"], "speed_hz"),
        (&["--speed-hz", "inf"], "speed_hz"),
        (
            &["--speed-hz", "70", "--unbalance-kgm", "NaN"],
            "unbalance_kgm",
        ),
        (&["--speed-hz", "70", "--friction", "inf"], "friction"),
        // Default flexible casing: 10 mm radial clearance.
        (
            &["--speed-hz", "70", "--eccentricity-m", "0.011"],
            "eccentricity_m",
        ),
        (
            &[
                "--speed-hz",
                "70",
                "--model",
                "rigid-ring",
                "--eccentricity-m",
                "0.02",
            ],
            "eccentricity_m",
        ),
        (
            &[
                "--speed-hz",
                "70",
                "--model",
                "rigid-ring",
                "--clearance-m",
                "-0.01",
            ],
            "clearance_m",
        ),
        // The flexible casing's clearance: the rim would lie outside the bore.
        (
            &["--speed-hz", "70", "--clearance-m", "-0.01"],
            "clearance_m",
        ),
        (&["--speed-hz", "70", "--duration-s", "601"], "--duration-s"),
        (&["--speed-hz", "70", "--duration-s", "inf"], "--duration-s"),
        (&["--speed-hz", "70", "--dt-s", "0"], "dt_s"),
        (
            &["--speed-hz", "70", "--breach-penetration-m", "-0.01"],
            "breach_penetration_m",
        ),
        (
            &["--speed-hz", "70", "--breach-penetration-m", "inf"],
            "breach_penetration_m",
        ),
    ];
    for (args, needle) in cases {
        refused(&d, &out, args, needle);
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn simulate_unwritable_out_exits_2_and_writes_nothing() {
    let d = tmp_dir("out");
    let args = [
        "--speed-hz",
        "40",
        "--model",
        "rigid-ring",
        "--duration-s",
        "0.1",
    ];
    // Directory does not exist.
    refused(
        &d,
        &d.join("missing").join("run.parquet"),
        &args,
        "does not exist",
    );
    // The target is a directory.
    let sub = d.join("sub");
    std::fs::create_dir(&sub).unwrap();
    let o = rubgen(&[&["simulate"][..], &args, &["--out", sub.to_str().unwrap()]].concat());
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert_eq!(std::fs::read_dir(&sub).unwrap().count(), 0);
    // The parent is a regular file.
    let file = d.join("plain");
    std::fs::write(&file, b"x").unwrap();
    let o = rubgen(
        &[
            &["simulate"][..],
            &args,
            &["--out", file.join("run.parquet").to_str().unwrap()],
        ]
        .concat(),
    );
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let names: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(names.len(), 2, "only sub/ and plain remain: {names:?}");
    let _ = std::fs::remove_dir_all(&d);
}

/// The control: the same flags with good values do write the file (so the
/// refusals above are not a broken `--out`).
#[test]
fn simulate_good_input_writes_the_file() {
    let d = tmp_dir("good");
    let out = d.join("run.parquet");
    let o = rubgen(&[
        "simulate",
        "--speed-hz",
        "40",
        "--model",
        "rigid-ring",
        "--duration-s",
        "0.2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let names: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("run.parquet")]);
    let _ = std::fs::remove_dir_all(&d);
}

/// `rubgen bench` refuses a bad duration, step or repeat count with exit 2
/// and a message naming the option, before any run.
#[test]
fn bench_bad_input_exits_2() {
    let cases: [(&[&str], &str); 5] = [
        (&["--duration-s", "0"], "--duration-s"),
        (&["--duration-s", "61"], "--duration-s"),
        (&["--repeats", "0"], "--repeats"),
        (&["--repeats", "51"], "--repeats"),
        (&["--dt-s", "0"], "dt_s"),
    ];
    for (args, needle) in cases {
        let mut all = vec!["bench"];
        all.extend_from_slice(args);
        exits_2_naming(&all, needle);
    }
}
