//! Time stepping against the flexible casing: at each step the rub forces of
//! every ring node inside the disk rim are solved together, implicitly, at
//! the end of the step (paper eqs. 1–6 with the disk and the casing both
//! responding to the forces within the step).
//!
//! * [`residual`]: the step's unknowns (the active nodes' forces on the
//!   disk), the residual R(x) = x − F(x) and its Jacobians;
//! * [`set_newton`]: Newton on one active set;
//! * [`active_set`]: the active set grown over the candidate nodes;
//! * [`search`]: the candidates near the rim, the bound that proves the
//!   search complete and its widening, the step's contacts;
//! * [`contact_state`]: the step's largest penetration and normal force;
//! * [`run_loop`]: the time loop, the recorded samples, the end state.

mod active_set;
mod contact_state;
mod residual;
mod run_loop;
mod search;
mod set_newton;

pub(super) use run_loop::{FlexibleRun, run};
