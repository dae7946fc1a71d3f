//! `rubgen plot` end to end: the help lists every kind; a run plotted from
//! its `simulate` file and simulated on the spot from the same flags give
//! the same picture; any file of a sweep leads to the sweep; and bad input
//! (a kind that needs data the file lacks, a file that is not a rubgen
//! output, an unknown kind or format, an unwritable output, bad options)
//! exits with code 2, names what is wrong, and leaves no file behind.

use crate::common_plot;

use arrow_array::{Float64Array, RecordBatch};
use arrow_schema::{DataType, Field, Schema};
use common_plot::{
    SMALL_RUN, check_png, entries, rubgen, rubgen_ok, scratch, simulate_small, sweep_small,
};
use std::path::Path;
use std::sync::Arc;

const KINDS: [&str; 9] = [
    "orbit",
    "time",
    "spectrum",
    "full-spectrum",
    "forces",
    "polar",
    "bifurcation",
    "waterfall",
    "campbell",
];

#[test]
fn help_lists_every_kind_with_a_description() {
    let o = rubgen(&["plot", "--help"]);
    assert!(o.status.success());
    let help = String::from_utf8_lossy(&o.stdout);
    for kind in KINDS {
        let line = help
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("- {kind}:")))
            .unwrap_or_else(|| panic!("no `- {kind}:` line in\n{help}"));
        let description = line.split_once(':').map(|x| x.1.trim()).unwrap_or("");
        assert!(description.len() > 20, "{line}");
    }
}

