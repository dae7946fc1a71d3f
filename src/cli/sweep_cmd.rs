//! `rubgen sweep`: the bifurcation data of the paper's figure 8 — for each
//! speed of a range, the once-per-revolution (Poincaré) disk positions over
//! the last revolutions of the steady-state window, plus the run's ground
//! truth and its largest rotor and casing peaks.
//!
//! Output files (both written atomically, published together at the end):
//!
//! * `--out FILE.parquet` — the bifurcation points, one row per
//!   (speed, revolution): `speed_hz`, `revolution` (0 = oldest of the last
//!   [`POINTS_PER_SPEED`]), `disk_x_m`, `disk_y_m`, `radius_m` (distance from
//!   the bearing axis). A failed speed has no rows here.
//! * `FILE.spectra.parquet` (beside it) — the steady-state amplitude
//!   spectra of the disk and casing-probe y signals, one row per (speed,
//!   bin) up to [`SPECTRA_MAX_ORDER`] × the highest speed: `speed_hz`,
//!   `freq_hz`, `rotor_amp_m`, `casing_amp_m` (the Hann spectrum the peaks
//!   are read from; the data of `rubgen plot waterfall`). A failed speed has
//!   no rows here.
//! * `FILE.summary.parquet` (beside it) — one row per speed, in speed
//!   order, failed speeds included: `speed_hz`, `status` (`ok` / `failed`),
//!   `failure` (the reason, null when ok), the ground truth (`regime`,
//!   `regime_code`, `contact_fraction`, `impacts_per_rev`,
//!   `rub_to_unbalance_force_ratio`, `peak_rub_to_unbalance_force_ratio`,
//!   `whirl_direction`, `forward_whirl_share`, `periodicity`,
//!   `max_whirl_radius_m`, `mean_whirl_radius_m`, `max_penetration_m`,
//!   `steady_state_reached`), and the largest [`PEAK_COLUMNS`] peaks of the
//!   disk and casing-probe y signals (`rotor_peak_1_hz`, `rotor_peak_1_m`,
//!   …, `casing_peak_1_hz`, …; null when absent), `continued` (the run
//!   started from the end of the speed before, see below) and `wall_s`.
//!
//! All three footers carry `rubgen.sweep` (the sweep's parameters as JSON).
//!
//! Speeds run in parallel (rayon) and are collected in speed order, so the
//! data do not depend on the thread count (only `wall_s` does). A speed that
//! fails (casing breach, divergence, even a solver panic) is recorded with
//! its reason and the sweep goes on.
//!
//! With `--continuation up` (or `down`) the speeds run one after another,
//! rising from `--from-hz` (or falling from `--to-hz`), each continuing from
//! the state in which the one before ended ([`simulate_from`]): a stepped
//! run-up or run-down that follows one solution branch, where every speed
//! of a parallel sweep starts afresh. A run-up and a run-down together show
//! the hysteresis of the rub response. After a failed speed the next one
//! starts afresh; the summary's `continued` column says which did not.

use super::BadInput;
use super::scenario_args::{ScenarioArgs, check_out_dir};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use rubgen::io::{Column, SPECTRA_PART, SUMMARY_PART, sweep_companion, write_table_uncommitted};
use rubgen::pipeline::panic_guard::catch_panic;
use rubgen::pipeline::{RunSummary, SpectralPeak, spectrum_up_to};
use rubgen::solve::rub::periodicity::poincare_points;
use rubgen::solve::rub::{RubScenario, RunEnd, simulate, simulate_from};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Once-per-revolution points kept per speed (the paper's figure 8 shows
/// the last 30 revolutions).
pub const POINTS_PER_SPEED: usize = 30;
/// Most speeds in one sweep.
pub const MAX_SPEEDS: usize = 10_000;
/// Peaks per signal in the summary table.
pub const PEAK_COLUMNS: usize = 3;
/// The spectra table covers 0 Hz to this many times the highest speed
/// (casing responses carry 2X-4X and combination tones).
pub const SPECTRA_MAX_ORDER: f64 = 6.0;

/// Arguments of `rubgen sweep`.
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// First speed, Hz.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    from_hz: f64,
    /// Last speed, Hz (included when on the grid).
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    to_hz: f64,
    /// Speed step, Hz.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    step_hz: f64,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0, value_name = "N")]
    threads: usize,
    /// Bifurcation points to this Parquet file (the per-speed summary goes
    /// to FILE.summary.parquet beside it).
    #[arg(long, value_name = "FILE.parquet")]
    out: PathBuf,
    /// Run the speeds one after another, each from the end state of the one
    /// before: `up` rises from --from-hz (a run-up), `down` falls from
    /// --to-hz (a run-down). Default: every speed starts afresh, in
    /// parallel.
    #[arg(long, value_enum, value_name = "DIRECTION")]
    continuation: Option<Direction>,
    /// Print the per-speed results as one JSON object.
    #[arg(long)]
    json: bool,
}

