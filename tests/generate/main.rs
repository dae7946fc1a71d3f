//! `rubgen generate`: scenario building, bad input, class balance, determinism
//! across threads and shards, the noise floor, resume; and the defaults the
//! generator and solver crates share; one dataset per output directory and
//! the built-in recipes.
//!
//! One test binary per area (linking each binary costs time on a 2-core
//! machine); each module is one former test file, named after its
//! reference case.

mod bad_input;
mod balance;
#[path = "../common_generate/mod.rs"]
mod common_generate;
mod defaults_agree;
mod determinism;
mod fixture_pins;
mod noise_floor;
mod out_dir;
mod resume;
mod scenario_build;
mod slurm_script;
