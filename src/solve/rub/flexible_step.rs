//! Time stepping against the flexible casing: at each step the rub forces of
//! every ring node inside the disk rim are solved together, implicitly, at
//! the end of the step (paper eqs. 1–6 with the disk and the casing both
//! responding to the forces within the step).

use super::casing_plant::{CasingPlant, ModalOutputs, NodeRuns};
use super::continuation::RunEnd;
use super::continuation::StatorEnd;
use super::error::RubError;
use super::history::Sample;
use super::low_rank_jacobian::LowRankJacobian;
use super::newton::{self, ChordJacobian, DenseLu};
use super::recorder::Recorder;
use super::rotor_plant::{DiskState, RotorPlant};
use super::run::RubRun;
use super::scenario::{FlexibleCasing, RubScenario};
use crate::contact::{
    DiskKinematics, node_contact_force, node_contact_jacobian, node_contact_principal_stiffness,
};
use crate::solve::dot::dot;
use crate::solve::propagator::ModalState;
use nalgebra::DMatrix;
use std::cell::RefCell;

/// The contacts of a step: (ring node, force of the node on the disk, N).
type Contacts = Vec<(usize, [f64; 2])>;

/// Rounds of "solve, then look for newly penetrating nodes" per step.
const ACTIVE_SET_ROUNDS: usize = 6;

struct Step<'a> {
    rotor: &'a RotorPlant,
    casing: &'a CasingPlant,
    stator: &'a FlexibleCasing,
    disk_radius_m: f64,
}

/// Predicted (force-free) end-of-step kinematics of one ring node.
#[derive(Clone, Copy)]
struct NodePrediction {
    node: usize,
    displacement_m: [f64; 2],
    /// Only the nodes of an active set need it (for the slip), so it is
    /// computed when a node joins one, and NaN before (a use by mistake
    /// would show as a non-finite force, which stops the run).
    velocity_m_per_s: [f64; 2],
}

