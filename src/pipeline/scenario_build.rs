//! From a sampled [`ScenarioParams`] (flat, SI) to the solver's
//! [`RubScenario`], and the simulated extent the measurement chain needs.

use crate::contact::{ClearanceGeometry, Friction, RigidRing};
use crate::model::casing::{BoundaryCondition, CasingParams};
use crate::model::rotor::{Bearing, Rotor, StructuralDamping, SupportMass};
use crate::solve::rub::{FlexibleCasing, FrameLoad, Integration, RubScenario, Start, Stator};
use generators::seeding::stream_for_attempt;
use generators::{Model, Mounting, OutputPlan, Purpose, Recipe, ScenarioParams};
use std::sync::Arc;

/// How many simulation samples the measurement chain reads, and where the
/// record sits in them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SimExtent {
    /// Simulation steps per output sample.
    pub decimation_factor: usize,
    /// Extra simulation samples at each end of the record (anti-alias edges).
    pub margin_samples: usize,
    /// Output samples in the record.
    pub record_samples: usize,
}

impl SimExtent {
    /// The extent of a validated recipe.
    pub fn of(plan: &OutputPlan) -> Self {
        let f = plan.decimation_factor;
        SimExtent {
            decimation_factor: f,
            margin_samples: generators::chain::margin_samples(f),
            record_samples: plan.record_samples,
        }
    }

    /// Simulation samples needed at the end of the run: the record plus a
    /// margin at each end.
    pub fn needed_samples(&self) -> usize {
        self.record_samples * self.decimation_factor + 2 * self.margin_samples
    }
}

/// The paper rotor with the sampled disk (its rim radius: the casing bore
/// less the clearance), shaft scale, bearings and shaft damping; on
/// pedestals on a frame when the scenario's mounting says so.
fn rotor(p: &ScenarioParams) -> Rotor {
    let mut r = Rotor::paper_default();
    for d in &mut r.disks {
        d.radius_m = p.disk_radius_m();
        d.mass_kg = p.disk_mass_kg;
        d.diametral_inertia_kgm2 = p.disk_diametral_inertia_kgm2;
        d.polar_inertia_kgm2 = p.disk_polar_inertia_kgm2;
    }
    for e in &mut r.elements {
        e.outer_diameter_m *= p.shaft_diameter_scale;
        e.inner_diameter_m *= p.shaft_diameter_scale;
    }
    for b in &mut r.bearings {
        *b = Bearing::isotropic(
            b.node,
            p.bearing_stiffness_n_per_m,
            p.bearing_damping_ns_per_m,
        );
    }
    r.structural_damping = StructuralDamping {
        alpha_per_s: p.rotor_alpha_per_s,
        beta_s: p.rotor_beta_s,
        modal_ratio: 0.0,
    };
    if p.mounting == Mounting::PedestalsOnFrame {
        let pedestal = SupportMass::tuned(
            p.pedestal_mass_kg,
            p.pedestal_freq_hz,
            p.pedestal_damping_ratio,
        );
        r.pedestals = vec![pedestal; r.bearings.len()];
        for (i, b) in r.bearings.iter_mut().enumerate() {
            b.pedestal = Some(i);
        }
        r.frame = Some(SupportMass::tuned(
            p.frame_mass_kg,
            p.frame_freq_hz,
            p.frame_damping_ratio,
        ));
    }
    r
}

fn boundary_condition(bc: generators::BoundaryCondition) -> BoundaryCondition {
    match bc {
        generators::BoundaryCondition::ClampedFree => BoundaryCondition::ClampedFree,
        generators::BoundaryCondition::ClampedClamped => BoundaryCondition::ClampedClamped,
        generators::BoundaryCondition::SimplySupported => BoundaryCondition::SimplySupported,
    }
}

/// The casing of a flexible scenario: the default mesh and material, the
/// sampled bore, wall, length, end conditions and damping. The bore does
/// not depend on the clearance (the disk rim does, [`ScenarioParams::disk_radius_m`]),
/// so scenarios of one casing family share one reduced model
/// ([`crate::model::casing::reduced_casing`]).
pub fn casing_params(p: &ScenarioParams) -> CasingParams {
    CasingParams {
        inner_radius_m: p.casing_inner_radius_m,
        thickness_m: p.casing_thickness_m,
        length_m: p.casing_length_m,
        bc: boundary_condition(p.casing_boundary_condition),
        damping_ratio: p.casing_damping_ratio,
        circumferential_elements: p.casing_circumferential_elements,
        ..CasingParams::default()
    }
}

/// Ring node recorded by the solver as the casing signal: the first casing
/// sensor node (the solver records one node; see [`crate::pipeline`]).
pub fn solver_probe_node(recipe: &Recipe) -> usize {
    recipe.sensors.casing_nodes.first().copied().unwrap_or(0)
}

