//! The linear orbit-to-gap ratio ρ of a scenario: how far the rotor's
//! linear unbalance response would reach into the clearance if there were
//! no casing. ρ < 1: the linear orbit stays inside the smallest gap; ρ > 1:
//! it would reach the casing. It is the main predictor of the rub regime
//! (together with friction and speed; `docs/dataset.md` shows the measured
//! class mix per band) and costs one frequency-domain solve of the rotor
//! ([`crate::solve::harmonic`]), so rejection balancing uses it to screen
//! draws before simulating them. It is recorded on every row as
//! `linear_orbit_gap_ratio`; the labels never depend on it.

use crate::model::rotor::DOFS_PER_NODE;
use crate::solve::harmonic::{Unbalance, node_response, unbalance_response_dofs};
use crate::solve::rub::RubScenario;
use faer::c64;

/// ρ = (major semi-axis of the disk's linear steady-state unbalance orbit,
/// relative to the frame that carries the stator when there is one)
/// / (smallest radial gap between disk and stator at rest). `None` when the
/// rotor's response cannot be solved or the gap is not positive.
pub fn linear_orbit_gap_ratio(scenario: &RubScenario) -> Option<f64> {
    let gap_m = scenario.min_gap_m();
    if gap_m.is_nan() || gap_m <= 0.0 {
        return None;
    }
    let unbalance = Unbalance {
        node: scenario.disk_node,
        magnitude_kgm: scenario.unbalance_kgm,
        phase_rad: scenario.unbalance_phase_rad,
    };
    let rotor = scenario.mounted_rotor();
    let q =
        unbalance_response_dofs(&rotor, &rotor.matrices(), &unbalance, scenario.speed_hz).ok()?;
    let disk = DOFS_PER_NODE * scenario.disk_node;
    let frame = |axis: usize| {
        rotor
            .frame_x_dof()
            .map_or(c64::new(0.0, 0.0), |f| q[f + axis])
    };
    let relative = node_response(
        scenario.speed_hz,
        q[disk] - frame(0),
        q[disk + 1] - frame(1),
    );
    let rho = relative.major_semi_axis_m / gap_m;
    rho.is_finite().then_some(rho)
}

/// True when `rho` lies in the band `[low, high)`.
pub fn in_band(rho: f64, band: [f64; 2]) -> bool {
    rho >= band[0] && rho < band[1]
}
