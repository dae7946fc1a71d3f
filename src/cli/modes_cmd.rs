//! `rubgen modes`: standstill natural frequencies and critical speeds of the
//! rotor (or, with `--casing`, the casing's lowest modes).

use super::BadInput;
use super::casing_cmd::{self, CasingArgs};
use super::rotor_arg::{RotorArg, solve_error};
use rubgen::model::rotor::Rotor;
use rubgen::solve::{
    CriticalDamping, CriticalSpeeds, Mode, critical_damping, critical_speeds,
    foundation_energy_share, grid_points_up_to, modes,
};

/// Foundation energy share at and above which a mode is listed as a
/// support mode (the shaft riding on its pedestals or frame).
const SUPPORT_MODE_SHARE: f64 = 0.5;
use serde_json::json;

/// Arguments of `rubgen modes`.
#[derive(Debug, clap::Args)]
pub struct ModesArgs {
    #[command(flatten)]
    rotor: RotorArg,
    /// Highest spin speed searched for critical speeds, Hz.
    #[arg(long, default_value_t = 200.0, value_name = "HZ")]
    max_speed_hz: f64,
    /// Number of standstill modes listed.
    #[arg(long, default_value_t = 8, value_name = "N")]
    count: usize,
    /// Print one JSON object instead of tables.
    #[arg(long)]
    json: bool,
    /// Show the flexible casing's lowest modes instead of the rotor's.
    #[arg(long)]
    casing: bool,
    #[command(flatten)]
    casing_args: CasingArgs,
    /// With --casing: how many distinct casing modes to print.
    #[arg(long = "casing-modes", value_name = "N", default_value_t = 12)]
    casing_modes: usize,
}

/// Run `rubgen modes`.
pub fn run(args: &ModesArgs) -> anyhow::Result<()> {
    if args.casing {
        return casing_cmd::run(&args.casing_args, args.casing_modes, args.json);
    }
    if !(args.max_speed_hz.is_finite() && args.max_speed_hz > 0.0 && args.max_speed_hz <= 1e5) {
        return Err(BadInput(format!(
            "--max-speed-hz = {} is not allowed: expected a value in (0, 1e5]",
            args.max_speed_hz
        ))
        .into());
    }
    let rotor = args.rotor.load()?;
    let standstill = modes(&rotor, 0.0).map_err(solve_error)?;
    let standstill: Vec<&Mode> = standstill.iter().take(args.count).collect();
    let critical = critical_speeds(
        &rotor,
        args.max_speed_hz,
        grid_points_up_to(args.max_speed_hz),
    )
    .map_err(solve_error)?;
    let damping = critical_damping(&rotor, &critical).map_err(solve_error)?;
    if args.json {
        let out = json!({
            "rotor_source": args.rotor.label(),
            "rotor": rotor,
            "max_speed_hz": args.max_speed_hz,
            "standstill_hz": standstill.iter().map(|m| m.freq_hz).collect::<Vec<_>>(),
            "standstill_damping_ratio": standstill.iter().map(|m| m.damping_ratio).collect::<Vec<_>>(),
            "standstill_foundation_energy_share": standstill.iter().map(|m| foundation_energy_share(&rotor, m)).collect::<Vec<_>>(),
            "critical_speeds_hz": { "forward": critical.forward, "backward": critical.backward },
            "critical_speed_damping_ratio": { "forward": damping.forward, "backward": damping.backward },
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        print_tables(args, &rotor, &standstill, &critical, &damping);
    }
    Ok(())
}

fn print_tables(
    args: &ModesArgs,
    rotor: &Rotor,
    standstill: &[&Mode],
    c: &CriticalSpeeds,
    d: &CriticalDamping,
) {
    println!("Rotor: {}", args.rotor.label());
    println!(
        "  {} nodes, {} shaft elements, {} disk(s), {} bearing(s), {} rigid support(s), {} pedestal(s), {}",
        rotor.node_count(),
        rotor.elements.len(),
        rotor.disks.len(),
        rotor.bearings.len(),
        rotor.supports.len(),
        rotor.pedestals.len(),
        if rotor.frame.is_some() {
            "a frame"
        } else {
            "no frame (rigid ground)"
        }
    );
    println!();
    println!("Standstill natural frequencies (damped); foundation_share: share of the");
    println!(
        "mode's kinetic energy in the pedestals and the frame (a support mode at >= {SUPPORT_MODE_SHARE})"
    );
    println!(
        "  {:>4}  {:>12}  {:>13}  {:>16}",
        "mode", "freq_hz", "damping_ratio", "foundation_share"
    );
    for (i, m) in standstill.iter().enumerate() {
        let share = foundation_energy_share(rotor, m);
        let kind = if share >= SUPPORT_MODE_SHARE {
            "  support mode"
        } else {
            ""
        };
        println!(
            "  {:>4}  {:>12.3}  {:>13.5}  {share:>16.3}{kind}",
            i + 1,
            m.freq_hz,
            m.damping_ratio
        );
    }
    println!();
    println!(
        "Critical speeds up to {} Hz (natural frequency = spin speed)",
        args.max_speed_hz
    );
    println!(
        "  {:>9}  {:>12}  {:>10}  {:>13}",
        "whirl", "speed_hz", "speed_rpm", "damping_ratio"
    );
    let rows = c
        .forward
        .iter()
        .zip(&d.forward)
        .map(|(s, z)| ("forward", s, z));
    let rows = rows.chain(
        c.backward
            .iter()
            .zip(&d.backward)
            .map(|(s, z)| ("backward", s, z)),
    );
    for (whirl, s, z) in rows {
        println!("  {whirl:>9}  {s:>12.3}  {:>10.0}  {z:>13.5}", s * 60.0);
    }
}
