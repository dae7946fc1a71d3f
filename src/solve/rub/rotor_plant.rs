//! The rotor as seen by the rub solver: an exactly propagated linear system
//! whose inputs are the rub force on the disk and whose outputs are the
//! disk centre's position and velocity, plus the unbalance drive.
//!
//! The state is kept as the deviation ξ = η − η_p(t) of the modal
//! coordinates from the linear steady-state unbalance response η_p(t)
//! (superposition: ξ obeys the same equations driven by the rub force
//! alone). The unbalance then costs nothing per step: its contribution to
//! the outputs is the closed-form steady state y_p(t) = Re(P e^{iΩt} +
//! M e^{−iΩt}) per output, added when the disk is read. A ramped
//! unbalance ([`UnbalanceRamp`]) enters as the force it withholds,
//! (s(t) − 1)·U Ω² e^{i(Ωt+φ)}, added to the rub force on the disk.
//!
//! **On a frame.** When the rotor has a frame ([`Rotor::frame`]), the
//! stator is mounted on it: the rub force acts on the disk and its reaction
//! on the frame (the stator's rigid-body inertia is part of the frame's
//! mass), and the plant's disk outputs are the disk *relative to the
//! frame* — what the contact law needs, and what a proximity probe mounted
//! on the casing reads. The unbalance and the ramp's withheld force then
//! enter through inputs of their own, on the disk alone, and a known force
//! history on the frame ([`FrameLoad`], the ambient vibration of the
//! surroundings) through two more, on the frame: the *known inputs*, whose
//! whole first-order-hold contribution enters the kept state at each step
//! (columns [`KNOWN_COLS`]). The frame's and pedestals' absolute motion and
//! the frame's acceleration are read with [`OutputTap`]s ([`Foundation`]).

use super::error::RubError;
use super::frame_load::FrameLoad;
use super::scenario::RubScenario;
use super::unbalance_ramp::UnbalanceRamp;
use crate::model::rotor::{DOFS_PER_NODE, Rotor};
use crate::solve::modal::{Measured, rotor_first_order_combined};
use crate::solve::propagator::{
    ChainedState, ChainedStep, ModalState, OutputTap, Propagator, SinusoidDrive,
};
use faer::c64;
use std::sync::Arc;

/// The input columns of the known inputs on a frame: the withheld
/// unbalance force on the disk (x, y), then the frame load (x, y).
const KNOWN_COLS: [usize; KNOWN] = [2, 3, 4, 5];
/// Number of known inputs on a frame.
const KNOWN: usize = 4;

/// Disk position and velocity (x, y, vx, vy).
pub type DiskState = [f64; 4];

/// The rotor plant at one spin speed.
#[derive(Debug, Clone)]
pub struct RotorPlant {
    propagator: Propagator,
    /// The step as one pass, for the run loops (input: the rub force on
    /// the disk; outputs: x, y, vx, vy).
    chained: ChainedStep<2, 4>,
    unbalance: SinusoidDrive,
    /// Linear steady-state phasors (P, M) of the outputs x, y, vx, vy.
    steady_outputs: [(c64, c64); 4],
    /// U Ω² e^{iφ}: the unbalance force at t = 0 as a complex number.
    unbalance_phasor: c64,
    /// ∂(x, y, vx, vy)_end / ∂(Fx, Fy)_end over one step.
    pub end_sensitivity: [[f64; 2]; 4],
    /// Spin speed ω, rad/s.
    pub spin_rad_s: f64,
    /// Unbalance force magnitude U ω², N.
    pub unbalance_force_n: f64,
    /// Unbalance magnitude, kg·m, and phase, rad.
    pub unbalance_kgm: f64,
    /// Unbalance angular position at t = 0, rad.
    pub unbalance_phase_rad: f64,
    /// The unbalance's start ramp, if any (full unbalance throughout when
    /// `None`).
    ramp: Option<UnbalanceRamp>,
    /// The pedestals and frame, when the rotor stands on them.
    foundation: Option<Foundation>,
    /// The known force history on the frame, if any.
    frame_load: Option<Arc<FrameLoad>>,
}

/// Linear steady-state phasors (P, M) of one output: y = Re(P e^{iΩt} + M e^{−iΩt}).
type Phasors = (c64, c64);