impl Step<'_> {
    fn disk(&self, y: &DiskState) -> DiskKinematics {
        DiskKinematics {
            position_m: [y[0], y[1]],
            velocity_m_per_s: [y[2], y[3]],
            spin_rad_s: self.rotor.spin_rad_s,
            radius_m: self.disk_radius_m,
        }
    }

    /// Disk state at the end of the step for the total force `f` on the disk.
    fn disk_with(&self, pred: &DiskState, f: [f64; 2]) -> DiskState {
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
    fn node_position_with(&self, p: &NodePrediction, active: &NodeRuns, x: &[f64]) -> [f64; 2] {
        let du = self.casing.end_displacement_response(p.node, active, x);
        let n0 = self.casing.nominal_m[p.node];
        [
            n0[0] + p.displacement_m[0] - du[0],
            n0[1] + p.displacement_m[1] - du[1],
        ]
    }

    /// The casing's end-of-step sensitivities between the active nodes
    /// (`active[l]`, `active[m]`), gathered once per active set.
    fn coupling(&self, active: &[usize]) -> Coupling {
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
    fn with_node_ends<R>(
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
    fn residual(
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
    fn jacobian(&self, pred: &DiskState, set: &ActiveSet, x: &[f64]) -> DenseLu {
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
    fn low_rank_jacobian(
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
type NodeEnd = ([f64; 2], [f64; 2]);

/// End-of-step casing sensitivities between the active nodes.
struct Coupling {
    /// Unknowns: two per active node.
    dofs: usize,
    /// ∂u/∂f over the active nodes' DOFs, dofs × dofs, row-major.
    displacement: Vec<f64>,
    /// ∂v/∂f, likewise.
    velocity: Vec<f64>,
}

/// The unknowns of one Newton solve: the active nodes' predictions
/// (`preds[l]` for the node of x[2l..2l+2]) and their coupling, with the
/// buffers of [`Step::with_node_ends`].
struct ActiveSet<'a> {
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
    fn new(preds: &'a [NodePrediction], coupling: &'a Coupling) -> Self {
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
enum Velocities<'v> {
    /// From the forces being evaluated: the exact residual.
    Exact,
    /// Held at the given values (one per active node). The velocities enter
    /// only through the slip, and so only through the regularised friction
    /// sign, whose slope is ε²/v_rel³: holding them during the Newton
    /// iterations saves half the coupling products, and the converged forces
    /// are then checked against the exact residual (see
    /// [`solve_active_set`]).
    Frozen(&'v [[f64; 2]]),
}

fn sum_forces(x: &[f64]) -> [f64; 2] {
    let mut f = [0.0; 2];
    for pair in x.chunks(2) {
        f[0] += pair[0];
        f[1] += pair[1];
    }
    f
}

/// Run the scenario from the rotor's `initial` deviation state and, when
/// continuing an earlier run, its casing state and contacts (`None`: the
/// casing at rest, out of contact).
pub(super) fn run(
    scenario: &RubScenario,
    rotor: &RotorPlant,
    casing: &CasingPlant,
    stator: &FlexibleCasing,
    disk_radius_m: f64,
    initial: ModalState,
    stator_start: Option<(ModalState, Contacts)>,
) -> Result<RubRun, RubError> {
    let dt = scenario.integration.dt_s;
    let step = Step {
        rotor,
        casing,
        stator,
        disk_radius_m,
    };
    // (contacts: force on the disk from node j)
    let (mut state_c, mut contacts) = stator_start.unwrap_or_else(|| (casing.rest(), Vec::new()));
    let mut state_r = rotor.run_state(&initial, total_on_disk(&contacts));
    let force_scale = (rotor.unbalance_force_n
        + stator.contact_stiffness_n_per_m * scenario.breach_penetration_m)
        .max(1.0);
    let y0 = rotor.disk(&initial, 0.0);
    let initial = Sample {
        unbalance_n: rotor.unbalance_force(0.0),
        ..record(
            &step,
            &state_c,
            0.0,
            &y0,
            &contacts,
            contact_state_of(&step, &state_c, &y0, &contacts),
        )
    };
    let mut rec = Recorder::new(scenario, &initial);
    let max_steps = (scenario.integration.max_duration_s / dt).ceil() as usize;
    let mut cache = StepCache::default();
    let mut before: Contacts = Vec::new(); // the contacts of the step before
    let mut modal_forces = casing.modal_forces(&contacts); // of `contacts`
    let mut t_end = 0.0;
    for k in 0..max_steps {
        let t0 = k as f64 * dt;
        let t1 = t0 + dt;
        t_end = t1;
        let phasor = rotor.phasor(t1);
        let pred = rotor.advance(&mut state_r, total_on_disk(&contacts), phasor);
        casing.predict(&mut state_c, &modal_forces);
        let (solved, report, contact) = solve_contacts(
            &step,
            &state_c,
            &pred,
            &contacts,
            &before,
            force_scale,
            &mut cache,
        );
        before = std::mem::take(&mut contacts);
        rec.stats.max_newton_iterations =
            rec.stats.max_newton_iterations.max(report.max_iterations);
        rec.stats.newton_iterations += report.iterations;
        rec.stats.jacobian_factorisations += report.factorisations;
        rec.stats.exact_jacobian_fallbacks += report.exact_fallbacks;
        rec.stats.search_widenings += report.search_widenings;
        rec.stats.contact_candidates += report.candidates;
        rec.stats.unconverged_steps += usize::from(!report.converged);
        contacts = solved;
        modal_forces = casing.modal_forces(&contacts);
        casing.add_end_forces(&mut state_c, &modal_forces);
        // The end state: the prediction plus the end force's exact effect.
        let y = step.disk_with(&pred, total_on_disk(&contacts));
        let sample = Sample {
            unbalance_n: rotor.unbalance_force_at(phasor),
            ..record(&step, &state_c, t1, &y, &contacts, contact)
        };
        if rec.accept(&sample)? {
            break;
        }
    }
    let end = RunEnd::new(
        scenario.rotor.clone(),
        rotor.system_state(&state_r, total_on_disk(&contacts), t_end),
        rotor.spin_rad_s * t_end + rotor.unbalance_phase_rad,
        StatorEnd::FlexibleCasing {
            params: stator.params.clone(),
            solver_cutoff_hz: stator.solver_cutoff_hz,
            casing: state_c,
            contacts,
        },
    );
    Ok(rec.finish(scenario, rotor.unbalance_force_n, end))
}

fn total_on_disk(contacts: &[(usize, [f64; 2])]) -> [f64; 2] {
    contacts
        .iter()
        .fold([0.0; 2], |a, (_, f)| [a[0] + f[0], a[1] + f[1]])
}

fn squared_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    dx * dx + dy * dy
}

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

/// Newton work of one step's contact solve.
#[derive(Debug, Default, Clone, Copy)]
struct SolveReport {
    iterations: usize,
    max_iterations: usize,
    factorisations: usize,
    /// Active-set solves the low-rank Jacobian did not converge and the
    /// exact one was used.
    exact_fallbacks: usize,
    /// Re-solves with a wider contact search margin.
    search_widenings: usize,
    /// Candidate nodes of the final solve.
    candidates: usize,
    converged: bool,
}

/// What the contact solve keeps between steps: the exact Jacobian's chord
/// factorisation (the low-rank approximation falls back to it) and the
/// casing coupling of the last active set (the set is unchanged from one
/// step to the next about half the time).
#[derive(Default)]
struct StepCache {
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
fn solve_contacts(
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
            if cfg!(debug_assertions) {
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

/// What a step's contact solve starts from: the casing's modal outputs
/// after the prediction, the force-free disk state, the contacts of the
/// step before and Newton's start forces for their nodes.
struct StepStart<'a> {
    out: ModalOutputs,
    pred: &'a DiskState,
    previous: &'a [(usize, [f64; 2])],
    forces: Vec<f64>,
}

/// The result of an active-set solve over a candidate set.
struct CandidateSolve {
    /// The active nodes.
    active: Vec<usize>,
    /// Their forces on the disk, x[2l..2l+2] for `active[l]`, N.
    x: Vec<f64>,
    /// The candidates' end positions, (node, position).
    near: Vec<(usize, [f64; 2])>,
    report: SolveReport,
}

/// The active-set solve over the candidate `nodes`, from `start`.
fn solve_on_candidates(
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

/// Newton on one active set, from the start `x`:
/// 1. chord iterations with the low-rank Jacobian (a fresh factorisation:
///    one kept from an earlier step has turned with the contact normals, see
///    `LowRankJacobian::REUSE_RATE`) and the node velocities frozen at
///    their values for the start forces;
/// 2. the exact residual (velocities from the converged forces) must then
///    be within the tolerance too; if not, the low-rank iterations go on
///    with the exact residual. While the rim slides, a bound on the
///    velocities' effect shows it is, without evaluating it
///    ([`frozen_slip_is_exact`]);
/// 3. where the low-rank Jacobian does not contract (near sticking, where
///    the slip terms it drops matter) the exact Jacobian, from the start.
fn solve_active_set(
    step: &Step,
    pred: &DiskState,
    aligned: &[NodePrediction],
    coupling: &Coupling,
    x: &mut Vec<f64>,
    force_scale: f64,
    exact_cache: &mut ChordJacobian<DenseLu>,
) -> (SolveReport, Vec<[f64; 2]>) {
    let start = x.clone();
    let set = ActiveSet::new(aligned, coupling);
    let frozen: Vec<[f64; 2]> = step.with_node_ends(&set, &start, Velocities::Exact, |ends| {
        ends.iter().map(|e| e.1).collect()
    });
    let mut report = SolveReport::default();
    let mut tally = |r: newton::ChordReport| {
        report.iterations += r.iterations;
        report.factorisations += r.factorisations;
        r.converged
    };
    let low_rank = |x: &mut [f64], v: Velocities| {
        newton::solve_chord(
            x,
            force_scale,
            &[],
            &mut ChordJacobian::default(),
            |xv, rv| step.residual(pred, &set, v, xv, rv),
            |xv| step.low_rank_jacobian(pred, &set, v, xv),
        )
    };
    // The active nodes' end positions at the solution (the last residual
    // evaluation was there, so they come from the memo).
    let positions = |x: &[f64]| -> Vec<[f64; 2]> {
        step.with_node_ends(&set, x, Velocities::Frozen(&frozen), |ends| {
            ends.iter().map(|e| e.0).collect()
        })
    };
    let frozen_is_exact = |x: &[f64]| {
        let sure = frozen_slip_is_exact(step, pred, &set, &frozen, x, &start, force_scale);
        if cfg!(debug_assertions) && sure {
            // The bound's claim, checked in test builds: the exact and the
            // frozen residuals differ by at most 1 % of the tolerance.
            let (mut exact, mut held) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            step.residual(pred, &set, Velocities::Exact, x, &mut exact);
            step.residual(pred, &set, Velocities::Frozen(&frozen), x, &mut held);
            let gap = exact
                .iter()
                .zip(&held)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(
                gap <= 0.01 * newton::tolerance(force_scale),
                "slip bound broken: {gap}"
            );
        }
        sure
    };
    if tally(low_rank(x, Velocities::Frozen(&frozen)))
        && (frozen_is_exact(x) || tally(low_rank(x, Velocities::Exact)))
    {
        report.converged = true;
        return (report, positions(x));
    }
    x.clone_from(&start);
    let key: Vec<usize> = aligned.iter().map(|p| p.node).collect();
    let exact = newton::solve_chord(
        x,
        force_scale,
        &key,
        exact_cache,
        |xv, rv| step.residual(pred, &set, Velocities::Exact, xv, rv),
        |xv| step.jacobian(pred, &set, xv),
    );
    report.converged = tally(exact);
    report.exact_fallbacks = 1;
    (report, positions(x))
}

/// True when the forces `x`, converged with the node velocities frozen at
/// their values `frozen` for the start forces `start`, are certain to meet
/// the exact residual to 1 % of the Newton tolerance, so that evaluating it
/// is not needed.
///
/// The velocities enter only through the friction's regularised sign:
/// node l's force changes by μ N_l |sgn_ε(v_exact) − sgn_ε(v_frozen)| ≤
/// μ N_l s'(v_min) Δv, where the slip changes by at most
/// Δv = √2 · max_i Σ_j |∂v_i/∂f_j| · max|x − start| and s' = ε²/(v² + ε²)^{3/2}
/// is largest at the smallest slip v_min = |v_frozen| − Δv on the way. While
/// the rim slides (|v| ≈ ωR ≫ ε) the bound is many orders below the
/// tolerance; near sticking it is not, and the exact residual is evaluated.
fn frozen_slip_is_exact(
    step: &Step,
    pred: &DiskState,
    set: &ActiveSet,
    frozen: &[[f64; 2]],
    x: &[f64],
    start: &[f64],
    force_scale: f64,
) -> bool {
    let dx = x
        .iter()
        .zip(start)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let dv = std::f64::consts::SQRT_2 * step.casing.end_velocity_row_sum_max * dx;
    let disk = step.disk(&step.disk_with(pred, sum_forces(x)));
    let (kc, friction) = (step.stator.contact_stiffness_n_per_m, &step.stator.friction);
    let allowed = 0.01 * newton::tolerance(force_scale);
    step.with_node_ends(set, x, Velocities::Frozen(frozen), |ends| {
        ends.iter().all(|&(pos, v)| {
            let c = node_contact_force(&disk, pos, v, kc, friction);
            let v_min = (c.slip_m_per_s.abs() - dv).max(0.0);
            friction.coefficient * c.normal_n * friction.sign_derivative(v_min) * dv <= allowed
        })
    })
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

/// The contact state of a step: the largest penetration over the ring
/// (negative: the smallest gap) and the total normal force Σ k_c·d of the
/// nodes in contact.
#[derive(Debug, Clone, Copy)]
struct ContactState {
    penetration_m: f64,
    normal_n: f64,
}

/// The contact state for the disk at `y` from the end positions `near` of
/// the nodes near the rim, (node, position). Nodes not in `near` are taken at
/// their undeformed positions (the callers include every node that can hold
/// the smallest gap).
fn contact_state(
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
fn contact_state_of(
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

/// Sample with the casing probe displacement (modal + residual) and the
/// contact state.
fn record(
    step: &Step,
    state_c: &ModalState,
    t: f64,
    y: &DiskState,
    contacts: &[(usize, [f64; 2])],
    state: ContactState,
) -> Sample {
    let ring: Vec<(usize, [f64; 2])> = contacts.iter().map(|&(j, f)| (j, [-f[0], -f[1]])).collect();
    let probe = step.stator.probe_node;
    let out = step.casing.outputs(state_c);
    let um = step.casing.modal_displacement(&out, probe);
    let ur = step.casing.residual_displacement(probe, &ring);
    Sample {
        time_s: t,
        disk: *y,
        casing_m: [um[0] + ur[0], um[1] + ur[1]],
        rub_n: total_on_disk(contacts),
        normal_n: state.normal_n,
        unbalance_n: [0.0, 0.0],
        penetration_m: state.penetration_m,
        nodes_in_contact: contacts.len() as u32,
    }
}
