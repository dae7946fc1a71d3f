//! The recipe's header (description, scenario count, splits), its sampled
//! parameters, and the clearance geometry they imply.

use super::limits::MAX_SCENARIOS;
use super::rules::{
    ANY, NON_NEGATIVE, POSITIVE, RATIO_TOL, check, dist, problem, range, scalar, show,
};
use crate::defaults as d;
use crate::error::Problem;
use crate::recipe::Recipe;

impl Recipe {
    pub(super) fn validate_header(&self) -> Result<(), Problem> {
        check(
            !self.description.trim().is_empty() && !self.description.contains('\n'),
            || {
                problem(
                    "description",
                    show(&self.description),
                    "one non-empty line",
                    "shown by `rubgen list`",
                )
            },
        )?;
        check((1..=MAX_SCENARIOS).contains(&self.scenarios), || {
            problem(
                "scenarios",
                self.scenarios.to_string(),
                format!("1 ..= {MAX_SCENARIOS}"),
                "a dataset needs at least one scenario",
            )
        })?;
        let s = self.splits;
        for (key, f) in [
            ("splits.train", s.train),
            ("splits.validation", s.validation),
            ("splits.test", s.test),
        ] {
            scalar(key, f, range(0.0, true, 1.0, true), "a fraction")?;
        }
        let sum = s.train + s.validation + s.test;
        check((sum - 1.0).abs() <= RATIO_TOL, || {
            problem(
                "splits",
                show(&s),
                "fractions summing to 1",
                format!("they sum to {sum}"),
            )
        })?;
        check(self.model.shape_problem().is_none(), || {
            let (what, allowed) = self.model.shape_problem().unwrap_or_default();
            problem("model", show(&self.model), allowed, what)
        })
    }

    /// The pedestals' and the frame's masses, frequencies and damping
    /// ratios (checked whether or not the mounting uses them).
    fn validate_foundation(&self) -> Result<(), Problem> {
        let f = &self.foundation;
        check(f.mounting.shape_problem().is_none(), || {
            let (what, allowed) = f.mounting.shape_problem().unwrap_or_default();
            problem("foundation.mounting", show(&f.mounting), allowed, what)
        })?;
        for (key, v) in [
            ("foundation.pedestal_mass_kg", &f.pedestal_mass_kg),
            ("foundation.frame_mass_kg", &f.frame_mass_kg),
        ] {
            dist(
                key,
                v,
                range(0.0, false, 1e5, true),
                "a support mass is positive; beyond 100 t it is the ground itself",
            )?;
        }
        for (key, v) in [
            ("foundation.pedestal_freq_hz", &f.pedestal_freq_hz),
            ("foundation.frame_freq_hz", &f.frame_freq_hz),
        ] {
            dist(
                key,
                v,
                range(0.0, false, 1e4, true),
                "a support's natural frequency is positive; beyond 10 kHz the support is rigid at every speed a recipe runs",
            )?;
        }
        for (key, v) in [
            (
                "foundation.pedestal_damping_ratio",
                &f.pedestal_damping_ratio,
            ),
            ("foundation.frame_damping_ratio", &f.frame_damping_ratio),
        ] {
            dist(
                key,
                v,
                range(0.0, true, 1.0, false),
                "an underdamped support",
            )?;
        }
        dist(
            "foundation.ambient_force_rms_n",
            &f.ambient_force_rms_n,
            range(0.0, true, 1e6, true),
            "a force RMS is not negative; beyond 1 MN it is no longer the surroundings",
        )?;
        let [low_hz, high_hz] = f.ambient_band_hz;
        scalar(
            "foundation.ambient_band_hz[0]",
            low_hz,
            range(0.0, false, 1e4, true),
            "the band's lower edge is a positive frequency",
        )?;
        scalar(
            "foundation.ambient_band_hz[1]",
            high_hz,
            range(low_hz, false, 1e4, true),
            "the band's upper edge lies above its lower edge",
        )?;
        Ok(())
    }

