//! Linear solvers of the rotor model: complex modes, Campbell diagram,
//! critical speeds, frequency-domain unbalance response.

pub mod campbell;
pub mod critical_speeds;
pub mod dot;
mod error;
pub mod harmonic;
pub mod modal;
pub mod propagator;
pub mod rub;
pub mod small_lu;

pub use campbell::{Branch, Campbell, campbell};
pub use critical_speeds::{CriticalSpeeds, critical_speeds};
pub use error::SolveError;
pub use harmonic::{NodeResponse, Unbalance, node_response, unbalance_response};
pub use modal::{Mode, Whirl, mac, modes};