/// The outputs of a rotor on a foundation beyond the disk's.
#[derive(Debug, Clone)]
struct Foundation {
    /// End-of-step output rows x, y, vx, vy per unit known input
    /// ([`KNOWN_COLS`]) at the start (`start`) and end (`end`) of a step, on
    /// a frame (zero without one: the withheld force then shares the rub
    /// columns).
    known_start: [[f64; KNOWN]; 4],
    known_end: [[f64; KNOWN]; 4],
    /// Absolute displacement rows: the frame's (x, y) if any, then each
    /// pedestal's (x, y).
    displacement: OutputTap,
    displacement_steady: Vec<Phasors>,
    /// The frame's acceleration (x, y), if there is a frame.
    acceleration: Option<FrameAcceleration>,
    /// On a frame the unbalance has input columns of its own (2, 3) on the
    /// disk alone, since the rub inputs 0, 1 carry the reaction on the
    /// frame; the frame load has columns 4, 5.
    has_frame: bool,
    /// The displacement pair of each bearing's housing (its pedestal, or the
    /// frame), `None` for a bearing on the ground.
    housing_pairs: Vec<Option<usize>>,
}

/// The frame's acceleration as a tap of its velocity rows.
#[derive(Debug, Clone)]
struct FrameAcceleration {
    tap: OutputTap,
    steady: [Phasors; 2],
    /// ∂a_end/∂(rub force on the disk)_end: through the state and the
    /// direct feedthrough (the reaction acting on the frame's mass).
    rub_sensitivity: [[f64; 2]; 2],
    /// The direct feedthrough of the known inputs ([`KNOWN_COLS`]) to the
    /// acceleration (their state part is in the kept state already).
    known_feedthrough: [[f64; KNOWN]; 2],
}

/// The absolute motion of the foundation at one instant, m: what the
/// history records of it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FoundationMotion {
    /// The frame's displacement (zero without a frame).
    pub frame_m: [f64; 2],
    /// The first two bearings' housing displacements: each its pedestal's,
    /// or the frame's (zero on the ground, or without such a bearing).
    pub housings_m: [[f64; 2]; 2],
}

impl RotorPlant {
    /// Build the plant for `rotor` at `speed_hz` with the disk at `disk_node`
    /// and step `dt_s`.
    pub fn new(
        rotor: &Rotor,
        disk_node: usize,
        speed_hz: f64,
        unbalance_kgm: f64,
        unbalance_phase_rad: f64,
        dt_s: f64,
    ) -> Result<Self, RubError> {
        let matrices = rotor.matrices();
        let (dx, dy) = (DOFS_PER_NODE * disk_node, DOFS_PER_NODE * disk_node + 1);
        let frame = rotor.frame_x_dof();
        // The disk relative to the frame (to the ground without a frame),
        // and the rub force on the disk with its reaction on the frame.
        let relative = |disk_dof: usize, axis: usize| -> Vec<(usize, f64)> {
            let mut p = vec![(disk_dof, 1.0)];
            p.extend(frame.map(|f| (f + axis, -1.0)));
            p
        };
        let (rel_x, rel_y) = (relative(dx, 0), relative(dy, 1));
        let mut inputs = vec![rel_x.clone(), rel_y.clone()];
        if let Some(f) = frame {
            inputs.extend([vec![(dx, 1.0)], vec![(dy, 1.0)]]);
            inputs.extend([vec![(f, 1.0)], vec![(f + 1, 1.0)]]);
        }
        let mut outputs = vec![
            (rel_x.clone(), Measured::Displacement),
            (rel_y.clone(), Measured::Displacement),
            (rel_x, Measured::Velocity),
            (rel_y, Measured::Velocity),
        ];
        let mounts: Vec<usize> = frame
            .into_iter()
            .chain((0..rotor.pedestals.len()).map(|p| rotor.pedestal_x_dof(p)))
            .collect();
        for &m in &mounts {
            outputs.push((vec![(m, 1.0)], Measured::Displacement));
            outputs.push((vec![(m + 1, 1.0)], Measured::Displacement));
        }
        if let Some(f) = frame {
            outputs.push((vec![(f, 1.0)], Measured::Velocity));
            outputs.push((vec![(f + 1, 1.0)], Measured::Velocity));
        }
        let sys = rotor_first_order_combined(&matrices, speed_hz, &inputs, &outputs)?;
        let propagator = Propagator::new(&sys.a, &sys.b, &sys.c, dt_s)?;
        let chained = propagator
            .chained()
            .expect("the rotor system has at least two inputs and four outputs");
        let omega = 2.0 * std::f64::consts::PI * speed_hz;
        let f = c64::from_polar(unbalance_kgm * omega * omega, unbalance_phase_rad);
        let zero = c64::new(0.0, 0.0);
        let unbalance_inputs = if frame.is_some() {
            vec![zero, zero, f, f * c64::new(0.0, -1.0), zero, zero]
        } else {
            vec![f, f * c64::new(0.0, -1.0)]
        };
        let unbalance = propagator.sinusoid(&unbalance_inputs, omega);
        let steady_outputs =
            std::array::from_fn(|r| propagator.sinusoid_output_phasors(&unbalance, r));
        let mut end_sensitivity = [[0.0; 2]; 4];
        for (row, r) in end_sensitivity.iter_mut().enumerate() {
            for (col, v) in r.iter_mut().enumerate() {
                *v = propagator.end_sensitivity(row, col);
            }
        }
        let has_frame = frame.is_some();
        let housing_pairs = rotor
            .bearings
            .iter()
            .map(|b| match (b.pedestal, has_frame) {
                (Some(p), _) => Some(p + usize::from(has_frame)),
                (None, true) => Some(0),
                (None, false) => None,
            })
            .collect();
        let foundation = rotor.has_foundation().then(|| {
            foundation_taps(
                &propagator,
                &sys,
                &unbalance,
                omega,
                mounts.len(),
                has_frame,
                housing_pairs,
            )
        });
        Ok(RotorPlant {
            propagator,
            chained,
            unbalance,
            steady_outputs,
            unbalance_phasor: f,
            end_sensitivity,
            spin_rad_s: omega,
            unbalance_force_n: unbalance_kgm * omega * omega,
            unbalance_kgm,
            unbalance_phase_rad,
            ramp: None,
            foundation,
            frame_load: None,
        })
    }

