//! Linear steady-state unbalance response in the frequency domain.
//!
//! An unbalance U = m·e (kg·m) at a node, spinning at Ω about +z with phase
//! φ, loads the node with f_x = UΩ² cos(Ωt + φ), f_y = UΩ² sin(Ωt + φ).
//! Writing f(t) = Re(F e^{iΩt}) gives F_x = UΩ² e^{iφ}, F_y = −i UΩ² e^{iφ}
//! and the steady state q(t) = Re(Q e^{iΩt}) solves
//! `[K − Ω² M + iΩ (C + Ω G)] Q = F` (Friswell et al. 2010, section 6.2),
//! here with a complex LU factorisation (faer) at each speed.

use super::error::{SolveError, check_range};
use crate::model::rotor::{DOFS_PER_NODE, Rotor, RotorError, RotorMatrices};
use faer::{Mat, c64};
use serde::Serialize;

/// An unbalance: magnitude, angular position and node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unbalance {
    /// Node carrying the unbalance.
    pub node: usize,
    /// Magnitude m·e in kg·m.
    pub magnitude_kgm: f64,
    /// Angular position at t = 0, rad, from +x towards +y.
    pub phase_rad: f64,
}

/// Steady-state response of one node at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NodeResponse {
    /// Spin speed, Hz.
    pub speed_hz: f64,
    /// Amplitude of x, m.
    pub x_amp_m: f64,
    /// Phase of x relative to cos(Ωt), rad (x = x_amp cos(Ωt + x_phase)).
    pub x_phase_rad: f64,
    /// Amplitude of y, m.
    pub y_amp_m: f64,
    /// Phase of y relative to cos(Ωt), rad.
    pub y_phase_rad: f64,
    /// Radius of the forward-whirling circular component, m.
    pub forward_amp_m: f64,
    /// Radius of the backward-whirling circular component, m.
    pub backward_amp_m: f64,
    /// Major semi-axis of the orbit ellipse (forward + backward), m.
    pub major_semi_axis_m: f64,
}

/// Complex response amplitudes Q of every global DOF at `speed_hz`
/// (fixed DOFs are zero).
pub fn unbalance_response_dofs(
    rotor: &Rotor,
    matrices: &RotorMatrices,
    unbalance: &Unbalance,
    speed_hz: f64,
) -> Result<Vec<c64>, SolveError> {
    check_range("speed_hz", speed_hz, 0.0, 1e6)?;
    check_range("unbalance.magnitude_kgm", unbalance.magnitude_kgm, 0.0, 1e6)?;
    check_node(rotor, "unbalance.node", unbalance.node)?;
    let omega = 2.0 * std::f64::consts::PI * speed_hz;
    let n = matrices.size();
    let d = Mat::<c64>::from_fn(n, n, |i, j| {
        let re = matrices.stiffness[(i, j)] - omega * omega * matrices.mass[(i, j)];
        let im = omega * (matrices.damping[(i, j)] + omega * matrices.gyroscopic[(i, j)]);
        c64::new(re, im)
    });
    let force = c64::from_polar(unbalance.magnitude_kgm * omega * omega, unbalance.phase_rad);
    let mut rhs = Mat::<c64>::zeros(n, 1);
    for (i, &dof) in matrices.dofs.iter().enumerate() {
        if dof == DOFS_PER_NODE * unbalance.node {
            rhs[(i, 0)] = force;
        } else if dof == DOFS_PER_NODE * unbalance.node + 1 {
            rhs[(i, 0)] = force * c64::new(0.0, -1.0);
        }
    }
    use faer::linalg::solvers::Solve;
    let q = d.partial_piv_lu().solve(&rhs);
    let mut out = vec![c64::new(0.0, 0.0); rotor.dof_count()];
    for (i, &dof) in matrices.dofs.iter().enumerate() {
        out[dof] = q[(i, 0)];
    }
    Ok(out)
}

/// Steady-state unbalance response of node `node` at each speed.
pub fn unbalance_response(
    rotor: &Rotor,
    unbalance: &Unbalance,
    node: usize,
    speeds_hz: &[f64],
) -> Result<Vec<NodeResponse>, SolveError> {
    rotor.validate("rotor")?;
    check_node(rotor, "response node", node)?;
    let matrices = rotor.matrices();
    speeds_hz
        .iter()
        .map(|&s| {
            let q = unbalance_response_dofs(rotor, &matrices, unbalance, s)?;
            Ok(node_response(
                s,
                q[DOFS_PER_NODE * node],
                q[DOFS_PER_NODE * node + 1],
            ))
        })
        .collect()
}

/// Amplitudes, phases and circular components from the complex x, y amplitudes.
pub fn node_response(speed_hz: f64, x: c64, y: c64) -> NodeResponse {
    let i = c64::new(0.0, 1.0);
    let forward = (x + i * y).norm() / 2.0;
    let backward = (x - i * y).norm() / 2.0;
    NodeResponse {
        speed_hz,
        x_amp_m: x.norm(),
        x_phase_rad: x.arg(),
        y_amp_m: y.norm(),
        y_phase_rad: y.arg(),
        forward_amp_m: forward,
        backward_amp_m: backward,
        major_semi_axis_m: forward + backward,
    }
}

fn check_node(rotor: &Rotor, name: &str, node: usize) -> Result<(), SolveError> {
    if node < rotor.node_count() {
        return Ok(());
    }
    Err(SolveError::Rotor(RotorError::InvalidParameter {
        origin: "analysis".into(),
        key: name.into(),
        value: node.to_string(),
        allowed: format!("a node index in 0..={}", rotor.node_count() - 1),
    }))
}
