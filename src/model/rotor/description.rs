//! The rotor description: what a rotor is made of, readable from TOML and
//! validated with errors that name the key and the allowed range.
//!
//! ```toml
//! # optional; Table 1 steel by default
//! material = { youngs_modulus_pa = 2.1e11, density_kg_m3 = 7800.0, poisson_ratio = 0.3 }
//!
//! [[elements]]          # shaft segments from node 0 (z = 0) towards +z
//! length_m = 0.2
//! outer_diameter_m = 0.07
//! inner_diameter_m = 0.0   # optional, 0 = solid
//!
//! [[disks]]
//! node = 0
//! mass_kg = 38.5
//! diametral_inertia_kgm2 = 0.13
//! polar_inertia_kgm2 = 0.26
//! radius_m = 0.19
//!
//! [[bearings]]
//! node = 1
//! kxx_n_per_m = 1e7
//! kyy_n_per_m = 1e7
//! cxx_ns_per_m = 1000.0
//! cyy_ns_per_m = 1000.0
//!
//! pedestal = 0           # optional: the bearing sits in pedestal 0
//!
//! [[pedestals]]         # optional bearing housings (point masses)
//! mass_kg = 40.0
//! kxx_n_per_m = 2e8     # to the frame, or to ground without a frame
//! kyy_n_per_m = 2e8
//! cxx_ns_per_m = 9000.0
//! cyy_ns_per_m = 9000.0
//!
//! [frame]               # optional common frame; carries the pedestals,
//! mass_kg = 150.0       # the bearings without a pedestal, and the casing
//! kxx_n_per_m = 1e8
//! kyy_n_per_m = 1e8
//! cxx_ns_per_m = 12000.0
//! cyy_ns_per_m = 12000.0
//!
//! [[supports]]          # optional rigid constraints (validation cases)
//! node = 4
//! fixed = ["x", "y"]
//! ```
//!
//! Without pedestals and frame every bearing stands on rigid ground, as in
//! the paper machine.

use super::foundation::{Mount, SupportMass};
use super::structural_damping::{MAX_ALPHA_PER_S, MAX_BETA_S, MAX_MODAL_RATIO};
use super::{Bearing, DOFS_PER_NODE, Disk, RotorError, StructuralDamping};
use crate::model::Material;
use serde::{Deserialize, Serialize};

/// One shaft segment of the description, between node i and node i + 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementSpec {
    /// Segment length in m.
    pub length_m: f64,
    /// Outer diameter in m.
    pub outer_diameter_m: f64,
    /// Inner diameter in m (0 for solid).
    #[serde(default)]
    pub inner_diameter_m: f64,
}

/// A lateral degree of freedom of a shaft node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dof {
    /// Displacement in x.
    X,
    /// Displacement in y.
    Y,
    /// Rotation about x.
    ThetaX,
    /// Rotation about y.
    ThetaY,
}

impl Dof {
    /// Position of this DOF within a node's four DOFs (x, y, θx, θy).
    pub fn offset(self) -> usize {
        match self {
            Dof::X => 0,
            Dof::Y => 1,
            Dof::ThetaX => 2,
            Dof::ThetaY => 3,
        }
    }
}

/// A rigid constraint on some DOFs of a node (pinned: x, y; clamped: all four).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Support {
    /// Node index.
    pub node: usize,
    /// DOFs held at zero.
    pub fixed: Vec<Dof>,
}

/// A complete rotor: shaft segments, disks, bearings, optional rigid supports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rotor {
    /// Shaft material.
    #[serde(default)]
    pub material: Material,
    /// Shaft segments, node 0 at z = 0, element i between nodes i and i + 1.
    pub elements: Vec<ElementSpec>,
    /// Rigid disks.
    #[serde(default)]
    pub disks: Vec<Disk>,
    /// Linear bearings.
    #[serde(default)]
    pub bearings: Vec<Bearing>,
    /// Rigid constraints (for validation cases; real rotors use bearings).
    #[serde(default)]
    pub supports: Vec<Support>,
    /// Bearing pedestals (housings): point masses the bearings sit in
    /// ([`super::foundation`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pedestals: Vec<SupportMass>,
    /// The common frame under the pedestals and the casing, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame: Option<SupportMass>,
    /// Rayleigh damping of the shaft elements (default none).
    #[serde(default, skip_serializing_if = "StructuralDamping::is_none")]
    pub structural_damping: StructuralDamping,
}

impl Rotor {
    /// Parse and validate a rotor from TOML text; `origin` names the file in
    /// error messages.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Rotor, RotorError> {
        let rotor: Rotor = toml::from_str(text).map_err(|e| RotorError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        rotor.validate(origin)?;
        Ok(rotor)
    }

