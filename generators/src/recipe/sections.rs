//! The tables of a recipe. Every key is optional and falls back to
//! [`crate::defaults`]; unknown keys are refused.

use crate::categories::{BoundaryCondition, CasingQuantity, Model, Mounting};
use crate::defaults as d;
use crate::distribution::{Categorical, Distribution};
use crate::noise::{Runout, SpeedFluctuation};
use serde::{Deserialize, Serialize};

/// `[recipes.NAME.rotor]`: the rotor parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RotorSpec {
    /// Equivalent disk mass, kg.
    pub disk_mass_kg: Distribution,
    /// Disk diametral moment of inertia, kg·m².
    pub disk_diametral_inertia_kgm2: Distribution,
    /// Disk polar moment of inertia, kg·m².
    pub disk_polar_inertia_kgm2: Distribution,
    /// Multiplier on all shaft diameters (1 = paper Table 1).
    pub shaft_diameter_scale: Distribution,
    /// Bearing stiffness (both bearings, x and y), N/m.
    pub bearing_stiffness_n_per_m: Distribution,
    /// Bearing damping (both bearings, x and y), N·s/m.
    pub bearing_damping_ns_per_m: Distribution,
    /// Rayleigh structural damping of the shaft elements, mass-proportional
    /// α, 1/s (C_e = α M_e + β K_e; the README's "Structural damping").
    pub rotor_alpha_per_s: Distribution,
    /// Rayleigh structural damping of the shaft elements,
    /// stiffness-proportional β, s.
    pub rotor_beta_s: Distribution,
}

impl Default for RotorSpec {
    fn default() -> Self {
        RotorSpec {
            disk_mass_kg: Distribution::fixed(d::DISK_MASS_KG),
            disk_diametral_inertia_kgm2: Distribution::fixed(d::DISK_DIAMETRAL_INERTIA_KGM2),
            disk_polar_inertia_kgm2: Distribution::fixed(d::DISK_POLAR_INERTIA_KGM2),
            shaft_diameter_scale: Distribution::fixed(d::SHAFT_DIAMETER_SCALE),
            bearing_stiffness_n_per_m: Distribution::fixed(d::BEARING_STIFFNESS_N_PER_M),
            bearing_damping_ns_per_m: Distribution::fixed(d::BEARING_DAMPING_NS_PER_M),
            rotor_alpha_per_s: Distribution::fixed(d::ROTOR_ALPHA_PER_S),
            rotor_beta_s: Distribution::fixed(d::ROTOR_BETA_S),
        }
    }
}

/// `[recipes.NAME.foundation]`: what the bearings and the stator stand on.
/// With `mounting = "pedestals-on-frame"` each bearing sits in a pedestal
/// (mass, own natural frequency on a rigid mount, damping ratio: k = m(2πf)²,
/// c = 2ζ√(km)), both pedestals stand on a frame that carries the stator
/// and stands on springs to the ground (likewise). The other keys are
/// sampled in either case and ignored on rigid ground.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FoundationSpec {
    /// Rigid ground (the paper machine, the default) or pedestals on a frame.
    pub mounting: Categorical<Mounting>,
    /// Mass of each pedestal, kg.
    pub pedestal_mass_kg: Distribution,
    /// A pedestal's natural frequency on a rigid mount, Hz.
    pub pedestal_freq_hz: Distribution,
    /// A pedestal's damping ratio.
    pub pedestal_damping_ratio: Distribution,
    /// Mass of the frame, kg, without the stator.
    pub frame_mass_kg: Distribution,
    /// The frame's natural frequency on its springs (without the stator), Hz.
    pub frame_freq_hz: Distribution,
    /// The frame's damping ratio.
    pub frame_damping_ratio: Distribution,
    /// RMS of the ambient force on the frame, N, in x and in y each: the
    /// vibration the machine's surroundings (process flow, neighbouring
    /// machines, the floor) put into its frame, as a band-limited Gaussian
    /// force (docs/design.md, "Ambient vibration"). 0 (the default): none.
    pub ambient_force_rms_n: Distribution,
    /// The ambient force's band, Hz: flat spectrum from the first to the
    /// second value, nothing outside.
    pub ambient_band_hz: [f64; 2],
}

