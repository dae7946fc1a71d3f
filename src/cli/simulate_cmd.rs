//! `rubgen simulate`: one rub scenario to steady state; time histories to
//! Parquet and a summary (ground truth, spectral peaks) to stdout.

use super::scenario_args::{ScenarioArgs, check_out_dir, rub_error};
use rubgen::io::write_history;
use rubgen::pipeline::RunSummary;
use rubgen::solve::rub::{GroundTruth, simulate};
use std::path::PathBuf;

/// Arguments of `rubgen simulate`.
#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// Constant spin speed, Hz.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    speed_hz: f64,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Write the time histories (one row per step) to this Parquet file.
    #[arg(long, value_name = "FILE.parquet")]
    out: Option<PathBuf>,
    /// Print the summary as one JSON object.
    #[arg(long)]
    json: bool,
}

/// Run `rubgen simulate`.
pub fn run(args: &SimulateArgs) -> anyhow::Result<()> {
    let sc = args.scenario.scenario(args.speed_hz)?;
    if let Some(out) = &args.out {
        check_out_dir(out)?;
    }
    let run = simulate(&sc).map_err(rub_error)?;
    let summary = RunSummary::of(&run, sc.integration.dt_s);
    let parameters = args.scenario.parameters_json(&sc);
    if let Some(out) = &args.out {
        let meta = vec![
            ("rubgen.parameters".to_string(), parameters.to_string()),
            (
                "rubgen.summary".to_string(),
                serde_json::to_string(&summary)?,
            ),
            (
                "rubgen.sample_rate_hz".to_string(),
                summary.sample_rate_hz.to_string(),
            ),
        ];
        write_history(out, &run.history, &meta)?;
    }
    if args.json {
        let mut v = serde_json::to_value(&summary)?;
        v["parameters"] = parameters;
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print_summary(&summary, args);
    }
    Ok(())
}

/// "81.20 Hz backward, 9.000 mm (1X 4.800 mm)", or "none (1X …)".
fn async_line(t: &GroundTruth) -> String {
    let a = &t.async_component;
    let sync = format!("1X {:.3} mm", 1e3 * a.sync_amp_m);
    match a.freq_hz {
        Some(f) => format!(
            "{f:.2} Hz {}, {:.3} mm ({sync})",
            a.direction_label(),
            1e3 * a.amp_m
        ),
        None => format!("none ({sync})"),
    }
}

fn print_summary(s: &RunSummary, args: &SimulateArgs) {
    let t = &s.truth;
    println!(
        "rub simulation at {} Hz ({})",
        args.speed_hz,
        args.scenario.model.description()
    );
    println!("  regime                 {}", t.regime.as_str());
    println!(
        "  rub class, severity    {}, {}",
        t.rub_class.as_str(),
        t.rub_severity.as_str()
    );
    println!("  contact fraction       {:.3}", t.contact_fraction);
    println!("  impacts per rev        {:.3}", t.impacts_per_rev);
    println!(
        "  rub / unbalance force  {:.3} (peak {:.3})",
        t.rub_to_unbalance_force_ratio, t.peak_rub_to_unbalance_force_ratio
    );
    println!(
        "  whirl (net orbit)      {} ({:.0} % forward)",
        t.whirl_direction.as_str(),
        100.0 * t.forward_whirl_share
    );
    println!("  largest async whirl    {}", async_line(t));
    println!("  periodicity            {}", s.periodicity_label);
    println!(
        "  max whirl radius       {:.3} mm",
        1e3 * t.max_whirl_radius_m
    );
    println!(
        "  max penetration        {:.3} mm",
        1e3 * t.max_penetration_m
    );
    println!(
        "  steady state reached   {} (window {:.3}-{:.3} s)",
        s.steady_state_reached, s.window_s[0], s.window_s[1]
    );
    println!("  rotor peaks (disk y):  {}", peaks(&s.rotor_peaks));
    println!("  casing peaks (node y): {}", peaks(&s.casing_peaks));
    if let Some(out) = &args.out {
        println!(
            "  time histories         {} ({} Hz)",
            out.display(),
            s.sample_rate_hz
        );
    }
}

fn peaks(p: &[rubgen::pipeline::SpectralPeak]) -> String {
    let v: Vec<String> = p
        .iter()
        .take(5)
        .map(|p| format!("{:.1} Hz ({:.3} mm)", p.freq_hz, 1e3 * p.amp_m))
        .collect();
    if v.is_empty() {
        "none".into()
    } else {
        v.join(", ")
    }
}
