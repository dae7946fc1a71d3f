//! `rubgen campbell`: natural frequencies against spin speed, tracked by
//! mode shape, with the critical speeds.

use super::BadInput;
use super::rotor_arg::{RotorArg, solve_error};
use rubgen::solve::{
    Campbell, CriticalSpeeds, Whirl, campbell, critical_speeds, grid_points_up_to,
};
use serde_json::json;

/// Arguments of `rubgen campbell`.
#[derive(Debug, clap::Args)]
pub struct CampbellArgs {
    #[command(flatten)]
    rotor: RotorArg,
    /// Lowest spin speed, Hz.
    #[arg(long, default_value_t = 0.0, value_name = "HZ")]
    from_hz: f64,
    /// Highest spin speed, Hz.
    #[arg(long, default_value_t = 200.0, value_name = "HZ")]
    to_hz: f64,
    /// Speed step, Hz.
    #[arg(long, default_value_t = 5.0, value_name = "HZ")]
    step_hz: f64,
    /// Branches per whirl direction (forward and backward).
    #[arg(long, default_value_t = 3, value_name = "N")]
    modes: usize,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// The speed grid `from_hz, from_hz + step_hz, …, to_hz` (the last speed
/// always included) for `modes` branches per direction, refused (bad input)
/// when malformed.
pub fn speed_grid(
    from_hz: f64,
    to_hz: f64,
    step_hz: f64,
    modes: usize,
) -> anyhow::Result<Vec<f64>> {
    let bad = |flag: &str, v: f64, allowed: &str| -> anyhow::Error {
        BadInput(format!("{flag} = {v} is not allowed: expected {allowed}")).into()
    };
    if !(from_hz.is_finite() && from_hz >= 0.0) {
        return Err(bad("--from-hz", from_hz, "a finite value >= 0"));
    }
    if !(to_hz.is_finite() && to_hz > from_hz && to_hz <= 1e5) {
        return Err(bad(
            "--to-hz",
            to_hz,
            &format!("a value in ({from_hz}, 1e5] (above --from-hz)"),
        ));
    }
    let span = to_hz - from_hz;
    if !(step_hz.is_finite() && step_hz > 0.0 && span / step_hz <= 10_000.0) {
        return Err(bad(
            "--step-hz",
            step_hz,
            &format!("a value in [{}, {span}]", span / 10_000.0),
        ));
    }
    if modes == 0 || modes > 50 {
        return Err(BadInput(format!("--modes = {modes} is not allowed: expected 1..=50")).into());
    }
    let n = (span / step_hz).floor() as usize;
    let mut grid: Vec<f64> = (0..=n).map(|i| from_hz + i as f64 * step_hz).collect();
    if to_hz - grid[n] > 1e-9 * span {
        grid.push(to_hz);
    }
    Ok(grid)
}

/// The Campbell diagram over `grid` and the critical speeds up to its last speed.
pub fn diagram_and_critical(
    rotor: &rubgen::model::rotor::Rotor,
    grid: &[f64],
    modes: usize,
) -> anyhow::Result<(Campbell, CriticalSpeeds)> {
    let to_hz = grid.last().copied().unwrap_or(0.0);
    let diagram = campbell(rotor, grid, modes).map_err(solve_error)?;
    let critical = critical_speeds(rotor, to_hz, grid_points_up_to(to_hz)).map_err(solve_error)?;
    Ok((diagram, critical))
}

/// Run `rubgen campbell`.
pub fn run(args: &CampbellArgs) -> anyhow::Result<()> {
    let grid = speed_grid(args.from_hz, args.to_hz, args.step_hz, args.modes)?;
    let rotor = args.rotor.load()?;
    let (diagram, critical) = diagram_and_critical(&rotor, &grid, args.modes)?;
    if args.json {
        let out = json!({
            "rotor_source": args.rotor.label(),
            "speeds_hz": diagram.speeds_hz,
            "branches": diagram.branches,
            "critical_speeds_hz": { "forward": critical.forward, "backward": critical.backward },
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        print_table(&diagram);
        println!();
        println!(
            "critical speeds, forward whirl (Hz): {}",
            list(&critical.forward)
        );
        println!(
            "critical speeds, backward whirl (Hz): {}",
            list(&critical.backward)
        );
    }
    Ok(())
}

fn list(v: &[f64]) -> String {
    let s: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
    if s.is_empty() {
        "none".into()
    } else {
        s.join(", ")
    }
}

fn print_table(d: &Campbell) {
    let name = |w: Whirl, i: usize| match w {
        Whirl::Forward => format!("F{}_hz", i + 1),
        Whirl::Backward => format!("B{}_hz", i + 1),
        Whirl::Planar => format!("P{}_hz", i + 1),
    };
    print!("{:>10}", "speed_hz");
    for b in &d.branches {
        print!("  {:>10}", name(b.whirl, b.index));
    }
    println!();
    for (k, s) in d.speeds_hz.iter().enumerate() {
        print!("{s:>10.2}");
        for b in &d.branches {
            print!("  {:>10.3}", b.freq_hz[k]);
        }
        println!();
    }
}