/// The direction of a continuation sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Direction {
    /// Rising speed.
    Up,
    /// Falling speed.
    Down,
}

impl Direction {
    fn as_str(self) -> &'static str {
        match self {
            Direction::Up => "up",
            Direction::Down => "down",
        }
    }
}

/// The steady-state spectra of one speed: bin frequencies, disk and
/// casing y amplitudes.
struct Spectra {
    freq_hz: Vec<f64>,
    rotor_m: Vec<f64>,
    casing_m: Vec<f64>,
}

/// The result of one speed: summary, Poincaré points, spectra.
struct SpeedResult {
    speed_hz: f64,
    outcome: Result<(RunSummary, Vec<[f64; 2]>, Spectra), String>,
    /// Started from the end of the speed before (a continuation sweep).
    continued: bool,
    wall_s: f64,
}

/// The speeds of the range, from + i·step, refused when malformed.
fn speeds(from_hz: f64, to_hz: f64, step_hz: f64) -> anyhow::Result<Vec<f64>> {
    let finite = from_hz.is_finite() && to_hz.is_finite() && step_hz.is_finite();
    if !finite || from_hz <= 0.0 {
        return Err(BadInput(format!(
            "--from-hz {from_hz}, --to-hz {to_hz}, --step-hz {step_hz}: expected finite values and --from-hz > 0"
        ))
        .into());
    }
    if to_hz < from_hz {
        return Err(BadInput(format!(
            "--to-hz {to_hz} is below --from-hz {from_hz}: the range is reversed"
        ))
        .into());
    }
    if step_hz <= 0.0 {
        return Err(BadInput(format!("--step-hz {step_hz}: expected a value > 0")).into());
    }
    let n = ((to_hz - from_hz) / step_hz * (1.0 + 1e-12)).floor() + 1.0;
    if n > MAX_SPEEDS as f64 {
        return Err(BadInput(format!(
            "the range gives {n} speeds: at most {MAX_SPEEDS} are allowed (widen --step-hz)"
        ))
        .into());
    }
    Ok((0..n as usize)
        .map(|i| from_hz + i as f64 * step_hz)
        .collect())
}

/// `FILE.summary.parquet` beside `FILE.parquet`.
pub fn summary_path(out: &Path) -> PathBuf {
    sweep_companion(out, SUMMARY_PART)
}

/// Run one speed, afresh or continuing from `from`; spectra are kept up
/// to `spectra_max_hz`. Returns the result and, when the run succeeded, its
/// end state.
fn run_speed(
    sc: &RubScenario,
    spectra_max_hz: f64,
    from: Option<&RunEnd>,
) -> (SpeedResult, Option<RunEnd>) {
    let start = Instant::now();
    // A panic in one scenario is recorded as that speed's failure rather
    // than aborting the sweep (the default hook still prints it).
    let result = catch_panic("solver", || match from {
        None => simulate(sc),
        Some(end) => simulate_from(sc, end),
    })
    .and_then(|r| r.map_err(|e| e.to_string()));
    let end = result.as_ref().ok().map(|run| run.end.clone());
    let outcome = result.map(|run| {
        let summary = RunSummary::of(&run, sc.integration.dt_s);
        let p = poincare_points(&run.history, run.window_start, sc.speed_hz);
        let keep = p.len().saturating_sub(POINTS_PER_SPEED);
        let (h, w, fs) = (&run.history, run.window_start, 1.0 / sc.integration.dt_s);
        let (freq_hz, rotor_m) = spectrum_up_to(&h.disk_y_m[w..], fs, spectra_max_hz);
        let (_, casing_m) = spectrum_up_to(&h.casing_y_m[w..], fs, spectra_max_hz);
        let spectra = Spectra {
            freq_hz,
            rotor_m,
            casing_m,
        };
        (summary, p[keep..].to_vec(), spectra)
    });
    let result = SpeedResult {
        speed_hz: sc.speed_hz,
        outcome,
        continued: from.is_some(),
        wall_s: start.elapsed().as_secs_f64(),
    };
    (result, end)
}