/// The solver scenario of `p` under `recipe`: the paper rotor with the
/// sampled disk (rim radius = bore − clearance), shaft scale and bearings; the rigid ring (support
/// stiffness = the contact stiffness) or the flexible casing; start and
/// step from the recipe; at least `settle_s` of settling, at most
/// `max_duration_s`, and an analysis window long enough for the record and
/// its filter margins. The breach bound is the clearance, as in
/// `rubgen simulate`.
pub fn rub_scenario(p: &ScenarioParams, recipe: &Recipe, extent: &SimExtent) -> RubScenario {
    let geometry = ClearanceGeometry::eccentric(p.eccentricity_m, p.eccentricity_angle_rad);
    let stator = match p.model {
        Model::RigidRing => Stator::RigidRing(RigidRing {
            stiffness_n_per_m: p.contact_stiffness_n_per_m,
            clearance_m: p.clearance_m,
            friction: Friction::coulomb(p.friction_coefficient),
            geometry,
        }),
        Model::Flexible => {
            let mut casing =
                FlexibleCasing::with_defaults(casing_params(p), p.friction_coefficient, geometry);
            casing.contact_stiffness_n_per_m = p.contact_stiffness_n_per_m;
            casing.probe_node = solver_probe_node(recipe);
            Stator::FlexibleCasing(casing)
        }
    };
    let sim = &recipe.simulation;
    let window_s = extent.needed_samples() as f64 * sim.dt_s;
    RubScenario::builder(rotor(p), stator, p.speed_hz)
        .unbalance_kgm(p.unbalance_kgm)
        .unbalance_phase_rad(p.unbalance_phase_rad)
        .integration(Integration {
            dt_s: sim.dt_s,
            min_settle_s: sim.settle_s,
            max_duration_s: sim.max_duration_s,
            analysis_revolutions: (window_s * p.speed_hz).ceil() as usize + 1,
            start: Start::Auto,
            ..Integration::default()
        })
        .clearance_m(p.clearance_m)
        .build()
}

/// `scenario` (of `p` under `recipe`, [`rub_scenario`]) with the ambient
/// force on its frame, when it has a frame and the recipe a positive
/// ambient level: the band-limited Gaussian force of
/// [`generators::ambient::ambient_force`] over the whole run on the
/// solver's grid, drawn from the candidate's own `Purpose::Ambient` stream.
/// Kept apart from [`rub_scenario`] so that severity screening, which
/// builds many scenarios per slot, does not synthesise it.
pub fn with_ambient(mut scenario: RubScenario, p: &ScenarioParams, recipe: &Recipe) -> RubScenario {
    if scenario.rotor.frame.is_none() || p.ambient_force_rms_n <= 0.0 {
        return scenario;
    }
    let dt_s = scenario.integration.dt_s;
    let n = (scenario.integration.max_duration_s / dt_s).ceil() as usize + 2;
    let mut rng = stream_for_attempt(recipe.seed, Purpose::Ambient, p.scenario_index, p.attempt);
    let samples = generators::ambient::ambient_force(
        p.ambient_force_rms_n,
        recipe.foundation.ambient_band_hz,
        n,
        dt_s,
        &mut rng,
    );
    scenario.frame_load = Some(Arc::new(FrameLoad::from_samples(dt_s, samples)));
    scenario
}

#[cfg(test)]
mod tests {
    use super::*;
    use generators::{RecipeBook, Sampler};

    fn first_rotor(toml_text: &str) -> Rotor {
        let book = RecipeBook::from_toml_str(toml_text, "test.toml").unwrap();
        let recipe = book.get("r").unwrap();
        rotor(&Sampler::new(recipe).sample(0))
    }

    /// The recipe's `[rotor]` structural-damping keys reach the solver's
    /// rotor, and a recipe without them gets the default machine's.
    #[test]
    fn recipe_structural_damping_reaches_the_rotor() {
        let with = first_rotor(
            "[recipes.r]\ndescription = \"t\"\nscenarios = 1\nseed = 1\n[recipes.r.rotor]\nrotor_alpha_per_s = 2.0\nrotor_beta_s = 3e-3\n",
        );
        assert_eq!(
            with.structural_damping,
            StructuralDamping {
                alpha_per_s: 2.0,
                beta_s: 3e-3,
                modal_ratio: 0.0
            }
        );
        let without = first_rotor("[recipes.r]\ndescription = \"t\"\nscenarios = 1\nseed = 1\n");
        assert_eq!(
            without.structural_damping,
            Rotor::default_machine().structural_damping
        );
    }

    /// A recipe on pedestals on a frame gives every bearing its own
    /// pedestal and a frame, each with k = m(2πf)² and c = 2ζ√(km) of the
    /// sampled mass, frequency and damping ratio; the default is rigid
    /// ground.
    #[test]
    fn recipe_foundation_reaches_the_rotor() {
        let r = first_rotor(
            "[recipes.r]\ndescription = \"t\"\nscenarios = 1\nseed = 1\n[recipes.r.foundation]\nmounting = \"pedestals-on-frame\"\npedestal_mass_kg = 30.0\npedestal_freq_hz = 200.0\npedestal_damping_ratio = 0.05\nframe_mass_kg = 100.0\nframe_freq_hz = 120.0\nframe_damping_ratio = 0.04\n",
        );
        assert_eq!(r.pedestals.len(), r.bearings.len());
        for (i, b) in r.bearings.iter().enumerate() {
            assert_eq!(b.pedestal, Some(i));
        }
        let w = std::f64::consts::TAU * 200.0;
        let p = r.pedestals[0];
        assert!((p.kxx_n_per_m - 30.0 * w * w).abs() <= 1e-9 * p.kxx_n_per_m);
        let c = 2.0 * 0.05 * (p.kxx_n_per_m * 30.0).sqrt();
        assert!((p.cxx_ns_per_m - c).abs() <= 1e-9 * c);
        let f = r.frame.expect("a frame");
        assert!((f.natural_freq_x_hz() - 120.0).abs() < 1e-9);
        let ground = first_rotor("[recipes.r]\ndescription = \"t\"\nscenarios = 1\nseed = 1\n");
        assert!(!ground.has_foundation());
    }
}
