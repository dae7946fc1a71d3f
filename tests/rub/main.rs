//! The coupled rub simulation: contact state, continuation, the linear and
//! Jeffcott references (V5, V6), the energy balance (V7), time-step convergence
//! (V8), the paper's regimes (V9-V11), the whirl-balance law of friction
//! whirl.
//!
//! One test binary per area (linking each binary costs time on a 2-core
//! machine); each module is one former test file, named after its
//! reference case.

#[path = "../common/mod.rs"]
mod common;
#[path = "../common_regimes/mod.rs"]
mod common_regimes;
mod contact_state;
mod continuation;
mod eccentric_regimes;
mod energy_balance;
mod foundation;
mod friction_regularisation;
mod give_up;
mod linear_and_jeffcott;
mod paper_regimes;
mod time_step;
mod whirl_balance;