impl Default for FoundationSpec {
    fn default() -> Self {
        FoundationSpec {
            mounting: Categorical::Fixed(Mounting::RigidGround),
            pedestal_mass_kg: Distribution::fixed(d::PEDESTAL_MASS_KG),
            pedestal_freq_hz: Distribution::fixed(d::PEDESTAL_FREQ_HZ),
            pedestal_damping_ratio: Distribution::fixed(d::PEDESTAL_DAMPING_RATIO),
            frame_mass_kg: Distribution::fixed(d::FRAME_MASS_KG),
            frame_freq_hz: Distribution::fixed(d::FRAME_FREQ_HZ),
            frame_damping_ratio: Distribution::fixed(d::FRAME_DAMPING_RATIO),
            ambient_force_rms_n: Distribution::fixed(0.0),
            ambient_band_hz: d::AMBIENT_BAND_HZ,
        }
    }
}

/// `[recipes.NAME.casing]`: the flexible casing (ignored by rigid-ring
/// scenarios except for the ring mesh used by casing sensors).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CasingSpec {
    /// Bore (inner) radius, m; the disk rim radius is this less the
    /// clearance, for either model.
    pub inner_radius_m: Distribution,
    /// Wall thickness, m.
    pub thickness_m: Distribution,
    /// Axial length, m.
    pub length_m: Distribution,
    /// End conditions.
    pub boundary_condition: Categorical<BoundaryCondition>,
    /// Modal damping ratio.
    pub damping_ratio: Distribution,
    /// Nodes (elements) around the rub ring; fixed per recipe (the mesh).
    pub circumferential_elements: usize,
}

impl Default for CasingSpec {
    fn default() -> Self {
        CasingSpec {
            inner_radius_m: Distribution::fixed(d::CASING_INNER_RADIUS_M),
            thickness_m: Distribution::fixed(d::CASING_THICKNESS_M),
            length_m: Distribution::fixed(d::CASING_LENGTH_M),
            boundary_condition: Categorical::Fixed(BoundaryCondition::ClampedFree),
            damping_ratio: Distribution::fixed(d::CASING_DAMPING_RATIO),
            circumferential_elements: d::CASING_CIRCUMFERENTIAL_ELEMENTS,
        }
    }
}

/// `[recipes.NAME.contact]`: clearance geometry and the rub law.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactSpec {
    /// Nominal radial clearance (concentric), m.
    pub clearance_m: Distribution,
    /// Offset of the casing centre from the bearing axis, m (minimum gap =
    /// clearance − eccentricity).
    pub eccentricity_m: Distribution,
    /// Direction of the offset from +x, rad.
    pub eccentricity_angle_rad: Distribution,
    /// Coulomb friction coefficient.
    pub friction_coefficient: Distribution,
    /// Contact stiffness per ring node (rigid ring: support stiffness), N/m.
    pub contact_stiffness_n_per_m: Distribution,
}

impl Default for ContactSpec {
    fn default() -> Self {
        ContactSpec {
            clearance_m: Distribution::fixed(d::CLEARANCE_M),
            eccentricity_m: Distribution::fixed(d::ECCENTRICITY_M),
            eccentricity_angle_rad: Distribution::fixed(d::ECCENTRICITY_ANGLE_RAD),
            friction_coefficient: Distribution::fixed(d::FRICTION_COEFFICIENT),
            contact_stiffness_n_per_m: Distribution::fixed(d::CONTACT_STIFFNESS_N_PER_M),
        }
    }
}

/// `[recipes.NAME.operation]`: speed and unbalance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OperationSpec {
    /// Constant spin speed, Hz.
    pub speed_hz: Distribution,
    /// Unbalance at the disk, kg·m.
    pub unbalance_kgm: Distribution,
    /// Angular position of the unbalance at t = 0, rad.
    pub unbalance_phase_rad: Distribution,
}

impl Default for OperationSpec {
    fn default() -> Self {
        OperationSpec {
            speed_hz: Distribution::fixed(d::SPEED_HZ),
            unbalance_kgm: Distribution::fixed(d::UNBALANCE_KGM),
            unbalance_phase_rad: Distribution::fixed(d::UNBALANCE_PHASE_RAD),
        }
    }
}

/// `[recipes.NAME.simulation]`: time integration extent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimulationSpec {
    /// Integration step, s (the simulation rate is 1/dt).
    pub dt_s: f64,
    /// Minimum simulated time before recording starts, s.
    pub settle_s: f64,
    /// Longest simulated time per scenario, s (settling + record).
    pub max_duration_s: f64,
    /// Recorded duration, s (the "simulated window" the analysis windows
    /// are cut from).
    pub record_s: f64,
}