/// The speeds one after another in `direction`, each from the end of the
/// one before (afresh after a failure); the results in speed order.
fn run_continuation(
    scenarios: &[RubScenario],
    direction: Direction,
    spectra_max_hz: f64,
    pb: &ProgressBar,
) -> Vec<SpeedResult> {
    let order: Vec<&RubScenario> = match direction {
        Direction::Up => scenarios.iter().collect(),
        Direction::Down => scenarios.iter().rev().collect(),
    };
    let mut end: Option<RunEnd> = None;
    let mut results = Vec::with_capacity(scenarios.len());
    for sc in order {
        let (r, e) = run_speed(sc, spectra_max_hz, end.as_ref());
        end = e;
        results.push(r);
        pb.inc(1);
    }
    if direction == Direction::Down {
        results.reverse();
    }
    results
}

fn progress_bar(n: usize) -> ProgressBar {
    // Hidden automatically when stderr is not a terminal.
    let pb = ProgressBar::new(n as u64);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} speeds  {elapsed} (eta {eta})")
    {
        pb.set_style(style);
    }
    pb
}

/// Run `rubgen sweep`.
pub fn run(args: &SweepArgs) -> anyhow::Result<()> {
    let grid = speeds(args.from_hz, args.to_hz, args.step_hz)?;
    let scenarios: Vec<RubScenario> = grid
        .iter()
        .map(|&s| args.scenario.scenario(s))
        .collect::<anyhow::Result<_>>()?;
    let summary_out = summary_path(&args.out);
    let spectra_out = sweep_companion(&args.out, SPECTRA_PART);
    check_out_dir(&args.out)?;
    check_out_dir(&summary_out)?;
    check_out_dir(&spectra_out)?;
    let spectra_max_hz = SPECTRA_MAX_ORDER * grid.iter().copied().fold(0.0, f64::max);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()?;
    let pb = progress_bar(scenarios.len());
    let start = Instant::now();
    let results: Vec<SpeedResult> = match args.continuation {
        Some(direction) => run_continuation(&scenarios, direction, spectra_max_hz, &pb),
        None => pool.install(|| {
            scenarios
                .par_iter()
                .map(|sc| {
                    let (r, _) = run_speed(sc, spectra_max_hz, None);
                    pb.inc(1);
                    r
                })
                .collect()
        }),
    };
    pb.finish_and_clear();
    let wall_s = start.elapsed().as_secs_f64();
    let sweep_json = serde_json::json!({
        "from_hz": args.from_hz,
        "to_hz": args.to_hz,
        "step_hz": args.step_hz,
        "speeds": grid.len(),
        "continuation": args.continuation.map(Direction::as_str),
        "scenario": args.scenario.parameters_json(&scenarios[0]),
    });
    let meta = vec![("rubgen.sweep".to_string(), sweep_json.to_string())];
    let points = write_table_uncommitted(&args.out, point_columns(&results), &meta)?;
    let summary = write_table_uncommitted(&summary_out, summary_columns(&results), &meta)?;
    let spectra = write_table_uncommitted(&spectra_out, spectra_columns(&results), &meta)?;
    points.commit()?;
    summary.commit()?;
    spectra.commit()?;
    let failed = results.iter().filter(|r| r.outcome.is_err()).count();
    if args.json {
        print_json(&results, &sweep_json, args, &summary_out, wall_s, failed)?;
    } else {
        print_table(&results, args, &summary_out, wall_s, failed);
    }
    Ok(())
}

fn point_columns(results: &[SpeedResult]) -> Vec<(&'static str, Column)> {
    let (mut speed, mut rev, mut x, mut y, mut r) = (vec![], vec![], vec![], vec![], vec![]);
    for res in results {
        if let Ok((_, pts, _)) = &res.outcome {
            for (k, p) in pts.iter().enumerate() {
                speed.push(res.speed_hz);
                rev.push(k as i64);
                x.push(p[0]);
                y.push(p[1]);
                r.push(p[0].hypot(p[1]));
            }
        }
    }
    vec![
        ("speed_hz", Column::F64(speed)),
        ("revolution", Column::I64(rev)),
        ("disk_x_m", Column::F64(x)),
        ("disk_y_m", Column::F64(y)),
        ("radius_m", Column::F64(r)),
    ]
}

