//! Casing parameters, their defaults (with reasons) and validation.

use super::element::MassMatrix;
use super::error::{CasingError, out_of_range};
use crate::model::Material;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The casing defaults, in one place, each with its reason.
pub mod defaults {
    /// Inner (contact) radius, m: Table 1's d1 = 400 mm read as the casing
    /// inner diameter (10 mm clearance to the
    /// 380 mm disk).
    pub const INNER_RADIUS_M: f64 = 0.200;
    /// Wall thickness, m. The paper does not give it. 5 mm is a typical
    /// sheet-steel fan-casing wall (t/R = 0.025, a thin shell); with
    /// [`LENGTH_M`] and the flange-mounted end it puts the casing's two lowest
    /// modes at 550 Hz (m=1, n=3) and 562 Hz (m=1, n=4), against the paper's
    /// lowest reported casing modes 550 and 564 Hz (section 3.1, Figure 6).
    /// The resulting static radial stiffness at a ring node is 2.0e7 N/m
    /// (point load; 6.7e7 N/m for a load spread over ±22.5°), so one node in
    /// contact through the paper's k = 1e7 N/m gives 6.7e6 N/m in series:
    /// the 6–7e6 N/m that puts the rotor's contact-constrained mode near
    /// 80 Hz (the first reading of the paper's ≈ 80 Hz component;
    /// docs/calibration.md records what the calibration found since).
    pub const THICKNESS_M: f64 = 0.005;
    /// Axial length, m. Not given by the paper; chosen with [`THICKNESS_M`]
    /// (see there). 0.32 m is 0.8 casing diameters: it spans the disk with
    /// 0.16 m either side of the disk plane.
    pub const LENGTH_M: f64 = 0.32;
    /// Axial elements: the paper's mesh (section 2, 10 axial x 64).
    pub const AXIAL_ELEMENTS: usize = 10;
    /// Circumferential elements: the paper's mesh (64 nodes on the rub ring).
    pub const CIRCUMFERENTIAL_ELEMENTS: usize = 64;
    /// Disk plane as a fraction of the length from the z = 0 end (the clamped
    /// flange for clamped-free). Mid-length: the disk sits inside the casing,
    /// neither at the stiff flange nor at the floppy free rim, and for the
    /// symmetric validation BCs the ring is the symmetry plane.
    pub const RING_AXIAL_FRACTION: f64 = 0.5;
    /// Rayleigh damping ratio: 1 % of critical at the two anchor
    /// frequencies, typical of a bolted sheet-steel casing (0.5–2 %).
    pub const DAMPING_RATIO: f64 = 0.01;
    /// Lower Rayleigh anchor, Hz: just below the casing's lowest mode.
    pub const DAMPING_LOW_HZ: f64 = 500.0;
    /// Upper Rayleigh anchor, Hz: the default cut-off, so every casing mode in
    /// the band of interest has between 0.8 % and 1 % damping.
    pub const DAMPING_HIGH_HZ: f64 = 2000.0;
    /// Band of interest of the reduced model, Hz: it reproduces every casing
    /// mode below this. Rub spectra reach a few times the top speed (4X at
    /// 150 Hz = 600 Hz, combination tones a little higher) and the casing's
    /// lowest modes sit near 550 Hz: 2 kHz covers 3x the highest rub harmonic
    /// of interest and the casing's lowest ~20 mode pairs; the quasi-static
    /// response to anything higher is exact through the constraint modes.
    pub const CUTOFF_HZ: f64 = 2000.0;
    /// Fixed-interface modes are kept up to this multiple of the cut-off.
    /// With 128 ring DOFs held, the fixed-interface modes converge slowly;
    /// measured on the default casing (worst error of the 26 full-model modes
    /// below 2 kHz): kept to 2x → 0.67 %, 2.5x → 0.22 %,
    /// 3x → 0.15 %, 4x → 0.08 %. 3x meets V4's 0.5 % with margin.
    pub const FIXED_INTERFACE_FACTOR: f64 = 3.0;
}

/// Boundary conditions at the two casing ends (z = 0 and z = L).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum BoundaryCondition {
    /// z = 0 clamped (flange mounted), z = L free. The default: a casing is
    /// bolted to the engine frame at one flange.
    ClampedFree,
    /// Both ends clamped.
    ClampedClamped,
    /// Both ends shear-diaphragm supported: radial, tangential displacement and
    /// the rotation about the axis fixed, axial displacement and the bending
    /// slope free (the classical Navier case of shell theory; validation).
    SimplySupported,
    /// No support (validation: six rigid-body modes).
    Free,
}

