//! The unknowns of a flexible-casing step and the residual that defines
//! them: the forces x of the active ring nodes on the disk (node l's is
//! x[2l..2l+2]) solve R(x) = x − F(x) = 0, where F is the contact law at the
//! end-of-step positions and velocities that the forces themselves leave
//! (the disk moves by S·Σx, the ring by −G·x). Also the exact Jacobian
//! ∂R/∂x and its low-rank approximation.

use crate::contact::{
    DiskKinematics, node_contact_force, node_contact_jacobian, node_contact_principal_stiffness,
};
use crate::solve::dot::dot;
use crate::solve::rub::casing_plant::{CasingPlant, NodeRuns};
use crate::solve::rub::low_rank_jacobian::LowRankJacobian;
use crate::solve::rub::newton::DenseLu;
use crate::solve::rub::rotor_plant::{DiskState, RotorPlant};
use crate::solve::rub::scenario::FlexibleCasing;
use nalgebra::DMatrix;
use std::cell::RefCell;

/// What every step of a run shares: the rotor and casing plants, the
/// contact law and the disk's rim radius.
pub(super) struct Step<'a> {
    pub(super) rotor: &'a RotorPlant,
    pub(super) casing: &'a CasingPlant,
    pub(super) stator: &'a FlexibleCasing,
    pub(super) disk_radius_m: f64,
}

/// Predicted (force-free) end-of-step kinematics of one ring node.
#[derive(Clone, Copy)]
pub(super) struct NodePrediction {
    pub(super) node: usize,
    pub(super) displacement_m: [f64; 2],
    /// Only the nodes of an active set need it (for the slip), so it is
    /// computed when a node joins one, and NaN before (a use by mistake
    /// would show as a non-finite force, which stops the run).
    pub(super) velocity_m_per_s: [f64; 2],
}

