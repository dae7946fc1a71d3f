//! The recipe schema: one `[recipes.NAME]` table of `datasets.toml`.
//!
//! ```toml
//! [recipes.example]
//! description = "One line for `rubgen list`"
//! scenarios = 100
//! seed = 42                     # master seed (0 ..= 2^63 − 1 in TOML)
//! sampling = "latin-hypercube"  # or "random" (default)
//! model = { dist = "choice", values = ["flexible", "rigid-ring"], weights = [1.0, 3.0] }
//! splits = { train = 0.8, validation = 0.1, test = 0.1 }
//! balance = { strategy = "rejection", max_attempts = 8 }
//!
//! [recipes.example.operation]
//! speed_hz = { dist = "uniform", min = 40.0, max = 110.0 }
//! unbalance_kgm = { dist = "log-uniform", min = 0.02, max = 0.3 }
//!
//! [recipes.example.contact]
//! clearance_m = 0.010
//! eccentricity_m = { dist = "uniform", min = 0.0, max = 0.005 }
//!
//! [recipes.example.noise.disk]
//! white_snr_db = { dist = "uniform", min = 20.0, max = 40.0 }
//! adc = { bits = 16, full_scale_m = 0.05 }
//! ```
//!
//! Tables: `rotor` ([`RotorSpec`]), `foundation` ([`FoundationSpec`]),
//! `casing` ([`CasingSpec`]), `contact`
//! ([`ContactSpec`]), `operation` ([`OperationSpec`]), `simulation`
//! ([`SimulationSpec`]), `output` ([`OutputSpec`]), `sensors`
//! ([`SensorSpec`]), `noise` ([`NoiseSpec`]). Every key but `description`,
//! `scenarios` and `seed` is optional, with the default of
//! [`crate::defaults`]. Distributions: [`crate::distribution`].

mod load;
mod sections;
mod validate;

pub use load::RecipeBook;
pub use sections::{
    AdcSpec, Balance, CasingSpec, ChannelNoiseSpec, ContactSpec, FoundationSpec, NoiseSpec,
    OperationSpec, OutputSpec, RotorSpec, SensorSpec, SimulationSpec, SplitFractions,
};
pub use validate::{
    ALIAS_FREE_ORDERS, MAX_SIMULATED_S, MIN_STEPS_PER_REVOLUTION, MIN_WINDOW_REVOLUTIONS,
};

use crate::categories::{CasingQuantity, Model, Sampling};
use crate::distribution::Categorical;
use serde::{Deserialize, Serialize};

/// One named recipe: what to simulate and how it is measured.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Recipe {
    /// One line, shown by `rubgen list`.
    pub description: String,
    /// Number of scenarios (slots).
    pub scenarios: u64,
    /// Master seed.
    pub seed: u64,
    /// Sampling scheme.
    #[serde(default)]
    pub sampling: Sampling,
    /// Stator model.
    #[serde(default = "sections::default_model")]
    pub model: Categorical<Model>,
    /// Train / validation / test fractions.
    #[serde(default)]
    pub splits: SplitFractions,
    /// Class-balance request.
    #[serde(default)]
    pub balance: Balance,
    /// Rotor parameters.
    #[serde(default)]
    pub rotor: RotorSpec,
    /// Casing parameters.
    #[serde(default)]
    pub casing: CasingSpec,
    /// Pedestals and frame.
    #[serde(default)]
    pub foundation: FoundationSpec,
    /// Clearance and rub law.
    #[serde(default)]
    pub contact: ContactSpec,
    /// Speed and unbalance.
    #[serde(default)]
    pub operation: OperationSpec,
    /// Integration extent.
    #[serde(default)]
    pub simulation: SimulationSpec,
    /// Output options.
    #[serde(default)]
    pub output: OutputSpec,
    /// Sensor placement.
    #[serde(default)]
    pub sensors: SensorSpec,
    /// Noise models.
    #[serde(default)]
    pub noise: NoiseSpec,
    /// Under rejection balancing with `proposals`: per target class, the
    /// recipe with that class's proposal distributions merged in (built and
    /// validated by [`RecipeBook`]; only its parameter distributions are
    /// used). Not part of the recipe's TOML.
    #[serde(skip)]
    pub proposal_recipes: std::collections::BTreeMap<String, Recipe>,
}

/// Sample counts and rates derived from a validated recipe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputPlan {
    /// Simulation steps per output sample (the decimation factor).
    pub decimation_factor: usize,
    /// Output samples per analysis window.
    pub window_samples: usize,
    /// Output samples in the record.
    pub record_samples: usize,
}

impl Recipe {
    /// Parses one recipe from a TOML table (no file context; see
    /// [`RecipeBook`] for files). Does not validate, nor write out the
    /// defaults ([`Recipe::write_out_defaults`]; the sampler applies them
    /// either way).
    pub fn from_toml_str(text: &str) -> Result<Recipe, toml::de::Error> {
        toml::from_str(text)
    }

    /// The recipe as TOML (defaults written out), for manifests and the
    /// Parquet footer. Fails only for a seed above 2^63 − 1 (TOML integers
    /// are signed 64-bit), which a `--seed` override can set.
    pub fn to_toml_string(&self) -> Result<String, toml::ser::Error> {
        toml::to_string(self)
    }

    /// The recipe with the CLI's `--seed` / `--scenarios` overrides applied,
    /// validated again (a zero scenario count is refused like in a file).
    /// Under Latin-hypercube sampling a different count changes every
    /// scenario (the strata are 1/N wide); under plain random sampling
    /// scenario i stays the same.
    pub fn with_overrides(
        mut self,
        seed: Option<u64>,
        scenarios: Option<u64>,
    ) -> Result<Recipe, crate::Problem> {
        if let Some(s) = seed {
            self.seed = s;
        }
        if let Some(n) = scenarios {
            self.scenarios = n;
        }
        self.validate()?;
        for p in self.proposal_recipes.values_mut() {
            *p = p.clone().with_overrides(seed, scenarios)?;
        }
        Ok(self)
    }

    /// Writes into the recipe the defaults that depend on another key: the
    /// noise floors, whose key and unit follow the channel's quantity
    /// (`noise.disk.floor_rms_m`; `noise.casing.floor_rms_m` or
    /// `floor_rms_m_per_s2` after `sensors.casing_quantity`). Then
    /// [`Recipe::to_toml_string`] shows every value applied, and a dataset
    /// written before the floor existed does not match the recipe on
    /// `--resume`. Idempotent; [`RecipeBook`] does it after validating.
    pub fn write_out_defaults(&mut self) {
        self.noise
            .disk
            .write_out_default_floor(CasingQuantity::Displacement);
        self.noise
            .casing
            .write_out_default_floor(self.sensors.casing_quantity);
        self.noise
            .housing
            .write_out_default_floor(CasingQuantity::Acceleration);
    }

    /// The simulation rate, Hz (1 / dt).
    pub fn simulation_rate_hz(&self) -> f64 {
        1.0 / self.simulation.dt_s
    }

    /// Rates and sample counts (meaningful once [`Recipe::validate`] passed).
    pub fn output_plan(&self) -> OutputPlan {
        let fs = self.output.sample_rate_hz;
        OutputPlan {
            decimation_factor: (self.simulation_rate_hz() / fs).round().max(1.0) as usize,
            window_samples: (self.output.window_s * fs).round() as usize,
            record_samples: (self.simulation.record_s * fs).round() as usize,
        }
    }
}
