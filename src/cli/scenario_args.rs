//! The physics flags shared by `rubgen simulate` and `rubgen sweep`, and
//! the rub scenario they describe (everything but the spin speed).

use super::BadInput;
use super::casing_cmd::{CasingArgs, params_from_args};
use super::rotor_arg::RotorArg;
use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::solve::rub::{
    DEFAULT_DT_S, FlexibleCasing, Integration, MAX_DURATION_S, RubError, RubScenario, Start,
    Stator, defaults,
};

/// Which stator model to rub against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Model {
    /// The flexible cylindrical-shell casing with the paper's multi-node law.
    Flexible,
    /// The massless rigid ring on an elastic support (paper eqs. 9-10).
    RigidRing,
}

impl Model {
    /// The value as typed on the command line.
    pub fn label(self) -> &'static str {
        match self {
            Model::Flexible => "flexible",
            Model::RigidRing => "rigid-ring",
        }
    }

    /// The stator in words, for text output.
    pub fn description(self) -> &'static str {
        match self {
            Model::Flexible => "flexible casing",
            Model::RigidRing => "rigid ring",
        }
    }
}

/// Initial condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum StartArg {
    /// The linear steady state if its orbit stays within 0.9 of the
    /// smallest gap; else the steady orbit of the unbalance scaled down to
    /// fit, with the unbalance raised to its full value over 0.3 s.
    Auto,
    /// From rest.
    Rest,
    /// From the linear (contact-free) unbalance steady state.
    Linear,
}

/// Physics and integration flags of a rub scenario (all but the speed).
#[derive(Debug, Clone, clap::Args)]
pub struct ScenarioArgs {
    /// Stator model.
    #[arg(long, value_enum, default_value_t = Model::Flexible)]
    pub model: Model,
    /// Casing-centre offset from the bearing axis, m (0 = concentric; the
    /// paper's eccentric case is 0.005).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "M",
        allow_negative_numbers = true
    )]
    pub eccentricity_m: f64,
    /// Direction of the casing offset, degrees from +x.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "DEG",
        allow_negative_numbers = true
    )]
    pub eccentricity_angle_deg: f64,
    /// Unbalance at the disk, kg·m (provisional default, see README).
    #[arg(long, default_value_t = defaults::UNBALANCE_KGM, value_name = "KGM", allow_negative_numbers = true)]
    pub unbalance_kgm: f64,
    /// Angular position of the unbalance at t = 0, degrees.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "DEG",
        allow_negative_numbers = true
    )]
    pub unbalance_phase_deg: f64,
    /// Coulomb friction coefficient μ.
    #[arg(long, default_value_t = defaults::FRICTION_COEFFICIENT, value_name = "MU", allow_negative_numbers = true)]
    pub friction: f64,
    /// Contact stiffness per casing node (flexible model), N/m.
    #[arg(long, default_value_t = defaults::CONTACT_STIFFNESS_N_PER_M, value_name = "N_PER_M", allow_negative_numbers = true)]
    pub contact_stiffness_n_per_m: f64,
    /// Support stiffness of the rigid ring, N/m.
    #[arg(long, default_value_t = defaults::RING_STIFFNESS_N_PER_M, value_name = "N_PER_M", allow_negative_numbers = true)]
    pub ring_stiffness_n_per_m: f64,
    /// Radial clearance between the disk rim and the stator, m, with one
    /// meaning in both models: the flexible casing keeps its bore and the
    /// disk rim moves to bore − clearance (replacing the radius of a --rotor
    /// file's disk); the rigid ring takes it as its r0. Default: the gap the
    /// rotor and casing give (bore − rim) for the flexible casing, the
    /// paper's 10 mm for the rigid ring; both are 10 mm with the defaults.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub clearance_m: Option<f64>,
    /// Casing ring node whose motion is recorded as the casing signal
    /// (flexible model; default: the node at 90°, +y, a quarter of the ring).
    #[arg(long, value_name = "NODE")]
    pub casing_node: Option<usize>,
    /// Penetration beyond which the run stops as a casing breach, m
    /// (default: the radial clearance, i.e. a whirl radius of twice it;
    /// allowed [0, 10]). The rigid ring is an elastic support with nothing
    /// behind it, and the paper sets no such limit: a larger bound lets its
    /// support deflect further.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub breach_penetration_m: Option<f64>,
    /// Maximum simulated duration, s (the run stops earlier at steady state).
    #[arg(
        long,
        default_value_t = Integration::default().max_duration_s,
        value_name = "S",
        allow_negative_numbers = true
    )]
    pub duration_s: f64,
    /// Time step, s.
    #[arg(long, default_value_t = DEFAULT_DT_S, value_name = "S", allow_negative_numbers = true)]
    pub dt_s: f64,
    /// Initial condition.
    #[arg(long, value_enum, default_value_t = StartArg::Auto)]
    pub start: StartArg,
    #[command(flatten)]
    pub rotor: RotorArg,
    #[command(flatten)]
    pub casing: CasingArgs,
}

