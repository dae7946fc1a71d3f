//! `rubgen plot KIND`: a PNG or SVG picture (format from the `--out`
//! extension) of a run (from a `simulate` output, or simulated here from
//! the same physics flags as `simulate`), of a `sweep` output, or of the
//! rotor's Campbell diagram. Bad input — an unknown kind or format, a file
//! that is not a rubgen output, a kind that needs data the file lacks, an
//! unwritable output — is refused with exit code 2 before anything is
//! written; the picture appears under its name only once complete.

use super::BadInput;
use super::campbell_cmd::{diagram_and_critical, speed_grid};
use super::scenario_args::{ScenarioArgs, check_out_dir, rub_error};
use clap::ValueEnum;
use rubgen::plot::{
    AmplitudeSpectrum, Bifurcation, CampbellPlot, Channel, Figure, ForceHistory, Format,
    FullSpectrumPlot, Orbit, PlotError, PlotSource, PolarAmplitude, RunData, Size, TimeTrace,
    Waterfall, write_figure,
};
use rubgen::solve::rub::simulate;
use std::path::PathBuf;

/// What to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Kind {
    /// [run] Disk orbit with the clearance circle (the eccentric casing profile when offset)
    Orbit,
    /// [run] x and y displacement against time (--channel rotor|casing)
    Time,
    /// [run] y amplitude spectrum, 1X/2X/asynchronous peaks labelled (--channel)
    Spectrum,
    /// [run] Full spectrum of x + i·y: forward and reverse whirl (--channel)
    FullSpectrum,
    /// [run] Rub force against unbalance force over time (paper fig. 9b)
    Forces,
    /// [run] Disk radius in polar coordinates, angle = time (paper fig. 13)
    Polar,
    /// [sweep] Once-per-revolution disk radius against speed (paper fig. 8)
    Bifurcation,
    /// [sweep] Cascade of the steady-state spectra over speed (--channel)
    Waterfall,
    /// [rotor] Natural frequencies against spin speed, critical speeds marked
    Campbell,
}

/// What a kind is drawn from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Needs {
    Run,
    Sweep,
    Rotor,
}

impl Kind {
    fn needs(self) -> Needs {
        match self {
            Kind::Bifurcation | Kind::Waterfall => Needs::Sweep,
            Kind::Campbell => Needs::Rotor,
            _ => Needs::Run,
        }
    }

    /// The name as typed on the command line.
    fn name(self) -> String {
        self.to_possible_value()
            .map(|v| v.get_name().to_string())
            .unwrap_or_default()
    }
}

/// Which probe pair a run plot or waterfall shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ChannelArg {
    /// The disk centre (the paper's rotor response).
    Rotor,
    /// The casing node at 90° (flexible casing) or the rigid ring.
    Casing,
}

/// The flags --input refuses: a file's run or sweep has its own physics.
const INPUT_CONFLICTS: [&str; 23] = [
    "speed_hz",
    "model",
    "eccentricity_m",
    "eccentricity_angle_deg",
    "unbalance_kgm",
    "unbalance_phase_deg",
    "friction",
    "contact_stiffness_n_per_m",
    "ring_stiffness_n_per_m",
    "clearance_m",
    "casing_node",
    "breach_penetration_m",
    "duration_s",
    "dt_s",
    "start",
    "rotor",
    "rotor_alpha_per_s",
    "rotor_beta_s",
    "rotor_modal_damping_ratio",
    "casing_thickness_m",
    "casing_length_m",
    "casing_bc",
    "casing_mesh",
];

