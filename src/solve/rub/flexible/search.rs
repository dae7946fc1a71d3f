//! A step's contact search: the candidate nodes near the rim, the bound
//! that proves no other node can touch (and the re-solve with a wider
//! margin when it does not), and from the solution the step's contacts and
//! contact state.

use super::active_set::{CandidateSolve, StepCache, StepStart, solve_on_candidates};
use super::contact_state::{ContactState, contact_state, squared_distance};
use super::residual::{NodePrediction, Step, sum_forces};
use super::set_newton::SolveReport;
use crate::solve::propagator::ModalState;
use crate::solve::rub::casing_plant::{ModalOutputs, NodeRuns};
use crate::solve::rub::rotor_plant::DiskState;

/// The contacts of a step: (ring node, force of the node on the disk, N).
pub(super) type Contacts = Vec<(usize, [f64; 2])>;

/// Nodes whose undeformed position is within `margin_m` of the rim of a
/// disk centred at `centre_m`.
fn candidates(step: &Step, centre_m: [f64; 2], margin_m: f64) -> Vec<usize> {
    let reach = step.disk_radius_m + margin_m;
    let mut nodes = Vec::with_capacity(step.casing.nodes);
    nodes.extend(
        (0..step.casing.nodes)
            .filter(|&i| squared_distance(step.casing.nominal_m[i], centre_m) < reach * reach),
    );
    nodes
}

/// Smallest contact search margin, m. The margin a step needs is bounded
/// afresh in every step ([`solve_contacts`]); this floor only spares the
/// re-solve with a wider margin in steps where a contact starts (the start
/// forces are then zero and bound nothing). With 0.1 mm, one of the 300 000
/// steps of `rubgen bench --duration-s 30` is solved twice.
const MIN_SEARCH_MARGIN_M: f64 = 1e-4;

/// A bound on how much nearer a ring node can come to the disk centre
/// under the end-of-step forces `x` (x[2l..2l+2] on node `active[l]`) than
/// it is in the prediction: the ring's response, |(G·x)_i| ≤ √2 ·
/// max_i Σ_j |G_ij| · max|x|, plus the disk centre's own move S·Σx.
fn force_response_bound_m(step: &Step, pred: &DiskState, x: &[f64]) -> f64 {
    let largest = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let ring = std::f64::consts::SQRT_2 * step.casing.end_displacement_row_sum_max * largest;
    let y = step.disk_with(pred, sum_forces(x));
    ring + squared_distance([y[0], y[1]], [pred[0], pred[1]]).sqrt()
}

/// Newton's starting force of a node in contact over the last two steps:
/// the linear extrapolation 2 f(t) − f(t − h) (the forces vary smoothly
/// while a node stays in contact); the last force for a node that has just
/// come into contact.
fn extrapolate(last: [f64; 2], before: Option<[f64; 2]>) -> [f64; 2] {
    match before {
        Some(b) => [2.0 * last[0] - b[0], 2.0 * last[1] - b[1]],
        None => last,
    }
}

/// Solve the end-of-step contact forces: Newton on the active set, grown
/// until no other candidate node penetrates. Returns the contacts (force on
/// the disk per node), the Newton work and the step's contact state.
///
/// Only the nodes near the rim are candidates, and the search margin that
/// makes this exact is checked in every step: a node whose undeformed
/// position is d from the predicted disk centre is, at the end of the step,
/// at least d − B from the disk centre, where B bounds its modal
/// displacement ([`CasingPlant::modal_displacement_bound_m`]) plus its and
/// the disk's response to the solved forces ([`force_response_bound_m`]).
/// When B exceeds the margin used, the step is solved again with a margin
/// of 2B (or with every node).
///
/// [`CasingPlant::modal_displacement_bound_m`]: crate::solve::rub::CasingPlant::modal_displacement_bound_m
pub(super) fn solve_contacts(
    step: &Step,
    state_c: &ModalState,
    pred: &DiskState,
    previous: &[(usize, [f64; 2])],
    before: &[(usize, [f64; 2])],
    force_scale: f64,
    cache: &mut StepCache,
) -> (Contacts, SolveReport, ContactState) {
    let out = step.casing.outputs(state_c);
    let modal_bound_m = step.casing.modal_displacement_bound_m(&out);
    let forces: Vec<f64> = previous
        .iter()
        .flat_map(|&(j, f)| extrapolate(f, before.iter().find(|c| c.0 == j).map(|c| c.1)))
        .collect();
    let mut margin_m =
        modal_bound_m + 2.0 * force_response_bound_m(step, pred, &forces) + MIN_SEARCH_MARGIN_M;
    let start = StepStart {
        out,
        pred,
        previous,
        forces,
    };
    let mut widenings = 0;
    loop {
        let mut nodes = candidates(step, [pred[0], pred[1]], margin_m);
        for &(j, _) in previous {
            if !nodes.contains(&j) {
                nodes.push(j);
            }
        }
        let mut solved = solve_on_candidates(step, &start, &nodes, force_scale, cache);
        let bound_m = modal_bound_m + force_response_bound_m(step, pred, &solved.x);
        if bound_m <= margin_m || nodes.len() == step.casing.nodes {
            solved.report.search_widenings = widenings;
            solved.report.candidates = nodes.len();
            let y = step.disk_with(pred, sum_forces(&solved.x));
            let contacts = in_contact(step, &y, &solved.near, &solved.active, &solved.x);
            let far = nearest_far_nodes(step, &start.out, &y, &solved, bound_m);
            solved.near.extend(far);
            let state = contact_state(step, &y, &solved.near, &contacts);
            if cfg!(any(debug_assertions, feature = "invariant-checks")) {
                check_search(step, &start.out, &y, &nodes, &solved, &state);
            }
            return (contacts, solved.report, state);
        }
        margin_m = 2.0 * bound_m;
        widenings += 1;
    }
}