impl ScenarioArgs {
    /// The scenario at `speed_hz`, validated (errors are bad input, exit 2).
    pub fn scenario(&self, speed_hz: f64) -> anyhow::Result<RubScenario> {
        self.check_duration()?;
        let sc = self.build(speed_hz)?;
        sc.validate().map_err(rub_error)?;
        Ok(sc)
    }

    fn check_duration(&self) -> anyhow::Result<()> {
        let d = self.duration_s;
        if d.is_finite() && d > 0.0 && d <= MAX_DURATION_S {
            return Ok(());
        }
        Err(BadInput(format!(
            "--duration-s = {d} is not allowed: expected a value in (0, {MAX_DURATION_S}]"
        ))
        .into())
    }

    fn build(&self, speed_hz: f64) -> anyhow::Result<RubScenario> {
        let rotor = self.rotor.load()?;
        if rotor.disks.is_empty() {
            return Err(BadInput("the rotor has no disk to rub".into()).into());
        }
        let integration = Integration {
            dt_s: self.dt_s,
            start: match self.start {
                StartArg::Rest => Start::Rest,
                StartArg::Linear => Start::LinearSteadyState,
                StartArg::Auto => Start::Auto,
            },
            ..Integration::up_to(self.duration_s)
        };
        let mut builder = RubScenario::builder(rotor, self.stator()?, speed_hz)
            .unbalance_kgm(self.unbalance_kgm)
            .unbalance_phase_rad(self.unbalance_phase_deg.to_radians())
            .integration(integration);
        if let Some(clearance_m) = self.clearance_m {
            builder = builder.clearance_m(clearance_m);
        }
        if let Some(bound_m) = self.breach_penetration_m {
            builder = builder.breach_penetration_m(bound_m);
        }
        Ok(builder.build())
    }

    /// The stator (its clearance is set by the builder, one rule for both).
    fn stator(&self) -> anyhow::Result<Stator> {
        let geometry = ClearanceGeometry::eccentric(
            self.eccentricity_m,
            self.eccentricity_angle_deg.to_radians(),
        );
        Ok(match self.model {
            Model::RigidRing => Stator::RigidRing(RigidRing {
                stiffness_n_per_m: self.ring_stiffness_n_per_m,
                clearance_m: defaults::CLEARANCE_M,
                friction: Friction::coulomb(self.friction),
                geometry,
            }),
            Model::Flexible => {
                let mut casing = FlexibleCasing::with_defaults(
                    params_from_args(&self.casing)?,
                    self.friction,
                    geometry,
                );
                casing.contact_stiffness_n_per_m = self.contact_stiffness_n_per_m;
                if let Some(node) = self.casing_node {
                    casing.probe_node = node;
                }
                Stator::FlexibleCasing(casing)
            }
        })
    }

