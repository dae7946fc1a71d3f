//! One sampled scenario: every parameter the solver needs, flat, SI, with
//! the unit in each name.

use crate::categories::{BoundaryCondition, Model, Mounting};
use crate::columns::{Columns, col};
use serde::{Deserialize, Serialize};

/// The parameters of one scenario (one candidate of one slot).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioParams {
    /// Slot index in the recipe, 0-based (`scenario_id`).
    pub scenario_index: u64,
    /// The split unit: every window of this scenario shares it. Equal to the
    /// scenario index.
    pub group_id: u64,
    /// Candidate number (0 unless rejection balancing redrew the slot).
    pub attempt: u32,
    /// Stator model.
    pub model: Model,
    /// Disk mass, kg.
    pub disk_mass_kg: f64,
    /// Disk diametral inertia, kg·m².
    pub disk_diametral_inertia_kgm2: f64,
    /// Disk polar inertia, kg·m².
    pub disk_polar_inertia_kgm2: f64,
    /// Multiplier on all shaft diameters.
    pub shaft_diameter_scale: f64,
    /// Bearing stiffness, N/m.
    pub bearing_stiffness_n_per_m: f64,
    /// Bearing damping, N·s/m.
    pub bearing_damping_ns_per_m: f64,
    /// Shaft Rayleigh damping α, 1/s.
    pub rotor_alpha_per_s: f64,
    /// Shaft Rayleigh damping β, s.
    pub rotor_beta_s: f64,
    /// What the bearings and the stator stand on.
    #[serde(default)]
    pub mounting: Mounting,
    /// Pedestal mass, kg (each bearing's).
    #[serde(default)]
    pub pedestal_mass_kg: f64,
    /// Pedestal natural frequency on a rigid mount, Hz.
    #[serde(default)]
    pub pedestal_freq_hz: f64,
    /// Pedestal damping ratio.
    #[serde(default)]
    pub pedestal_damping_ratio: f64,
    /// Frame mass without the stator, kg.
    #[serde(default)]
    pub frame_mass_kg: f64,
    /// Frame natural frequency on its springs, Hz.
    #[serde(default)]
    pub frame_freq_hz: f64,
    /// Frame damping ratio.
    #[serde(default)]
    pub frame_damping_ratio: f64,
    /// RMS of the ambient force on the frame in x and in y, N (0: none).
    #[serde(default)]
    pub ambient_force_rms_n: f64,
    /// Casing bore (inner) radius, m.
    pub casing_inner_radius_m: f64,
    /// Casing wall thickness, m.
    pub casing_thickness_m: f64,
    /// Casing length, m.
    pub casing_length_m: f64,
    /// Casing end conditions.
    pub casing_boundary_condition: BoundaryCondition,
    /// Casing damping ratio.
    pub casing_damping_ratio: f64,
    /// Casing ring nodes.
    pub casing_circumferential_elements: usize,
    /// Nominal radial clearance, m.
    pub clearance_m: f64,
    /// Casing-centre offset, m.
    pub eccentricity_m: f64,
    /// Offset direction from +x, rad.
    pub eccentricity_angle_rad: f64,
    /// Spin speed, Hz.
    pub speed_hz: f64,
    /// Unbalance, kg·m.
    pub unbalance_kgm: f64,
    /// Unbalance angle at t = 0, rad.
    pub unbalance_phase_rad: f64,
    /// Friction coefficient.
    pub friction_coefficient: f64,
    /// Contact stiffness per node (rigid ring: support stiffness), N/m.
    pub contact_stiffness_n_per_m: f64,
    /// Speed × unbalance cell under stratified balancing.
    pub balance_stratum: Option<u32>,
    /// Target class under rejection balancing.
    pub balance_target: Option<String>,
}

impl ScenarioParams {
    /// `concentric` when the offset is zero, else `eccentric` (the
    /// `clearance_config` label).
    pub fn clearance_config(&self) -> &'static str {
        if self.eccentricity_m == 0.0 {
            "concentric"
        } else {
            "eccentric"
        }
    }

    /// Disk rim radius, m: the casing bore less the clearance (the
    /// clearance is the rotor's: a casing family keeps its bore).
    pub fn disk_radius_m(&self) -> f64 {
        self.casing_inner_radius_m - self.clearance_m
    }

    /// Smallest radial gap, m.
    pub fn min_gap_m(&self) -> f64 {
        self.clearance_m - self.eccentricity_m
    }

    /// The categorical columns `(name, value)`.
    pub fn categorical_columns(&self) -> Vec<(&'static str, &'static str)> {
        vec![
            ("model", self.model.as_str()),
            (
                "casing_boundary_condition",
                self.casing_boundary_condition.as_str(),
            ),
            ("clearance_config", self.clearance_config()),
            ("mounting", self.mounting.as_str()),
        ]
    }
}

impl Columns for ScenarioParams {
    /// Every numeric parameter (identifiers and categoricals excluded).
    fn columns(&self, prefix: &str) -> Vec<(String, f64)> {
        vec![
            col(prefix, "disk_mass_kg", self.disk_mass_kg),
            col(
                prefix,
                "disk_diametral_inertia_kgm2",
                self.disk_diametral_inertia_kgm2,
            ),
            col(
                prefix,
                "disk_polar_inertia_kgm2",
                self.disk_polar_inertia_kgm2,
            ),
            col(prefix, "shaft_diameter_scale", self.shaft_diameter_scale),
            col(
                prefix,
                "bearing_stiffness_n_per_m",
                self.bearing_stiffness_n_per_m,
            ),
            col(
                prefix,
                "bearing_damping_ns_per_m",
                self.bearing_damping_ns_per_m,
            ),
            col(prefix, "rotor_alpha_per_s", self.rotor_alpha_per_s),
            col(prefix, "rotor_beta_s", self.rotor_beta_s),
            col(prefix, "pedestal_mass_kg", self.pedestal_mass_kg),
            col(prefix, "pedestal_freq_hz", self.pedestal_freq_hz),
            col(
                prefix,
                "pedestal_damping_ratio",
                self.pedestal_damping_ratio,
            ),
            col(prefix, "frame_mass_kg", self.frame_mass_kg),
            col(prefix, "frame_freq_hz", self.frame_freq_hz),
            col(prefix, "frame_damping_ratio", self.frame_damping_ratio),
            col(prefix, "ambient_force_rms_n", self.ambient_force_rms_n),
            col(prefix, "casing_inner_radius_m", self.casing_inner_radius_m),
            col(prefix, "casing_thickness_m", self.casing_thickness_m),
            col(prefix, "casing_length_m", self.casing_length_m),
            col(prefix, "casing_damping_ratio", self.casing_damping_ratio),
            col(
                prefix,
                "casing_circumferential_elements",
                self.casing_circumferential_elements as f64,
            ),
            col(prefix, "clearance_m", self.clearance_m),
            col(prefix, "eccentricity_m", self.eccentricity_m),
            col(
                prefix,
                "eccentricity_angle_rad",
                self.eccentricity_angle_rad,
            ),
            col(prefix, "speed_hz", self.speed_hz),
            col(prefix, "unbalance_kgm", self.unbalance_kgm),
            col(prefix, "unbalance_phase_rad", self.unbalance_phase_rad),
            col(prefix, "friction_coefficient", self.friction_coefficient),
            col(
                prefix,
                "contact_stiffness_n_per_m",
                self.contact_stiffness_n_per_m,
            ),
        ]
    }
}
