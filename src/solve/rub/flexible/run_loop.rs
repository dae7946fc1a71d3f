//! The flexible-casing run: the time loop (predict the rotor and the
//! casing force-free, solve the end-of-step contacts, add their effect),
//! the recorded samples and the end state to continue from.

use super::active_set::StepCache;
use super::contact_state::{ContactState, contact_state_of};
use super::residual::Step;
use super::search::{Contacts, solve_contacts};
use super::set_newton::SolveReport;
use crate::solve::propagator::{ChainedState, ModalState};
use crate::solve::rub::casing_plant::CasingPlant;
use crate::solve::rub::continuation::RunEnd;
use crate::solve::rub::continuation::StatorEnd;
use crate::solve::rub::error::RubError;
use crate::solve::rub::history::Sample;
use crate::solve::rub::recorder::Recorder;
use crate::solve::rub::rotor_plant::{DiskState, RotorPlant};
use crate::solve::rub::run::{RubRun, RunStats};
use crate::solve::rub::scenario::{FlexibleCasing, RubScenario};

/// What a flexible-casing run needs: the scenario, its rotor and casing
/// plants, the casing as a rub partner, the disk's rim radius, and where
/// the run starts.
pub(in crate::solve::rub) struct FlexibleRun<'a> {
    /// The scenario run.
    pub(in crate::solve::rub) scenario: &'a RubScenario,
    /// The rotor at the scenario's speed.
    pub(in crate::solve::rub) rotor: &'a RotorPlant,
    /// The reduced casing.
    pub(in crate::solve::rub) casing: &'a CasingPlant,
    /// The contact law, friction and probe node.
    pub(in crate::solve::rub) stator: &'a FlexibleCasing,
    /// Rim radius of the rubbing disk, m.
    pub(in crate::solve::rub) disk_radius_m: f64,
    /// The rotor's initial deviation state.
    pub(in crate::solve::rub) initial: ModalState,
    /// When continuing an earlier run, its casing state and contacts
    /// (`None`: the casing at rest, out of contact).
    pub(in crate::solve::rub) stator_start: Option<(ModalState, Contacts)>,
}

/// Run the scenario from the rotor's `initial` deviation state and the
/// casing's `stator_start` (see [`FlexibleRun`]).
pub(in crate::solve::rub) fn run(run: FlexibleRun) -> Result<RubRun, RubError> {
    let FlexibleRun {
        scenario,
        rotor,
        casing,
        stator,
        disk_radius_m,
        initial,
        stator_start,
    } = run;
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
    let initial = initial_sample(&step, &state_c, &state_r, &initial, &contacts);
    let mut rec = Recorder::new(scenario, &initial);
    let max_steps = (scenario.integration.max_duration_s / dt).ceil() as usize;
    let mut cache = StepCache::default();
    let mut before: Contacts = Vec::new(); // the contacts of the step before
    // The modal forces at the start of the next step: of `contacts`, plus
    // the frame's acceleration on a casing mounted on a frame.
    let frame = rotor.frame_acceleration_sensitivity();
    let mut modal_forces = casing.modal_forces(&contacts);
    if let Some(a) = frame_acceleration(rotor, &state_r, &contacts, 0.0) {
        add(&mut modal_forces, &casing.frame_modal_forces(a));
    }
    let mut t_end = 0.0;
    for k in 0..max_steps {
        let t0 = k as f64 * dt;
        let t1 = t0 + dt;
        t_end = t1;
        let pred = rotor.advance(&mut state_r, total_on_disk(&contacts), t0);
        casing.predict(&mut state_c, &modal_forces);
        // On a frame: the end-of-step load of its predicted acceleration
        // (the part the end rub force adds is in the end sensitivities,
        // [`CasingPlant::mount_on_frame`], and enters below).
        let frame_pred = rotor.frame_acceleration_prediction(&state_r, t1);
        if let Some(a) = frame_pred {
            casing.add_end_forces(&mut state_c, &casing.frame_modal_forces(a));
        }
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
        tally(&mut rec.stats, &report);
        contacts = solved;
        modal_forces = casing.modal_forces(&contacts);
        let f_end = total_on_disk(&contacts);
        if let (Some(s), Some(a)) = (frame, frame_pred) {
            // The end rub force's share of the frame's acceleration, then
            // the whole end acceleration's load for the next step's start.
            let da = [
                s[0][0] * f_end[0] + s[0][1] * f_end[1],
                s[1][0] * f_end[0] + s[1][1] * f_end[1],
            ];
            let mut end = modal_forces.clone();
            add(&mut end, &casing.frame_modal_forces(da));
            casing.add_end_forces(&mut state_c, &end);
            add(
                &mut modal_forces,
                &casing.frame_modal_forces([a[0] + da[0], a[1] + da[1]]),
            );
        } else {
            casing.add_end_forces(&mut state_c, &modal_forces);
        }
        // The end state: the prediction plus the end force's exact effect.
        let y = step.disk_with(&pred, f_end);
        let sample = Sample {
            unbalance_n: rotor.unbalance_force(t1),
            ..record(&step, &state_c, t1, &y, &contacts, contact)
        }
        .on_foundation(rotor.foundation_motion(&state_r, f_end, t1).as_ref());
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

/// The sample at t = 0 of the rotor's `initial` state and the casing's
/// `state_c` with its `contacts`.
fn initial_sample(
    step: &Step,
    state_c: &ModalState,
    state_r: &ChainedState,
    initial: &ModalState,
    contacts: &[(usize, [f64; 2])],
) -> Sample {
    let y0 = step.rotor.disk(initial, 0.0);
    Sample {
        unbalance_n: step.rotor.unbalance_force(0.0),
        ..record(
            step,
            state_c,
            0.0,
            &y0,
            contacts,
            contact_state_of(step, state_c, &y0, contacts),
        )
    }
    .on_foundation(
        step.rotor
            .foundation_motion(state_r, total_on_disk(contacts), 0.0)
            .as_ref(),
    )
}

/// The frame's acceleration in the run state `state_r` whose step ended
/// with `contacts` at `t_s` (`None` without a frame).
fn frame_acceleration(
    rotor: &RotorPlant,
    state_r: &ChainedState,
    contacts: &[(usize, [f64; 2])],
    t_s: f64,
) -> Option<[f64; 2]> {
    let a = rotor.frame_acceleration_prediction(state_r, t_s)?;
    let s = rotor.frame_acceleration_sensitivity()?;
    let f = total_on_disk(contacts);
    Some(std::array::from_fn(|r| {
        a[r] + s[r][0] * f[0] + s[r][1] * f[1]
    }))
}

/// a += b, element by element.
fn add(a: &mut [f64], b: &[f64]) {
    a.iter_mut().zip(b).for_each(|(x, y)| *x += y);
}

/// Add a step's Newton work `report` to the run's diagnostics.
fn tally(stats: &mut RunStats, report: &SolveReport) {
    stats.max_newton_iterations = stats.max_newton_iterations.max(report.max_iterations);
    stats.newton_iterations += report.iterations;
    stats.jacobian_factorisations += report.factorisations;
    stats.exact_jacobian_fallbacks += report.exact_fallbacks;
    stats.search_widenings += report.search_widenings;
    stats.contact_candidates += report.candidates;
    stats.unconverged_steps += usize::from(!report.converged);
}

/// The total force of the `contacts` on the disk, N.
fn total_on_disk(contacts: &[(usize, [f64; 2])]) -> [f64; 2] {
    contacts
        .iter()
        .fold([0.0; 2], |a, (_, f)| [a[0] + f[0], a[1] + f[1]])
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
        ..Sample::default()
    }
}
