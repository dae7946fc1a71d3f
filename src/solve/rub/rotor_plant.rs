//! The rotor as seen by the rub solver: an exactly propagated linear system
//! whose inputs are the rub force on the disk and whose outputs are the
//! disk centre's position and velocity, plus the unbalance drive.
//!
//! The state is kept as the deviation ξ = η − η_p(t) of the modal
//! coordinates from the linear steady-state unbalance response η_p(t)
//! (superposition: ξ obeys the same equations driven by the rub force
//! alone). The unbalance then costs nothing per step: its contribution to
//! the outputs is the closed-form steady state y_p(t) = Re(P e^{iΩt} +
//! M e^{−iΩt}) per output, added when the disk is read.

use super::error::RubError;
use crate::model::rotor::{DOFS_PER_NODE, Rotor};
use crate::solve::modal::{Measured, rotor_first_order};
use crate::solve::propagator::{ChainedState, ChainedStep, ModalState, Propagator, SinusoidDrive};
use faer::c64;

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
        let outputs = [
            (dx, Measured::Displacement),
            (dy, Measured::Displacement),
            (dx, Measured::Velocity),
            (dy, Measured::Velocity),
        ];
        let sys = rotor_first_order(&matrices, speed_hz, &[dx, dy], &outputs)?;
        let propagator = Propagator::new(&sys.a, &sys.b, &sys.c, dt_s)?;
        let chained = propagator
            .chained()
            .expect("the rotor system has two inputs and four outputs");
        let omega = 2.0 * std::f64::consts::PI * speed_hz;
        let f = c64::from_polar(unbalance_kgm * omega * omega, unbalance_phase_rad);
        let unbalance = propagator.sinusoid(&[f, f * c64::new(0.0, -1.0)], omega);
        let steady_outputs =
            std::array::from_fn(|r| propagator.sinusoid_output_phasors(&unbalance, r));
        let mut end_sensitivity = [[0.0; 2]; 4];
        for (row, r) in end_sensitivity.iter_mut().enumerate() {
            for (col, v) in r.iter_mut().enumerate() {
                *v = propagator.end_sensitivity(row, col);
            }
        }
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
        })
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
        self.chained.deferred(state, f)
    }

    /// Advance the run state over [t, t + h] whose start rub force `f` is the
    /// end force of the step before (from [`Self::run_state`] or the last
    /// `advance`), and return the disk's predicted (force-free) end state at
    /// the instant of phasor `p` ([`Self::phasor`] of t + h). The end force,
    /// once solved, acts on the disk through [`Self::end_sensitivity`] and
    /// enters the state with the next step.
    pub fn advance(&self, state: &mut ChainedState, f: [f64; 2], p: c64) -> DiskState {
        let deviation = self.chained.advance(state, f);
        let mut y = self.linear_disk_at(p);
        for (v, d) in y.iter_mut().zip(deviation) {
            *v += d;
        }
        y
    }

    /// The rotor's own state z (see [`Propagator::system_state`]: the
    /// undamped modal coordinates, the same at every spin speed) at `t_s`,
    /// from the run state `state` whose last step ended with the rub force
    /// `f`: the deviation plus the linear unbalance response at `t_s`.
    pub fn system_state(&self, state: &ChainedState, f: [f64; 2], t_s: f64) -> Vec<f64> {
        let mut eta = self.chained.undeferred(state, f);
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

    /// Unbalance force (x, y) at time t, N.
    pub fn unbalance_force(&self, t_s: f64) -> [f64; 2] {
        self.unbalance_force_at(self.phasor(t_s))
    }

    /// [`Self::unbalance_force`] at the instant of phasor `p`:
    /// U Ω² (cos, sin)(Ωt + φ).
    pub fn unbalance_force_at(&self, p: c64) -> [f64; 2] {
        let f = p * self.unbalance_phasor;
        [f.re, f.im]
    }

    /// The step, s.
    pub fn step_s(&self) -> f64 {
        self.propagator.step_s()
    }
}