impl BoundaryCondition {
    /// The CLI / TOML name.
    pub fn name(self) -> &'static str {
        match self {
            Self::ClampedFree => "clamped-free",
            Self::ClampedClamped => "clamped-clamped",
            Self::SimplySupported => "simply-supported",
            Self::Free => "free",
        }
    }
}

impl fmt::Display for BoundaryCondition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for BoundaryCondition {
    type Err = CasingError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "clamped-free" => Ok(Self::ClampedFree),
            "clamped-clamped" => Ok(Self::ClampedClamped),
            "simply-supported" => Ok(Self::SimplySupported),
            "free" => Ok(Self::Free),
            other => Err(CasingError::UnknownBoundaryCondition {
                value: other.to_string(),
            }),
        }
    }
}

impl TryFrom<String> for BoundaryCondition {
    type Error = CasingError;
    fn try_from(s: String) -> Result<Self, Self::Error> {
        s.parse()
    }
}

impl From<BoundaryCondition> for String {
    fn from(bc: BoundaryCondition) -> Self {
        bc.name().to_string()
    }
}

/// Everything that defines a casing model, SI units. Read from a TOML table
/// with [`CasingParams::from_toml_str`]; missing keys take the defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CasingParams {
    /// Inner (contact) radius, m; FE nodes sit on the mid-surface, radius
    /// `inner_radius_m + thickness_m / 2`.
    pub inner_radius_m: f64,
    /// Wall thickness, m; in (0, inner_radius_m).
    pub thickness_m: f64,
    /// Axial length, m.
    pub length_m: f64,
    /// End conditions.
    pub bc: BoundaryCondition,
    /// Elements along the axis, ≥ 1.
    pub axial_elements: usize,
    /// Elements round the circumference, ≥ 8 (= nodes on the rub ring).
    pub circumferential_elements: usize,
    /// Axial position of the disk (rub-ring) plane as a fraction of the length
    /// from the z = 0 end, in [0, 1]; snapped to the nearest node ring.
    pub ring_axial_fraction: f64,
    /// The shell material (steel by default).
    pub material: Material,
    /// Lumped (default) or consistent element mass.
    pub mass_matrix: MassMatrix,
    /// Rayleigh damping ratio at the two anchor frequencies, in [0, 1).
    pub damping_ratio: f64,
    /// Lower Rayleigh anchor frequency, Hz.
    pub damping_low_hz: f64,
    /// Upper Rayleigh anchor frequency, Hz (> lower).
    pub damping_high_hz: f64,
    /// Band of interest of the reduced model, Hz: fixed-interface modes are
    /// kept up to [`defaults::FIXED_INTERFACE_FACTOR`] times this, so that all
    /// casing modes below it are reproduced.
    pub cutoff_hz: f64,
}

impl Default for CasingParams {
    fn default() -> Self {
        use defaults::*;
        Self {
            inner_radius_m: INNER_RADIUS_M,
            thickness_m: THICKNESS_M,
            length_m: LENGTH_M,
            bc: BoundaryCondition::ClampedFree,
            axial_elements: AXIAL_ELEMENTS,
            circumferential_elements: CIRCUMFERENTIAL_ELEMENTS,
            ring_axial_fraction: RING_AXIAL_FRACTION,
            material: Material::STEEL,
            mass_matrix: MassMatrix::Lumped,
            damping_ratio: DAMPING_RATIO,
            damping_low_hz: DAMPING_LOW_HZ,
            damping_high_hz: DAMPING_HIGH_HZ,
            cutoff_hz: CUTOFF_HZ,
        }
    }
}

impl CasingParams {
    /// Mass of the whole shell, kg: ρ · 2π R_mid · t · L (R_mid the
    /// mid-surface radius). On a frame the casing moves with it as one
    /// rigid body to first order, so this is the frame's payload.
    pub fn shell_mass_kg(&self) -> f64 {
        self.material.density_kg_m3
            * std::f64::consts::TAU
            * self.mid_surface_radius_m()
            * self.thickness_m
            * self.length_m
    }

    /// Parse a TOML table (keys as the field names) and validate it.
    pub fn from_toml_str(text: &str) -> Result<Self, CasingError> {
        let p: Self = toml::from_str(text).map_err(|e| match e.message() {
            m if m.contains("unknown casing boundary condition") => {
                let value = m.split('`').nth(1).unwrap_or_default().to_string();
                CasingError::UnknownBoundaryCondition { value }
            }
            _ => CasingError::Toml {
                message: e.to_string(),
            },
        })?;
        p.validate()?;
        Ok(p)
    }

    /// Mid-surface radius of the shell (where the FE nodes sit), m.
    pub fn mid_surface_radius_m(&self) -> f64 {
        self.inner_radius_m + 0.5 * self.thickness_m
    }