impl Default for SimulationSpec {
    fn default() -> Self {
        SimulationSpec {
            dt_s: d::DT_S,
            settle_s: d::SETTLE_S,
            max_duration_s: d::MAX_DURATION_S,
            record_s: d::RECORD_S,
        }
    }
}

/// `[recipes.NAME.output]`: what is written.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputSpec {
    /// Also write the waveform table.
    pub waveforms: bool,
    /// Analysis windows per scenario.
    pub windows_per_scenario: usize,
    /// Analysis window length, s.
    pub window_s: f64,
    /// Output sample rate, Hz (must divide the simulation rate).
    pub sample_rate_hz: f64,
}

impl Default for OutputSpec {
    fn default() -> Self {
        OutputSpec {
            waveforms: false,
            windows_per_scenario: d::WINDOWS_PER_SCENARIO,
            window_s: d::WINDOW_S,
            sample_rate_hz: d::SAMPLE_RATE_HZ,
        }
    }
}

/// `[recipes.NAME.sensors]`: where the sensors are.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorSpec {
    /// Angle of disk probe A from +x, rad (probe B is 90° further).
    pub disk_probe_angle_rad: f64,
    /// Casing ring nodes carrying a radial sensor.
    pub casing_nodes: Vec<usize>,
    /// What the casing sensors measure.
    pub casing_quantity: CasingQuantity,
    /// Record the keyphasor.
    pub keyphasor: bool,
    /// Angle of the keyphasor mark on the shaft, rad (pulse when the shaft
    /// angle passes it).
    pub keyphasor_mark_angle_rad: f64,
    /// Record an accelerometer on each of the first two bearings' housings
    /// (horizontal, the x direction; channels `housing1`, `housing2`): the
    /// housing's absolute acceleration, its pedestal's or the frame's (a
    /// housing on rigid ground reads its noise floor alone).
    pub housing_accelerometers: bool,
}

impl Default for SensorSpec {
    /// Probes along x and y, one casing accelerometer at node 0 (+x, the
    /// eccentric configuration's narrowest gap by default), keyphasor on.
    fn default() -> Self {
        SensorSpec {
            disk_probe_angle_rad: 0.0,
            casing_nodes: vec![0],
            casing_quantity: CasingQuantity::Acceleration,
            keyphasor: true,
            keyphasor_mark_angle_rad: 0.0,
            housing_accelerometers: false,
        }
    }
}

/// ADC settings of a channel group; exactly one full-scale key, with the
/// unit of the channel's quantity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdcSpec {
    /// Resolution, bits.
    pub bits: u32,
    /// Half range for displacement channels, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub full_scale_m: Option<f64>,
    /// Half range for acceleration channels, m/s².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub full_scale_m_per_s2: Option<f64>,
}

/// Noise of one channel group (`noise.disk`, `noise.casing`). Absent
/// white, pink and ADC entries are off; an absent noise floor takes the
/// default for the channel's quantity ([`ChannelNoiseSpec::floor_rms`]).
/// SNRs and floors may vary per scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ChannelNoiseSpec {
    /// White Gaussian noise SNR, dB.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub white_snr_db: Option<Distribution>,
    /// Pink noise SNR, dB.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pink_snr_db: Option<Distribution>,
    /// Pink noise low corner, Hz.
    pub pink_low_hz: f64,
    /// Absolute noise floor of a displacement channel, m RMS over the
    /// recorded band (0 = off); only for displacement channels.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floor_rms_m: Option<Distribution>,
    /// Absolute noise floor of an acceleration channel, m/s² RMS over the
    /// recorded band (0 = off); only for acceleration channels.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floor_rms_m_per_s2: Option<Distribution>,
    /// ADC quantisation.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adc: Option<AdcSpec>,
}

impl Default for ChannelNoiseSpec {
    fn default() -> Self {
        ChannelNoiseSpec {
            white_snr_db: None,
            pink_snr_db: None,
            pink_low_hz: d::PINK_LOW_HZ,
            floor_rms_m: None,
            floor_rms_m_per_s2: None,
            adc: None,
        }
    }
}

impl ChannelNoiseSpec {
    /// The noise-floor key of a channel measuring `quantity`
    /// (`floor_rms_m` or `floor_rms_m_per_s2`), as written (`None` if
    /// absent).
    pub fn floor_key(&self, quantity: CasingQuantity) -> (&'static str, Option<&Distribution>) {
        match quantity {
            CasingQuantity::Displacement => ("floor_rms_m", self.floor_rms_m.as_ref()),
            CasingQuantity::Acceleration => {
                ("floor_rms_m_per_s2", self.floor_rms_m_per_s2.as_ref())
            }
        }
    }