/// Arguments of `rubgen plot`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Run kinds read --input (a `rubgen simulate --out` file) or simulate \
    --speed-hz with the physics flags; sweep kinds read --input (any file of a `rubgen sweep \
    --out` set); campbell uses --rotor and --from-hz/--to-hz/--step-hz/--modes."
)]
pub struct PlotArgs {
    /// What to draw (see the list below).
    #[arg(value_enum)]
    kind: Kind,
    /// A `rubgen simulate --out` or `rubgen sweep --out` file to plot.
    #[arg(long, value_name = "FILE.parquet", conflicts_with_all = INPUT_CONFLICTS)]
    input: Option<PathBuf>,
    /// Simulate one run at this speed (with the physics flags below, as
    /// `rubgen simulate`) instead of reading --input.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    speed_hz: Option<f64>,
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// The picture to write; the extension chooses the format: .png or .svg.
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    out: PathBuf,
    /// Picture width, px.
    #[arg(long, default_value_t = Size::DEFAULT.width, value_name = "PX")]
    width: u32,
    /// Picture height, px.
    #[arg(long, default_value_t = Size::DEFAULT.height, value_name = "PX")]
    height: u32,
    /// Signal of time, spectrum, full-spectrum and waterfall.
    #[arg(long, value_enum, default_value_t = ChannelArg::Rotor)]
    channel: ChannelArg,
    /// Highest frequency shown by spectrum (default 6X), full-spectrum
    /// (±4X) and waterfall (4X of the top speed), Hz.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    max_freq_hz: Option<f64>,
    /// spectrum: amplitude in dB relative to the largest peak (down to
    /// −80 dB), so that components far below 1X show.
    #[arg(long)]
    db: bool,
    /// Show only the last N revolutions of the steady-state window (orbit,
    /// forces: default all; time: default 10; polar: default 3).
    #[arg(long, value_name = "N")]
    revolutions: Option<usize>,
    /// campbell: lowest spin speed, Hz.
    #[arg(long, default_value_t = 0.0, value_name = "HZ")]
    from_hz: f64,
    /// campbell: highest spin speed, Hz.
    #[arg(long, default_value_t = 200.0, value_name = "HZ")]
    to_hz: f64,
    /// campbell: speed step, Hz.
    #[arg(long, default_value_t = 2.0, value_name = "HZ")]
    step_hz: f64,
    /// campbell: branches per whirl direction.
    #[arg(long, default_value_t = 3, value_name = "N")]
    modes: usize,
}

/// A plot error as an anyhow error; input errors are marked for exit 2.
fn plot_error(e: PlotError) -> anyhow::Error {
    if e.is_invalid_input() {
        BadInput(e.to_string()).into()
    } else {
        anyhow::Error::new(e)
    }
}

fn check_options(args: &PlotArgs) -> anyhow::Result<Size> {
    let size = Size {
        width: args.width,
        height: args.height,
    }
    .validate()
    .map_err(plot_error)?;
    Format::from_path(&args.out).map_err(|e| BadInput(format!("--out {e}")))?;
    if let Some(f) = args.max_freq_hz
        && !(f.is_finite() && f > 0.0)
    {
        return Err(BadInput(format!(
            "--max-freq-hz = {f} is not allowed: expected a finite value > 0"
        ))
        .into());
    }
    if args.revolutions == Some(0) {
        return Err(BadInput("--revolutions = 0 is not allowed: expected >= 1".into()).into());
    }
    check_out_dir(&args.out)?;
    Ok(size)
}

/// The data of a run or sweep kind: --input, or a run simulated at --speed-hz.
fn load(args: &PlotArgs) -> anyhow::Result<PlotSource> {
    let kind = args.kind.name();
    if let Some(input) = &args.input {
        return PlotSource::open(input).map_err(plot_error);
    }
    match (args.speed_hz, args.kind.needs()) {
        (Some(_), Needs::Sweep) => Err(BadInput(format!(
            "`{kind}` needs a `rubgen sweep --out` file as --input; --speed-hz simulates one run only"
        ))
        .into()),
        (Some(speed_hz), _) => {
            let sc = args.scenario.scenario(speed_hz)?;
            let run = simulate(&sc).map_err(rub_error)?;
            Ok(PlotSource::Run(Box::new(RunData::from_run(&run, &sc))))
        }
        (None, _) => Err(BadInput(format!(
            "`{kind}` needs --input FILE.parquet (a `rubgen simulate` or `rubgen sweep` output){}",
            if args.kind.needs() == Needs::Run {
                " or --speed-hz HZ to simulate a run"
            } else {
                ""
            }
        ))
        .into()),
    }
}