fn spectra_columns(results: &[SpeedResult]) -> Vec<(&'static str, Column)> {
    let (mut speed, mut freq, mut rotor, mut casing) = (vec![], vec![], vec![], vec![]);
    for res in results {
        if let Ok((_, _, sp)) = &res.outcome {
            speed.extend(std::iter::repeat_n(res.speed_hz, sp.freq_hz.len()));
            freq.extend_from_slice(&sp.freq_hz);
            rotor.extend_from_slice(&sp.rotor_m);
            casing.extend_from_slice(&sp.casing_m);
        }
    }
    vec![
        ("speed_hz", Column::F64(speed)),
        ("freq_hz", Column::F64(freq)),
        ("rotor_amp_m", Column::F64(rotor)),
        ("casing_amp_m", Column::F64(casing)),
    ]
}

const PEAK_NAMES: [[&str; 2]; 6] = [
    ["rotor_peak_1_hz", "rotor_peak_1_m"],
    ["rotor_peak_2_hz", "rotor_peak_2_m"],
    ["rotor_peak_3_hz", "rotor_peak_3_m"],
    ["casing_peak_1_hz", "casing_peak_1_m"],
    ["casing_peak_2_hz", "casing_peak_2_m"],
    ["casing_peak_3_hz", "casing_peak_3_m"],
];

/// The run summary of a speed that succeeded.
fn ok(r: &SpeedResult) -> Option<&RunSummary> {
    r.outcome.as_ref().ok().map(|(s, _, _)| s)
}

fn summary_columns(results: &[SpeedResult]) -> Vec<(&'static str, Column)> {
    let f = |g: &dyn Fn(&RunSummary) -> f64| {
        Column::OptF64(results.iter().map(|r| ok(r).map(g)).collect())
    };
    let s = |g: &dyn Fn(&RunSummary) -> String| {
        Column::OptStr(results.iter().map(|r| ok(r).map(g)).collect())
    };
    let mut cols = vec![
        (
            "speed_hz",
            Column::F64(results.iter().map(|r| r.speed_hz).collect()),
        ),
        (
            "status",
            Column::Str(
                results
                    .iter()
                    .map(|r| if r.outcome.is_ok() { "ok" } else { "failed" }.to_string())
                    .collect(),
            ),
        ),
        (
            "failure",
            Column::OptStr(
                results
                    .iter()
                    .map(|r| r.outcome.as_ref().err().cloned())
                    .collect(),
            ),
        ),
        ("regime", s(&|x| x.truth.regime.as_str().to_string())),
        (
            "regime_code",
            Column::OptI64(
                results
                    .iter()
                    .map(|r| ok(r).map(|x| x.regime_code))
                    .collect(),
            ),
        ),
        ("contact_fraction", f(&|x| x.truth.contact_fraction)),
        ("impacts_per_rev", f(&|x| x.truth.impacts_per_rev)),
        (
            "rub_to_unbalance_force_ratio",
            f(&|x| x.truth.rub_to_unbalance_force_ratio),
        ),
        (
            "peak_rub_to_unbalance_force_ratio",
            f(&|x| x.truth.peak_rub_to_unbalance_force_ratio),
        ),
        ("whirl_direction", s(&|x| whirl_label(x))),
        ("forward_whirl_share", f(&|x| x.truth.forward_whirl_share)),
        ("periodicity", s(&|x| x.periodicity_label.clone())),
        ("max_whirl_radius_m", f(&|x| x.truth.max_whirl_radius_m)),
        ("mean_whirl_radius_m", f(&|x| x.truth.mean_whirl_radius_m)),
        ("max_penetration_m", f(&|x| x.truth.max_penetration_m)),
        (
            "steady_state_reached",
            Column::OptBool(
                results
                    .iter()
                    .map(|r| ok(r).map(|x| x.steady_state_reached))
                    .collect(),
            ),
        ),
    ];
    for (j, names) in PEAK_NAMES.iter().enumerate() {
        let pick = |x: &RunSummary| -> Option<SpectralPeak> {
            let list = if j < PEAK_COLUMNS {
                &x.rotor_peaks
            } else {
                &x.casing_peaks
            };
            list.get(j % PEAK_COLUMNS).copied()
        };
        let peak = |r: &SpeedResult| ok(r).and_then(pick);
        cols.push((
            names[0],
            Column::OptF64(results.iter().map(|r| peak(r).map(|p| p.freq_hz)).collect()),
        ));
        cols.push((
            names[1],
            Column::OptF64(results.iter().map(|r| peak(r).map(|p| p.amp_m)).collect()),
        ));
    }
    cols.push((
        "continued",
        Column::OptBool(results.iter().map(|r| Some(r.continued)).collect()),
    ));
    cols.push((
        "wall_s",
        Column::F64(results.iter().map(|r| r.wall_s).collect()),
    ));
    cols
}

