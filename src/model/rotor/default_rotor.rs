//! The default rotor: the paper's overhung fan rotor (Liu, Lu & Feng,
//! Aerospace 2026, 13, 298, Table 1 and section 3.1) with the equivalent
//! disk explained below.
//!
//! | node | z (mm) | what sits there |
//! |------|--------|-----------------|
//! | 0 | 0    | disk (overhung end) |
//! | 1 | 200  | bearing 1 |
//! | 2 | 500  | mid-span |
//! | 3 | 800  | bearing 2 |
//! | 4 | 1000 | free end |
//!
//! The paper's bladed assembly is "a rigid body carrying the equivalent
//! mass"; a literal 380 × 15 mm solid steel disk on a 200 mm overhang puts the
//! first mode near 73–79 Hz, not at the reported 48.1 Hz. The equivalent disk
//! below (38.5 kg, I_d = 0.130 kg·m², I_p = 0.260 kg·m²) is fitted to the
//! paper's two reported critical speeds, 48.1 Hz
//! (disk pitching) and 151.9 Hz (overall bending).

use super::{Bearing, Disk, ElementSpec, Rotor};
use crate::model::Material;

/// Overhang L1 (disk to bearing 1), m — paper Table 1.
pub const OVERHANG_LENGTH_M: f64 = 0.200;
/// Bearing span L2, m — paper Table 1 (split in two elements at mid-span).
pub const BEARING_SPAN_M: f64 = 0.600;
/// Free-end stub L3, m — paper Table 1.
pub const STUB_LENGTH_M: f64 = 0.200;
/// Overhang shaft diameter d4, m — paper Table 1.
pub const OVERHANG_DIAMETER_M: f64 = 0.070;
/// Main shaft diameter d3, m — paper Table 1.
pub const SHAFT_DIAMETER_M: f64 = 0.060;
/// Disk outer diameter d2 = 380 mm (paper Table 1), so the rim radius is 190 mm.
pub const DISK_RADIUS_M: f64 = 0.190;
/// Equivalent disk mass, kg (fitted to 48.1 / 151.9 Hz, see the module docs).
pub const DISK_MASS_KG: f64 = 38.5;
/// Equivalent disk diametral inertia, kg·m² (the same fit).
pub const DISK_DIAMETRAL_INERTIA_KGM2: f64 = 0.130;
/// Equivalent disk polar inertia, kg·m² (the same fit; = 2 I_d as
/// for a thin disk).
pub const DISK_POLAR_INERTIA_KGM2: f64 = 0.260;
/// Bearing stiffness, N/m, both bearings, x and y — paper Table 1.
pub const BEARING_STIFFNESS_N_PER_M: f64 = 1e7;
/// Bearing damping, N·s/m, both bearings, x and y — paper Table 1.
pub const BEARING_DAMPING_NS_PER_M: f64 = 1000.0;
/// Node of the disk in the default rotor.
pub const DISK_NODE: usize = 0;
/// Stiffness-proportional (Rayleigh β) damping of the default machine's
/// shaft, s. Not in the paper: its rotor damping matrix came from commercial
/// FE software and Table 1 lists only the bearings' damping. Chosen from the
/// whirl-balance law f_a/f₁ − f₁/f_a = 2ζ₁/μ (docs/design.md, section 3):
/// with the paper's μ = 0.1 its ≈ 80 Hz asynchronous component needs
/// ζ₁ ≈ 5.5 %; β = 1.2e-3 s gives ζ₁ = 5.4 % (bearings 1.1 %, shaft 4.3 %)
/// and damps the 160–210 Hz backward mode that otherwise lets higher-speed
/// rub run away (docs/calibration.md, study 10).
pub const DEFAULT_MACHINE_BETA_S: f64 = 1.2e-3;

impl Rotor {
    /// The default machine of every command and recipe: the paper's rotor
    /// ([`Rotor::paper_default`]) with the shaft damping
    /// [`DEFAULT_MACHINE_BETA_S`], so that the paper's μ = 0.1 gives its
    /// bounded ≈ 80 Hz backward whirl instead of a dry-whip runaway.
    pub fn default_machine() -> Rotor {
        let mut rotor = Rotor::paper_default();
        rotor.structural_damping.beta_s = DEFAULT_MACHINE_BETA_S;
        rotor
    }

    /// The paper's overhung rotor with the equivalent disk of the module
    /// docs. Its forward critical speeds are 48.1 Hz and 151.9 Hz
    /// (checked by the test suite against the paper's reported values).
    pub fn paper_default() -> Rotor {
        let half_span = BEARING_SPAN_M / 2.0;
        let segment = |length_m, outer_diameter_m| ElementSpec {
            length_m,
            outer_diameter_m,
            inner_diameter_m: 0.0,
        };
        Rotor {
            material: Material::STEEL,
            elements: vec![
                segment(OVERHANG_LENGTH_M, OVERHANG_DIAMETER_M),
                segment(half_span, SHAFT_DIAMETER_M),
                segment(half_span, SHAFT_DIAMETER_M),
                segment(STUB_LENGTH_M, SHAFT_DIAMETER_M),
            ],
            disks: vec![Disk {
                node: DISK_NODE,
                mass_kg: DISK_MASS_KG,
                diametral_inertia_kgm2: DISK_DIAMETRAL_INERTIA_KGM2,
                polar_inertia_kgm2: DISK_POLAR_INERTIA_KGM2,
                radius_m: DISK_RADIUS_M,
            }],
            structural_damping: Default::default(),
            bearings: vec![
                Bearing::isotropic(1, BEARING_STIFFNESS_N_PER_M, BEARING_DAMPING_NS_PER_M),
                Bearing::isotropic(3, BEARING_STIFFNESS_N_PER_M, BEARING_DAMPING_NS_PER_M),
            ],
            supports: vec![],
            pedestals: vec![],
            frame: None,
        }
    }
}
