//! The indicator benchmark (`rubgen bench-indicators`), its metrics, and the
//! README's indicator table.
//!
//! One test binary per area (linking each binary costs time on a 2-core
//! machine); each module is one former test file, named after its
//! reference case.

mod cli;
#[path = "../common_bench/mod.rs"]
mod common_bench;
#[path = "../common_generate/mod.rs"]
mod common_generate;
mod metrics;
mod readme;