    /// The plant of `scenario`: its rotor, rubbing disk, speed, unbalance
    /// and step, on the scenario's [`RubScenario::mounted_rotor`]. (The
    /// scenario's frame load is added to the run by superposition,
    /// [`Self::load_only`].)
    pub fn of(scenario: &RubScenario) -> Result<Self, RubError> {
        RotorPlant::new(
            &scenario.mounted_rotor(),
            scenario.disk_node,
            scenario.speed_hz,
            scenario.unbalance_kgm,
            scenario.unbalance_phase_rad,
            scenario.integration.dt_s,
        )
    }

    /// The same plant driven by the known force history `load` on its frame
    /// alone: no unbalance (nor its ramp), so that from rest its outputs are
    /// the response to the load. A rotor without a frame has no input for
    /// it and stays at rest ([`RubScenario::validate`] refuses that case).
    pub fn load_only(&self, load: Arc<FrameLoad>) -> Self {
        let zero = c64::new(0.0, 0.0);
        let mut p = self.clone();
        p.steady_outputs = [(zero, zero); 4];
        p.unbalance_phasor = zero;
        p.unbalance_force_n = 0.0;
        p.ramp = None;
        if let Some(fd) = p.foundation.as_mut() {
            fd.displacement_steady.fill((zero, zero));
            if let Some(acc) = fd.acceleration.as_mut() {
                acc.steady = [(zero, zero); 2];
            }
        }
        p.frame_load = Some(load);
        p
    }

    /// The longest decay time 1/|Re λ| of the plant's modes, s.
    pub fn slowest_decay_s(&self) -> f64 {
        self.propagator
            .eigenvalues()
            .iter()
            .map(|l| 1.0 / l.re.abs())
            .fold(0.0, f64::max)
    }

    /// The run state at rest with no force on the disk (of a
    /// [`Self::load_only`] plant: the deviation from a zero steady state).
    pub fn rest_run_state(&self) -> ChainedState {
        let rest = ModalState(vec![c64::new(0.0, 0.0); self.propagator.len()]);
        self.chained.deferred(&rest, [0.0; 2])
    }

    /// Largest disk radius of the linear steady orbit, m, over `samples`
    /// instants of one revolution.
    pub fn linear_orbit_radius_m(&self, samples: usize) -> f64 {
        let period_s = std::f64::consts::TAU / self.spin_rad_s;
        (0..samples)
            .map(|k| {
                let y = self.linear_disk(k as f64 * period_s / samples as f64);
                y[0].hypot(y[1])
            })
            .fold(0.0, f64::max)
    }

    /// The plant with the unbalance ramped by `ramp` (`None`: full
    /// unbalance from t = 0).
    pub fn with_ramp(mut self, ramp: Option<UnbalanceRamp>) -> Self {
        self.ramp = ramp;
        self
    }