fn write<F: Figure>(figure: &F, args: &PlotArgs, size: Size) -> anyhow::Result<()> {
    write_figure(figure, &args.out, size).map_err(plot_error)
}

/// The Campbell picture: from the rotor, so neither --input nor --speed-hz.
fn campbell_plot(args: &PlotArgs) -> anyhow::Result<CampbellPlot> {
    if args.input.is_some() || args.speed_hz.is_some() {
        return Err(BadInput(
            "`campbell` is computed from the rotor (--rotor FILE.toml, or the default); \
             it takes no --input or --speed-hz"
                .into(),
        )
        .into());
    }
    let grid = speed_grid(args.from_hz, args.to_hz, args.step_hz, args.modes)?;
    let rotor = args.scenario.rotor.load()?;
    let (diagram, critical) = diagram_and_critical(&rotor, &grid, args.modes)?;
    Ok(CampbellPlot {
        diagram,
        critical,
        rotor_label: args.scenario.rotor.label(),
    })
}

/// Run `rubgen plot`.
pub fn run(args: &PlotArgs) -> anyhow::Result<()> {
    let size = check_options(args)?;
    let kind = args.kind.name();
    let channel = match args.channel {
        ChannelArg::Rotor => Channel::Rotor,
        ChannelArg::Casing => Channel::Casing,
    };
    let (revolutions, max_freq_hz) = (args.revolutions, args.max_freq_hz);
    let source = match args.kind.needs() {
        Needs::Rotor => None,
        Needs::Run | Needs::Sweep => Some(load(args)?),
    };
    let source = || {
        source
            .as_ref()
            .ok_or_else(|| anyhow::anyhow!("`{kind}` has no data source"))
    };
    let run = || source()?.run(&kind).map_err(plot_error);
    let sweep = || source()?.sweep(&kind).map_err(plot_error);
    match args.kind {
        Kind::Orbit => write(
            &Orbit {
                run: run()?,
                revolutions,
            },
            args,
            size,
        )?,
        Kind::Time => {
            let fig = TimeTrace {
                run: run()?,
                channel,
                revolutions,
            };
            write(&fig, args, size)?
        }
        Kind::Spectrum => {
            let fig = AmplitudeSpectrum {
                run: run()?,
                channel,
                max_freq_hz,
                decibel: args.db,
            };
            write(&fig, args, size)?
        }
        Kind::FullSpectrum => {
            let fig = FullSpectrumPlot {
                run: run()?,
                channel,
                max_freq_hz,
            };
            write(&fig, args, size)?
        }
        Kind::Forces => write(
            &ForceHistory {
                run: run()?,
                revolutions,
            },
            args,
            size,
        )?,
        Kind::Polar => write(
            &PolarAmplitude {
                run: run()?,
                revolutions,
            },
            args,
            size,
        )?,
        Kind::Bifurcation => write(&Bifurcation { sweep: sweep()? }, args, size)?,
        Kind::Waterfall => {
            let fig = Waterfall {
                sweep: sweep()?,
                channel,
                max_freq_hz,
            };
            write(&fig, args, size)?
        }
        Kind::Campbell => write(&campbell_plot(args)?, args, size)?,
    }
    println!(
        "wrote {} ({kind}, {} x {} px)",
        args.out.display(),
        size.width,
        size.height
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Args;

    /// Every physics flag of `ScenarioArgs` conflicts with --input (a flag
    /// added there later must be added to the list, or it would be silently
    /// ignored beside --input).
    #[test]
    fn input_refuses_every_physics_flag() {
        let cmd = ScenarioArgs::augment_args(clap::Command::new("plot"));
        let mut ids: Vec<String> = cmd
            .get_arguments()
            .map(|a| a.get_id().to_string())
            .collect();
        ids.push("speed_hz".into());
        ids.sort();
        let mut listed: Vec<String> = INPUT_CONFLICTS.iter().map(|s| s.to_string()).collect();
        listed.sort();
        assert_eq!(ids, listed);
    }
}
