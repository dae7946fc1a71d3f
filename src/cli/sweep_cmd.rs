//! `rubgen sweep`: parses the range and the scenario flags, runs the
//! sweep of the library ([`rubgen::pipeline::sweep`]) under a progress bar,
//! writes its files ([`rubgen::pipeline::sweep::files`]) and prints the per-speed
//! results as a table or JSON.

use super::BadInput;
use super::scenario_args::{ScenarioArgs, check_out_dir};
use indicatif::{ProgressBar, ProgressStyle};
use rubgen::pipeline::labels::whirl_label;
use rubgen::pipeline::sweep::SweepFiles;
use rubgen::pipeline::sweep::{
    Continuation, SpeedData, SpeedResult, SweepError, SweepRun, SweepSpec, run_sweep,
};
use rubgen::solve::rub::RubScenario;
use std::path::PathBuf;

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

impl From<Direction> for Continuation {
    fn from(d: Direction) -> Self {
        match d {
            Direction::Up => Continuation::Up,
            Direction::Down => Continuation::Down,
        }
    }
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

/// A library error as an anyhow error; a malformed range is bad input.
fn sweep_error(e: SweepError) -> anyhow::Error {
    if e.is_invalid_input() {
        BadInput(e.to_string()).into()
    } else {
        anyhow::Error::new(e)
    }
}

/// Run `rubgen sweep`.
pub fn run(args: &SweepArgs) -> anyhow::Result<()> {
    let spec = SweepSpec {
        from_hz: args.from_hz,
        to_hz: args.to_hz,
        step_hz: args.step_hz,
        continuation: args.continuation.map(Continuation::from),
    };
    let grid = spec.speeds_hz().map_err(sweep_error)?;
    let scenarios: Vec<RubScenario> = grid
        .iter()
        .map(|&s| args.scenario.scenario(s))
        .collect::<anyhow::Result<_>>()?;
    let files = SweepFiles::beside(&args.out);
    check_out_dir(&files.points)?;
    check_out_dir(&files.summary)?;
    check_out_dir(&files.spectra)?;
    let pb = progress_bar(scenarios.len());
    let sweep = run_sweep(&scenarios, spec.continuation, args.threads, &|n| pb.inc(n))
        .map_err(sweep_error)?;
    pb.finish_and_clear();
    let sweep_json = spec.parameters_json(grid.len(), args.scenario.parameters_json(&scenarios[0]));
    files.write(&sweep.speeds, &sweep_json.to_string())?;
    if args.json {
        print_json(&sweep, &sweep_json, &files)?;
    } else {
        print_table(&sweep, args, &files);
    }
    Ok(())
}

/// One speed as an entry of the JSON report.
fn speed_json(r: &SpeedResult) -> serde_json::Value {
    match &r.outcome {
        Ok(d) => {
            let (lo, hi) = d.poincare_radius_range_m();
            serde_json::json!({
                "speed_hz": r.speed_hz, "status": "ok", "summary": d.summary,
                "poincare_points": d.poincare_m.len(),
                "poincare_radius_min_m": lo, "poincare_radius_max_m": hi,
                "continued": r.continued, "wall_s": r.wall_s,
            })
        }
        Err(e) => serde_json::json!({
            "speed_hz": r.speed_hz, "status": "failed", "failure": e,
            "continued": r.continued, "wall_s": r.wall_s,
        }),
    }
}

fn print_json(
    sweep: &SweepRun,
    parameters: &serde_json::Value,
    files: &SweepFiles,
) -> anyhow::Result<()> {
    let v = serde_json::json!({
        "sweep": parameters,
        "points_file": files.points.display().to_string(),
        "summary_file": files.summary.display().to_string(),
        "spectra_file": files.spectra.display().to_string(),
        "failed": sweep.failed(),
        "wall_s": sweep.wall_s,
        "speeds": sweep.speeds.iter().map(speed_json).collect::<Vec<_>>(),
    });
    println!("{}", serde_json::to_string_pretty(&v)?);
    Ok(())
}

fn print_table(sweep: &SweepRun, args: &SweepArgs, files: &SweepFiles) {
    println!(
        "sweep {}-{} Hz step {} Hz ({}): {} speeds, {} failed, {:.1} s wall",
        args.from_hz,
        args.to_hz,
        args.step_hz,
        args.scenario.model.description(),
        sweep.speeds.len(),
        sweep.failed(),
        sweep.wall_s
    );
    println!(
        "  speed Hz  regime            contact  whirl     periodicity     Poincaré r mm     top rotor peak"
    );
    for r in &sweep.speeds {
        match &r.outcome {
            Ok(d) => print_speed_row(r.speed_hz, d),
            Err(e) => println!("  {:8.2}  failed: {e}", r.speed_hz),
        }
    }
    println!(
        "  points: {}   summary: {}   spectra: {}",
        files.points.display(),
        files.summary.display(),
        files.spectra.display()
    );
}

fn print_speed_row(speed_hz: f64, d: &SpeedData) {
    let s = &d.summary;
    let (lo, hi) = d.poincare_radius_range_m();
    let peak = s.rotor_peaks.first().map_or("none".to_string(), |p| {
        format!("{:.1} Hz {:.3} mm", p.freq_hz, 1e3 * p.amp_m)
    });
    println!(
        "  {:8.2}  {:16}  {:7.3}  {:8}  {:14}  {:7.3}-{:<7.3}  {peak}",
        speed_hz,
        s.truth.regime.as_str(),
        s.truth.contact_fraction,
        whirl_label(&s.truth),
        s.periodicity_label,
        1e3 * lo,
        1e3 * hi
    );
}