fn whirl_label(s: &RunSummary) -> String {
    serde_json::to_value(s.truth.whirl_direction)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

fn radius_range(pts: &[[f64; 2]]) -> (f64, f64) {
    pts.iter()
        .map(|p| p[0].hypot(p[1]))
        .fold((f64::INFINITY, 0.0), |(lo, hi), r| (lo.min(r), hi.max(r)))
}

fn print_json(
    results: &[SpeedResult],
    sweep: &serde_json::Value,
    args: &SweepArgs,
    summary_out: &Path,
    wall_s: f64,
    failed: usize,
) -> anyhow::Result<()> {
    let speeds: Vec<serde_json::Value> = results
        .iter()
        .map(|r| match &r.outcome {
            Ok((s, pts, _)) => {
                let (lo, hi) = radius_range(pts);
                serde_json::json!({
                    "speed_hz": r.speed_hz, "status": "ok", "summary": s,
                    "poincare_points": pts.len(),
                    "poincare_radius_min_m": lo, "poincare_radius_max_m": hi,
                    "continued": r.continued, "wall_s": r.wall_s,
                })
            }
            Err(e) => serde_json::json!({
                "speed_hz": r.speed_hz, "status": "failed", "failure": e,
                "continued": r.continued, "wall_s": r.wall_s,
            }),
        })
        .collect();
    let v = serde_json::json!({
        "sweep": sweep,
        "points_file": args.out.display().to_string(),
        "summary_file": summary_out.display().to_string(),
        "spectra_file": sweep_companion(&args.out, SPECTRA_PART).display().to_string(),
        "failed": failed,
        "wall_s": wall_s,
        "speeds": speeds,
    });
    println!("{}", serde_json::to_string_pretty(&v)?);
    Ok(())
}

fn print_table(
    results: &[SpeedResult],
    args: &SweepArgs,
    summary_out: &Path,
    wall_s: f64,
    failed: usize,
) {
    println!(
        "sweep {}-{} Hz step {} Hz ({} stator): {} speeds, {failed} failed, {wall_s:.1} s wall",
        args.from_hz,
        args.to_hz,
        args.step_hz,
        args.scenario.model.label(),
        results.len()
    );
    println!(
        "  speed Hz  regime            contact  whirl     periodicity     Poincaré r mm     top rotor peak"
    );
    for r in results {
        match &r.outcome {
            Ok((s, pts, _)) => {
                let (lo, hi) = radius_range(pts);
                let peak = s.rotor_peaks.first().map_or("none".to_string(), |p| {
                    format!("{:.1} Hz {:.3} mm", p.freq_hz, 1e3 * p.amp_m)
                });
                println!(
                    "  {:8.2}  {:16}  {:7.3}  {:8}  {:14}  {:7.3}-{:<7.3}  {peak}",
                    r.speed_hz,
                    s.truth.regime.as_str(),
                    s.truth.contact_fraction,
                    whirl_label(s),
                    s.periodicity_label,
                    1e3 * lo,
                    1e3 * hi
                );
            }
            Err(e) => println!("  {:8.2}  failed: {e}", r.speed_hz),
        }
    }
    println!(
        "  points: {}   summary: {}   spectra: {}",
        args.out.display(),
        summary_out.display(),
        sweep_companion(&args.out, SPECTRA_PART).display()
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_includes_the_end_and_refuses_bad_ranges() {
        let g = speeds(40.0, 110.0, 5.0).unwrap();
        assert_eq!(g.len(), 15);
        assert_eq!(g[14], 110.0);
        assert_eq!(speeds(0.1, 0.3, 0.1).unwrap().len(), 3);
        assert!(speeds(110.0, 40.0, 5.0).is_err());
        assert!(speeds(40.0, 110.0, 0.0).is_err());
        assert!(speeds(40.0, 110.0, -1.0).is_err());
        assert!(speeds(40.0, f64::NAN, 1.0).is_err());
        assert!(speeds(1.0, 1e4, 0.1).is_err());
    }

    #[test]
    fn summary_file_sits_beside_the_points_file() {
        assert_eq!(
            summary_path(Path::new("out/sweep.parquet")),
            PathBuf::from("out/sweep.summary.parquet")
        );
    }
}