impl Step<'_> {
    /// The disk's kinematics in the state `y`, for the contact law.
    pub(super) fn disk(&self, y: &DiskState) -> DiskKinematics {
        DiskKinematics {
            position_m: [y[0], y[1]],
            velocity_m_per_s: [y[2], y[3]],
            spin_rad_s: self.rotor.spin_rad_s,
            radius_m: self.disk_radius_m,
        }
    }

    /// Disk state at the end of the step for the total force `f` on the disk.
    pub(super) fn disk_with(&self, pred: &DiskState, f: [f64; 2]) -> DiskState {
        let s = &self.rotor.end_sensitivity;
        let mut y = *pred;
        for (row, v) in y.iter_mut().enumerate() {
            *v += s[row][0] * f[0] + s[row][1] * f[1];
        }
        y
    }

    /// End-of-step position of node `p` when the active nodes (given as
    /// their runs) carry the disk forces `x` (node l's force on the disk is
    /// x[2l..2l+2]; the ring feels the opposite).
    pub(super) fn node_position_with(
        &self,
        p: &NodePrediction,
        active: &NodeRuns,
        x: &[f64],
    ) -> [f64; 2] {
        let du = self.casing.end_displacement_response(p.node, active, x);
        let n0 = self.casing.nominal_m[p.node];
        [
            n0[0] + p.displacement_m[0] - du[0],
            n0[1] + p.displacement_m[1] - du[1],
        ]
    }

    /// The casing's end-of-step sensitivities between the active nodes
    /// (`active[l]`, `active[m]`), gathered once per active set.
    pub(super) fn coupling(&self, active: &[usize]) -> Coupling {
        let dofs = 2 * active.len();
        let mut displacement = Vec::with_capacity(dofs * dofs);
        let mut velocity = Vec::with_capacity(dofs * dofs);
        self.casing
            .gather_end_sensitivities(active, &mut displacement, &mut velocity);
        Coupling {
            dofs,
            displacement,
            velocity,
        }
    }

    /// Calls `f` with the end-of-step position and velocity of every node of
    /// the active set under its forces `x`: the prediction minus the
    /// casing's response G·x to the ring forces (the velocity as
    /// `velocities` says). The positions of the last `x` are kept: the chord
    /// solver evaluates the residual and the Jacobian at the same forces.
    /// (A callback on the set's own buffer rather than a returned vector:
    /// this runs several times per Newton iteration.)
    pub(super) fn with_node_ends<R>(
        &self,
        set: &ActiveSet,
        x: &[f64],
        velocities: Velocities,
        f: impl FnOnce(&[NodeEnd]) -> R,
    ) -> R {
        let k = set.coupling;
        let mut scratch = set.scratch.borrow_mut();
        let Scratch {
            positions_of,
            positions,
            ends,
        } = &mut *scratch;
        if positions_of.as_slice() != x {
            positions_of.clear();
            positions_of.extend_from_slice(x);
            positions.clear();
            for (l, p) in set.preds.iter().enumerate() {
                let mut u = p.displacement_m;
                for (a, ua) in u.iter_mut().enumerate() {
                    let row = (2 * l + a) * k.dofs;
                    *ua -= dot(&k.displacement[row..row + k.dofs], x);
                }
                let n0 = self.casing.nominal_m[p.node];
                positions.push([n0[0] + u[0], n0[1] + u[1]]);
            }
        }
        ends.clear();
        for (l, p) in set.preds.iter().enumerate() {
            let v = match velocities {
                Velocities::Frozen(v) => v[l],
                Velocities::Exact => {
                    let mut v = p.velocity_m_per_s;
                    for (a, va) in v.iter_mut().enumerate() {
                        let row = (2 * l + a) * k.dofs;
                        *va -= dot(&k.velocity[row..row + k.dofs], x);
                    }
                    v
                }
            };
            ends.push((positions[l], v));
        }
        f(ends)
    }

    /// Residual R_l = x_l − F_l(x) of the active set (`preds[l]` belongs to
    /// `active[l]`).
    pub(super) fn residual(
        &self,
        pred: &DiskState,
        set: &ActiveSet,
        velocities: Velocities,
        x: &[f64],
        r: &mut [f64],
    ) {
        let disk = self.disk(&self.disk_with(pred, sum_forces(x)));
        let (kc, friction) = (self.stator.contact_stiffness_n_per_m, &self.stator.friction);
        self.with_node_ends(set, x, velocities, |ends| {
            for (l, &(pos, v)) in ends.iter().enumerate() {
                let c = node_contact_force(&disk, pos, v, kc, friction);
                r[2 * l] = x[2 * l] - c.force_n[0];
                r[2 * l + 1] = x[2 * l + 1] - c.force_n[1];
            }
        });
    }

    /// ∂R/∂x of [`Self::residual`].
    pub(super) fn jacobian(&self, pred: &DiskState, set: &ActiveSet, x: &[f64]) -> DenseLu {
        let k = set.coupling;
        let mut jac = DMatrix::<f64>::zeros(k.dofs, k.dofs);
        let disk = self.disk(&self.disk_with(pred, sum_forces(x)));
        let (kc, friction) = (self.stator.contact_stiffness_n_per_m, &self.stator.friction);
        let s = &self.rotor.end_sensitivity;
        let ends = self.with_node_ends(set, x, Velocities::Exact, <[NodeEnd]>::to_vec);
        for (l, &(pos, v)) in ends.iter().enumerate() {
            let (_, dj) = node_contact_jacobian(&disk, pos, v, kc, friction);
            let (jp, jv) = (dj.d_relative_position, dj.d_relative_velocity);
            // Δp = p_node − p_disk, Δv = v_disk − v_node; the disk moves by
            // S·Σx (the same for every column pair), the node by −G·x_m.
            let mut disk_block = [[0.0; 2]; 2];
            for a in 0..2 {
                for b in 0..2 {
                    disk_block[a][b] = -(jp[a][0] * s[0][b] + jp[a][1] * s[1][b])
                        + (jv[a][0] * s[2][b] + jv[a][1] * s[3][b]);
                }
            }
            let (g0, g1) = (2 * l * k.dofs, (2 * l + 1) * k.dofs);
            for col in 0..k.dofs {
                let g = [k.displacement[g0 + col], k.displacement[g1 + col]];
                let gv = [k.velocity[g0 + col], k.velocity[g1 + col]];
                for a in 0..2 {
                    let dnode = -(jp[a][0] * g[0] + jp[a][1] * g[1])
                        + (jv[a][0] * gv[0] + jv[a][1] * gv[1]);
                    jac[(2 * l + a, col)] =
                        f64::from(2 * l + a == col) - (disk_block[a][col % 2] + dnode);
                }
            }
        }
        DenseLu::new(jac)
    }

    /// The approximate Jacobian of [`Self::residual`] at `x`: the contact
    /// laws' principal dyads with the casing and disk coupling (see
    /// [`LowRankJacobian`]).
    pub(super) fn low_rank_jacobian(
        &self,
        pred: &DiskState,
        set: &ActiveSet,
        velocities: Velocities,
        x: &[f64],
    ) -> LowRankJacobian {
        let disk = self.disk(&self.disk_with(pred, sum_forces(x)));
        let (kc, friction) = (self.stator.contact_stiffness_n_per_m, &self.stator.friction);
        let dyads: Vec<_> = self.with_node_ends(set, x, velocities, |ends| {
            ends.iter()
                .map(|&(pos, v)| node_contact_principal_stiffness(&disk, pos, v, kc, friction))
                .collect()
        });
        let s = &self.rotor.end_sensitivity;
        LowRankJacobian::new(&dyads, &set.coupling.displacement, [s[0], s[1]])
    }
}

