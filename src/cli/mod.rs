//! Command-line interface: argument parsing, output formatting, exit codes.
//!
//! This is the only place that uses `anyhow`. Exit codes: 0 success,
//! 2 bad input (invalid arguments, invalid or non-physical input files),
//! 1 any other failure.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod bench_cmd;
mod bench_indicators_cmd;
mod campbell_cmd;
mod casing_cmd;
mod exit;
mod features_cmd;
mod finalize_cmd;
mod generate_cmd;
mod list_cmd;
mod modes_cmd;
mod plot_cmd;
mod rotor_arg;
mod scenario_args;
mod simulate_cmd;
mod sweep_cmd;
mod unbalance_cmd;

pub use exit::BadInput;

/// rubgen: labelled, reproducible vibration datasets of rotor-casing rub.
///
/// A finite-element rotor (Timoshenko shaft, rigid disk, linear bearings)
/// inside a flexible casing, after Liu, Lu & Feng, Aerospace 2026, 13, 298.
/// Exit codes: 0 success, 2 bad input, 1 other failure.
#[derive(Debug, Parser)]
#[command(name = "rubgen", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Natural frequencies at standstill and critical speeds of the rotor
    /// (or, with --casing, the casing's lowest modes).
    Modes(modes_cmd::ModesArgs),
    /// Campbell diagram: natural frequencies against spin speed, tracked by
    /// mode shape, with the forward and backward critical speeds.
    Campbell(campbell_cmd::CampbellArgs),
    /// Simulate one rub scenario to steady state: time histories to Parquet,
    /// ground truth and spectral peaks to stdout.
    Simulate(simulate_cmd::SimulateArgs),
    /// Sweep the spin speed: once-per-revolution disk positions (the
    /// bifurcation data of the paper's figure 8) and ground truth per speed.
    Sweep(sweep_cmd::SweepArgs),
    /// Draw a picture (PNG or SVG) of a run, a sweep or the Campbell
    /// diagram: orbit, time, spectrum, full-spectrum, forces, polar,
    /// bifurcation, waterfall, campbell.
    Plot(plot_cmd::PlotArgs),
    /// Simulated seconds per wall second of the rigid-ring and flexible
    /// models at 70 Hz in rub, one thread (use a release build).
    Bench(bench_cmd::BenchArgs),
    /// Rank the indicators of a generated dataset: ROC AUC and best-threshold
    /// balanced accuracy per regime (one-vs-rest), overall and per noise
    /// level; Markdown and CSV reports.
    BenchIndicators(bench_indicators_cmd::BenchIndicatorsArgs),
    /// Linear steady-state unbalance response (amplitude and phase) over speed.
    Unbalance(unbalance_cmd::UnbalanceArgs),
    /// Compute rub indicators from a measured or simulated signal file.
    Features(features_cmd::FeaturesArgs),
    /// Generate a labelled dataset (or one shard of it) from a named recipe.
    Generate(generate_cmd::GenerateArgs),
    /// List the recipes of a recipe file.
    List(list_cmd::ListArgs),
    /// Verify that every shard of a dataset is complete; write its manifest.
    Finalize(finalize_cmd::FinalizeArgs),
}

/// Parse arguments, run the command, map errors to exit codes.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    rubgen::solve::sequential_linear_algebra();
    let result = match &cli.command {
        Command::Modes(args) => modes_cmd::run(args),
        Command::Campbell(args) => campbell_cmd::run(args),
        Command::Unbalance(args) => unbalance_cmd::run(args),
        Command::Simulate(args) => simulate_cmd::run(args),
        Command::Sweep(args) => sweep_cmd::run(args),
        Command::Plot(args) => plot_cmd::run(args),
        Command::Bench(args) => bench_cmd::run(args),
        Command::BenchIndicators(args) => bench_indicators_cmd::run(args),
        Command::Features(args) => features_cmd::run(args),
        Command::Generate(args) => generate_cmd::run(args),
        Command::List(args) => list_cmd::run(args),
        Command::Finalize(args) => finalize_cmd::run(args),
    };
    exit::report(result)
}