    pub(super) fn validate_parameters(&self) -> Result<(), Problem> {
        let r = &self.rotor;
        dist(
            "rotor.disk_mass_kg",
            &r.disk_mass_kg,
            POSITIVE,
            "a mass is positive",
        )?;
        dist(
            "rotor.disk_diametral_inertia_kgm2",
            &r.disk_diametral_inertia_kgm2,
            POSITIVE,
            "an inertia is positive",
        )?;
        dist(
            "rotor.disk_polar_inertia_kgm2",
            &r.disk_polar_inertia_kgm2,
            POSITIVE,
            "an inertia is positive",
        )?;
        dist(
            "rotor.shaft_diameter_scale",
            &r.shaft_diameter_scale,
            range(0.25, true, 4.0, true),
            "the rotor mesh and the disk fit are made for Table 1's shaft; beyond 4x either way the model is another machine",
        )?;
        dist(
            "rotor.bearing_stiffness_n_per_m",
            &r.bearing_stiffness_n_per_m,
            POSITIVE,
            "a bearing stiffness is positive",
        )?;
        dist(
            "rotor.bearing_damping_ns_per_m",
            &r.bearing_damping_ns_per_m,
            NON_NEGATIVE,
            "damping cannot be negative",
        )?;
        dist(
            "rotor.rotor_alpha_per_s",
            &r.rotor_alpha_per_s,
            range(0.0, true, d::MAX_ROTOR_ALPHA_PER_S, true),
            "Rayleigh alpha is not negative, and beyond 1e4 1/s it alone makes every mode below about 800 Hz critically damped",
        )?;
        dist(
            "rotor.rotor_beta_s",
            &r.rotor_beta_s,
            range(0.0, true, d::MAX_ROTOR_BETA_S, true),
            "Rayleigh beta is not negative, and beyond 0.1 s it makes every mode above 3.2 Hz overdamped",
        )?;
        self.validate_foundation()?;
        let c = &self.casing;
        dist(
            "casing.inner_radius_m",
            &c.inner_radius_m,
            range(0.05, true, 1.0, true),
            "the casing mesh and the contact search are made for a bore of the paper's size (0.2 m); beyond 0.05-1 m the model is another machine",
        )?;
        dist(
            "casing.thickness_m",
            &c.thickness_m,
            range(0.0, false, 0.05, true),
            "a thin shell: thickness at most a quarter of the 0.2 m inner radius",
        )?;
        dist(
            "casing.length_m",
            &c.length_m,
            POSITIVE,
            "a length is positive",
        )?;
        dist(
            "casing.damping_ratio",
            &c.damping_ratio,
            range(0.0, true, 1.0, false),
            "an underdamped structure",
        )?;
        check(c.boundary_condition.shape_problem().is_none(), || {
            let (what, allowed) = c.boundary_condition.shape_problem().unwrap_or_default();
            problem(
                "casing.boundary_condition",
                show(&c.boundary_condition),
                allowed,
                what,
            )
        })?;
        check(c.circumferential_elements >= 8, || {
            problem(
                "casing.circumferential_elements",
                c.circumferential_elements.to_string(),
                "≥ 8",
                "the ring must resolve at least the n = 4 lobe shape",
            )
        })?;
        let k = &self.contact;
        let smallest_bore_m = c.inner_radius_m.support().0;
        dist(
            "contact.clearance_m",
            &k.clearance_m,
            range(0.0, false, 0.5 * smallest_bore_m, true),
            &format!(
                "a clearance is positive, and the disk rim radius (casing.inner_radius_m - clearance_m) at least half the smallest bore, {smallest_bore_m} m"
            ),
        )?;
        dist(
            "contact.eccentricity_m",
            &k.eccentricity_m,
            NON_NEGATIVE,
            "an offset magnitude (set its direction with eccentricity_angle_rad)",
        )?;
        dist(
            "contact.eccentricity_angle_rad",
            &k.eccentricity_angle_rad,
            ANY,
            "an angle",
        )?;
        dist(
            "contact.friction_coefficient",
            &k.friction_coefficient,
            range(0.0, true, 1.0, true),
            "dry metal-on-metal friction is 0.1–0.8; beyond 1 the Coulomb law is not a rub model",
        )?;
        dist(
            "contact.contact_stiffness_n_per_m",
            &k.contact_stiffness_n_per_m,
            POSITIVE,
            "a stiffness is positive",
        )?;
        let o = &self.operation;
        dist(
            "operation.speed_hz",
            &o.speed_hz,
            POSITIVE,
            "a spin speed is positive (constant-speed runs)",
        )?;
        dist(
            "operation.unbalance_kgm",
            &o.unbalance_kgm,
            NON_NEGATIVE,
            "an unbalance magnitude (set its angle with unbalance_phase_rad)",
        )?;
        dist(
            "operation.unbalance_phase_rad",
            &o.unbalance_phase_rad,
            ANY,
            "an angle",
        )
    }

    /// Eccentricity against clearance over the sampled supports: the
    /// narrowest gap, clearance − eccentricity, must stay positive for every
    /// combination, so max eccentricity < min clearance.
    pub(super) fn validate_geometry(&self) -> Result<(), Problem> {
        let (c_min, _) = self.contact.clearance_m.support();
        let (_, e_max) = self.contact.eccentricity_m.support();
        check(e_max < c_min, || {
            problem(
                "contact.eccentricity_m",
                show(&self.contact.eccentricity_m),
                format!("[0, {c_min}) (below the smallest clearance_m)"),
                format!(
                    "an offset of {e_max} m would put the casing wall on or inside the disk at a clearance of {c_min} m"
                ),
            )
        })
    }
}
