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

use super::error::RubError;
use super::scenario::RubScenario;
use super::unbalance_ramp::UnbalanceRamp;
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
    /// The unbalance's start ramp, if any (full unbalance throughout when
    /// `None`).
    ramp: Option<UnbalanceRamp>,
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
            ramp: None,
        })
    }

    /// The plant of `scenario`: its rotor, rubbing disk, speed, unbalance
    /// and step.
    pub fn of(scenario: &RubScenario) -> Result<Self, RubError> {
        RotorPlant::new(
            &scenario.rotor,
            scenario.disk_node,
            scenario.speed_hz,
            scenario.unbalance_kgm,
            scenario.unbalance_phase_rad,
            scenario.integration.dt_s,
        )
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

    /// `f` plus the withheld force at `t_s`: the disk's whole non-linear
    /// input besides the steady unbalance.
    fn with_withheld(&self, f: [f64; 2], t_s: f64) -> [f64; 2] {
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
    /// input at both ends.
    pub fn advance(&self, state: &mut ChainedState, f: [f64; 2], t0_s: f64) -> DiskState {
        let t1_s = t0_s + self.step_s();
        let deviation = self.chained.advance(state, self.with_withheld(f, t0_s));
        let mut y = self.linear_disk_at(self.phasor(t1_s));
        let w = self.withheld(t1_s);
        for (row, (v, d)) in y.iter_mut().zip(deviation).enumerate() {
            let s = &self.end_sensitivity[row];
            *v += d + s[0] * w[0] + s[1] * w[1];
        }
        y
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
