//! The `--rotor FILE.toml` option shared by the rotor commands.

use super::BadInput;
use rubgen::model::rotor::Rotor;
use rubgen::solve::SolveError;
use std::path::PathBuf;

/// Which rotor to analyse.
#[derive(Debug, Clone, clap::Args)]
pub struct RotorArg {
    /// Rotor description (TOML: elements, disks, bearings, optional material
    /// and supports; see the README). Default: the default machine, the
    /// paper's overhung rotor with its equivalent disk and the shaft damping
    /// β = 1.2e-3 s (README, "The default rotor").
    #[arg(long, value_name = "FILE.toml")]
    pub rotor: Option<PathBuf>,
    /// Rayleigh structural damping of the shaft, mass-proportional α, 1/s
    /// (replaces the rotor file's `structural_damping.alpha_per_s`; each
    /// shaft element gets C_e = α M_e + β K_e, so a mode at ω gets
    /// ζ ≈ α/(2ω) + βω/2; `rubgen modes` prints the resulting ratios).
    #[arg(long, value_name = "PER_S", allow_negative_numbers = true)]
    pub rotor_alpha_per_s: Option<f64>,
    /// Rayleigh structural damping of the shaft, stiffness-proportional
    /// β, s (replaces the rotor file's `structural_damping.beta_s`).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub rotor_beta_s: Option<f64>,
    /// Modal structural damping of the rotor: the same damping ratio for
    /// every mode of the rotor on its bearings at standstill, in [0, 1]
    /// (replaces the rotor file's `structural_damping.modal_ratio`; added to
    /// the bearings' and any Rayleigh damping; README, "Structural damping").
    #[arg(long, value_name = "ZETA", allow_negative_numbers = true)]
    pub rotor_modal_damping_ratio: Option<f64>,
}

impl RotorArg {
    /// Load and validate the rotor; errors are bad input (exit code 2).
    pub fn load(&self) -> anyhow::Result<Rotor> {
        let mut rotor = match &self.rotor {
            None => Rotor::default_machine(),
            Some(path) => Rotor::from_toml_file(path).map_err(|e| BadInput(e.to_string()))?,
        };
        if !self.damping_flags_given() {
            return Ok(rotor);
        }
        let d = &mut rotor.structural_damping;
        d.alpha_per_s = self.rotor_alpha_per_s.unwrap_or(d.alpha_per_s);
        d.beta_s = self.rotor_beta_s.unwrap_or(d.beta_s);
        d.modal_ratio = self.rotor_modal_damping_ratio.unwrap_or(d.modal_ratio);
        rotor
            .validate("--rotor-alpha-per-s / --rotor-beta-s / --rotor-modal-damping-ratio")
            .map_err(|e| BadInput(e.to_string()))?;
        Ok(rotor)
    }

    /// A short label of the rotor's origin for reports, naming the damping
    /// flags when they replace the rotor's own.
    pub fn label(&self) -> String {
        let base = match &self.rotor {
            None if !self.damping_flags_given() => {
                return "default machine (paper Table 1, the README's equivalent disk, \
                        shaft β = 1.2e-3 s)"
                    .into();
            }
            None => "paper Table 1 rotor".to_string(),
            Some(p) => p.display().to_string(),
        };
        if !self.damping_flags_given() {
            return base;
        }
        let flag = |name: &str, v: Option<f64>| v.map(|v| format!(" {name} {v}"));
        let flags: String = [
            flag("--rotor-alpha-per-s", self.rotor_alpha_per_s),
            flag("--rotor-beta-s", self.rotor_beta_s),
            flag(
                "--rotor-modal-damping-ratio",
                self.rotor_modal_damping_ratio,
            ),
        ]
        .into_iter()
        .flatten()
        .collect();
        format!("{base} with{flags}")
    }

    fn damping_flags_given(&self) -> bool {
        self.rotor_alpha_per_s.is_some()
            || self.rotor_beta_s.is_some()
            || self.rotor_modal_damping_ratio.is_some()
    }
}

/// Turn a solver error into an anyhow error, marking input errors for exit 2.
pub fn solve_error(e: SolveError) -> anyhow::Error {
    if e.is_invalid_input() {
        BadInput(e.to_string()).into()
    } else {
        anyhow::Error::new(e)
    }
}
