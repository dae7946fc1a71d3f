//! Time stepping against the rigid ring: one implicit 2-unknown contact
//! solve (the rub force on the disk) per step.

use super::continuation::RunEnd;
use super::continuation::StatorEnd;
use super::error::RubError;
use super::history::Sample;
use super::newton;
use super::recorder::Recorder;
use super::rotor_plant::DiskState;
use super::run::RubRun;
use super::scenario::RubScenario;
use crate::contact::RigidRing;
use crate::contact::rigid_ring::{RingContact, RingContactJacobian};
use crate::solve::propagator::ModalState;

/// The ring and its centre (computed once per run).
struct Ring<'a> {
    law: &'a RigidRing,
    centre_m: [f64; 2],
}

fn ring_force(ring: &Ring, y: &DiskState, spin: f64, radius: f64) -> RingContact {
    ring.law
        .force_about(ring.centre_m, [y[0], y[1]], [y[2], y[3]], spin, radius)
}

/// The residual R(x) = x − F(y(x)) of the end-of-step force x and its
/// Jacobian I − ∂F/∂p·S_p − ∂F/∂v·S_v, where y = pred + S x is the disk
/// state the force x leaves at the end of the step (S: rows 0–1 position,
/// 2–3 velocity).
fn residual(
    ring: &Ring,
    pred: &DiskState,
    s: &[[f64; 2]; 4],
    x: &[f64; 2],
    spin: f64,
    radius: f64,
) -> ([f64; 2], [[f64; 2]; 2]) {
    let y = with_force(pred, s, x);
    let (
        c,
        RingContactJacobian {
            d_position: jp,
            d_velocity: jv,
        },
    ) = ring
        .law
        .force_and_jacobian_about(ring.centre_m, [y[0], y[1]], [y[2], y[3]], spin, radius);
    let mut j = [[0.0; 2]; 2];
    for (a, row) in j.iter_mut().enumerate() {
        for (b, v) in row.iter_mut().enumerate() {
            let dfdx =
                jp[a][0] * s[0][b] + jp[a][1] * s[1][b] + jv[a][0] * s[2][b] + jv[a][1] * s[3][b];
            *v = f64::from(a == b) - dfdx;
        }
    }
    ([x[0] - c.force_n[0], x[1] - c.force_n[1]], j)
}

/// Disk state at the end of the step for end force `f`.
fn with_force(pred: &DiskState, s: &[[f64; 2]; 4], f: &[f64]) -> DiskState {
    let mut y = *pred;
    for (row, v) in y.iter_mut().enumerate() {
        *v += s[row][0] * f[0] + s[row][1] * f[1];
    }
    y
}

pub(super) fn run(
    scenario: &RubScenario,
    plant: &super::rotor_plant::RotorPlant,
    ring: &RigidRing,
    disk_radius_m: f64,
    initial: ModalState,
) -> Result<RubRun, RubError> {
    let dt = scenario.integration.dt_s;
    let spin = plant.spin_rad_s;
    let law = ring;
    let ring = &Ring {
        law,
        centre_m: law.geometry.centre_m(),
    };
    let y0 = plant.disk(&initial, 0.0);
    let mut contact = ring_force(ring, &y0, spin, disk_radius_m);
    let mut state = plant.run_state(&initial, contact.force_n);
    let mut rec = Recorder::new(
        scenario,
        &sample(ring, 0.0, &y0, &contact, plant.unbalance_force(0.0)).on_foundation(
            plant
                .foundation_motion(&state, contact.force_n, 0.0)
                .as_ref(),
        ),
    );
    let force_scale = (plant.unbalance_force_n + law.stiffness_n_per_m * law.clearance_m).max(1.0);
    let max_steps = (scenario.integration.max_duration_s / dt).ceil() as usize;
    let mut before = RingContact::default(); // the contact of the step before
    let mut t_end = 0.0;
    for k in 0..max_steps {
        let t0 = k as f64 * dt;
        let t1 = t0 + dt;
        t_end = t1;
        let pred = plant.advance(&mut state, contact.force_n, t0);
        // Newton starts from the linear extrapolation of the last two
        // forces (smooth while the contact lasts).
        let mut f = if contact.normal_n > 0.0 && before.normal_n > 0.0 {
            [
                2.0 * contact.force_n[0] - before.force_n[0],
                2.0 * contact.force_n[1] - before.force_n[1],
            ]
        } else {
            contact.force_n
        };
        let s = &plant.end_sensitivity;
        let report = newton::solve2(&mut f, force_scale, |x| {
            residual(ring, &pred, s, x, spin, disk_radius_m)
        });
        rec.stats.max_newton_iterations = rec.stats.max_newton_iterations.max(report.iterations);
        rec.stats.newton_iterations += report.iterations;
        rec.stats.unconverged_steps += usize::from(!report.converged);
        let y = with_force(&pred, &plant.end_sensitivity, &f);
        before = contact;
        contact = ring_force(ring, &y, spin, disk_radius_m);
        // Use the solved force (consistent with the state to the tolerance).
        contact.force_n = f;
        let s = sample(ring, t1, &y, &contact, plant.unbalance_force(t1))
            .on_foundation(plant.foundation_motion(&state, f, t1).as_ref());
        if rec.accept(&s)? {
            break;
        }
    }
    let end = RunEnd::new(
        scenario.rotor.clone(),
        plant.system_state(&state, contact.force_n, t_end),
        plant.spin_rad_s * t_end + plant.unbalance_phase_rad,
        StatorEnd::RigidRing,
    );
    Ok(rec.finish(scenario, plant.unbalance_force_n, end))
}

/// The ring moves with the contact: its support deflects by the
/// penetration along the contact normal; that is the rigid model's
/// "casing" signal (relative to the frame that carries the ring, made
/// absolute by [`Sample::on_foundation`]).
fn sample(ring: &Ring, t: f64, y: &DiskState, c: &RingContact, unbalance: [f64; 2]) -> Sample {
    let centre = ring.centre_m;
    let (dx, dy) = (y[0] - centre[0], y[1] - centre[1]);
    let r = (dx * dx + dy * dy).sqrt();
    let ring_m = if c.normal_n > 0.0 && r > 0.0 {
        [c.penetration_m * dx / r, c.penetration_m * dy / r]
    } else {
        [0.0, 0.0]
    };
    Sample {
        time_s: t,
        disk: *y,
        casing_m: ring_m,
        rub_n: c.force_n,
        normal_n: c.normal_n,
        unbalance_n: unbalance,
        penetration_m: c.penetration_m,
        nodes_in_contact: u32::from(c.normal_n > 0.0),
        ..Sample::default()
    }
}
