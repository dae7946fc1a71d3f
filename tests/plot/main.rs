//! `rubgen plot`: the command and every kind of picture.
//!
//! One test binary per area (linking each binary costs time on a 2-core
//! machine); each module is one former test file, named after its
//! reference case.

mod cli;
#[path = "../common_plot/mod.rs"]
mod common_plot;
mod kinds;
