//! Newton on one active set: the forces of a fixed set of ring nodes, by
//! chord iterations with the low-rank Jacobian and frozen slip velocities,
//! checked against the exact residual, with the exact Jacobian as the
//! fallback.

use super::residual::{ActiveSet, Coupling, NodePrediction, Step, Velocities, sum_forces};
use crate::contact::node_contact_force;
use crate::solve::rub::newton::{self, ChordJacobian, DenseLu};
use crate::solve::rub::rotor_plant::DiskState;

/// Newton work of one step's contact solve.
#[derive(Debug, Default, Clone, Copy)]
pub(super) struct SolveReport {
    pub(super) iterations: usize,
    pub(super) max_iterations: usize,
    pub(super) factorisations: usize,
    /// Active-set solves the low-rank Jacobian did not converge and the
    /// exact one was used.
    pub(super) exact_fallbacks: usize,
    /// Re-solves with a wider contact search margin.
    pub(super) search_widenings: usize,
    /// Candidate nodes of the final solve.
    pub(super) candidates: usize,
    pub(super) converged: bool,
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
pub(super) fn solve_active_set(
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
        if cfg!(any(debug_assertions, feature = "invariant-checks")) && sure {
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
