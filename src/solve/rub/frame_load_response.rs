//! The machine's response to the known force history on its frame
//! ([`FrameLoad`]: the ambient vibration of its surroundings), added to a
//! finished run's history by superposition.
//!
//! Out of contact the rotor on its foundation and the casing on the frame
//! are linear, so their response to the frame load is that of the same
//! plants driven by the load alone, from rest at t = 0: the rotor plant with
//! the load on its two frame inputs and no unbalance
//! ([`RotorPlant::load_only`]), the casing through the base load of the
//! frame's acceleration. The run keeps it apart from its history
//! ([`super::RubRun::frame_load_response`]), and the sensors read the sum
//! ([`super::RubRun::sensed_history`]): the disk relative to the frame, the
//! frame, the housings, the casing probe.
//!
//! The one thing left out is the contact's reaction to it: the rub force is
//! solved without the ambient motion, so the labels and the steady-state
//! detection describe the rub itself, not the surroundings. The ambient
//! motion of the disk relative to the frame is micrometres (measured in
//! docs/design.md, "Ambient vibration") against clearances of millimetres
//! and rub penetrations of tens of micrometres; what it would change in the
//! contact force is of the order of the contact stiffness times that motion.

use super::casing_plant::CasingPlant;
use super::frame_load::FrameLoad;
use super::history::History;
use super::rotor_plant::RotorPlant;
use std::sync::Arc;

/// The flexible casing the load's response also reaches, and the ring node
/// its history records.
pub(super) struct CasingProbe<'a> {
    pub casing: &'a CasingPlant,
    pub node: usize,
}

/// The response of the machine to its frame load, one row per row of the
/// run's history (zero at t = 0, the plants starting at rest).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrameLoadResponse {
    /// The disk relative to the frame: x, y, m, and vx, vy, m/s.
    pub disk: [Vec<f64>; 4],
    /// The casing probe's absolute displacement (frame plus the flexible
    /// casing's own), x and y, m.
    pub casing_m: [Vec<f64>; 2],
    /// The frame's displacement, x and y, m.
    pub frame_m: [Vec<f64>; 2],
    /// The first two bearings' housing displacements, x and y, m.
    pub housing_m: [[Vec<f64>; 2]; 2],
}

impl FrameLoadResponse {
    /// `history` with this response added to its disk, casing, frame and
    /// housing columns: what the machine's sensors see.
    pub fn added_to(&self, history: &History) -> History {
        let mut h = history.clone();
        let add = |column: &mut Vec<f64>, response: &[f64]| {
            column.iter_mut().zip(response).for_each(|(v, r)| *v += r);
        };
        add(&mut h.disk_x_m, &self.disk[0]);
        add(&mut h.disk_y_m, &self.disk[1]);
        add(&mut h.disk_vx_m_per_s, &self.disk[2]);
        add(&mut h.disk_vy_m_per_s, &self.disk[3]);
        add(&mut h.casing_x_m, &self.casing_m[0]);
        add(&mut h.casing_y_m, &self.casing_m[1]);
        add(&mut h.frame_x_m, &self.frame_m[0]);
        add(&mut h.frame_y_m, &self.frame_m[1]);
        for (columns, response) in h.housing_m.iter_mut().zip(&self.housing_m) {
            add(&mut columns[0], &response[0]);
            add(&mut columns[1], &response[1]);
        }
        h
    }

    fn with_len(n: usize) -> Self {
        let column = || vec![0.0; n];
        FrameLoadResponse {
            disk: std::array::from_fn(|_| column()),
            casing_m: std::array::from_fn(|_| column()),
            frame_m: std::array::from_fn(|_| column()),
            housing_m: std::array::from_fn(|_| std::array::from_fn(|_| column())),
        }
    }
}

/// Decay times the response is given to become stationary before the rows
/// it must cover: after three of the slowest mode's decay times the
/// response's variance is within e⁻⁶ (0.25 %) of its stationary value.
pub const SETTLING_DECAY_TIMES: f64 = 3.0;

/// The response to `load` of the rotor `plant` on its frame and, when
/// given, of the flexible casing mounted on it, over a run's `rows` steps
/// from t = 0. Only the rows from `needed_from` on are wanted (the analysis
/// window): the plants start at rest [`SETTLING_DECAY_TIMES`] slowest decay
/// times before it (or at t = 0), and the rows before that stay zero.
pub(super) fn frame_load_response(
    rows: usize,
    needed_from: usize,
    plant: &RotorPlant,
    casing: Option<CasingProbe<'_>>,
    load: &Arc<FrameLoad>,
) -> FrameLoadResponse {
    let mut out = FrameLoadResponse::with_len(rows);
    let rotor = plant.load_only(Arc::clone(load));
    let dt = rotor.step_s();
    let slowest_s = casing
        .as_ref()
        .map_or(0.0, |c| c.casing.slowest_decay_s(dt))
        .max(rotor.slowest_decay_s());
    let lead_rows = (SETTLING_DECAY_TIMES * slowest_s / dt).ceil();
    let from = if lead_rows.is_finite() {
        needed_from.saturating_sub(lead_rows as usize)
    } else {
        0
    };
    let mut state_r = rotor.rest_run_state();
    let mut casing_state = casing.as_ref().map(|c| {
        let t_s = from as f64 * dt;
        let a0 = rotor
            .frame_acceleration_prediction(&state_r, t_s)
            .unwrap_or([0.0; 2]);
        (c.casing.rest(), c.casing.frame_modal_forces(a0))
    });
    for k in from + 1..rows {
        let (t0, t1) = ((k - 1) as f64 * dt, k as f64 * dt);
        let disk = rotor.advance(&mut state_r, [0.0; 2], t0);
        let Some(motion) = rotor.foundation_motion(&state_r, [0.0; 2], t1) else {
            return out;
        };
        let mut casing_rel = [0.0; 2];
        if let (Some(c), Some((state_c, start))) = (&casing, &mut casing_state) {
            let a1 = rotor
                .frame_acceleration_prediction(&state_r, t1)
                .unwrap_or([0.0; 2]);
            let end = c.casing.frame_modal_forces(a1);
            c.casing.predict(state_c, start);
            c.casing.add_end_forces(state_c, &end);
            *start = end;
            casing_rel = c
                .casing
                .modal_displacement(&c.casing.outputs(state_c), c.node);
        }
        for (column, v) in out.disk.iter_mut().zip(disk) {
            column[k] = v;
        }
        for axis in 0..2 {
            out.frame_m[axis][k] = motion.frame_m[axis];
            out.casing_m[axis][k] = motion.frame_m[axis] + casing_rel[axis];
            for (columns, m) in out.housing_m.iter_mut().zip(&motion.housings_m) {
                columns[axis][k] = m[axis];
            }
        }
    }
    out
}
