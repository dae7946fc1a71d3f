//! The contact state of a step, a ground-truth signal: the largest
//! penetration over the whole ring (negative: the smallest gap) and the
//! total normal force of the nodes in contact.

use super::residual::Step;
use crate::solve::propagator::ModalState;
use crate::solve::rub::rotor_plant::DiskState;

/// The squared distance between the points `a` and `b`, m².
pub(super) fn squared_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    dx * dx + dy * dy
}

/// The contact state of a step: the largest penetration over the ring
/// (negative: the smallest gap) and the total normal force Σ k_c·d of the
/// nodes in contact.
#[derive(Debug, Clone, Copy)]
pub(super) struct ContactState {
    pub(super) penetration_m: f64,
    pub(super) normal_n: f64,
}

/// The contact state for the disk at `y` from the end positions `near` of
/// the nodes near the rim, (node, position). Nodes not in `near` are taken at
/// their undeformed positions (the callers include every node that can hold
/// the smallest gap).
pub(super) fn contact_state(
    step: &Step,
    y: &DiskState,
    near: &[(usize, [f64; 2])],
    contacts: &[(usize, [f64; 2])],
) -> ContactState {
    let centre = [y[0], y[1]];
    let mut is_near = vec![false; step.casing.nodes];
    for n in near {
        is_near[n.0] = true;
    }
    let nearest_far_m2 = (0..step.casing.nodes)
        .filter(|&i| !is_near[i])
        .map(|i| squared_distance(step.casing.nominal_m[i], centre))
        .fold(f64::INFINITY, f64::min);
    let mut penetration_m = step.disk_radius_m - nearest_far_m2.sqrt();
    let mut in_contact = vec![false; step.casing.nodes];
    for c in contacts {
        in_contact[c.0] = true;
    }
    let mut normal_n = 0.0;
    for &(i, pos) in near {
        let d = step.disk_radius_m - squared_distance(pos, centre).sqrt();
        penetration_m = penetration_m.max(d);
        if in_contact[i] {
            normal_n += step.stator.contact_stiffness_n_per_m * d.max(0.0);
        }
    }
    ContactState {
        penetration_m,
        normal_n,
    }
}

/// [`contact_state`] from the casing's state (modal plus residual
/// displacement of every node), for a state the contact solve has not
/// produced (the start of the run).
pub(super) fn contact_state_of(
    step: &Step,
    state_c: &ModalState,
    y: &DiskState,
    contacts: &[(usize, [f64; 2])],
) -> ContactState {
    let ring: Vec<(usize, [f64; 2])> = contacts.iter().map(|&(j, f)| (j, [-f[0], -f[1]])).collect();
    let out = step.casing.outputs(state_c);
    let near: Vec<(usize, [f64; 2])> = (0..step.casing.nodes)
        .map(|i| {
            let (um, ur) = (
                step.casing.modal_displacement(&out, i),
                step.casing.residual_displacement(i, &ring),
            );
            let n = step.casing.nominal_m[i];
            (i, [n[0] + um[0] + ur[0], n[1] + um[1] + ur[1]])
        })
        .collect();
    contact_state(step, y, &near, contacts)
}
