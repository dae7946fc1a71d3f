//! The command line: `features`, the rotor flags, `simulate`'s refusals of bad
//! input, `sweep`.
//!
//! One test binary per area (linking each binary costs time on a 2-core
//! machine); each module is one former test file, named after its
//! reference case.

mod features;
mod rotor;
mod simulate_bad_input;
mod sweep;
