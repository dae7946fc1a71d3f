//! Linear bearing: springs and dampers between a shaft node and its mount
//! (the ground, a pedestal or the frame; [`super::foundation`]).
//!
//! The bearing force on the shaft is f = −K_b [x, y]ᵀ − C_b [ẋ, ẏ]ᵀ with
//! K_b = [[kxx, kxy], [kyx, kyy]] and C_b likewise (Friswell et al. 2010,
//! section 5.5). Cross-coupled terms default to zero; the default rotor uses
//! isotropic bearings, kxx = kyy.

use serde::{Deserialize, Serialize};

/// A linear bearing at a shaft node, acting on the lateral translations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bearing {
    /// Index of the shaft node the bearing supports.
    pub node: usize,
    /// Direct stiffness in x, N/m.
    pub kxx_n_per_m: f64,
    /// Direct stiffness in y, N/m.
    pub kyy_n_per_m: f64,
    /// Cross-coupled stiffness (force in x per displacement in y), N/m.
    #[serde(default)]
    pub kxy_n_per_m: f64,
    /// Cross-coupled stiffness (force in y per displacement in x), N/m.
    #[serde(default)]
    pub kyx_n_per_m: f64,
    /// Direct damping in x, N·s/m.
    pub cxx_ns_per_m: f64,
    /// Direct damping in y, N·s/m.
    pub cyy_ns_per_m: f64,
    /// Cross-coupled damping (x force per y velocity), N·s/m.
    #[serde(default)]
    pub cxy_ns_per_m: f64,
    /// Cross-coupled damping (y force per x velocity), N·s/m.
    #[serde(default)]
    pub cyx_ns_per_m: f64,
    /// Index of the pedestal ([`super::Rotor::pedestals`]) the bearing sits
    /// in; `None`: the frame when the rotor has one, otherwise the ground.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pedestal: Option<usize>,
}

impl Bearing {
    /// An isotropic bearing with stiffness `k_n_per_m` and damping
    /// `c_ns_per_m` in both directions and no cross-coupling.
    pub fn isotropic(node: usize, k_n_per_m: f64, c_ns_per_m: f64) -> Self {
        Bearing {
            node,
            kxx_n_per_m: k_n_per_m,
            kyy_n_per_m: k_n_per_m,
            kxy_n_per_m: 0.0,
            kyx_n_per_m: 0.0,
            cxx_ns_per_m: c_ns_per_m,
            cyy_ns_per_m: c_ns_per_m,
            cxy_ns_per_m: 0.0,
            cyx_ns_per_m: 0.0,
            pedestal: None,
        }
    }

    /// 2×2 stiffness on the node's (x, y) DOFs.
    pub fn stiffness_matrix(&self) -> [[f64; 2]; 2] {
        [
            [self.kxx_n_per_m, self.kxy_n_per_m],
            [self.kyx_n_per_m, self.kyy_n_per_m],
        ]
    }

    /// 2×2 damping on the node's (x, y) DOFs.
    pub fn damping_matrix(&self) -> [[f64; 2]; 2] {
        [
            [self.cxx_ns_per_m, self.cxy_ns_per_m],
            [self.cyx_ns_per_m, self.cyy_ns_per_m],
        ]
    }
}
