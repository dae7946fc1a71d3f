//! `rubgen features` end to end: the built binary on a CSV and a Parquet
//! file written to a temporary directory, and bad input → exit code 2.

use std::f64::consts::PI;
use std::path::PathBuf;
use std::process::Command;

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rubgen-cli-features-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rubgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rubgen"))
        .args(args)
        .output()
        .expect("run rubgen")
}

/// The run succeeded (its stderr in the message if not).
fn assert_success(out: &std::process::Output) {
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

const FS: f64 = 5000.0;
const SPEED: f64 = 50.0;

/// x = 2e-3 cos(θ) + 5e-4 cos(2θ + 1), y = 2e-3 sin(θ), θ = 2π·50·t, 1 s.
fn samples() -> Vec<(f64, f64, f64)> {
    (0..5000)
        .map(|n| {
            let t = n as f64 / FS;
            let th = 2.0 * PI * SPEED * t;
            (
                t,
                2e-3 * th.cos() + 5e-4 * (2.0 * th + 1.0).cos(),
                2e-3 * th.sin(),
            )
        })
        .collect()
}

fn write_csv(path: &PathBuf, header: &str, rows: usize) {
    let mut s = format!("{header}\n");
    for (t, x, y) in samples().into_iter().take(rows) {
        s.push_str(&format!("{t},{x},{y}\n"));
    }
    std::fs::write(path, s).unwrap();
}

fn check_json(stdout: &[u8]) {
    let v: serde_json::Value = serde_json::from_slice(stdout).expect("one JSON object");
    let get = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k} missing"));
    // Exact by construction (on-bin order components): interpolation error only.
    assert!((get("x_amp_1x") - 2e-3).abs() < 2e-3 * 1e-3);
    assert!((get("x_ratio_2x_1x") - 0.25).abs() < 1e-3);
    assert!((get("x_phase_2x_rad") - 1.0).abs() < 1e-3);
    assert_eq!(get("whirl_dir_code"), 1.0);
    assert_eq!(
        v.as_object().unwrap().len(),
        features::feature_names().len()
    );
}

