//! Continuing a run at another speed from the state in which an earlier run
//! ended: a stepped speed sweep that follows one solution branch, run-up or
//! run-down, as a slow speed ramp on a test rig does, instead of starting
//! every speed afresh.
//!
//! Above the first critical speed a rubbing branch can coexist with the
//! contact-free one (docs/calibration.md); which one a run lands on depends
//! on where it starts. A run that starts from the end of the previous speed
//! stays on the branch the sweep is on until that branch ends (a jump), so
//! a run-up and a run-down together show the hysteresis of the rub
//! response (Choy & Padovan, *J. Sound Vib.* 113 (1987) 529–545, for the
//! rub jump phenomena).
//!
//! What carries over: the rotor's own state (its undamped modal coordinates
//! and their rates, which do not depend on the spin speed, see
//! [`RotorPlant::system_state`](super::rotor_plant::RotorPlant::system_state)); the
//! unbalance's angular position, so that the unbalance force turns on
//! without a jump; and for the flexible casing its modal state and the
//! contact forces of the last step. The change of speed itself is a step:
//! the gyroscopic and the unbalance terms take the new speed at once.

use super::error::RubError;
use super::scenario::{RubScenario, Stator};
use crate::model::casing::CasingParams;
use crate::model::rotor::Rotor;
use crate::solve::propagator::ModalState;

/// Where a run ended, to continue from ([`crate::solve::rub::simulate_from`]).
#[derive(Debug, Clone, PartialEq)]
pub struct RunEnd {
    /// The rotor of the run (a continuation must use the same one).
    pub(super) rotor: Rotor,
    /// The rotor's own state z at the end.
    pub(super) rotor_state: Vec<f64>,
    /// The unbalance's angular position at the end, rad, in [−π, π].
    pub unbalance_angle_rad: f64,
    /// The stator's part.
    pub(super) stator: StatorEnd,
}

/// The stator's part of a [`RunEnd`].
#[derive(Debug, Clone, PartialEq)]
pub(super) enum StatorEnd {
    /// The rigid ring has no state of its own (its force follows from the
    /// disk's position and velocity).
    RigidRing,
    /// The casing's modal state and the last contacts (ring node, force on
    /// the disk, N), with the casing and solver cut-off they belong to.
    FlexibleCasing {
        params: CasingParams,
        solver_cutoff_hz: f64,
        casing: ModalState,
        contacts: Vec<(usize, [f64; 2])>,
    },
}

impl RunEnd {
    /// The end of a run of `rotor` whose unbalance stood at `angle_rad`
    /// (any value; wrapped here).
    pub(super) fn new(
        rotor: Rotor,
        rotor_state: Vec<f64>,
        angle_rad: f64,
        stator: StatorEnd,
    ) -> Self {
        let tau = std::f64::consts::TAU;
        let wrapped = angle_rad - tau * (angle_rad / tau).round();
        RunEnd {
            rotor,
            rotor_state,
            unbalance_angle_rad: wrapped,
            stator,
        }
    }

    /// Refuse to continue into a scenario whose rotor, stator kind or
    /// casing differ from the ended run's (its states would mean nothing
    /// there). Speed, unbalance, friction, contact stiffness and the
    /// integration settings may change.
    pub(super) fn check_fits(&self, scenario: &RubScenario) -> Result<(), RubError> {
        if self.rotor != scenario.rotor {
            return Err(mismatch("rotor", "the rotor of the ended run"));
        }
        match (&self.stator, &scenario.stator) {
            (StatorEnd::RigidRing, Stator::RigidRing(_)) => Ok(()),
            (
                StatorEnd::FlexibleCasing {
                    params,
                    solver_cutoff_hz,
                    ..
                },
                Stator::FlexibleCasing(c),
            ) => {
                if *params == c.params && *solver_cutoff_hz == c.solver_cutoff_hz {
                    Ok(())
                } else {
                    Err(mismatch(
                        "casing",
                        "the casing and solver cut-off of the ended run",
                    ))
                }
            }
            _ => Err(mismatch("stator", "a run of the same stator model")),
        }
    }
}

/// The error of a continuation that does not fit the scenario.
pub(super) fn mismatch(what: &str, allowed: &str) -> RubError {
    RubError::InvalidParameter {
        name: format!("continuation.{what}"),
        value: "the ended run's".into(),
        allowed: allowed.into(),
    }
}