/// End-of-step position and velocity of a ring node, m and m/s.
pub(super) type NodeEnd = ([f64; 2], [f64; 2]);

/// End-of-step casing sensitivities between the active nodes.
pub(super) struct Coupling {
    /// Unknowns: two per active node.
    pub(super) dofs: usize,
    /// ∂u/∂f over the active nodes' DOFs, dofs × dofs, row-major.
    pub(super) displacement: Vec<f64>,
    /// ∂v/∂f, likewise.
    pub(super) velocity: Vec<f64>,
}

/// The unknowns of one Newton solve: the active nodes' predictions
/// (`preds[l]` for the node of x[2l..2l+2]) and their coupling, with the
/// buffers of [`Step::with_node_ends`].
pub(super) struct ActiveSet<'a> {
    preds: &'a [NodePrediction],
    coupling: &'a Coupling,
    scratch: RefCell<Scratch>,
}

/// The node positions of the last forces evaluated, and the buffer of the
/// node ends handed out.
#[derive(Default)]
struct Scratch {
    positions_of: Vec<f64>,
    positions: Vec<[f64; 2]>,
    ends: Vec<NodeEnd>,
}

impl<'a> ActiveSet<'a> {
    /// The active set of the nodes predicted in `preds`, coupled by `coupling`.
    pub(super) fn new(preds: &'a [NodePrediction], coupling: &'a Coupling) -> Self {
        let n = preds.len();
        ActiveSet {
            preds,
            coupling,
            // (sized once: the evaluations fill them several times a step)
            scratch: RefCell::new(Scratch {
                positions_of: Vec::with_capacity(2 * n),
                positions: Vec::with_capacity(n),
                ends: Vec::with_capacity(n),
            }),
        }
    }
}

/// How the node velocities enter a residual evaluation.
#[derive(Clone, Copy)]
pub(super) enum Velocities<'v> {
    /// From the forces being evaluated: the exact residual.
    Exact,
    /// Held at the given values (one per active node). The velocities enter
    /// only through the slip, and so only through the regularised friction
    /// sign, whose slope is ε²/v_rel³: holding them during the Newton
    /// iterations saves half the coupling products, and the converged forces
    /// are then checked against the exact residual (see
    /// [`solve_active_set`](super::set_newton::solve_active_set)).
    Frozen(&'v [[f64; 2]]),
}

/// The total force on the disk of the forces `x` (x[2l..2l+2] per node), N.
pub(super) fn sum_forces(x: &[f64]) -> [f64; 2] {
    let mut f = [0.0; 2];
    for pair in x.chunks(2) {
        f[0] += pair[0];
        f[1] += pair[1];
    }
    f
}