#[test]
fn csv_to_json_and_table() {
    let d = tmp_dir("csv");
    let f = d.join("probe.csv");
    write_csv(&f, "t,x,y", 5000);
    let fp = f.to_str().unwrap();
    let out = rubgen(&[
        "features",
        "--input",
        fp,
        "--fs-hz",
        "5000",
        "--speed-hz",
        "50",
        "--json",
    ]);
    assert_success(&out);
    check_json(&out.stdout);
    let out = rubgen(&[
        "features",
        "--input",
        fp,
        "--fs-hz",
        "5000",
        "--speed-hz",
        "50",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let table = String::from_utf8(out.stdout).unwrap();
    assert!(
        table
            .lines()
            .any(|l| l.starts_with("x_amp_1x") && l.contains("signal units"))
    );
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn parquet_input() {
    use arrow_array::{ArrayRef, Float64Array, RecordBatch};
    use std::sync::Arc;
    let d = tmp_dir("parquet");
    let f = d.join("probe.parquet");
    let s = samples();
    let x: ArrayRef = Arc::new(Float64Array::from(
        s.iter().map(|r| r.1).collect::<Vec<_>>(),
    ));
    let y: ArrayRef = Arc::new(Float64Array::from(
        s.iter().map(|r| r.2).collect::<Vec<_>>(),
    ));
    let batch = RecordBatch::try_from_iter([("x", x), ("y", y)]).unwrap();
    let file = std::fs::File::create(&f).unwrap();
    let mut w = parquet::arrow::ArrowWriter::try_new(file, batch.schema(), None).unwrap();
    w.write(&batch).unwrap();
    w.close().unwrap();
    let out = rubgen(&[
        "features",
        "--input",
        f.to_str().unwrap(),
        "--fs-hz",
        "5000",
        "--speed-hz",
        "50",
        "--json",
    ]);
    assert_success(&out);
    check_json(&out.stdout);
    std::fs::remove_dir_all(d).ok();
}

/// Each bad input exits with 2 and names what is wrong.
#[test]
fn bad_input_exits_with_code_2() {
    let d = tmp_dir("bad");
    let good = d.join("good.csv");
    write_csv(&good, "t,x,y", 5000);
    let no_y = d.join("no_y.csv");
    write_csv(&no_y, "t,x,z", 5000);
    let short = d.join("short.csv");
    write_csv(&short, "t,x,y", 100);
    let no_header = d.join("no_header.csv");
    std::fs::write(&no_header, "0,1,2\n1,2,3\n").unwrap();
    let text = d.join("text.csv");
    std::fs::write(&text, "x,y\n1,2\n1,abc\n").unwrap();
    let missing = d.join("missing.csv");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![missing.display().to_string(), "5000".into(), "50".into()],
            "missing.csv",
        ),
        (
            vec![no_y.display().to_string(), "5000".into(), "50".into()],
            "`y`",
        ),
        (
            vec![short.display().to_string(), "5000".into(), "50".into()],
            "revolutions",
        ),
        (
            vec![no_header.display().to_string(), "5000".into(), "50".into()],
            "header",
        ),
        (
            vec![text.display().to_string(), "5000".into(), "50".into()],
            "abc",
        ),
        (
            vec![good.display().to_string(), "5000".into(), "900".into()],
            "speed",
        ),
        (
            vec![good.display().to_string(), "0".into(), "50".into()],
            "must agree",
        ),
        (
            vec![good.display().to_string(), "4000".into(), "50".into()],
            "its time column",
        ),
    ];
    for (a, needle) in cases {
        let out = rubgen(&[
            "features",
            "--input",
            &a[0],
            "--fs-hz",
            &a[1],
            "--speed-hz",
            &a[2],
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{a:?}: {err}");
        assert!(err.contains(needle), "{a:?}: `{needle}` not in: {err}");
    }
    std::fs::remove_dir_all(d).ok();
}

/// Keyphasor column: pulses high on samples 40..45 of every 100 (one per
/// revolution at 50 Hz, 5 kHz). The rising mid-level crossing is at sample
/// 39.5, so θ = 0 there and x = cos(2π·50·t) has phase 2π·50·39.5/5000 (exact).
#[test]
fn keyphasor_column_sets_the_phase_reference() {
    let d = tmp_dir("kp");
    let f = d.join("kp.csv");
    let mut s = String::from("t,x,y,kp\n");
    for (n, (t, _, _)) in samples().into_iter().enumerate() {
        let th = 2.0 * PI * SPEED * t;
        let kp = if (40..45).contains(&(n % 100)) {
            1.0
        } else {
            0.0
        };
        s.push_str(&format!("{t},{},{},{kp}\n", th.cos(), th.sin()));
    }
    std::fs::write(&f, s).unwrap();
    let out = rubgen(&[
        "features",
        "--input",
        f.to_str().unwrap(),
        "--fs-hz",
        "5000",
        "--speed-hz",
        "50",
        "--keyphasor-col",
        "kp",
        "--json",
    ]);
    assert_success(&out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let expected = 2.0 * PI * 50.0 * 39.5 / 5000.0;
    let phase = v["x_phase_1x_rad"].as_f64().unwrap();
    // Cubic interpolation at 100 points/rev: phase error ~1e-6 rad.
    assert!((phase - expected).abs() < 1e-3, "{phase} vs {expected}");
    assert!((v["speed_mean_hz"].as_f64().unwrap() - 50.0).abs() < 1e-9);
    std::fs::remove_dir_all(d).ok();
}

/// Without `--fs-hz` the time column gives the rate; without a time column
/// the flag is required.
#[test]
fn sample_rate_from_the_time_column() {
    let d = tmp_dir("rate");
    let timed = d.join("timed.csv");
    write_csv(&timed, "t,x,y", 5000);
    let out = rubgen(&[
        "features",
        "--input",
        timed.to_str().unwrap(),
        "--speed-hz",
        "50",
        "--json",
    ]);
    assert_success(&out);
    check_json(&out.stdout);
    let untimed = d.join("untimed.csv");
    let text: String = std::iter::once("x,y\n".to_string())
        .chain(samples().into_iter().map(|(_, x, y)| format!("{x},{y}\n")))
        .collect();
    std::fs::write(&untimed, text).unwrap();
    let out = rubgen(&[
        "features",
        "--input",
        untimed.to_str().unwrap(),
        "--speed-hz",
        "50",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--fs-hz is required"), "{err}");
    // Other channel names.
    let named = d.join("named.csv");
    write_csv(&named, "t,probe_h,probe_v", 5000);
    let out = rubgen(&[
        "features",
        "--input",
        named.to_str().unwrap(),
        "--x-col",
        "probe_h",
        "--y-col",
        "probe_v",
        "--speed-hz",
        "50",
        "--json",
    ]);
    assert_success(&out);
    check_json(&out.stdout);
    std::fs::remove_dir_all(d).ok();
}

/// A `simulate --out` file is read as it is: disk probes, sample rate from
/// its time column, speed from its footer, and the run's analysis window.
/// The 1X amplitude of y then matches the simulation's own summary (its
/// largest rotor peak, from an independent spectrum with peak
/// interpolation) within 1 %: a steady 30 Hz orbit without rub, 30 whole
/// revolutions in the 1 s window.
#[test]
fn simulate_file_gives_the_summary_1x() {
    let d = tmp_dir("simulate-file");
    let h = d.join("h30.parquet");
    let out = rubgen(&[
        "simulate",
        "--speed-hz",
        "30",
        "--model",
        "rigid-ring",
        "--json",
        "--out",
        h.to_str().unwrap(),
    ]);
    assert_success(&out);
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let peak = &summary["rotor_peaks"][0];
    assert!(
        (peak["freq_hz"].as_f64().unwrap() - 30.0).abs() < 0.1,
        "{peak}"
    );
    let sim_1x = peak["amp_m"].as_f64().unwrap();
    let out = rubgen(&["features", "--input", h.to_str().unwrap(), "--json"]);
    assert_success(&out);
    let f: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let y_1x = f["y_amp_1x"].as_f64().unwrap();
    assert!(
        (y_1x - sim_1x).abs() <= 0.01 * sim_1x,
        "features {y_1x} vs simulate {sim_1x}"
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("analysis window"), "{err}");
    // A speed that disagrees with the file's is refused.
    let out = rubgen(&[
        "features",
        "--input",
        h.to_str().unwrap(),
        "--speed-hz",
        "31",
    ]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(d).ok();
}

/// A row of a dataset's waveforms table gives back the features table's
/// indicators of the same window: the same signals (stored as f32), rate,
/// speed and keyphasor pulses. Tolerance 1e-5 relative: the f32 storage
/// rounds each sample by at most 6e-8 relative.
#[test]
fn waveforms_row_gives_the_dataset_indicators() {
    use arrow_array::cast::AsArray;
    use arrow_array::types::{Float64Type, Int64Type};
    use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
    let d = tmp_dir("waveforms");
    let out_dir = d.join("w");
    let recipes =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/generate_small.toml");
    let out = rubgen(&[
        "generate",
        "small",
        "--recipes",
        recipes.to_str().unwrap(),
        "--scenarios",
        "3",
        "--waveforms",
        "--overwrite",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert_success(&out);
    let table = out_dir.join("features/train-00000-of-00001.parquet");
    let file = std::fs::File::open(&table).unwrap();
    let batch = ParquetRecordBatchReaderBuilder::try_new(file)
        .unwrap()
        .build()
        .unwrap()
        .next()
        .unwrap()
        .unwrap();
    assert!(batch.num_rows() >= 2);
    let col = |name: &str| {
        batch
            .column_by_name(name)
            .unwrap()
            .as_primitive::<Float64Type>()
            .clone()
    };
    let (a1x, b1x) = (col("disk_a_amp_1x_m"), col("disk_b_amp_1x_m"));
    let window = batch
        .column_by_name("window_idx")
        .unwrap()
        .as_primitive::<Int64Type>()
        .clone();
    let waves = out_dir.join("waveforms/train-00000-of-00001.parquet");
    for row in 0..batch.num_rows().min(3) {
        let out = rubgen(&[
            "features",
            "--input",
            waves.to_str().unwrap(),
            "--row",
            &row.to_string(),
            "--json",
        ]);
        assert_success(&out);
        let f: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        for (mine, theirs) in [("x_amp_1x", a1x.value(row)), ("y_amp_1x", b1x.value(row))] {
            let v = f[mine].as_f64().unwrap();
            assert!(
                (v - theirs).abs() <= 1e-5 * theirs.abs(),
                "row {row} (window {}): {mine} {v} vs table {theirs}",
                window.value(row)
            );
        }
    }
    let out = rubgen(&[
        "features",
        "--input",
        waves.to_str().unwrap(),
        "--row",
        "999",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--row 999"));
    std::fs::remove_dir_all(d).ok();
}
