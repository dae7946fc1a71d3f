//! A rub scenario: the rotor, what its disk rubs against, the unbalance, and
//! the integration settings; built with [`RubScenario::builder`], which sets
//! the documented defaults, and checked by [`RubScenario::validate`].
//!
//! **Clearance.** `clearance_m` is the radial gap between the disk rim and
//! the stator when concentric and at rest. It has one meaning in every
//! front end (`simulate`, `sweep`, `bench`, recipes):
//! [`RubScenarioBuilder::clearance_m`] keeps the stator where it is and sets
//! the gap — the flexible casing keeps its bore and the rubbing disk's rim
//! moves to `bore − clearance`; the rigid ring, which has no bore of its own
//! (its law reads only the gap r0), takes the gap as its r0. Without it the
//! clearance is what the rotor and stator give: the casing bore minus the
//! rim radius, or the ring's r0.

use super::defaults;
use super::error::{RubError, check};
use super::frame_load::FrameLoad;
use super::regime::RegimeSet;
use super::steady::SteadySettings;
use crate::contact::{ClearanceGeometry, Friction, RigidRing};
use crate::model::casing::CasingParams;
use crate::model::rotor::{Disk, Rotor};
use std::sync::Arc;

/// Default time step, s: 100 steps per revolution at 100 Hz and ≈ 120 steps
/// per period of the ≈ 80 Hz contact-constrained mode. V8 (halving the step)
/// is checked at this value.
pub const DEFAULT_DT_S: f64 = 1e-4;
/// Longest simulated duration accepted, s: the recipes' bound
/// ([`generators::recipe::MAX_SIMULATED_S`]), so that a recipe the
/// validation accepts is one the solver runs.
pub const MAX_DURATION_S: f64 = generators::recipe::MAX_SIMULATED_S;

/// What the disk rubs against.
#[derive(Debug, Clone, PartialEq)]
pub enum Stator {
    /// The massless rigid ring on an elastic support (paper eqs. 9–10).
    RigidRing(RigidRing),
    /// The flexible cylindrical-shell casing with the paper's multi-node law.
    FlexibleCasing(FlexibleCasing),
}

/// The flexible casing as a rub partner.
#[derive(Debug, Clone, PartialEq)]
pub struct FlexibleCasing {
    /// Casing geometry, mesh, boundary conditions, damping, cut-off.
    pub params: CasingParams,
    /// Contact stiffness per ring node k_c, N/m (paper: the multi-node law's k_casing).
    pub contact_stiffness_n_per_m: f64,
    /// Friction law.
    pub friction: Friction,
    /// Position of the casing centre.
    pub geometry: ClearanceGeometry,
    /// Ring node recorded as the "stator node" signal.
    pub probe_node: usize,
    /// Casing modes kept as dynamic states below this frequency, Hz (the
    /// rest enter through the residual flexibility).
    pub solver_cutoff_hz: f64,
}

impl FlexibleCasing {
    /// The casing `params` with the default contact stiffness
    /// ([`defaults::CONTACT_STIFFNESS_N_PER_M`]), Coulomb friction `mu`,
    /// the clearance `geometry`, the default probe node (a quarter of the
    /// ring from node 0), and the casing's own solver cut-off.
    pub fn with_defaults(params: CasingParams, mu: f64, geometry: ClearanceGeometry) -> Self {
        FlexibleCasing {
            solver_cutoff_hz: params.cutoff_hz,
            probe_node: (params.circumferential_elements as f64
                * defaults::PROBE_NODE_FRACTION_OF_RING)
                .round() as usize,
            params,
            contact_stiffness_n_per_m: defaults::CONTACT_STIFFNESS_N_PER_M,
            friction: Friction::coulomb(mu),
            geometry,
        }
    }
}

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// From rest (zero displacement and velocity).
    Rest,
    /// From the linear (contact-free) unbalance steady state.
    LinearSteadyState,
    /// From the linear steady state when its orbit stays within
    /// [`AUTO_START_GAP_FRACTION`] of the smallest gap (no transient to wait
    /// for when the run does not rub). Otherwise from the exact steady orbit
    /// of the unbalance scaled down until it fits, with the unbalance then
    /// growing to its full value over
    /// [`crate::solve::rub::AUTO_START_RAMP_S`] (a raised cosine,
    /// [`crate::solve::rub::UnbalanceRamp`]): the orbit grows into the
    /// casing over several decay times, instead of the impact of a start
    /// from rest at full speed, or a start already deep inside the casing.
    /// The analysis window starts after the ramp.
    Auto,
}