/// The claims of [`solve_contacts`], checked in test builds against every
/// ring node's exact end position: no node outside the candidates `nodes`
/// penetrates the disk at `y`, and the contact state's largest penetration
/// (the smallest gap) is the whole ring's.
fn check_search(
    step: &Step,
    out: &ModalOutputs,
    y: &DiskState,
    nodes: &[usize],
    solved: &CandidateSolve,
    state: &ContactState,
) {
    let (active, x) = (&NodeRuns::of(&solved.active), &solved.x);
    let centre = [y[0], y[1]];
    let mut largest_m = f64::NEG_INFINITY;
    for i in 0..step.casing.nodes {
        let p = NodePrediction {
            node: i,
            displacement_m: step.casing.modal_displacement(out, i),
            velocity_m_per_s: [f64::NAN; 2],
        };
        let d = step.disk_radius_m
            - squared_distance(step.node_position_with(&p, active, x), centre).sqrt();
        assert!(
            nodes.contains(&i) || d < 0.0,
            "ring node {i} outside the contact search penetrates by {d} m"
        );
        largest_m = largest_m.max(d);
    }
    assert!(
        (largest_m - state.penetration_m).abs() <= 1e-12,
        "contact state penetration {} m, the ring's {largest_m} m",
        state.penetration_m
    );
}

/// The end positions (node, position) of the nodes outside the candidates
/// (`solved.near`) that may hold the smallest gap to the disk at `y`. A
/// node's true distance to the disk centre is within `bound_m` of its
/// undeformed one, so a far node can be the nearest only if its undeformed
/// distance is below min(nearest candidate's true distance, nearest far
/// node's undeformed distance + `bound_m`) + `bound_m`. In most steps the
/// candidates hold the nearest node and this is empty. With these nodes the
/// step's contact state (the smallest gap when nothing touches) is exact,
/// not the undeformed ring's.
fn nearest_far_nodes(
    step: &Step,
    out: &ModalOutputs,
    y: &DiskState,
    solved: &CandidateSolve,
    bound_m: f64,
) -> Vec<(usize, [f64; 2])> {
    let centre = [y[0], y[1]];
    let mut is_near = vec![false; step.casing.nodes];
    for n in &solved.near {
        is_near[n.0] = true;
    }
    let nominal_m = |i: usize| squared_distance(step.casing.nominal_m[i], centre).sqrt();
    let nearest_candidate_m = solved
        .near
        .iter()
        .map(|n| squared_distance(n.1, centre))
        .fold(f64::INFINITY, f64::min)
        .sqrt();
    let nearest_far_m = (0..step.casing.nodes)
        .filter(|&i| !is_near[i])
        .map(nominal_m)
        .fold(f64::INFINITY, f64::min);
    let below_m = nearest_candidate_m.min(nearest_far_m + bound_m) + bound_m;
    if nearest_far_m > below_m {
        return Vec::new();
    }
    let active = NodeRuns::of(&solved.active);
    (0..step.casing.nodes)
        .filter(|&i| !is_near[i] && nominal_m(i) <= below_m)
        .map(|i| {
            let p = NodePrediction {
                node: i,
                displacement_m: step.casing.modal_displacement(out, i),
                velocity_m_per_s: [f64::NAN; 2],
            };
            (i, step.node_position_with(&p, &active, &solved.x))
        })
        .collect()
}

/// The contacts of the solution: the active nodes that penetrate the rim
/// (disk at `y`, node end positions `near`), with their forces. An active
/// node that has come out of contact carries a force within the Newton
/// tolerance of zero (not always exactly zero): it is dropped, so that it is
/// not counted as a contact (the contact fraction and the impact count are
/// ground-truth labels).
fn in_contact(
    step: &Step,
    y: &DiskState,
    near: &[(usize, [f64; 2])],
    active: &[usize],
    x: &[f64],
) -> Contacts {
    let r2 = step.disk_radius_m * step.disk_radius_m;
    let penetrates = |j: usize| {
        near.iter()
            .find(|n| n.0 == j)
            .is_some_and(|n| squared_distance(n.1, [y[0], y[1]]) < r2)
    };
    active
        .iter()
        .enumerate()
        .filter(|&(l, &j)| (x[2 * l] != 0.0 || x[2 * l + 1] != 0.0) && penetrates(j))
        .map(|(l, &j)| (j, [x[2 * l], x[2 * l + 1]]))
        .collect()
}