    /// The force the ramp withholds at `t_s` (zero without a ramp and once
    /// it has ended): (s(t) − 1) times the full unbalance force, N.
    fn withheld(&self, t_s: f64) -> [f64; 2] {
        let Some(ramp) = self.ramp else {
            return [0.0; 2];
        };
        let k = ramp.scale(t_s) - 1.0;
        if k == 0.0 {
            return [0.0; 2];
        }
        let f = self.full_unbalance_force_at(self.phasor(t_s));
        [k * f[0], k * f[1]]
    }

    /// The known inputs at `t_s` ([`KNOWN_COLS`]): the withheld force, then
    /// the frame load.
    fn known(&self, t_s: f64) -> [f64; KNOWN] {
        let w = self.withheld(t_s);
        let l = self.frame_load.as_ref().map_or([0.0; 2], |l| l.at(t_s));
        [w[0], w[1], l[0], l[1]]
    }

    /// True when the unbalance (and so the withheld force) has inputs of
    /// its own, apart from the rub force (a rotor on a frame).
    fn separate_unbalance(&self) -> bool {
        self.foundation.as_ref().is_some_and(|f| f.has_frame)
    }

    /// The input of the rub columns at `t_s`: `f`, plus the withheld force
    /// when it shares them (no frame): the disk's whole non-linear input
    /// besides the steady unbalance.
    fn with_withheld(&self, f: [f64; 2], t_s: f64) -> [f64; 2] {
        if self.separate_unbalance() {
            return f;
        }
        let w = self.withheld(t_s);
        [f[0] + w[0], f[1] + w[1]]
    }

    /// The state that starts the run at `scale` times the linear steady
    /// state (at t = 0): 1 is the linear steady state itself (ξ = 0), 0 is
    /// rest (ξ = −η_p(0)).
    pub fn scaled_linear_steady_state(&self, scale: f64) -> ModalState {
        let mut xi = self.propagator.sinusoid_steady_state(&self.unbalance, 0.0);
        xi.0.iter_mut().for_each(|v| *v *= scale - 1.0);
        xi
    }

    /// The disk position and velocity of the linear steady state at `t_s`.
    pub fn linear_disk(&self, t_s: f64) -> DiskState {
        self.linear_disk_at(self.phasor(t_s))
    }

    /// e^{iΩt}: the rotation phasor at `t_s`, shared by the reads of one
    /// instant ([`Self::advance`], [`Self::unbalance_force_at`]).
    pub fn phasor(&self, t_s: f64) -> c64 {
        c64::from_polar(1.0, self.spin_rad_s * t_s)
    }

    fn linear_disk_at(&self, p: c64) -> DiskState {
        self.steady_outputs
            .map(|(plus, minus)| (plus * p + minus * p.conj()).re)
    }

    /// The run state of the modal state `state` whose step ended with the
    /// rub force `f` on the disk: the state without that force's
    /// end-of-step contribution (see [`ChainedStep`]), which each
    /// [`Self::advance`] then carries into the next step.
    pub fn run_state(&self, state: &ModalState, f: [f64; 2]) -> ChainedState {
        self.chained.deferred(state, self.with_withheld(f, 0.0))
    }

    /// Advance the run state over [t0, t0 + h] whose start rub force `f` is
    /// the end force of the step before (from [`Self::run_state`] or the
    /// last `advance`), and return the disk's predicted end state at
    /// t0 + h, free of the end rub force. The end rub force, once solved,
    /// acts on the disk through [`Self::end_sensitivity`] and enters the
    /// state with the next step. The ramp's withheld force is part of the
    /// input at both ends, and so is the frame load.
    pub fn advance(&self, state: &mut ChainedState, f: [f64; 2], t0_s: f64) -> DiskState {
        let t1_s = t0_s + self.step_s();
        let deviation = self.chained.advance(state, self.with_withheld(f, t0_s));
        let mut y = self.linear_disk_at(self.phasor(t1_s));
        if let Some(fd) = self.foundation.as_ref().filter(|f| f.has_frame) {
            // The known inputs, known at both ends, enter the kept state
            // whole (they are not deferred like the rub force).
            let (u0, u1) = (self.known(t0_s), self.known(t1_s));
            for (v, (d, (s0, s1))) in y.iter_mut().zip(
                deviation
                    .iter()
                    .zip(fd.known_start.iter().zip(&fd.known_end)),
            ) {
                *v += d + dot(s0, &u0) + dot(s1, &u1);
            }
            for (j, &col) in KNOWN_COLS.iter().enumerate() {
                self.propagator.add_known_input(state, col, u0[j], u1[j]);
            }
            return y;
        }
        let w1 = self.withheld(t1_s);
        for (row, (v, d)) in y.iter_mut().zip(deviation).enumerate() {
            let s = &self.end_sensitivity[row];
            *v += d + s[0] * w1[0] + s[1] * w1[1];
        }
        y
    }