/// Share of the smallest gap the scaled linear orbit of [`Start::Auto`] may reach.
pub const AUTO_START_GAP_FRACTION: f64 = 0.9;

/// Time-integration settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integration {
    /// Fixed step, s.
    pub dt_s: f64,
    /// Initial condition.
    pub start: Start,
    /// Minimum simulated time before steady state may be declared, s.
    pub min_settle_s: f64,
    /// Maximum simulated time, s (the analysis window ends here at the latest).
    pub max_duration_s: f64,
    /// Length of the analysis window, revolutions (the paper shows 30).
    pub analysis_revolutions: usize,
    /// Steady-state detector.
    pub steady: SteadySettings,
    /// Stop the run with [`RubError::NotWanted`] as soon as its analysis
    /// window rules out every regime of this set (a rejection-balanced
    /// dataset's candidate that can no longer be kept); [`RegimeSet::ALL`],
    /// the default, never stops.
    pub give_up_unless: RegimeSet,
}

impl Integration {
    /// The defaults, run for at most `max_duration_s`, and settling for at
    /// most half of it (so that a short run still has a window to analyse).
    pub fn up_to(max_duration_s: f64) -> Self {
        let d = Integration::default();
        Integration {
            min_settle_s: d.min_settle_s.min(0.5 * max_duration_s.max(0.0)),
            max_duration_s,
            ..d
        }
    }
}

impl Default for Integration {
    /// dt = 1e-4 s, start with [`Start::Auto`] (a contact-free run starts on
    /// its exact steady state, so it is exactly periodic from the first
    /// revolution and labelled so; a rubbing run approaches the casing
    /// gently; above the first critical speed a rubbing branch can coexist
    /// with the contact-free one, and `Start::Rest` reaches it more often —
    /// see docs/calibration.md), settle at least 1 s (about three decay
    /// times of the paper rotor's ≈1 %-damped first mode), at most 20 s,
    /// then a 30-revolution window.
    fn default() -> Self {
        Integration {
            dt_s: DEFAULT_DT_S,
            start: Start::Auto,
            min_settle_s: 1.0,
            max_duration_s: 20.0,
            analysis_revolutions: 30,
            steady: SteadySettings::default(),
            give_up_unless: RegimeSet::ALL,
        }
    }
}

/// One rub scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct RubScenario {
    /// The rotor.
    pub rotor: Rotor,
    /// Node of the rubbing disk (its rim radius comes from the rotor's disk).
    pub disk_node: usize,
    /// Constant spin speed, Hz.
    pub speed_hz: f64,
    /// Unbalance at the disk, kg·m.
    pub unbalance_kgm: f64,
    /// Angular position of the unbalance at t = 0, rad.
    pub unbalance_phase_rad: f64,
    /// What the disk rubs against.
    pub stator: Stator,
    /// Integration settings.
    pub integration: Integration,
    /// Penetration beyond which the run stops as a casing breach, m
    /// (default: the radial clearance, i.e. a whirl radius of twice it).
    pub breach_penetration_m: f64,
    /// A known force history on the frame (the ambient vibration of the
    /// machine's surroundings), `None` for none. Needs a rotor on a frame.
    pub frame_load: Option<Arc<FrameLoad>>,
}