    /// The scenario parameters as JSON (for reports and file footers).
    pub fn parameters_json(&self, sc: &RubScenario) -> serde_json::Value {
        let mut v = serde_json::json!({
            "speed_hz": sc.speed_hz,
            "model": self.model.label(),
            "unbalance_kgm": sc.unbalance_kgm,
            "unbalance_phase_rad": sc.unbalance_phase_rad,
            "friction_coefficient": self.friction,
            "contact_stiffness_n_per_m": self.contact_stiffness_n_per_m,
            "eccentricity_m": self.eccentricity_m,
            "eccentricity_angle_rad": self.eccentricity_angle_deg.to_radians(),
            "clearance_m": sc.clearance_m(),
            "breach_penetration_m": sc.breach_penetration_m,
            "dt_s": sc.integration.dt_s,
        });
        // Only when set, so that a run without it reports what it always did.
        let damping = sc.rotor.structural_damping;
        if !damping.is_none() {
            v["rotor_structural_damping"] = serde_json::json!(damping);
        }
        for_people(&mut v);
        v
    }
}

/// Significant digits of the parameters as reported: 12, so that a
/// derived value reads as the number it stands for (the default clearance
/// 0.2 − 0.19 m is 0.010000000000000009 in binary, reported 0.01), far
/// beyond any parameter's meaning.
const REPORTED_DIGITS: i32 = 12;

/// Rounds every number in `v` to [`REPORTED_DIGITS`] significant digits.
fn for_people(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Number(n) => {
            if let Some(x) = n
                .as_f64()
                .filter(|x| x.is_finite() && *x != 0.0 && n.is_f64())
            {
                let scale = 10f64.powi(REPORTED_DIGITS - 1 - x.abs().log10().floor() as i32);
                let rounded = (x * scale).round() / scale;
                if let Some(r) = serde_json::Number::from_f64(rounded) {
                    *n = r;
                }
            }
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(for_people),
        serde_json::Value::Object(o) => o.values_mut().for_each(for_people),
        _ => {}
    }
}

/// A solver error as an anyhow error; input errors are marked for exit 2.
pub fn rub_error(e: RubError) -> anyhow::Error {
    if e.is_invalid_input() {
        return BadInput(e.to_string()).into();
    }
    if matches!(e, RubError::CasingBreach { .. }) {
        return anyhow::anyhow!("{e}\n  {BREACH_ADVICE}");
    }
    anyhow::Error::new(e)
}

/// What to change when a run ends in a casing breach.
const BREACH_ADVICE: &str = "The disk went out through the casing: a friction-driven \
backward whirl that runs away, or a violent first impact when the run starts from rest. \
To keep the run bounded: lower --friction; damp the rotor more (the default machine's \
--rotor-beta-s 1.2e-3 gives a first-mode damping ratio of 5.4 %; the whirl stays bounded \
roughly while friction / damping ratio stays below 2); lower the unbalance; start from \
the linear orbit (--start auto or linear) instead of rest; or, on the rigid ring, whose support \
has nothing behind it, raise --breach-penetration-m. docs/calibration.md (study 10) \
shows which of these work at which speed";

/// Refuse an `--out` path that cannot be written (bad input): missing
/// directory, a directory as target, or a directory that refuses a file.
pub fn check_out_dir(out: &std::path::Path) -> anyhow::Result<()> {
    let dir = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    if !dir.is_dir() {
        return Err(BadInput(format!(
            "--out {}: directory {} does not exist",
            out.display(),
            dir.display()
        ))
        .into());
    }
    if out.is_dir() {
        return Err(BadInput(format!("--out {}: is a directory", out.display())).into());
    }
    // Probe: the temporary file the writer will use, removed on drop.
    rubgen::io::AtomicFile::create(out)
        .map(drop)
        .map_err(|e| BadInput(format!("--out {}: not writable: {e}", out.display())).into())
}
