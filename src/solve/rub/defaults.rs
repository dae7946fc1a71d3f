//! Scenario defaults of the rub simulation, in one place, each with its
//! reason. The paper gives the contact law's parameters only for its
//! rigid-ring comparison (section 3.5: k = 1e7 N/m, μ = 0.1, r0 = 10 mm);
//! it gives no unbalance and no rotor damping besides the bearings'. The
//! defaults take the paper's μ = 0.1 on the default machine
//! ([`crate::model::rotor::Rotor::default_machine`], whose shaft damping is
//! chosen from the whirl-balance law). docs/calibration.md (study 10) has
//! the table of every paper row against these defaults.

/// Contact stiffness per ring node, N/m: the paper's k_casing (section 3.5).
/// With one node in contact in series with the default casing's 2.0e7 N/m
/// point stiffness it gives 6.7e6 N/m (see
/// [`crate::model::casing::params::defaults::THICKNESS_M`]).
pub const CONTACT_STIFFNESS_N_PER_M: f64 = 1e7;
/// Friction coefficient: the paper's μ = 0.1 (section 3.5). On the
/// paper's rotor with its bearing damping alone (ζ₁ ≈ 1.1 %) it ends in
/// dry-whip backward whirl (a casing breach) at most speeds; on the default
/// machine (ζ₁ ≈ 5.4 %) the whirl-balance law puts its backward whirl at
/// ≈ 80 Hz and the rub stays bounded from 30 to 100 Hz at 0.25 kg·m
/// (docs/calibration.md, study 10).
pub const FRICTION_COEFFICIENT: f64 = 0.1;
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