    /// The foundation's absolute displacement at the end of the step just
    /// advanced (`state` after [`Self::advance`] to `t1_s`) whose end rub
    /// force is `f`. `None` when the rotor stands on rigid ground.
    pub fn foundation_motion(
        &self,
        state: &ChainedState,
        f: [f64; 2],
        t1_s: f64,
    ) -> Option<FoundationMotion> {
        let fd = self.foundation.as_ref()?;
        let p = self.phasor(t1_s);
        let u = self.with_withheld(f, t1_s);
        // The kept state holds the known inputs whole; only the deferred
        // end input (the rub force, with the withheld force without a
        // frame) is added through the end sensitivities.
        let row = |r: usize| {
            let (plus, minus) = fd.displacement_steady[r];
            let s = |c: usize| fd.displacement.end_sensitivity(r, c);
            fd.displacement.read_row(state, r)
                + (plus * p + minus * p.conj()).re
                + s(0) * u[0]
                + s(1) * u[1]
        };
        let pair = |i: usize| [row(2 * i), row(2 * i + 1)];
        let frame_m = if fd.has_frame { pair(0) } else { [0.0; 2] };
        let housings_m = std::array::from_fn(|b| match fd.housing_pairs.get(b) {
            Some(Some(0)) if fd.has_frame => frame_m,
            Some(Some(i)) => pair(*i),
            _ => [0.0; 2],
        });
        Some(FoundationMotion {
            frame_m,
            housings_m,
        })
    }

    /// The frame's acceleration at the end of the step just advanced
    /// (`state` after [`Self::advance`] to `t1_s`), free of the end rub
    /// force, m/s²; add [`Self::frame_acceleration_sensitivity`] times the
    /// end rub force on the disk. `None` without a frame.
    pub fn frame_acceleration_prediction(
        &self,
        state: &ChainedState,
        t1_s: f64,
    ) -> Option<[f64; 2]> {
        let fd = self.foundation.as_ref()?;
        let acc = fd.acceleration.as_ref()?;
        let p = self.phasor(t1_s);
        let known = self.known(t1_s);
        Some(std::array::from_fn(|r| {
            let (plus, minus) = acc.steady[r];
            acc.tap.read_row(state, r)
                + (plus * p + minus * p.conj()).re
                + dot(&acc.known_feedthrough[r], &known)
        }))
    }

    /// ∂(frame acceleration)_end/∂(rub force on the disk)_end, (m/s²)/N:
    /// the reaction on the frame's mass, directly, and through the state
    /// over the step. `None` without a frame.
    pub fn frame_acceleration_sensitivity(&self) -> Option<[[f64; 2]; 2]> {
        Some(
            self.foundation
                .as_ref()?
                .acceleration
                .as_ref()?
                .rub_sensitivity,
        )
    }

    /// The rotor's own state z (see [`Propagator::system_state`]: the
    /// undamped modal coordinates, the same at every spin speed) at `t_s`,
    /// from the run state `state` whose last step ended with the rub force
    /// `f`: the deviation plus the linear unbalance response at `t_s`.
    pub fn system_state(&self, state: &ChainedState, f: [f64; 2], t_s: f64) -> Vec<f64> {
        let mut eta = self.chained.undeferred(state, self.with_withheld(f, t_s));
        let steady = self.propagator.sinusoid_steady_state(&self.unbalance, t_s);
        for (e, p) in eta.0.iter_mut().zip(&steady.0) {
            *e += p;
        }
        self.propagator.system_state(&eta)
    }

    /// The modal deviation state (from the linear unbalance response) at
    /// t = 0 of the rotor's own state `z`, for a run that continues from
    /// another plant's [`Self::system_state`]. `None` when `z` is not a
    /// state of this rotor (another size).
    pub fn deviation_of(&self, z: &[f64]) -> Option<ModalState> {
        if z.len() != self.system_size() {
            return None;
        }
        let mut xi = self.propagator.modal_state(z);
        let steady = self.propagator.sinusoid_steady_state(&self.unbalance, 0.0);
        for (e, p) in xi.0.iter_mut().zip(&steady.0) {
            *e -= p;
        }
        Some(xi)
    }