impl RubScenario {
    /// Check every parameter; errors name the parameter and its range.
    pub fn validate(&self) -> Result<(), RubError> {
        self.rotor
            .validate("rotor")
            .map_err(crate::solve::SolveError::from)?;
        check("speed_hz", self.speed_hz, 1e-3, 1e4)?;
        check("unbalance_kgm", self.unbalance_kgm, 0.0, 1e3)?;
        check("unbalance_phase_rad", self.unbalance_phase_rad, -1e3, 1e3)?;
        let i = &self.integration;
        check("dt_s", i.dt_s, 1e-7, 1e-2)?;
        check("max_duration_s", i.max_duration_s, i.dt_s, MAX_DURATION_S)?;
        check("min_settle_s", i.min_settle_s, 0.0, i.max_duration_s)?;
        if self.disk().is_none() {
            return Err(RubError::InvalidParameter {
                name: "disk_node".into(),
                value: self.disk_node.to_string(),
                allowed: "the node of one of the rotor's disks".into(),
            });
        }
        match &self.stator {
            Stator::RigidRing(ring) => {
                check("ring.stiffness_n_per_m", ring.stiffness_n_per_m, 0.0, 1e12)?;
                check("clearance_m", ring.clearance_m, 1e-6, 1.0)?;
                check_friction(&ring.friction)?;
                check(
                    "eccentricity_m",
                    ring.geometry.eccentricity_m,
                    0.0,
                    ring.clearance_m,
                )?;
            }
            Stator::FlexibleCasing(c) => {
                c.params.validate()?;
                let disk_radius_m = self.disk_radius_m();
                let clearance = c.params.inner_radius_m - disk_radius_m;
                if clearance <= 0.0 {
                    return Err(RubError::InvalidParameter {
                        name: "clearance_m".into(),
                        value: clearance.to_string(),
                        allowed: format!(
                            "a positive gap between the casing bore {} m and the disk rim \
                             (radius {disk_radius_m} m)",
                            c.params.inner_radius_m
                        ),
                    });
                }
                check(
                    "contact_stiffness_n_per_m",
                    c.contact_stiffness_n_per_m,
                    0.0,
                    1e12,
                )?;
                check_friction(&c.friction)?;
                check("eccentricity_m", c.geometry.eccentricity_m, 0.0, clearance)?;
                check(
                    "probe_node",
                    c.probe_node as f64,
                    0.0,
                    (c.params.circumferential_elements - 1) as f64,
                )?;
                check("solver_cutoff_hz", c.solver_cutoff_hz, 1.0, 1e6)?;
            }
        }
        check("breach_penetration_m", self.breach_penetration_m, 0.0, 10.0)?;
        if let Some(load) = &self.frame_load {
            if self.rotor.frame.is_none() {
                return Err(RubError::InvalidParameter {
                    name: "frame_load".into(),
                    value: "a force history".into(),
                    allowed: "none on a rotor without a frame (the load acts on the frame)".into(),
                });
            }
            check("frame_load.dt_s", load.dt_s(), 1e-9, 1.0)?;
        }
        Ok(())
    }

    /// Radial clearance between the disk rim and the stator when
    /// concentric, m: the rigid ring's r0, or the casing's inner radius minus
    /// the disk radius.
    pub fn clearance_m(&self) -> f64 {
        match &self.stator {
            Stator::RigidRing(r) => r.clearance_m,
            Stator::FlexibleCasing(c) => {
                let disk_radius_m = self.disk_radius_m();
                c.params.inner_radius_m - disk_radius_m
            }
        }
    }

    /// Smallest radial gap between the disk rim and the stator at rest, m
    /// (clearance minus eccentricity).
    pub fn min_gap_m(&self) -> f64 {
        let eccentricity_m = match &self.stator {
            Stator::RigidRing(r) => r.geometry.eccentricity_m,
            Stator::FlexibleCasing(c) => c.geometry.eccentricity_m,
        };
        self.clearance_m() - eccentricity_m
    }
}

fn check_friction(f: &Friction) -> Result<(), RubError> {
    check("friction.coefficient", f.coefficient, 0.0, 10.0)?;
    check(
        "friction.regularisation_m_per_s",
        f.regularisation_m_per_s,
        0.0,
        10.0,
    )
}

impl RubScenario {
    /// Start building the scenario of `rotor` rubbing on `stator` at the
    /// constant spin speed `speed_hz`. Defaults, each replaceable on the
    /// builder: the rotor's first disk rubs; the unbalance is
    /// [`defaults::UNBALANCE_KGM`] at phase 0; [`Integration::default`];
    /// the breach bound is the radial clearance (a whirl radius of twice
    /// the clearance).
    pub fn builder(rotor: Rotor, stator: Stator, speed_hz: f64) -> RubScenarioBuilder {
        RubScenarioBuilder {
            disk_node: rotor.disks.first().map_or(0, |d| d.node),
            rotor,
            stator,
            speed_hz,
            unbalance_kgm: defaults::UNBALANCE_KGM,
            unbalance_phase_rad: 0.0,
            integration: Integration::default(),
            clearance_m: None,
            breach_penetration_m: None,
            frame_load: None,
        }
    }
}

