//! Errors of the rub simulation.

use crate::model::casing::CasingError;
use crate::solve::SolveError;
use crate::solve::propagator::PropagatorError;

/// Why a rub simulation was refused or stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RubError {
    /// A scenario parameter is outside its range (refused before any work).
    #[error("{name} = {value} is not allowed: expected {allowed}")]
    InvalidParameter {
        /// Parameter name with its unit.
        name: String,
        /// The offending value.
        value: String,
        /// The allowed range.
        allowed: String,
    },
    /// The linear model could not be built.
    #[error(transparent)]
    Model(#[from] SolveError),
    /// The casing parameters are invalid or its model could not be built.
    #[error(transparent)]
    Casing(#[from] CasingError),
    /// The linear system could not be diagonalised.
    #[error(transparent)]
    Propagator(#[from] PropagatorError),
    /// The state became non-finite.
    #[error("integration diverged at t = {time_s:.6} s (non-finite state)")]
    NonFinite {
        /// Time of the failure, s.
        time_s: f64,
    },
    /// The disk went through the casing: a penetration beyond the physical
    /// bound is not a rub regime but a casing breach (README, "Simulating one
    /// rub scenario").
    #[error(
        "casing breach at t = {time_s:.4} s: penetration {penetration_m:.4} m exceeds the bound {bound_m:.4} m (whirl radius {whirl_radius_m:.4} m)"
    )]
    CasingBreach {
        /// Time of the breach, s.
        time_s: f64,
        /// Penetration reached, m.
        penetration_m: f64,
        /// The bound, m.
        bound_m: f64,
        /// Disk whirl radius at the breach, m.
        whirl_radius_m: f64,
    },
    /// The analysis window ruled out every regime the run was wanted for
    /// ([`crate::solve::rub::Integration::give_up_unless`]); not a failure.
    #[error("stopped at t = {time_s:.4} s: the analysis window rules out every wanted regime")]
    NotWanted {
        /// Time of the stop, s.
        time_s: f64,
    },
}

impl RubError {
    /// True when the error is caused by the user's input (exit code 2).
    pub fn is_invalid_input(&self) -> bool {
        match self {
            RubError::InvalidParameter { .. } => true,
            RubError::Model(e) => e.is_invalid_input(),
            RubError::Casing(e) => !matches!(e, CasingError::Linalg { .. }),
            _ => false,
        }
    }
}

/// Check that `value` is finite and in `[lo, hi]`.
pub(crate) fn check(name: &str, value: f64, lo: f64, hi: f64) -> Result<(), RubError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(RubError::InvalidParameter {
            name: name.into(),
            value: value.to_string(),
            allowed: format!("a finite value in [{lo}, {hi}]"),
        })
    }
}
