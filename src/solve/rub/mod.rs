//! The coupled rub-impact simulation: rotor + stator (rigid ring, or the
//! flexible casing) + unbalance + contact, integrated to steady state.
//!
//! * [`scenario`] — what to simulate ([`RubScenario`], built with
//!   [`RubScenario::builder`]), its defaults and its validation;
//! * [`run`] — [`simulate`] and [`simulate_from`]: the start, the stators'
//!   time loops (`rigid_ring_step`, `flexible`) and the run clock;
//! * [`GroundTruth`], [`regime`], [`rub_class`], [`periodicity`],
//!   [`async_component`] —
//!   the labels of a run;
//! * [`defaults`] — the rub defaults, each with its reason.
//!
//! This file only declares the modules and re-exports their public items.

pub mod async_component;
mod casing_plant;
mod continuation;
pub mod defaults;
mod error;
mod flexible;
pub mod frame_load;
pub mod frame_load_response;
mod ground_truth;
mod history;
mod low_rank_jacobian;
mod newton;
pub mod periodicity;
mod recorder;
pub mod regime;
mod rigid_ring_step;
mod rotor_plant;
pub mod rub_class;
pub mod run;
pub mod scenario;
mod steady;
pub mod unbalance_ramp;

pub use async_component::AsyncComponent;
pub use casing_plant::CasingPlant;
pub use continuation::RunEnd;
pub use error::RubError;
pub use frame_load::FrameLoad;
pub use frame_load_response::FrameLoadResponse;
pub use ground_truth::{GroundTruth, WHIRL_DIRECTION_SHARE, WhirlDirection, ground_truth};
pub use history::{History, Sample};
pub use periodicity::Periodicity;
pub use regime::{Regime, RegimeSet};
pub use rotor_plant::{FoundationMotion, RotorPlant};
pub use rub_class::{RubClass, RubSeverity};
pub use run::{RubRun, RunStats, simulate, simulate_from};
pub use scenario::{
    AUTO_START_GAP_FRACTION, DEFAULT_DT_S, FlexibleCasing, Integration, MAX_DURATION_S,
    RubScenario, RubScenarioBuilder, Start, Stator,
};
pub use steady::{SteadyDetector, SteadySettings};
pub use unbalance_ramp::{AUTO_START_RAMP_S, UnbalanceRamp};
