//! Scenario defaults of the rub simulation, in one place, each with its
//! reason. The paper gives the contact law's parameters only for its
//! rigid-ring comparison (section 3.5: k = 1e7 N/m, μ = 0.1, r0 = 10 mm);
//! it gives no unbalance. These defaults are **provisional**: the paper's
//! ≈ 80 Hz asynchronous component (validation V9) is not yet reproduced at
//! its μ = 0.1, since with its lightly damped bearings many speeds end in
//! dry-whip backward whirl, which the solver reports as a casing breach
//! (docs/calibration.md records the studies and why).

/// Contact stiffness per ring node, N/m: the paper's k_casing (section 3.5).
/// With one node in contact in series with the default casing's 2.0e7 N/m
/// point stiffness it gives 6.7e6 N/m (see
/// [`crate::model::casing::params::defaults::THICKNESS_M`]).
pub const CONTACT_STIFFNESS_N_PER_M: f64 = 1e7;
/// Friction coefficient. The paper gives μ = 0.1 for its rigid-ring
/// comparison only (section 3.5). With the paper's lightly damped bearings
/// μ = 0.1 ends in dry-whip backward whirl (a casing breach) at every speed
/// from 47 to 100 Hz at 0.25 kg·m on the default casing, while μ = 0.02 keeps
/// the rub bounded there (docs/calibration.md, study 1); the critical μ of
/// the rigid ring is ≈ 0.02 as well. Provisional.
pub const FRICTION_COEFFICIENT: f64 = 0.02;
/// Unbalance, kg·m. The default rotor's linear 1X response is ≈ 0.045 m per
/// kg·m at 70 Hz (`rubgen unbalance`), so contact through the 10 mm
/// clearance at 70 Hz needs ≈ 0.22 kg·m; 0.25 kg·m reaches the casing from
/// just below the first critical speed upwards, as in the paper's sweep.
pub const UNBALANCE_KGM: f64 = 0.25;
/// Rigid-ring support stiffness, N/m (paper section 3.5).
pub const RING_STIFFNESS_N_PER_M: f64 = 1e7;
/// Radial clearance between the disk rim and the stator, m: the paper's
/// 10 mm (section 3.5, r0 = 10 mm; the default casing bore 0.200 m less the
/// default rim 0.190 m). One meaning for both stators: see
/// [`crate::solve::rub::scenario`].
pub const CLEARANCE_M: f64 = 0.010;
/// Casing ring node recorded as the stator signal: the node at 90° (+y),
/// since the paper plots y-direction responses.
pub const PROBE_NODE_FRACTION_OF_RING: f64 = 0.25;