    /// Check every parameter against its allowed range.
    pub fn validate(&self) -> Result<(), CasingError> {
        let pos = |name, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(out_of_range(name, v, "> 0 (finite)"))
            }
        };
        pos("inner_radius_m", self.inner_radius_m)?;
        pos("length_m", self.length_m)?;
        let t = self.thickness_m;
        if !(t.is_finite() && t > 0.0 && t < self.inner_radius_m) {
            let allowed = format!("0 < thickness_m < inner_radius_m = {}", self.inner_radius_m);
            return Err(out_of_range("thickness_m", t, allowed));
        }
        if !(1..=1000).contains(&self.axial_elements) {
            return Err(out_of_range(
                "axial_elements",
                self.axial_elements as f64,
                "1..=1000",
            ));
        }
        if !(8..=4096).contains(&self.circumferential_elements) {
            let n = self.circumferential_elements as f64;
            return Err(out_of_range("circumferential_elements", n, "8..=4096"));
        }
        let f = self.ring_axial_fraction;
        if !(0.0..=1.0).contains(&f) {
            return Err(out_of_range("ring_axial_fraction", f, "0..=1"));
        }
        self.validate_ring_position()?;
        self.validate_material()?;
        self.validate_damping()
    }

    /// The rub ring (snapped to the nearest node ring) must not sit on a
    /// supported end, where its in-plane DOFs are fixed.
    fn validate_ring_position(&self) -> Result<(), CasingError> {
        let na = self.axial_elements;
        let j = (self.ring_axial_fraction * na as f64).round() as usize;
        let half = 0.5 / na as f64;
        let (at_start, at_end) = (j == 0, j == na);
        let refused = match self.bc {
            BoundaryCondition::Free => None,
            BoundaryCondition::ClampedFree => {
                at_start.then(|| format!("> {half} (off the clamped end z = 0)"))
            }
            BoundaryCondition::ClampedClamped | BoundaryCondition::SimplySupported => {
                (at_start || at_end).then(|| {
                    format!(
                        "{half} < fraction < {} (off both supported ends)",
                        1.0 - half
                    )
                })
            }
        };
        match refused {
            Some(allowed) => Err(out_of_range(
                "ring_axial_fraction",
                self.ring_axial_fraction,
                allowed,
            )),
            None => Ok(()),
        }
    }

    fn validate_material(&self) -> Result<(), CasingError> {
        let m = &self.material;
        for (name, v) in [
            ("material.youngs_modulus_pa", m.youngs_modulus_pa),
            ("material.density_kg_m3", m.density_kg_m3),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(out_of_range(name, v, "> 0 (finite)"));
            }
        }
        if !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5) {
            return Err(out_of_range(
                "material.poisson_ratio",
                m.poisson_ratio,
                "-1 < ν < 0.5",
            ));
        }
        Ok(())
    }

    fn validate_damping(&self) -> Result<(), CasingError> {
        if !(0.0..1.0).contains(&self.damping_ratio) {
            return Err(out_of_range(
                "damping_ratio",
                self.damping_ratio,
                "0 <= ζ < 1",
            ));
        }
        let lo = self.damping_low_hz;
        if !(lo.is_finite() && lo > 0.0) {
            return Err(out_of_range("damping_low_hz", lo, "> 0 (finite)"));
        }
        let hi = self.damping_high_hz;
        if !(hi.is_finite() && hi > lo) {
            return Err(out_of_range(
                "damping_high_hz",
                hi,
                format!("> damping_low_hz = {lo}"),
            ));
        }
        let c = self.cutoff_hz;
        if !(c.is_finite() && c > 0.0) {
            return Err(out_of_range("cutoff_hz", c, "> 0 (finite)"));
        }
        Ok(())
    }

    /// Rayleigh coefficients (α in 1/s, β in s) giving `damping_ratio` at both
    /// anchors: ζ(ω) = α/(2ω) + βω/2.
    pub fn rayleigh_coefficients(&self) -> (f64, f64) {
        let w1 = 2.0 * std::f64::consts::PI * self.damping_low_hz;
        let w2 = 2.0 * std::f64::consts::PI * self.damping_high_hz;
        let z = self.damping_ratio;
        (2.0 * z * w1 * w2 / (w1 + w2), 2.0 * z / (w1 + w2))
    }
}

/// Parse a mesh given as `AXIALxCIRC` (e.g. `10x64`) into element counts.
pub fn parse_mesh_spec(text: &str) -> Result<(usize, usize), CasingError> {
    let bad = || CasingError::BadMeshSpec {
        value: text.to_string(),
    };
    let (a, c) = text.trim().split_once(['x', 'X']).ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        c.trim().parse().map_err(|_| bad())?,
    ))
}
