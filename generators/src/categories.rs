//! The categorical parameters and options of a recipe, with their TOML names.

use serde::{Deserialize, Serialize};

/// Which stator model a scenario uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Model {
    /// The flexible finite-element casing with the multi-node rub law.
    Flexible,
    /// The massless rigid ring on an elastic support (paper eqs. 9–10); its
    /// support stiffness is the scenario's `contact_stiffness_n_per_m`.
    RigidRing,
}

/// Casing end conditions (names as in the root package's casing model).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BoundaryCondition {
    /// z = 0 clamped (flange), z = L free: the default.
    ClampedFree,
    /// Both ends clamped.
    ClampedClamped,
    /// Both ends shear-diaphragm supported.
    SimplySupported,
}

/// What the bearings and the stator stand on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mounting {
    /// Bearings and stator on rigid ground (the paper machine): out of
    /// contact the casing does not move.
    #[default]
    RigidGround,
    /// Each bearing in a pedestal, both pedestals and the stator on one
    /// frame, the frame on springs to the ground: the casing carries the
    /// vibration the frame transmits.
    PedestalsOnFrame,
}

/// Plain random or Latin-hypercube sampling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sampling {
    /// Independent uniform draws per scenario and parameter.
    #[default]
    Random,
    /// Per-parameter stratified permutation over the whole recipe.
    LatinHypercube,
}

/// What the casing sensors measure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CasingQuantity {
    /// Radial displacement of the ring node, m.
    Displacement,
    /// Radial acceleration of the ring node, m/s² (an accelerometer).
    #[default]
    Acceleration,
}

/// Kind of probe runout (both add a shaft-synchronous pattern to the
/// displacement probe reading; the kind is recorded as a label).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RunoutKind {
    /// Out-of-roundness / scratches of the probed shaft surface.
    #[default]
    Mechanical,
    /// Conductivity / permeability variations of the shaft material.
    Electrical,
}

impl Model {
    /// TOML / column name.
    pub fn as_str(self) -> &'static str {
        match self {
            Model::Flexible => "flexible",
            Model::RigidRing => "rigid-ring",
        }
    }
}

impl Mounting {
    /// TOML / column name.
    pub fn as_str(self) -> &'static str {
        match self {
            Mounting::RigidGround => "rigid-ground",
            Mounting::PedestalsOnFrame => "pedestals-on-frame",
        }
    }
}

impl BoundaryCondition {
    /// TOML / column name.
    pub fn as_str(self) -> &'static str {
        match self {
            BoundaryCondition::ClampedFree => "clamped-free",
            BoundaryCondition::ClampedClamped => "clamped-clamped",
            BoundaryCondition::SimplySupported => "simply-supported",
        }
    }
}

impl RunoutKind {
    /// TOML / column name.
    pub fn as_str(self) -> &'static str {
        match self {
            RunoutKind::Mechanical => "mechanical",
            RunoutKind::Electrical => "electrical",
        }
    }
}

impl CasingQuantity {
    /// The SI unit as it ends key and column names: `m` or `m_per_s2`
    /// (`floor_rms_m`, `casing_node00_rms_m_per_s2`).
    pub fn unit(self) -> &'static str {
        match self {
            CasingQuantity::Displacement => "m",
            CasingQuantity::Acceleration => "m_per_s2",
        }
    }
}