    /// Read, parse and validate a rotor TOML file.
    pub fn from_toml_file(path: &std::path::Path) -> Result<Rotor, RotorError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| RotorError::Io {
            origin: origin.clone(),
            message: e.to_string(),
        })?;
        Rotor::from_toml_str(&text, &origin)
    }

    /// Number of shaft nodes (elements + 1).
    pub fn node_count(&self) -> usize {
        self.elements.len() + 1
    }

    /// Number of global DOFs: four per shaft node, then two (x, y) per
    /// pedestal, then two for the frame.
    pub fn dof_count(&self) -> usize {
        DOFS_PER_NODE * self.node_count() + 2 * self.pedestals.len() + 2 * self.frame.iter().count()
    }

    /// Global x DOF of pedestal `p` (its y DOF is the next one).
    pub fn pedestal_x_dof(&self, p: usize) -> usize {
        DOFS_PER_NODE * self.node_count() + 2 * p
    }

    /// Global x DOF of the frame, if there is one.
    pub fn frame_x_dof(&self) -> Option<usize> {
        self.frame
            .map(|_| DOFS_PER_NODE * self.node_count() + 2 * self.pedestals.len())
    }

    /// What the frame stands on or the casing is mounted on: the frame, or
    /// the ground without one.
    pub fn frame_mount(&self) -> Mount {
        self.frame_x_dof()
            .map_or(Mount::Ground, |x_dof| Mount::Mass { x_dof })
    }

    /// Where bearing `b` is attached: its pedestal, else the frame, else
    /// the ground.
    pub fn bearing_mount(&self, b: &Bearing) -> Mount {
        match b.pedestal {
            Some(p) => Mount::Mass {
                x_dof: self.pedestal_x_dof(p),
            },
            None => self.frame_mount(),
        }
    }

    /// True when something other than rigid ground carries the bearings.
    pub fn has_foundation(&self) -> bool {
        !self.pedestals.is_empty() || self.frame.is_some()
    }

    /// A copy whose frame also carries `mass_kg` (the casing mounted on it,
    /// moving as a rigid body with the frame). No change without a frame.
    pub fn with_frame_payload_kg(&self, mass_kg: f64) -> Rotor {
        let mut r = self.clone();
        if let Some(f) = &mut r.frame {
            f.mass_kg += mass_kg;
        }
        r
    }

    /// Axial positions of the nodes in m, node 0 at z = 0.
    pub fn node_positions_m(&self) -> Vec<f64> {
        let mut z = vec![0.0];
        for e in &self.elements {
            z.push(z.last().copied().unwrap_or(0.0) + e.length_m);
        }
        z
    }

    /// Check every value against its physical range.
    pub fn validate(&self, origin: &str) -> Result<(), RotorError> {
        let bad = |key: String, value: f64, allowed: &str| RotorError::InvalidParameter {
            origin: origin.to_string(),
            key,
            value: value.to_string(),
            allowed: allowed.to_string(),
        };
        validate_material(&self.material, &bad)?;
        if self.elements.is_empty() {
            return Err(RotorError::InvalidParameter {
                origin: origin.to_string(),
                key: "elements".into(),
                value: "[]".into(),
                allowed: "at least one shaft element".into(),
            });
        }
        for (i, e) in self.elements.iter().enumerate() {
            validate_element(i, e, &bad)?;
        }
        let nodes = self.node_count();
        let node_range = format!("a node index in 0..={}", nodes - 1);
        let check_node = |key: String, node: usize| {
            if node < nodes {
                Ok(())
            } else {
                Err(RotorError::InvalidParameter {
                    origin: origin.to_string(),
                    key,
                    value: node.to_string(),
                    allowed: node_range.clone(),
                })
            }
        };
        for (i, d) in self.disks.iter().enumerate() {
            check_node(format!("disks[{i}].node"), d.node)?;
            validate_disk(i, d, &bad)?;
        }
        for (i, b) in self.bearings.iter().enumerate() {
            check_node(format!("bearings[{i}].node"), b.node)?;
            validate_bearing(i, b, &bad)?;
            if let Some(p) = b.pedestal.filter(|&p| p >= self.pedestals.len()) {
                return Err(RotorError::InvalidParameter {
                    origin: origin.to_string(),
                    key: format!("bearings[{i}].pedestal"),
                    value: p.to_string(),
                    allowed: match self.pedestals.len() {
                        0 => "no pedestal: the rotor has no [[pedestals]]".to_string(),
                        n => format!("a pedestal index in 0..={}", n - 1),
                    },
                });
            }
        }
        for (i, p) in self.pedestals.iter().enumerate() {
            validate_support_mass(&format!("pedestals[{i}]"), p, &bad)?;
        }
        if let Some(f) = &self.frame {
            validate_support_mass("frame", f, &bad)?;
        }
        for (i, s) in self.supports.iter().enumerate() {
            check_node(format!("supports[{i}].node"), s.node)?;
        }
        validate_structural_damping(&self.structural_damping, &bad)
    }
}

