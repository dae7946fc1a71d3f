//! `rubgen sweep` end to end on the rigid ring (cheap enough for every
//! `cargo test`): file layout, a failed speed recorded and not dropped, the
//! no-rub Poincaré radius against the harmonic solution, thread-count
//! independence, bad input → exit code 2 with nothing written, and (on the
//! flexible casing) the branches a continuation run-up and run-down follow.

use arrow_array::{Array, Float64Array, Int64Array, RecordBatch, StringArray};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use rubgen::model::rotor::Rotor;
use rubgen::solve::{Unbalance, unbalance_response};
use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rubgen-cli-sweep-{}-{name}", std::process::id()));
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

fn read(path: &Path) -> RecordBatch {
    let file = std::fs::File::open(path).unwrap();
    let reader = ParquetRecordBatchReaderBuilder::try_new(file)
        .unwrap()
        .build()
        .unwrap();
    let batches: Vec<RecordBatch> = reader.map(|b| b.unwrap()).collect();
    // The tables are small: one batch each.
    assert_eq!(batches.len(), 1, "one record batch expected");
    batches[0].clone()
}

fn f64s(b: &RecordBatch, name: &str) -> Vec<f64> {
    let c = b.column_by_name(name).unwrap_or_else(|| panic!("{name}"));
    let a = c.as_any().downcast_ref::<Float64Array>().unwrap();
    (0..a.len())
        .map(|i| if a.is_null(i) { f64::NAN } else { a.value(i) })
        .collect()
}

fn strs(b: &RecordBatch, name: &str) -> Vec<Option<String>> {
    let c = b.column_by_name(name).unwrap_or_else(|| panic!("{name}"));
    let a = c.as_any().downcast_ref::<StringArray>().unwrap();
    (0..a.len())
        .map(|i| (!a.is_null(i)).then(|| a.value(i).to_string()))
        .collect()
}

const SWEEP: [&str; 12] = [
    "sweep",
    "--model",
    "rigid-ring",
    "--friction",
    "0.1",
    "--start",
    "linear",
    "--from-hz",
    "30",
    "--to-hz",
    "100",
    "--step-hz",
];

