//! The active set over a step's candidate nodes: start from the nodes in
//! contact in the step before, solve their forces, and add the candidates
//! that then penetrate the rim, until none does.

use super::contact_state::squared_distance;
use super::residual::{Coupling, NodePrediction, Step, sum_forces};
use super::set_newton::{SolveReport, solve_active_set};
use crate::solve::rub::casing_plant::{ModalOutputs, NodeRuns};
use crate::solve::rub::newton::{ChordJacobian, DenseLu};
use crate::solve::rub::rotor_plant::DiskState;

/// Rounds of "solve, then look for newly penetrating nodes" per step.
const ACTIVE_SET_ROUNDS: usize = 6;

/// What the contact solve keeps between steps: the exact Jacobian's chord
/// factorisation (the low-rank approximation falls back to it) and the
/// casing coupling of the last active set (the set is unchanged from one
/// step to the next about half the time).
#[derive(Default)]
pub(super) struct StepCache {
    exact: ChordJacobian<DenseLu>,
    couplings: CouplingCache,
}

/// The coupling of the last active set.
#[derive(Default)]
struct CouplingCache {
    coupling_key: Vec<usize>,
    coupling: Option<Coupling>,
}

impl CouplingCache {
    /// The coupling of `active`, gathered only when the set changed.
    fn coupling(&mut self, step: &Step, active: &[usize]) -> &Coupling {
        if self.coupling.is_none() || self.coupling_key != active {
            self.coupling_key = active.to_vec();
            self.coupling = Some(step.coupling(active));
        }
        self.coupling.as_ref().expect("just set")
    }
}

/// What a step's contact solve starts from: the casing's modal outputs
/// after the prediction, the force-free disk state, the contacts of the
/// step before and Newton's start forces for their nodes.
pub(super) struct StepStart<'a> {
    pub(super) out: ModalOutputs,
    pub(super) pred: &'a DiskState,
    pub(super) previous: &'a [(usize, [f64; 2])],
    pub(super) forces: Vec<f64>,
}

/// The result of an active-set solve over a candidate set.
pub(super) struct CandidateSolve {
    /// The active nodes.
    pub(super) active: Vec<usize>,
    /// Their forces on the disk, x[2l..2l+2] for `active[l]`, N.
    pub(super) x: Vec<f64>,
    /// The candidates' end positions, (node, position).
    pub(super) near: Vec<(usize, [f64; 2])>,
    pub(super) report: SolveReport,
}

/// The active-set solve over the candidate `nodes`, from `start`.
pub(super) fn solve_on_candidates(
    step: &Step,
    start: &StepStart,
    nodes: &[usize],
    force_scale: f64,
    cache: &mut StepCache,
) -> CandidateSolve {
    let (out, pred) = (&start.out, start.pred);
    let preds: Vec<NodePrediction> = nodes
        .iter()
        .map(|&i| NodePrediction {
            node: i,
            displacement_m: step.casing.modal_displacement(out, i),
            velocity_m_per_s: [f64::NAN; 2],
        })
        .collect();
    let mut active: Vec<usize> = start.previous.iter().map(|c| c.0).collect();
    let mut x = start.forces.clone();
    let mut report = SolveReport {
        converged: true,
        ..SolveReport::default()
    };
    // The end positions of the candidates under the current forces; nodes
    // that already penetrate with the starting forces join at once, which
    // saves a second round in most steps where the arc grows.
    // (the active nodes' own positions are not needed for that: a solve
    // follows whenever the set is not empty, and recomputes them)
    let outside: Vec<NodePrediction> = preds
        .iter()
        .filter(|p| !active.contains(&p.node))
        .copied()
        .collect();
    let mut near = candidate_ends(step, &outside, &active, &x, &[]);
    let early = penetrating_outside(step, pred, &near, &active, &x);
    grow(&mut active, &mut x, early);
    for _ in 0..ACTIVE_SET_ROUNDS {
        if !active.is_empty() {
            let aligned = active_predictions(step, out, &preds, &active);
            let coupling = cache.couplings.coupling(step, &active);
            let (r, positions) = solve_active_set(
                step,
                pred,
                &aligned,
                coupling,
                &mut x,
                force_scale,
                &mut cache.exact,
            );
            report.iterations += r.iterations;
            report.factorisations += r.factorisations;
            report.max_iterations = report.max_iterations.max(r.iterations);
            report.exact_fallbacks += r.exact_fallbacks;
            report.converged &= r.converged;
            let known: Vec<(usize, [f64; 2])> = active.iter().copied().zip(positions).collect();
            near = candidate_ends(step, &preds, &active, &x, &known);
        }
        let added = penetrating_outside(step, pred, &near, &active, &x);
        if added.is_empty() {
            break;
        }
        // (the new nodes start at zero force, so `near` stays valid)
        grow(&mut active, &mut x, added);
    }
    CandidateSolve {
        active,
        x,
        near,
        report,
    }
}

/// The predictions of the active nodes, in the active set's order, with
/// their slip velocities (which only active nodes need).
fn active_predictions(
    step: &Step,
    out: &ModalOutputs,
    preds: &[NodePrediction],
    active: &[usize],
) -> Vec<NodePrediction> {
    active
        .iter()
        .map(|&j| NodePrediction {
            velocity_m_per_s: step.casing.velocity(out, j),
            ..*preds
                .iter()
                .find(|p| p.node == j)
                .expect("active node is a candidate")
        })
        .collect()
}

/// End-of-step positions (node, position) of the candidates when the
/// active nodes carry the forces `x`; those in `known` (node, position) are
/// taken from there.
fn candidate_ends(
    step: &Step,
    preds: &[NodePrediction],
    active: &[usize],
    x: &[f64],
    known: &[(usize, [f64; 2])],
) -> Vec<(usize, [f64; 2])> {
    let runs = NodeRuns::of(active);
    preds
        .iter()
        .map(|p| match known.iter().find(|k| k.0 == p.node) {
            Some(&k) => k,
            None => (p.node, step.node_position_with(p, &runs, x)),
        })
        .collect()
}

/// Candidate nodes not in the active set that penetrate the rim under the
/// forces `x`, from their end positions `near`.
fn penetrating_outside(
    step: &Step,
    pred: &DiskState,
    near: &[(usize, [f64; 2])],
    active: &[usize],
    x: &[f64],
) -> Vec<usize> {
    let y = step.disk_with(pred, sum_forces(x));
    let r2 = step.disk_radius_m * step.disk_radius_m;
    near.iter()
        .filter(|(j, pos)| !active.contains(j) && squared_distance(*pos, [y[0], y[1]]) < r2)
        .map(|n| n.0)
        .collect()
}

/// Add the nodes `added` to the active set, with zero starting force.
fn grow(active: &mut Vec<usize>, x: &mut Vec<f64>, added: Vec<usize>) {
    for j in added {
        active.push(j);
        x.extend([0.0, 0.0]);
    }
}