/// Builder of a [`RubScenario`] (see [`RubScenario::builder`]); the only
/// way the front ends make one, so every default lives here.
#[derive(Debug, Clone)]
#[must_use = "a builder does nothing until `build` is called"]
pub struct RubScenarioBuilder {
    rotor: Rotor,
    stator: Stator,
    speed_hz: f64,
    disk_node: usize,
    unbalance_kgm: f64,
    unbalance_phase_rad: f64,
    integration: Integration,
    clearance_m: Option<f64>,
    breach_penetration_m: Option<f64>,
    frame_load: Option<Arc<FrameLoad>>,
}

impl RubScenarioBuilder {
    /// The rubbing disk, by its rotor node (default: the first disk's).
    pub fn disk_node(mut self, node: usize) -> Self {
        self.disk_node = node;
        self
    }

    /// Unbalance at the disk, kg·m.
    pub fn unbalance_kgm(mut self, kgm: f64) -> Self {
        self.unbalance_kgm = kgm;
        self
    }

    /// Angular position of the unbalance at t = 0, rad.
    pub fn unbalance_phase_rad(mut self, rad: f64) -> Self {
        self.unbalance_phase_rad = rad;
        self
    }

    /// Integration settings (default [`Integration::default`]).
    pub fn integration(mut self, integration: Integration) -> Self {
        self.integration = integration;
        self
    }

    /// The radial clearance, m, with the one rule of the module docs: the
    /// casing keeps its bore and the rim moves; the rigid ring takes it as r0.
    pub fn clearance_m(mut self, clearance_m: f64) -> Self {
        self.clearance_m = Some(clearance_m);
        self
    }

    /// Penetration beyond which the run stops as a casing breach, m
    /// (default: the radial clearance, as set with
    /// [`RubScenarioBuilder::clearance_m`] or else as the rotor and stator
    /// give it).
    pub fn breach_penetration_m(mut self, bound_m: f64) -> Self {
        self.breach_penetration_m = Some(bound_m);
        self
    }

    /// A known force history on the frame (default none): see
    /// [`RubScenario::frame_load`].
    pub fn frame_load(mut self, load: Option<Arc<FrameLoad>>) -> Self {
        self.frame_load = load;
        self
    }

    /// The scenario (not yet validated: [`RubScenario::validate`], which
    /// [`crate::solve::rub::simulate`] calls, names any parameter out of range).
    pub fn build(self) -> RubScenario {
        let mut sc = RubScenario {
            rotor: self.rotor,
            disk_node: self.disk_node,
            speed_hz: self.speed_hz,
            unbalance_kgm: self.unbalance_kgm,
            unbalance_phase_rad: self.unbalance_phase_rad,
            stator: self.stator,
            integration: self.integration,
            breach_penetration_m: 0.0,
            frame_load: self.frame_load,
        };
        if let Some(c) = self.clearance_m {
            sc.set_clearance_m(c);
        }
        // The clearance as given (bore − (bore − c) may differ from c in the
        // last bit), else as the rotor and stator give it.
        let clearance_m = self.clearance_m.unwrap_or_else(|| sc.clearance_m());
        sc.breach_penetration_m = self.breach_penetration_m.unwrap_or(clearance_m.max(0.0));
        sc
    }
}

impl RubScenario {
    /// Set the radial clearance by the rule of the module docs.
    fn set_clearance_m(&mut self, clearance_m: f64) {
        match &mut self.stator {
            Stator::RigidRing(ring) => ring.clearance_m = clearance_m,
            Stator::FlexibleCasing(c) => {
                let rim_m = c.params.inner_radius_m - clearance_m;
                let node = self.disk_node;
                if let Some(d) = self.rotor.disks.iter_mut().find(|d| d.node == node) {
                    d.radius_m = rim_m;
                }
            }
        }
    }

    /// The rotor as the solver builds it: on a frame, the flexible casing's
    /// shell mass rides on the frame ([`Rotor::with_frame_payload_kg`]); the
    /// rigid ring is massless. The rotor itself otherwise.
    pub fn mounted_rotor(&self) -> Rotor {
        let payload_kg = match &self.stator {
            Stator::FlexibleCasing(c) => c.params.shell_mass_kg(),
            Stator::RigidRing(_) => 0.0,
        };
        self.rotor.with_frame_payload_kg(payload_kg)
    }

