//! [`Recipe::validate`]: every rule a recipe must meet before any work, each
//! refusal naming the key, the value, the allowed range and the reason.
//! The rules live in one file per part of the recipe; [`rules`] holds the
//! shared building blocks and [`limits`] the public limits.

mod balance;
mod limits;
mod measurement;
mod parameters;
mod rules;
mod timing;

pub use limits::{
    ALIAS_FREE_ORDERS, MAX_SIMULATED_S, MIN_STEPS_PER_REVOLUTION, MIN_WINDOW_REVOLUTIONS,
};

use crate::error::Problem;
use crate::recipe::Recipe;

impl Recipe {
    /// Checks every rule; the first problem found is returned.
    pub fn validate(&self) -> Result<(), Problem> {
        self.validate_header()?;
        self.validate_parameters()?;
        self.validate_geometry()?;
        self.validate_timing()?;
        self.validate_sensors()?;
        self.validate_noise()?;
        self.validate_balance()
    }
}