    /// Size of the rotor's own state z.
    pub fn system_size(&self) -> usize {
        self.propagator.system_size()
    }

    /// Disk position and velocity at time `t_s` for the state `state`.
    pub fn disk(&self, state: &ModalState, t_s: f64) -> DiskState {
        self.disk_at(state, self.phasor(t_s))
    }

    /// [`Self::disk`] at the instant of phasor `p` ([`Self::phasor`]).
    pub fn disk_at(&self, state: &ModalState, p: c64) -> DiskState {
        let mut y = self.linear_disk_at(p);
        for (row, v) in y.iter_mut().enumerate() {
            *v += self.propagator.output(state, row);
        }
        y
    }

    /// Unbalance force (x, y) acting at time t, ramp included, N.
    pub fn unbalance_force(&self, t_s: f64) -> [f64; 2] {
        let scale = self.ramp.map_or(1.0, |r| r.scale(t_s));
        let f = self.full_unbalance_force_at(self.phasor(t_s));
        [scale * f[0], scale * f[1]]
    }

    /// The full unbalance force at the instant of phasor `p`
    /// ([`Self::phasor`]): U Ω² (cos, sin)(Ωt + φ).
    fn full_unbalance_force_at(&self, p: c64) -> [f64; 2] {
        let f = p * self.unbalance_phasor;
        [f.re, f.im]
    }

    /// The step, s.
    pub fn step_s(&self) -> f64 {
        self.propagator.step_s()
    }
}

/// The foundation's taps of a plant whose outputs are the disk's four, the
/// `mounts` (x, y) displacement pairs, then the frame's velocity pair when
/// `has_frame`; `housing_pairs` names each bearing's housing pair.
fn foundation_taps(
    propagator: &Propagator,
    sys: &crate::solve::modal::FirstOrderSystem,
    unbalance: &SinusoidDrive,
    omega: f64,
    mounts: usize,
    has_frame: bool,
    housing_pairs: Vec<Option<usize>>,
) -> Foundation {
    let rows: Vec<usize> = (4..4 + 2 * mounts).collect();
    let displacement = propagator.tap(&rows, false);
    let displacement_steady = rows
        .iter()
        .map(|&r| propagator.sinusoid_output_phasors(unbalance, r))
        .collect();
    let known_cols = |r: usize, f: &dyn Fn(usize, usize) -> f64| -> [f64; KNOWN] {
        if has_frame {
            KNOWN_COLS.map(|c| f(r, c))
        } else {
            [0.0; KNOWN]
        }
    };
    let known_start =
        std::array::from_fn(|r| known_cols(r, &|r, c| propagator.start_sensitivity(r, c)));
    let known_end =
        std::array::from_fn(|r| known_cols(r, &|r, c| propagator.end_sensitivity(r, c)));
    let acceleration = has_frame.then(|| {
        let v_rows = [4 + 2 * mounts, 5 + 2 * mounts];
        let tap = propagator.tap(&v_rows, true);
        let i_omega = c64::new(0.0, omega);
        let steady = v_rows.map(|r| {
            let (plus, minus) = propagator.sinusoid_output_phasors(unbalance, r);
            (i_omega * plus, -i_omega * minus)
        });
        // Direct feedthrough D = C_v B: the input's own acceleration of
        // the frame's mass.
        let feedthrough = |row: usize, col: usize| -> f64 {
            (0..sys.b.nrows())
                .map(|i| sys.c[(row, i)] * sys.b[(i, col)])
                .sum()
        };
        let rub_sensitivity = std::array::from_fn(|r| {
            std::array::from_fn(|j| tap.end_sensitivity(r, j) + feedthrough(v_rows[r], j))
        });
        let known_feedthrough =
            std::array::from_fn(|r| KNOWN_COLS.map(|c| feedthrough(v_rows[r], c)));
        FrameAcceleration {
            rub_sensitivity,
            known_feedthrough,
            tap,
            steady,
        }
    });
    Foundation {
        known_start,
        known_end,
        displacement,
        displacement_steady,
        acceleration,
        has_frame,
        housing_pairs,
    }
}

/// Σ aⱼ bⱼ.
fn dot<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