    /// Rim radius of the rubbing disk, m (0 when `disk_node` names no disk,
    /// which [`RubScenario::validate`] refuses).
    pub fn disk_radius_m(&self) -> f64 {
        self.disk().map_or(0.0, |d| d.radius_m)
    }

    /// The rubbing disk.
    pub(crate) fn disk(&self) -> Option<&Disk> {
        self.rotor.disks.iter().find(|d| d.node == self.disk_node)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flexible() -> Stator {
        Stator::FlexibleCasing(FlexibleCasing::with_defaults(
            CasingParams::default(),
            0.02,
            ClearanceGeometry::concentric(),
        ))
    }

    fn ring(clearance_m: f64) -> Stator {
        Stator::RigidRing(RigidRing {
            stiffness_n_per_m: 1e7,
            clearance_m,
            friction: Friction::coulomb(0.02),
            geometry: ClearanceGeometry::concentric(),
        })
    }

    #[test]
    fn builder_defaults_are_the_documented_ones() {
        let rotor = Rotor::paper_default();
        let sc = RubScenario::builder(rotor.clone(), ring(0.01), 70.0).build();
        assert_eq!(sc.disk_node, rotor.disks[0].node);
        assert_eq!(sc.unbalance_kgm, defaults::UNBALANCE_KGM);
        assert_eq!(sc.unbalance_phase_rad, 0.0);
        assert_eq!(sc.integration, Integration::default());
        assert_eq!(sc.breach_penetration_m, 0.01);
        assert_eq!(sc.rotor, rotor);
        sc.validate().unwrap();
    }

    /// The casing keeps its bore, the rim moves, and the breach bound
    /// follows the clearance as given.
    #[test]
    fn clearance_moves_the_rim_inside_the_casing() {
        let sc = RubScenario::builder(Rotor::paper_default(), flexible(), 70.0)
            .clearance_m(0.012)
            .build();
        let Stator::FlexibleCasing(c) = &sc.stator else {
            unreachable!()
        };
        assert_eq!(
            c.params.inner_radius_m,
            CasingParams::default().inner_radius_m
        );
        assert_eq!(sc.disk_radius_m(), c.params.inner_radius_m - 0.012);
        assert!((sc.clearance_m() - 0.012).abs() < 1e-15);
        assert_eq!(sc.breach_penetration_m, 0.012);
    }

    /// The rigid ring takes the clearance as r0; the rim keeps its radius.
    #[test]
    fn clearance_is_the_rigid_rings_r0() {
        let rotor = Rotor::paper_default();
        let sc = RubScenario::builder(rotor.clone(), ring(0.01), 70.0)
            .clearance_m(0.007)
            .build();
        assert_eq!(sc.clearance_m(), 0.007);
        assert_eq!(sc.disk_radius_m(), rotor.disks[0].radius_m);
        assert_eq!(sc.breach_penetration_m, 0.007);
    }

    /// Without a clearance the gap is what the rotor and casing give, and
    /// an explicit breach bound is kept whatever the clearance.
    #[test]
    fn clearance_from_the_geometry_and_explicit_breach_bound() {
        let rotor = Rotor::paper_default();
        let bore_m = CasingParams::default().inner_radius_m;
        let sc = RubScenario::builder(rotor.clone(), flexible(), 70.0).build();
        assert_eq!(sc.clearance_m(), bore_m - rotor.disks[0].radius_m);
        assert_eq!(sc.breach_penetration_m, sc.clearance_m());
        let sc = RubScenario::builder(rotor, flexible(), 70.0)
            .breach_penetration_m(0.05)
            .clearance_m(0.008)
            .build();
        assert_eq!(sc.breach_penetration_m, 0.05);
    }

    #[test]
    fn a_clearance_beyond_the_bore_is_refused_by_name() {
        let sc = RubScenario::builder(Rotor::paper_default(), flexible(), 70.0)
            .clearance_m(-0.001)
            .build();
        let e = sc.validate().unwrap_err().to_string();
        assert!(e.starts_with("clearance_m = "), "{e}");
    }
}