fn plot(kind: &str, input: &Path, out: &Path, extra: &[&str]) {
    let mut args = vec![
        "plot",
        kind,
        "--input",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = rubgen(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("wrote"));
}

#[test]
fn run_kinds_from_the_file_equal_those_simulated_from_the_flags() {
    let d = scratch("cli-run");
    let file = simulate_small(&d);
    for kind in &KINDS[..6] {
        let out = d.join(format!("{kind}.png"));
        plot(kind, &file, &out, &[]);
        check_png(&std::fs::read(&out).unwrap(), 800, 600, &[], 0);
    }
    // The same physics simulated by `plot` itself: the file holds the run
    // exactly (float64 columns, the window start and the geometry in its
    // footer), so the pictures are identical byte for byte.
    for kind in ["orbit", "spectrum"] {
        let direct = d.join(format!("{kind}-direct.png"));
        let mut args = vec!["plot", kind, "--out", direct.to_str().unwrap()];
        args.extend(SMALL_RUN);
        rubgen_ok(&args);
        let from_file = std::fs::read(d.join(format!("{kind}.png"))).unwrap();
        assert!(
            std::fs::read(&direct).unwrap() == from_file,
            "{kind}: the picture from the file differs from the simulated one"
        );
    }
    let svg = d.join("orbit.svg");
    plot(
        "orbit",
        &file,
        &svg,
        &["--width", "1000", "--height", "500"],
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("width=\"1000\" height=\"500\""));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn sweep_kinds_from_any_file_of_the_sweep() {
    let d = scratch("cli-sweep");
    let points = sweep_small(&d);
    let summary = d.join("sweep.summary.parquet");
    let spectra = d.join("sweep.spectra.parquet");
    assert!(summary.exists() && spectra.exists());
    let (a, b) = (d.join("a.png"), d.join("b.png"));
    plot("bifurcation", &points, &a, &[]);
    plot("bifurcation", &summary, &b, &[]);
    assert!(std::fs::read(&a).unwrap() == std::fs::read(&b).unwrap());
    let w = d.join("w.png");
    plot("waterfall", &spectra, &w, &["--channel", "casing"]);
    check_png(&std::fs::read(&w).unwrap(), 800, 600, &[], 0);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn campbell_from_the_default_rotor() {
    let d = scratch("cli-campbell");
    let out = d.join("c.svg");
    rubgen_ok(&[
        "plot",
        "campbell",
        "--to-hz",
        "160",
        "--step-hz",
        "5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(svg.contains("Natural frequency (Hz)"));
    let _ = std::fs::remove_dir_all(&d);
}

/// Run `rubgen` with `args` (the output inside `dir`): exit code 2, the
/// message contains every one of `says`, and `dir` still holds only `keep`.
fn refused(dir: &Path, args: &[&str], says: &[&str], keep: &[String]) {
    let o = rubgen(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    for s in says {
        assert!(err.contains(s), "{args:?}: `{s}` not in: {err}");
    }
    assert_eq!(entries(dir), keep, "{args:?} left a file behind");
}

/// A Parquet file rubgen did not write (no rubgen footer metadata).
fn foreign_parquet(path: &Path) {
    let schema = Arc::new(Schema::new(vec![Field::new("x", DataType::Float64, false)]));
    let batch = RecordBatch::try_new(
        schema.clone(),
        vec![Arc::new(Float64Array::from(vec![1.0, 2.0]))],
    )
    .unwrap();
    let file = std::fs::File::create(path).unwrap();
    let mut w = parquet::arrow::ArrowWriter::try_new(file, schema, None).unwrap();
    w.write(&batch).unwrap();
    w.close().unwrap();
}

#[test]
fn bad_input_exits_2_names_the_problem_and_writes_nothing() {
    let inputs = scratch("cli-bad-inputs");
    let run = simulate_small(&inputs);
    let sweep = sweep_small(&inputs);
    let foreign = inputs.join("foreign.parquet");
    foreign_parquet(&foreign);
    let text = inputs.join("notes.parquet");
    std::fs::write(&text, "not parquet").unwrap();
    let d = scratch("cli-bad-out");
    let out = d.join("p.png");
    let (o, r, s) = (
        out.to_str().unwrap(),
        run.to_str().unwrap(),
        sweep.to_str().unwrap(),
    );
    let (jpg, nodir) = (d.join("p.jpg"), d.join("no/p.png"));
    let (jpg, nodir) = (jpg.to_str().unwrap(), nodir.to_str().unwrap());
    let none: Vec<String> = Vec::new();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        // A kind that needs data the file lacks.
        (
            vec!["plot", "bifurcation", "--input", r, "--out", o],
            vec!["`bifurcation`", r, "range of speeds"],
        ),
        (
            vec!["plot", "orbit", "--input", s, "--out", o],
            vec!["`orbit`", s, "time histories"],
        ),
        (
            vec!["plot", "waterfall", "--speed-hz", "30", "--out", o],
            vec!["`waterfall`", "sweep"],
        ),
        (
            vec!["plot", "polar", "--out", o],
            vec!["`polar`", "--input", "--speed-hz"],
        ),
        (
            vec!["plot", "campbell", "--input", r, "--out", o],
            vec!["`campbell`", "rotor"],
        ),
        // Not rubgen outputs.
        (
            vec![
                "plot",
                "orbit",
                "--input",
                foreign.to_str().unwrap(),
                "--out",
                o,
            ],
            vec!["foreign.parquet", "not a rubgen output"],
        ),
        (
            vec![
                "plot",
                "orbit",
                "--input",
                text.to_str().unwrap(),
                "--out",
                o,
            ],
            vec!["notes.parquet", "not a readable Parquet file"],
        ),
        (
            vec![
                "plot",
                "orbit",
                "--input",
                "/no/such/run.parquet",
                "--out",
                o,
            ],
            vec!["/no/such/run.parquet"],
        ),
        // Unknown kind, unknown format, unwritable output.
        (
            vec!["plot", "orbitz", "--input", r, "--out", o],
            vec!["orbitz", "possible values"],
        ),
        (
            vec!["plot", "orbit", "--input", r, "--out", jpg],
            vec!["p.jpg", ".png or .svg"],
        ),
        (
            vec!["plot", "orbit", "--input", r, "--out", nodir],
            vec!["does not exist"],
        ),
        // Options out of range; physics flags beside --input.
        (
            vec!["plot", "orbit", "--input", r, "--out", o, "--width", "50"],
            vec!["width"],
        ),
        (
            vec![
                "plot",
                "spectrum",
                "--input",
                r,
                "--out",
                o,
                "--max-freq-hz",
                "-3",
            ],
            vec!["--max-freq-hz"],
        ),
        (
            vec![
                "plot",
                "orbit",
                "--input",
                r,
                "--out",
                o,
                "--revolutions",
                "0",
            ],
            vec!["--revolutions"],
        ),
        (
            vec![
                "plot",
                "orbit",
                "--input",
                r,
                "--out",
                o,
                "--model",
                "rigid-ring",
            ],
            vec!["--input", "--model"],
        ),
        (
            vec!["plot", "orbit", "--speed-hz", "-5", "--out", o],
            vec!["speed_hz"],
        ),
    ];
    for (args, says) in &cases {
        refused(&d, args, says, &none);
    }
    // The output is a directory.
    let dir_out = d.join("pic.png");
    std::fs::create_dir(&dir_out).unwrap();
    refused(
        &d,
        &[
            "plot",
            "orbit",
            "--input",
            r,
            "--out",
            dir_out.to_str().unwrap(),
        ],
        &["is a directory"],
        &["pic.png".to_string()],
    );
    // A sweep without its spectra table (written before it existed).
    std::fs::remove_file(inputs.join("sweep.spectra.parquet")).unwrap();
    refused(
        &d,
        &["plot", "waterfall", "--input", s, "--out", o],
        &[
            "`waterfall`",
            "sweep.spectra.parquet",
            "re-run `rubgen sweep`",
        ],
        &["pic.png".to_string()],
    );
    let _ = std::fs::remove_dir_all(&d);
    let _ = std::fs::remove_dir_all(&inputs);
}
