//! The solvers: the linear rotor's complex modes, Campbell diagram,
//! critical speeds and frequency-domain unbalance response; the exact
//! modal propagator of the time integration; and, in [`rub`], the
//! nonlinear rub-impact simulation that couples the rotor to its stator.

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
pub use critical_speeds::{
    CriticalDamping, CriticalSpeeds, critical_damping, critical_speeds, grid_points_up_to,
};
pub use error::SolveError;
pub use harmonic::{NodeResponse, Unbalance, node_response, unbalance_response};
pub use modal::{Mode, Whirl, foundation_energy_share, mac, modes};

/// Make faer's dense linear algebra run sequentially, process-wide.
///
/// faer parallelises its factorisations over the current rayon pool by
/// default, which makes the last bits of every eigensolve depend on the
/// thread count (measured: sweep results differing at 1e-13 between 1 and
/// 2 threads). rubgen's results must not depend on it, so linear algebra
/// runs sequentially and parallelism is across scenarios only. This is the
/// one place the setting is made; the binary calls it at start-up (for
/// every command), and [`rub::simulate`] calls it for library users.
pub fn sequential_linear_algebra() {
    faer::set_global_parallelism(faer::Par::Seq);
}