    /// The noise floor (RMS in the unit of `quantity`) of a channel
    /// measuring `quantity`: its key if given, else the default
    /// ([`d::DISPLACEMENT_FLOOR_RMS_M`], [`d::ACCELERATION_FLOOR_RMS_M_PER_S2`]).
    pub fn floor_rms(&self, quantity: CasingQuantity) -> Distribution {
        let default = match quantity {
            CasingQuantity::Displacement => d::DISPLACEMENT_FLOOR_RMS_M,
            CasingQuantity::Acceleration => d::ACCELERATION_FLOOR_RMS_M_PER_S2,
        };
        self.floor_key(quantity)
            .1
            .cloned()
            .unwrap_or_else(|| Distribution::fixed(default))
    }

    /// Writes the default floor into the key of `quantity` when neither
    /// floor key is given, so that the recipe's TOML (manifest, Parquet
    /// footer) shows the floor that was applied. A wrong-unit key is left
    /// for [`crate::Recipe::validate`] to refuse.
    pub fn write_out_default_floor(&mut self, quantity: CasingQuantity) {
        if self.floor_rms_m.is_some() || self.floor_rms_m_per_s2.is_some() {
            return;
        }
        let floor = Some(self.floor_rms(quantity));
        match quantity {
            CasingQuantity::Displacement => self.floor_rms_m = floor,
            CasingQuantity::Acceleration => self.floor_rms_m_per_s2 = floor,
        }
    }
}

/// `[recipes.NAME.noise]`: measurement noise and imperfections.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NoiseSpec {
    /// Disk probes.
    pub disk: ChannelNoiseSpec,
    /// Casing sensors.
    pub casing: ChannelNoiseSpec,
    /// Bearing-housing accelerometers (with `sensors.housing_accelerometers`).
    pub housing: ChannelNoiseSpec,
    /// Disk-probe runout.
    pub runout: Runout,
    /// Slow speed fluctuation.
    pub speed_fluctuation: SpeedFluctuation,
}

/// `splits = { train, validation, test }`: fractions summing to 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SplitFractions {
    /// Training fraction.
    pub train: f64,
    /// Validation fraction.
    pub validation: f64,
    /// Test fraction.
    pub test: f64,
}

impl Default for SplitFractions {
    fn default() -> Self {
        let [train, validation, test] = d::SPLITS;
        SplitFractions {
            train,
            validation,
            test,
        }
    }
}