/// 30, 65, 100 Hz on the paper's rigid ring (k = 1e7 N/m, r0 = 10 mm,
/// μ = 0.1), started on the linear steady state, with the default 0.25 kg·m: 30 and 100 Hz stay inside the
/// clearance (linear orbits 3.8 and 7.6 mm), 65 Hz (linear orbit above
/// 10 mm) jumps to the contact-stiffened branch and breaches.
#[test]
fn sweep_records_points_summary_and_failures() {
    let d = tmp_dir("layout");
    let out = d.join("sweep.parquet");
    let mut args: Vec<&str> = SWEEP.to_vec();
    args.extend([
        "35",
        "--threads",
        "2",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    let o = rubgen(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json["failed"], 1);

    let summary = read(&d.join("sweep.summary.parquet"));
    assert_eq!(f64s(&summary, "speed_hz"), vec![30.0, 65.0, 100.0]);
    let status = strs(&summary, "status");
    assert_eq!(
        status,
        vec![Some("ok".into()), Some("failed".into()), Some("ok".into())]
    );
    let failure = strs(&summary, "failure");
    assert!(failure[0].is_none() && failure[2].is_none());
    assert!(
        failure[1]
            .as_deref()
            .is_some_and(|f| f.contains("casing breach")),
        "{failure:?}"
    );
    assert_eq!(strs(&summary, "regime")[0].as_deref(), Some("no_rub"));
    assert!(
        f64s(&summary, "contact_fraction")[1].is_nan(),
        "failed speed has null truth"
    );

    let points = read(&out);
    let speed = f64s(&points, "speed_hz");
    assert_eq!(
        speed.len(),
        60,
        "30 revolutions for each of the two good speeds"
    );
    let rev = points
        .column_by_name("revolution")
        .unwrap()
        .as_any()
        .downcast_ref::<Int64Array>()
        .unwrap()
        .clone();
    let (x, y, r) = (
        f64s(&points, "disk_x_m"),
        f64s(&points, "disk_y_m"),
        f64s(&points, "radius_m"),
    );
    // The default machine, which the sweep runs on.
    let rotor = Rotor::default_machine();
    let u = Unbalance {
        node: 0,
        magnitude_kgm: 0.25,
        phase_rad: 0.0,
    };
    for i in 0..speed.len() {
        assert_eq!(rev.value(i), (i % 30) as i64);
        assert_eq!(speed[i], if i < 30 { 30.0 } else { 100.0 });
        assert_eq!(r[i], x[i].hypot(y[i]));
        // No rub, isotropic bearings, run started on the linear steady
        // state: a circular orbit of the harmonic amplitude. The points are
        // interpolated linearly between steps, which errs by at most
        // r(ωdt)²/8 ≈ 5e-4 r at 100 Hz, dt = 1e-4 s (they fall on steps
        // here, so the error is far smaller); 1e-3 bounds it.
        let exact = unbalance_response(&rotor, &u, 0, &[speed[i]]).unwrap()[0].x_amp_m;
        assert!(
            (r[i] - exact).abs() < 1e-3 * exact,
            "{} Hz rev {}: {} vs {exact}",
            speed[i],
            rev.value(i),
            r[i]
        );
    }
    check_spectra(&d.join("sweep.spectra.parquet"), &rotor, &u);
    let _ = std::fs::remove_dir_all(&d);
}

/// The spectra table of the same sweep: for each good speed the disk y
/// spectrum of the steady window from 0 Hz up to 6 × the top speed
/// (600 Hz), none for the failed speed. No rub, circular orbit: its largest
/// bin is the 1X of the harmonic solution. The window is 30 whole
/// revolutions, so 1X falls on a bin, where the amplitude-corrected Hann
/// spectrum reads the tone exactly; the tolerance covers the sample grid
/// (the window holds 30 revolutions to within one step, a frequency error
/// below 1/333 of a bin at 100 Hz, i.e. a scalloping loss below 1e-4;
/// measured 6e-6 at 30 Hz and 6e-5 at 100 Hz).
fn check_spectra(path: &Path, rotor: &Rotor, u: &Unbalance) {
    let spectra = read(path);
    let (speed, freq, amp) = (
        f64s(&spectra, "speed_hz"),
        f64s(&spectra, "freq_hz"),
        f64s(&spectra, "rotor_amp_m"),
    );
    assert_eq!(f64s(&spectra, "casing_amp_m").len(), speed.len());
    assert!(!speed.contains(&65.0), "the failed speed has no spectrum");
    for s in [30.0, 100.0] {
        let rows: Vec<usize> = (0..speed.len()).filter(|&i| speed[i] == s).collect();
        assert!(rows.len() > 100, "{s} Hz: {} bins", rows.len());
        let df = freq[rows[1]] - freq[rows[0]];
        let last = freq[*rows.last().unwrap()];
        assert!(
            last <= 600.0 && last > 600.0 - df,
            "{s} Hz: last bin {last}"
        );
        let k = *rows
            .iter()
            .max_by(|&&i, &&j| amp[i].total_cmp(&amp[j]))
            .unwrap();
        let exact = unbalance_response(rotor, u, 0, &[s]).unwrap()[0].x_amp_m;
        assert!(
            (freq[k] - s).abs() < 0.5 * df,
            "{s} Hz: peak at {}",
            freq[k]
        );
        assert!(
            (amp[k] - exact).abs() < 1e-3 * exact,
            "{s} Hz: {} vs {exact}",
            amp[k]
        );
    }
}

/// The data do not depend on the thread count: identical point and
/// spectra files (byte for byte) and identical summaries apart from the
/// wall times. The
/// flexible casing is included: its eigensolves are where faer's default
/// pool-wide parallelism changed the last bits with the thread count.
#[test]
fn sweep_does_not_depend_on_thread_count() {
    let rigid: Vec<&str> = [&SWEEP[..], &["10"]].concat();
    let flexible = [
        "sweep",
        "--from-hz",
        "60",
        "--to-hz",
        "70",
        "--step-hz",
        "10",
        "--friction",
        "0.02",
        "--duration-s",
        "0.3",
    ];
    for (name, base) in [("rigid", rigid), ("flexible", flexible.to_vec())] {
        same_for_one_and_two_threads(name, &base);
    }
}

fn same_for_one_and_two_threads(name: &str, base: &[&str]) {
    let d = tmp_dir(&format!("threads-{name}"));
    let mut summaries = Vec::new();
    let mut bytes = Vec::new();
    let mut spectra = Vec::new();
    for threads in ["1", "2"] {
        let out = d.join(format!("t{threads}.parquet"));
        let mut args: Vec<&str> = base.to_vec();
        args.extend(["--threads", threads, "--out", out.to_str().unwrap()]);
        let o = rubgen(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        bytes.push(std::fs::read(&out).unwrap());
        spectra.push(std::fs::read(d.join(format!("t{threads}.spectra.parquet"))).unwrap());
        let s = read(&d.join(format!("t{threads}.summary.parquet")));
        let keep: Vec<usize> = (0..s.num_columns())
            .filter(|&i| s.schema().field(i).name() != "wall_s")
            .collect();
        summaries.push(s.project(&keep).unwrap());
    }
    assert!(
        bytes[0] == bytes[1],
        "{name}: points differ between 1 and 2 threads"
    );
    assert_eq!(summaries[0], summaries[1], "{name}");
    assert!(
        spectra[0] == spectra[1],
        "{name}: spectra differ between 1 and 2 threads"
    );
    let _ = std::fs::remove_dir_all(&d);
}

fn assert_bad_input(d: &Path, extra: &[&str], out: &Path) {
    let mut args = vec!["sweep", "--model", "rigid-ring"];
    args.extend_from_slice(extra);
    args.extend(["--out", out.to_str().unwrap()]);
    let o = rubgen(&args);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{extra:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!o.stderr.is_empty());
    let left: Vec<_> = std::fs::read_dir(d)
        .map(|r| r.flatten().collect())
        .unwrap_or_default();
    assert!(left.is_empty(), "{extra:?} left {left:?}");
}

#[test]
fn sweep_bad_input_exits_2_and_writes_nothing() {
    let d = tmp_dir("bad");
    let out = d.join("s.parquet");
    for extra in [
        &["--from-hz", "100", "--to-hz", "40", "--step-hz", "5"][..],
        &["--from-hz", "40", "--to-hz", "100", "--step-hz", "0"],
        &["--from-hz", "40", "--to-hz", "100", "--step-hz", "-5"],
        &["--from-hz", "-10", "--to-hz", "100", "--step-hz", "5"],
        &["--from-hz", "40", "--to-hz", "nan", "--step-hz", "5"],
        &["--from-hz", "1", "--to-hz", "5000", "--step-hz", "0.01"],
        &[
            "--from-hz",
            "40",
            "--to-hz",
            "50",
            "--step-hz",
            "5",
            "--friction",
            "-1",
        ],
        &[
            "--from-hz",
            "40",
            "--to-hz",
            "50",
            "--step-hz",
            "5",
            "--eccentricity-m",
            "0.02",
        ],
    ] {
        assert_bad_input(&d, extra, &out);
    }
    let missing = d.join("no-such-dir").join("s.parquet");
    assert_bad_input(
        &d,
        &["--from-hz", "40", "--to-hz", "50", "--step-hz", "5"],
        &missing,
    );
    let _ = std::fs::remove_dir_all(&d);
}

/// `--continuation`: a run-up and a run-down over 70–90 Hz on the default
/// flexible casing follow different branches, and the summary says which
/// speeds continued.
///
/// At 80 and 90 Hz the contact-free orbit (the harmonic solution: 9.26 and
/// 8.25 mm) fits inside the 10 mm clearance, so a contact-free steady state
/// exists; at 70 Hz it does not (the linear orbit exceeds the clearance).
/// The run-down starts at 90 Hz afresh (the default auto start, on the
/// contact-free orbit), and continuing from there 80 Hz must stay on that
/// orbit: its radius is the harmonic amplitude (to 1e-3, the tolerance of
/// the no-rub check above) and nothing touches; at 70 Hz the branch ends
/// and the run-down rubs. The run-up arrives at 80 and 90 Hz from the
/// rubbing 70 Hz state and stays in contact all the time (measured: the
/// rub-dominated branch, 13.4 and 14.3 mm), where a sweep that starts every
/// speed afresh finds the contact-free orbit: the rub hysteresis
/// (docs/calibration.md).
#[test]
fn continuation_sweeps_follow_one_branch_up_and_down() {
    let d = tmp_dir("continuation");
    let run = |direction: &str| -> serde_json::Value {
        let out = d.join(format!("{direction}.parquet"));
        let o = rubgen(&[
            "sweep",
            "--from-hz",
            "70",
            "--to-hz",
            "90",
            "--step-hz",
            "10",
            "--continuation",
            direction,
            "--friction",
            "0.02",
            "--rotor-beta-s",
            "0",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let summary = read(&d.join(format!("{direction}.summary.parquet")));
        let continued = summary
            .column_by_name("continued")
            .unwrap()
            .as_any()
            .downcast_ref::<arrow_array::BooleanArray>()
            .unwrap()
            .clone();
        let first = if direction == "up" { 0 } else { 2 };
        for i in 0..3 {
            assert_eq!(continued.value(i), i != first, "{direction}: row {i}");
        }
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let (up, down) = (run("up"), run("down"));
    assert_eq!(up["sweep"]["continuation"], "up");
    let field = |v: &serde_json::Value, i: usize, name: &str| -> f64 {
        assert_eq!(v["speeds"][i]["status"], "ok", "{}", v["speeds"][i]);
        v["speeds"][i]["summary"][name].as_f64().unwrap()
    };
    // The paper's rotor (bearing damping only) with μ = 0.02: the state this
    // hysteresis was measured on (on the default machine with μ = 0.1 the
    // run-up past 76 Hz runs away, docs/calibration.md, study 10).
    let rotor = Rotor::paper_default();
    let u = Unbalance {
        node: 0,
        magnitude_kgm: 0.25,
        phase_rad: 0.0,
    };
    let linear = |hz: f64| unbalance_response(&rotor, &u, 0, &[hz]).unwrap()[0].x_amp_m;
    for (i, hz) in [(1, 80.0), (2, 90.0)] {
        assert!(linear(hz) < 0.010, "{hz} Hz: a contact-free orbit exists");
        assert_eq!(field(&up, i, "contact_fraction"), 1.0, "run-up at {hz} Hz");
        assert!(field(&up, i, "mean_whirl_radius_m") > 0.010);
        assert_eq!(
            field(&down, i, "contact_fraction"),
            0.0,
            "run-down at {hz} Hz"
        );
        let r = field(&down, i, "mean_whirl_radius_m");
        assert!(
            (r - linear(hz)).abs() < 1e-3 * linear(hz),
            "run-down at {hz} Hz: {r} m against the harmonic {} m",
            linear(hz)
        );
    }
    assert!(linear(70.0) > 0.010);
    assert!(
        field(&down, 0, "contact_fraction") > 0.9,
        "run-down rubs at 70 Hz"
    );
    let _ = std::fs::remove_dir_all(&d);
}
