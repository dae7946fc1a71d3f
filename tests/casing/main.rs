//! The flexible casing: shell elements, mesh and cyclic symmetry, parameters,
//! the reduction, against plate and shell theory (V3, V4).
//!
//! One test binary per area (linking each binary costs time on a 2-core
//! machine); each module is one former test file, named after its
//! reference case. The reduced-casing cache tests are binaries of their own
//! (tests/casing_cache.rs, tests/casing_cache_damping.rs): the cache is
//! process-wide, and other tests would change its contents meanwhile.

mod cyclic;
mod element;
mod params;
mod plate;
mod reduction;
mod shell_theory;