/// The class-balance request, `balance = { strategy = ..., ... }`.
///
/// * `none`: scenarios as sampled.
/// * `stratified-speed-unbalance`: joint stratification of the
///   speed × unbalance plane (where the regime boundaries lie): scenario i
///   falls in cell `i mod (speed_bins · unbalance_bins)`, and its speed and
///   unbalance are drawn inside that cell (in probability space), so every
///   cell gets the same number of scenarios ±1. Coverage balance; the class
///   counts then follow the regime map and are reported.
/// * `rejection`: class balance by per-slot rejection. Slot i aims at class
///   `classes[i mod len]`; the pipeline simulates candidate attempts
///   0, 1, … (fresh parameter draws, see
///   [`crate::Sampler::sample_attempt`]) until one lands in the target
///   class or `max_attempts` are spent (then the last miss is kept and
///   recorded). With `keep_any`, a miss fills another open slot of its
///   group of [`crate::defaults::KEEP_ANY_GROUP_SLOTS`] whose target it
///   hit when both targets draw alike ([`Balance::same_draws`]); a group is
///   decided on its own, in slot order, so it is deterministic and
///   shard-proof.
///   With `severity_bands`, draws whose linear orbit-to-gap ratio lies
///   outside the target class's band are discarded before simulation (a
///   cheap frequency-domain solve), which makes the rare classes reachable
///   without simulating hundreds of misses; the labels still come from the
///   simulation only.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "strategy", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Balance {
    /// No balancing.
    #[default]
    None,
    /// Joint speed × unbalance stratification.
    StratifiedSpeedUnbalance {
        /// Bins over the speed distribution's probability range.
        speed_bins: u32,
        /// Bins over the unbalance distribution's probability range.
        unbalance_bins: u32,
    },
    /// Per-slot rejection towards a target class.
    Rejection {
        /// Target classes (regime labels), cycled over slots.
        #[serde(default = "default_classes")]
        classes: Vec<String>,
        /// Simulated candidates per slot (≥ 1).
        #[serde(default = "default_max_attempts")]
        max_attempts: u32,
        /// Optional pre-screening by severity, per target class: the band
        /// `[low, high)` of the linear orbit-to-gap ratio ρ (the disk's
        /// linear unbalance-response orbit, major semi-axis, over the
        /// smallest radial gap; computed by the solver side before any
        /// simulation). A draw for a slot whose target class has a band is
        /// simulated only when its ρ lies in the band, or once
        /// `screen_draws` draws have been screened out.
        #[serde(default)]
        severity_bands: std::collections::BTreeMap<String, [f64; 2]>,
        /// Draws per slot that pre-screening may discard (≥ 0).
        #[serde(default = "default_screen_draws")]
        screen_draws: u32,
        /// Optional proposal distributions per target class: tables with
        /// the recipe's parameter sections (`model`, `rotor`, `casing`,
        /// `contact`, `operation`) whose keys replace the recipe's for the
        /// draws of slots aiming at that class (importance sampling of the
        /// regions where a rare class lives; the label still comes from the
        /// simulation). Merged and validated at load time into
        /// [`crate::Recipe::proposal_recipes`].
        #[serde(default)]
        proposals: std::collections::BTreeMap<String, toml::Table>,
        /// Keep a candidate that misses its slot's target for another slot
        /// of the same group of [`crate::defaults::KEEP_ANY_GROUP_SLOTS`]
        /// slots whose target it hit, when both targets draw from the same
        /// distribution (the same proposal and the same severity band), so
        /// that the kept candidates of each class keep the distribution
        /// rejection gives (docs/dataset.md, "Class balance").
        #[serde(default = "default_keep_any")]
        keep_any: bool,
    },
}

impl Balance {
    /// The severity band `[low, high)` of target class `class`, if any.
    pub fn severity_band(&self, class: &str) -> Option<[f64; 2]> {
        match self {
            Balance::Rejection { severity_bands, .. } => severity_bands.get(class).copied(),
            _ => None,
        }
    }

    /// The slots that share candidates (see `keep_any`): groups of
    /// [`crate::defaults::KEEP_ANY_GROUP_SLOTS`] when the recipe balances
    /// by rejection with `keep_any` on and two of its classes draw alike
    /// ([`Balance::same_draws`]); otherwise every slot on its own (1).
    pub fn group_slots(&self) -> u64 {
        match self {
            Balance::Rejection {
                classes, keep_any, ..
            } if *keep_any => {
                let shared = classes.iter().enumerate().any(|(i, a)| {
                    classes[i + 1..]
                        .iter()
                        .any(|b| a != b && self.same_draws(a, b))
                });
                if shared { d::KEEP_ANY_GROUP_SLOTS } else { 1 }
            }
            _ => 1,
        }
    }

    /// Whether slots aiming at classes `a` and `b` draw their candidates
    /// from the same distribution: neither has a proposal of its own (or
    /// both are the same class) and their severity bands are equal (or
    /// both absent). Only then may a candidate drawn for one fill the
    /// other's quota without changing either class's distribution.
    pub fn same_draws(&self, a: &str, b: &str) -> bool {
        match self {
            Balance::Rejection {
                severity_bands,
                proposals,
                ..
            } => {
                a == b
                    || (!proposals.contains_key(a)
                        && !proposals.contains_key(b)
                        && severity_bands.get(a) == severity_bands.get(b))
            }
            _ => a == b,
        }
    }

    /// Draws per slot that severity pre-screening may discard (0 when the
    /// recipe does not screen).
    pub fn screen_draws(&self) -> u32 {
        match self {
            Balance::Rejection {
                severity_bands,
                screen_draws,
                ..
            } if !severity_bands.is_empty() => *screen_draws,
            _ => 0,
        }
    }
}

fn default_screen_draws() -> u32 {
    d::SCREEN_DRAWS
}

fn default_classes() -> Vec<String> {
    d::REGIME_CLASSES.iter().map(|s| s.to_string()).collect()
}

fn default_keep_any() -> bool {
    true
}

fn default_max_attempts() -> u32 {
    d::MAX_ATTEMPTS
}

/// The stator model choice, defaulting to the flexible casing.
pub fn default_model() -> Categorical<Model> {
    Categorical::Fixed(Model::Flexible)
}