type Bad<'a> = dyn Fn(String, f64, &str) -> RotorError + 'a;

fn validate_structural_damping(d: &StructuralDamping, bad: &Bad) -> Result<(), RotorError> {
    let in_range = |key: &str, v: f64, hi: f64| {
        if v.is_finite() && (0.0..=hi).contains(&v) {
            Ok(())
        } else {
            Err(bad(key.into(), v, &format!("a value in [0, {hi}]")))
        }
    };
    in_range(
        "structural_damping.alpha_per_s",
        d.alpha_per_s,
        MAX_ALPHA_PER_S,
    )?;
    in_range("structural_damping.beta_s", d.beta_s, MAX_BETA_S)?;
    in_range(
        "structural_damping.modal_ratio",
        d.modal_ratio,
        MAX_MODAL_RATIO,
    )
}

fn positive(key: String, v: f64, bad: &Bad) -> Result<(), RotorError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(key, v, "a finite value > 0"))
    }
}

fn non_negative(key: String, v: f64, bad: &Bad) -> Result<(), RotorError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(bad(key, v, "a finite value >= 0"))
    }
}

fn validate_material(m: &Material, bad: &Bad) -> Result<(), RotorError> {
    positive(
        "material.youngs_modulus_pa".into(),
        m.youngs_modulus_pa,
        bad,
    )?;
    // Density 0 would make the shaft massless: allowed only through disks,
    // which the eigen-solver handles, but a negative one is never physical.
    non_negative("material.density_kg_m3".into(), m.density_kg_m3, bad)?;
    let nu = m.poisson_ratio;
    if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
        return Err(bad(
            "material.poisson_ratio".into(),
            nu,
            "a value in (-1, 0.5)",
        ));
    }
    Ok(())
}

fn validate_element(i: usize, e: &ElementSpec, bad: &Bad) -> Result<(), RotorError> {
    positive(format!("elements[{i}].length_m"), e.length_m, bad)?;
    positive(
        format!("elements[{i}].outer_diameter_m"),
        e.outer_diameter_m,
        bad,
    )?;
    let di = e.inner_diameter_m;
    if !(di.is_finite() && di >= 0.0 && di < e.outer_diameter_m) {
        let allowed = format!("a value in [0, outer_diameter_m = {})", e.outer_diameter_m);
        return Err(bad(format!("elements[{i}].inner_diameter_m"), di, &allowed));
    }
    Ok(())
}

fn validate_disk(i: usize, d: &Disk, bad: &Bad) -> Result<(), RotorError> {
    non_negative(format!("disks[{i}].mass_kg"), d.mass_kg, bad)?;
    non_negative(
        format!("disks[{i}].diametral_inertia_kgm2"),
        d.diametral_inertia_kgm2,
        bad,
    )?;
    non_negative(
        format!("disks[{i}].polar_inertia_kgm2"),
        d.polar_inertia_kgm2,
        bad,
    )?;
    positive(format!("disks[{i}].radius_m"), d.radius_m, bad)
}

/// Mass and stiffness strictly positive (a mass on no spring would be a
/// rigid-body mode), damping non-negative.
fn validate_support_mass(key: &str, s: &SupportMass, bad: &Bad) -> Result<(), RotorError> {
    positive(format!("{key}.mass_kg"), s.mass_kg, bad)?;
    positive(format!("{key}.kxx_n_per_m"), s.kxx_n_per_m, bad)?;
    positive(format!("{key}.kyy_n_per_m"), s.kyy_n_per_m, bad)?;
    non_negative(format!("{key}.cxx_ns_per_m"), s.cxx_ns_per_m, bad)?;
    non_negative(format!("{key}.cyy_ns_per_m"), s.cyy_ns_per_m, bad)
}

fn validate_bearing(i: usize, b: &Bearing, bad: &Bad) -> Result<(), RotorError> {
    non_negative(format!("bearings[{i}].kxx_n_per_m"), b.kxx_n_per_m, bad)?;
    non_negative(format!("bearings[{i}].kyy_n_per_m"), b.kyy_n_per_m, bad)?;
    non_negative(format!("bearings[{i}].cxx_ns_per_m"), b.cxx_ns_per_m, bad)?;
    non_negative(format!("bearings[{i}].cyy_ns_per_m"), b.cyy_ns_per_m, bad)?;
    for (key, v) in [
        ("kxy_n_per_m", b.kxy_n_per_m),
        ("kyx_n_per_m", b.kyx_n_per_m),
        ("cxy_ns_per_m", b.cxy_ns_per_m),
        ("cyx_ns_per_m", b.cyx_ns_per_m),
    ] {
        if !v.is_finite() {
            return Err(bad(format!("bearings[{i}].{key}"), v, "a finite value"));
        }
    }
    Ok(())
}
