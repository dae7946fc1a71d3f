//! What the bearings stand on: bearing pedestals (housings) and a common
//! frame, as point masses on springs and dampers, in the way ROSS models
//! supports (point masses that bearings link to, each linked to ground).
//!
//! ```text
//!   shaft node ──bearing── pedestal ──support── frame ──support── ground
//!                                  (or ground)        (the casing sits here)
//! ```
//!
//! * A bearing connects its shaft node to its pedestal
//!   ([`super::Bearing::pedestal`]); without one, to the frame when there is
//!   one, otherwise to the ground (the paper machine).
//! * A pedestal stands on the frame when there is one, otherwise on the
//!   ground.
//! * The frame stands on the ground, and it carries the casing: the casing's
//!   flange moves with it, and the rub reaction on the casing reaches it
//!   ([`crate::solve::rub`]).
//!
//! Each support mass has two DOFs (x, y), numbered after the shaft's
//! (`4 · nodes + 2p` for pedestal p, then the frame). The spring and damper
//! between a mass and its mount give the usual two-node element
//! [[k, −k], [−k, k]] on (mass, mount), or k on the mass alone when the
//! mount is the ground (Friswell et al., *Dynamics of Rotating Machines*,
//! 2010, section 5.5 on flexible foundations).

use serde::{Deserialize, Serialize};

/// A point mass on an (orthotropic) spring and damper to its mount, in x
/// and y.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportMass {
    /// Mass moving in x and y, kg.
    pub mass_kg: f64,
    /// Stiffness to the mount in x, N/m.
    pub kxx_n_per_m: f64,
    /// Stiffness to the mount in y, N/m.
    pub kyy_n_per_m: f64,
    /// Damping to the mount in x, N·s/m.
    pub cxx_ns_per_m: f64,
    /// Damping to the mount in y, N·s/m.
    pub cyy_ns_per_m: f64,
}

impl SupportMass {
    /// An isotropic support mass.
    pub fn isotropic(mass_kg: f64, k_n_per_m: f64, c_ns_per_m: f64) -> Self {
        SupportMass {
            mass_kg,
            kxx_n_per_m: k_n_per_m,
            kyy_n_per_m: k_n_per_m,
            cxx_ns_per_m: c_ns_per_m,
            cyy_ns_per_m: c_ns_per_m,
        }
    }

    /// The isotropic support mass whose own mode on rigid ground is at
    /// `freq_hz` with damping ratio `damping_ratio`: k = m (2πf)²,
    /// c = 2 ζ √(k m).
    pub fn tuned(mass_kg: f64, freq_hz: f64, damping_ratio: f64) -> Self {
        let omega = std::f64::consts::TAU * freq_hz;
        let k = mass_kg * omega * omega;
        SupportMass::isotropic(mass_kg, k, 2.0 * damping_ratio * (k * mass_kg).sqrt())
    }

    /// Undamped natural frequency on a rigid mount in x, Hz.
    pub fn natural_freq_x_hz(&self) -> f64 {
        (self.kxx_n_per_m / self.mass_kg).sqrt() / std::f64::consts::TAU
    }
}

/// Where a spring-damper's far end is attached.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mount {
    /// Rigid ground (no DOF).
    Ground,
    /// A support mass, by its x DOF (its y DOF follows).
    Mass {
        /// Global index of the mass's x DOF.
        x_dof: usize,
    },
}

impl Mount {
    /// The global (x, y) DOFs of the mount, if it moves.
    pub fn dofs(self) -> Option<[usize; 2]> {
        match self {
            Mount::Ground => None,
            Mount::Mass { x_dof } => Some([x_dof, x_dof + 1]),
        }
    }
}
