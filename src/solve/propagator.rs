//! Exact discrete-time propagation of a linear system in diagonal (complex
//! modal) form.
//!
//! A linear time-invariant system ż = A z + B u(t), y = C z is diagonalised,
//! A = W Λ W⁻¹, so each modal coordinate η_k = (W⁻¹z)_k obeys the scalar
//! equation η̇_k = λ_k η_k + b̃_k u(t) with b̃ = W⁻¹B, and y = C W η. Over a
//! step h the scalar equation is integrated exactly for
//!
//! * an input that varies linearly over the step (first-order hold, used for
//!   the contact forces, which the integrator solves for at the end of the
//!   step — the force never lags the state):
//!   η₁ = E η₀ + b̃ [(I₁ − I₂/h) u₀ + (I₂/h) u₁], with E = e^{λh},
//!   I₁ = (E − 1)/λ, I₂ = (E − 1 − λh)/λ²;
//! * a sinusoidal input Re(F̂ e^{iΩt}) (the unbalance), integrated in closed
//!   form: ∫₀ʰ e^{λ(h−s)} e^{iΩ(t₀+s)} ds = e^{iΩt₀} (e^{iΩh} − E)/(iΩ − λ).
//!
//! Real systems have conjugate eigenvalue pairs; only the member with
//! Im λ > 0 is propagated and counted twice (y = Σ 2 Re(c̃_k η_k)), real
//! eigenvalues once. The linear part therefore has no time-step error and
//! no stability limit at all: the step only has to resolve the contact
//! events and the force variation (Moler & Van Loan, SIAM Review 45 (2003)
//! 3–49, method 15; the first-order-hold formula is that of Franklin, Powell
//! & Workman, *Digital Control of Dynamic Systems*, 1998, section 6.3).

use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::{Mat, c64};

/// Errors building a propagator.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PropagatorError {
    /// The eigen-decomposition failed or is defective (no full set of
    /// eigenvectors, so the system cannot be diagonalised).
    #[error("cannot diagonalise the linear system: {0}")]
    Diagonalisation(String),
}

/// One propagated modal coordinate with its precomputed step coefficients.
#[derive(Debug, Clone)]
struct ModeStep {
    /// e^{λh}
    e: c64,
    /// FOH weights of u₀ and u₁ (per unit b̃).
    w0: c64,
    w1: c64,
    /// 1 for a real eigenvalue, 2 for the representative of a conjugate pair.
    weight: f64,
}

/// A diagonalised linear system with exact step coefficients for step `h`.
#[derive(Debug, Clone)]
pub struct Propagator {
    modes: Vec<ModeStep>,
    /// b̃: modal input matrix, modes × inputs, row-major (mode k's inputs
    /// are contiguous).
    input: Vec<c64>,
    /// FOH start-of-step gains w₀·b̃, inputs × modes, row-major (one
    /// input's modal gains are contiguous, so a step is a few axpys).
    start_gain: Vec<c64>,
    /// FOH end-of-step gains w₁·b̃, inputs × modes, row-major.
    end_gain: Vec<c64>,
    inputs: usize,
    /// c̃ (already multiplied by the pair weight): outputs × modes,
    /// row-major (one output's modal weights are contiguous).
    output: Vec<c64>,
    eigenvalues: Vec<c64>,
    step_s: f64,
    /// W, the eigenvectors of A (columns; all of them, both members of
    /// every conjugate pair), and its LU: the maps between the modal state
    /// and the system's own state z (see [`Self::system_state`]).
    eigenvectors: Mat<c64>,
    eigenvector_lu: PartialPivLu<c64>,
    /// Column of W of each propagated mode.
    keep: Vec<usize>,
}

/// State of a [`Propagator`]: the modal coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalState(pub Vec<c64>);

impl Propagator {
    /// Diagonalise ż = A z + B u, y = C z for the step `step_s`.
    pub fn new(
        a: &Mat<f64>,
        b: &Mat<f64>,
        c: &Mat<f64>,
        step_s: f64,
    ) -> Result<Self, PropagatorError> {
        let n = a.nrows();
        let evd = a
            .eigen()
            .map_err(|e| PropagatorError::Diagonalisation(format!("{e:?}")))?;
        let (s, w) = (evd.S(), evd.U());
        let scale = (0..n).map(|k| s[k].norm()).fold(0.0, f64::max).max(1.0);
        let keep: Vec<usize> = (0..n).filter(|&k| s[k].im >= -1e-12 * scale).collect();
        // b̃ = W⁻¹ B via a complex LU of W; a defective A shows as a singular W.
        let b_c = Mat::<c64>::from_fn(n, b.ncols(), |i, j| c64::new(b[(i, j)], 0.0));
        let lu = w.partial_piv_lu();
        let b_modal = lu.solve(&b_c);
        check_finite(&b_modal)?;
        let c_c = Mat::<c64>::from_fn(c.nrows(), n, |i, j| c64::new(c[(i, j)], 0.0));
        let c_modal = &c_c * w;
        let mut modes = Vec::with_capacity(keep.len());
        for &k in &keep {
            let lambda = s[k];
            let weight = if lambda.im > 1e-12 * scale { 2.0 } else { 1.0 };
            modes.push(step_coefficients(lambda, step_s, weight));
        }
        let inputs = b.ncols();
        let input: Vec<c64> = (0..keep.len())
            .flat_map(|i| (0..inputs).map(move |j| (i, j)))
            .map(|(i, j)| b_modal[(keep[i], j)])
            .collect();
        let gain = |w: fn(&ModeStep) -> c64| -> Vec<c64> {
            (0..inputs)
                .flat_map(|j| (0..modes.len()).map(move |k| (j, k)))
                .map(|(j, k)| w(&modes[k]) * input[k * inputs + j])
                .collect()
        };
        let (start_gain, end_gain) = (gain(|m| m.w0), gain(|m| m.w1));
        let output = (0..c.nrows())
            .flat_map(|i| (0..keep.len()).map(move |k| (i, k)))
            .map(|(i, k)| c_modal[(i, keep[k])] * modes[k].weight)
            .collect();
        Ok(Propagator {
            eigenvectors: w.to_owned(),
            eigenvector_lu: lu,
            keep: keep.clone(),
            eigenvalues: keep.iter().map(|&k| s[k]).collect(),
            modes,
            input,
            start_gain,
            end_gain,
            inputs,
            output,
            step_s,
        })
    }

    /// Number of propagated modal coordinates.
    pub fn len(&self) -> usize {
        self.modes.len()
    }

    /// True when the system has no state.
    pub fn is_empty(&self) -> bool {
        self.modes.is_empty()
    }

    /// The system's own (real) state z = W η of the modal state `state`:
    /// each conjugate pair's representative counts with its partner,
    /// z = Σ weight_k Re(w_k η_k). The inverse of [`Self::modal_state`] for
    /// the states of a real system.
    pub fn system_state(&self, state: &ModalState) -> Vec<f64> {
        let w = &self.eigenvectors;
        (0..w.nrows())
            .map(|i| {
                self.keep
                    .iter()
                    .zip(&self.modes)
                    .zip(&state.0)
                    .map(|((&k, m), eta)| m.weight * (w[(i, k)] * eta).re)
                    .sum()
            })
            .collect()
    }

    /// Size of the system's own state z.
    pub fn system_size(&self) -> usize {
        self.eigenvectors.nrows()
    }

    /// The modal state of the system state `z` (η = W⁻¹ z, the propagated
    /// members). With [`Self::system_state`] this carries a state from one
    /// propagator to another of the same state space — the rotor at
    /// another spin speed, whose state z is in the same (speed-independent)
    /// coordinates.
    pub fn modal_state(&self, z: &[f64]) -> ModalState {
        assert_eq!(
            z.len(),
            self.eigenvectors.nrows(),
            "a state of the system's size"
        );
        let rhs = Mat::<c64>::from_fn(z.len(), 1, |i, _| c64::new(z[i], 0.0));
        let eta = self.eigenvector_lu.solve(&rhs);
        ModalState(self.keep.iter().map(|&k| eta[(k, 0)]).collect())
    }

    /// The step h the coefficients are for, s.
    pub fn step_s(&self) -> f64 {
        self.step_s
    }

    /// Eigenvalues of the propagated modes, rad/s.
    pub fn eigenvalues(&self) -> &[c64] {
        &self.eigenvalues
    }

    /// The zero state.
    pub fn zero_state(&self) -> ModalState {
        ModalState(vec![c64::new(0.0, 0.0); self.len()])
    }

    /// Outputs y = Re(c̃ η).
    pub fn outputs(&self, state: &ModalState, out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.output(state, i);
        }
    }

    /// One output row y_i = Re(c̃_i η) = Σ (Re c̃ Re η − Im c̃ Im η).
    pub fn output(&self, state: &ModalState, row: usize) -> f64 {
        let n = self.len();
        let c = &self.output[row * n..(row + 1) * n];
        c.iter()
            .zip(&state.0)
            .map(|(c, e)| c.re * e.re - c.im * e.im)
            .sum()
    }

    /// Sensitivity of output `row` at the end of a step to input `col` at
    /// the end of the step (FOH weight I₂/h): ∂y₁/∂u₁.
    pub fn end_sensitivity(&self, row: usize, col: usize) -> f64 {
        self.sensitivity(row, col, |m| m.w1)
    }

    /// Σ_k Re(c̃_row,k b̃_k,col · weight(mode k)): an output's sensitivity
    /// to an input through one of the FOH weights.
    fn sensitivity(&self, row: usize, col: usize, weight: fn(&ModeStep) -> c64) -> f64 {
        let n = self.len();
        (0..n)
            .map(|k| {
                (self.output[row * n + k]
                    * self.input[k * self.inputs + col]
                    * weight(&self.modes[k]))
                .re
            })
            .sum()
    }

    /// The step coefficients of a system with exactly one propagated mode
    /// and one input (a single damped oscillator): `None` otherwise.
    pub fn single_mode(&self) -> Option<SingleMode> {
        if self.len() != 1 || self.inputs != 1 {
            return None;
        }
        Some(SingleMode {
            e: self.modes[0].e,
            start_gain: self.start_gain[0],
            end_gain: self.end_gain[0],
            outputs: self.output.clone(),
        })
    }

    /// Advance the state by one step with inputs `u0` at the start and `u1`
    /// at the end (first-order hold). Inputs that are zero in both can be
    /// skipped by listing only the active input columns in `active`.
    pub fn step(&self, state: &mut ModalState, active: &[usize], u0: &[f64], u1: &[f64]) {
        self.step_start(state, active, u0);
        self.add_end_input(state, active, u1);
    }

    /// Advance the state by one step with inputs `u0` at the start and none
    /// at the end: η ← E η + w₀ b̃ u₀. [`Self::add_end_input`] completes the
    /// step once the end-of-step inputs are known.
    pub fn step_start(&self, state: &mut ModalState, active: &[usize], u0: &[f64]) {
        for (m, eta) in self.modes.iter().zip(state.0.iter_mut()) {
            *eta *= m.e;
        }
        self.add_gains(&self.start_gain, state, active, u0);
    }

    /// Add the end-of-step input contribution w₁ b̃ u₁ (w₁ = I₂/h) alone:
    /// after [`Self::step_start`] this completes the step once u₁ is known.
    pub fn add_end_input(&self, state: &mut ModalState, active: &[usize], u1: &[f64]) {
        self.add_gains(&self.end_gain, state, active, u1);
    }

    /// η += Σ_j gain_j u_j over the active inputs (one axpy per input).
    fn add_gains(&self, gain: &[c64], state: &mut ModalState, active: &[usize], u: &[f64]) {
        let n = self.len();
        for &j in active {
            let uj = u[j];
            if uj == 0.0 {
                continue;
            }
            for (eta, g) in state.0.iter_mut().zip(&gain[j * n..(j + 1) * n]) {
                *eta += g * uj;
            }
        }
    }

    /// Modal response to the sinusoidal input Re(F̂ e^{iΩt}) (complex input
    /// amplitudes `f_hat` per input column): precomputed exact step terms.
    pub fn sinusoid(&self, f_hat: &[c64], omega_rad_s: f64) -> SinusoidDrive {
        let h = self.step_s;
        let i = c64::new(0.0, 1.0);
        let mut plus = Vec::with_capacity(self.len());
        let mut minus = Vec::with_capacity(self.len());
        let mut steady_plus = Vec::with_capacity(self.len());
        let mut steady_minus = Vec::with_capacity(self.len());
        for (k, m) in self.modes.iter().enumerate() {
            let lambda = self.eigenvalues[k];
            let b = &self.input[k * self.inputs..(k + 1) * self.inputs];
            let bf: c64 = (0..f_hat.len()).map(|j| b[j] * f_hat[j]).sum();
            let bf_conj: c64 = (0..f_hat.len()).map(|j| b[j] * f_hat[j].conj()).sum();
            plus.push(0.5 * bf * exact_sine_integral(i * omega_rad_s, lambda, m.e, h));
            minus.push(0.5 * bf_conj * exact_sine_integral(-i * omega_rad_s, lambda, m.e, h));
            steady_plus.push(0.5 * bf / (i * omega_rad_s - lambda));
            steady_minus.push(0.5 * bf_conj / (-i * omega_rad_s - lambda));
        }
        SinusoidDrive {
            omega_rad_s,
            plus,
            minus,
            steady_plus,
            steady_minus,
        }
    }

    /// Add the sinusoid's exact contribution over the step starting at `t0_s`.
    pub fn step_sinusoid(&self, state: &mut ModalState, drive: &SinusoidDrive, t0_s: f64) {
        let phasor = c64::from_polar(1.0, drive.omega_rad_s * t0_s);
        let conj = phasor.conj();
        for k in 0..self.len() {
            state.0[k] += drive.plus[k] * phasor + drive.minus[k] * conj;
        }
    }

    /// The steady-state output `row` under the sinusoid alone as phasor
    /// coefficients (P, M): y(t) = Re(P e^{iΩt} + M e^{−iΩt}).
    pub fn sinusoid_output_phasors(&self, drive: &SinusoidDrive, row: usize) -> (c64, c64) {
        let n = self.len();
        let c = &self.output[row * n..(row + 1) * n];
        let plus = c.iter().zip(&drive.steady_plus).map(|(c, s)| c * s).sum();
        let minus = c.iter().zip(&drive.steady_minus).map(|(c, s)| c * s).sum();
        (plus, minus)
    }

    /// The periodic steady state of the system driven by the sinusoid alone,
    /// at time `t_s` (the linear steady-state response).
    pub fn sinusoid_steady_state(&self, drive: &SinusoidDrive, t_s: f64) -> ModalState {
        let phasor = c64::from_polar(1.0, drive.omega_rad_s * t_s);
        ModalState(
            (0..self.len())
                .map(|k| drive.steady_plus[k] * phasor + drive.steady_minus[k] * phasor.conj())
                .collect(),
        )
    }
}

/// The exact step of one oscillator mode η with one input u (see
/// [`Propagator::single_mode`]): η₁ = e η₀ + start_gain u₀ + end_gain u₁,
/// and output i is Re(outputs[i] η).
#[derive(Debug, Clone, PartialEq)]
pub struct SingleMode {
    /// e^{λh}.
    pub e: c64,
    /// FOH gain of the start-of-step input, w₀ b̃.
    pub start_gain: c64,
    /// FOH gain of the end-of-step input, w₁ b̃.
    pub end_gain: c64,
    /// Output weights c̃ (pair weight included), one per output row.
    pub outputs: Vec<c64>,
}

/// The step of a [`Propagator`] in a loop where the input at the end of
/// one step is the input at the start of the next (a contact force solved
/// at the end of each step), with I inputs and O outputs, as one fused pass
/// per step.
///
/// The first-order-hold step is η₊ = E η + w₀ b̃ u + w₁ b̃ u₊. The state
/// kept is ζ = η − w₁ b̃ u, the modal state without the contribution of its
/// own end input: the *prediction* of the step, before its end input is
/// known. Then ζ₊ = E ζ + (E w₁ + w₀) b̃ u — the end input of one step is
/// never added separately, and the prediction's outputs are read in the
/// same pass. The arithmetic is the propagator's, regrouped: ζ's outputs
/// equal those of [`Propagator::step_start`] to rounding.
///
/// (Each mode's coefficients are contiguous. Separate real and imaginary
/// arrays, with the outputs as dot products, measured 20 % more
/// instructions for a whole rigid-ring run with the rotor's 20 modes: the
/// four output reductions then cost more than the vectorised update saves.)
#[derive(Debug, Clone)]
pub struct ChainedStep<const I: usize, const O: usize> {
    modes: Vec<ChainedMode<I, O>>,
}

/// One mode's coefficients of a [`ChainedStep`].
#[derive(Debug, Clone, Copy)]
struct ChainedMode<const I: usize, const O: usize> {
    e: c64,
    /// (E w₁ + w₀) b̃_j per input j.
    carry: [c64; I],
    /// w₁ b̃_j per input j.
    end: [c64; I],
    /// c̃ (pair weight included) per output row.
    output: [c64; O],
}

/// The kept state ζ of a [`ChainedStep`].
#[derive(Debug, Clone, PartialEq)]
pub struct ChainedState(Vec<c64>);

impl<const I: usize, const O: usize> ChainedStep<I, O> {
    /// The kept state ζ = η − w₁ b̃ u of the modal state `state`, whose
    /// step ended with the input `u`.
    pub fn deferred(&self, state: &ModalState, u: [f64; I]) -> ChainedState {
        ChainedState(self.plus_end_input(&state.0, u, -1.0))
    }

    /// The modal state η = ζ + w₁ b̃ u of the kept state `zeta` whose step
    /// ended with the input `u` (the inverse of [`Self::deferred`]).
    pub fn undeferred(&self, zeta: &ChainedState, u: [f64; I]) -> ModalState {
        ModalState(self.plus_end_input(&zeta.0, u, 1.0))
    }

    /// `state` + `sign` · w₁ b̃ u.
    fn plus_end_input(&self, state: &[c64], u: [f64; I], sign: f64) -> Vec<c64> {
        self.modes
            .iter()
            .zip(state)
            .map(|(m, s)| {
                let mut z = *s;
                for (g, uj) in m.end.iter().zip(u) {
                    z += g * (sign * uj);
                }
                z
            })
            .collect()
    }

    /// Advance the kept state over one step whose start input is `u` (the
    /// end input of the step before) and return the outputs of the
    /// prediction, Re(c̃ ζ₊) per row.
    pub fn advance(&self, zeta: &mut ChainedState, u: [f64; I]) -> [f64; O] {
        let mut y = [0.0; O];
        for (m, z) in self.modes.iter().zip(zeta.0.iter_mut()) {
            let mut next = m.e * *z;
            for (g, uj) in m.carry.iter().zip(u) {
                next += g * uj;
            }
            *z = next;
            for (yr, c) in y.iter_mut().zip(&m.output) {
                *yr += c.re * next.re - c.im * next.im;
            }
        }
        y
    }
}

impl Propagator {
    /// The [`ChainedStep`] of this propagator over its first I inputs and
    /// first O output rows (further inputs enter with
    /// [`Self::add_known_input`], further rows are read with an
    /// [`OutputTap`]); `None` unless it has at least I inputs and O outputs.
    pub fn chained<const I: usize, const O: usize>(&self) -> Option<ChainedStep<I, O>> {
        let n = self.len();
        if self.inputs < I || self.output.len() < O * n {
            return None;
        }
        let modes = self
            .modes
            .iter()
            .enumerate()
            .map(|(k, m)| {
                let b = |j: usize| self.input[k * self.inputs + j];
                ChainedMode {
                    e: m.e,
                    carry: std::array::from_fn(|j| (m.e * m.w1 + m.w0) * b(j)),
                    end: std::array::from_fn(|j| m.w1 * b(j)),
                    output: std::array::from_fn(|r| self.output[r * n + k]),
                }
            })
            .collect();
        Some(ChainedStep { modes })
    }
}

/// Output rows of a [`Propagator`] read from the kept state ζ of its
/// [`ChainedStep`], outside the fused pass: outputs only some runs need
/// (the frame and pedestal motion of a rotor on a foundation), so the
/// others pay nothing for them. A row can also be read differentiated in
/// time: d/dt Re(c̃ η) = Re(c̃ λ η) for the free response, which with the
/// system's direct feedthrough (added by the caller) is the derivative of
/// the output (a velocity row gives an acceleration).
#[derive(Debug, Clone)]
pub struct OutputTap {
    /// Weights per row and mode, rows × modes, row-major.
    weights: Vec<c64>,
    /// ∂y_end/∂u_end per row and input, rows × inputs, row-major.
    end: Vec<f64>,
    inputs: usize,
    rows: usize,
}

impl OutputTap {
    /// The rows' values of the kept state `zeta`: after
    /// [`ChainedStep::advance`], the prediction at the end of the step,
    /// free of the end input.
    pub fn read(&self, zeta: &ChainedState) -> Vec<f64> {
        (0..self.rows).map(|r| self.read_row(zeta, r)).collect()
    }

    /// Row `r` of [`Self::read`] alone (no allocation).
    pub fn read_row(&self, zeta: &ChainedState, r: usize) -> f64 {
        let n = zeta.0.len();
        self.weights[r * n..(r + 1) * n]
            .iter()
            .zip(&zeta.0)
            .map(|(c, z)| c.re * z.re - c.im * z.im)
            .sum()
    }

    /// ∂(row)_end/∂(input col)_end through the state (feedthrough not
    /// included).
    pub fn end_sensitivity(&self, row: usize, col: usize) -> f64 {
        self.end[row * self.inputs + col]
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }
}

impl Propagator {
    /// Sensitivity of output `row` at the end of a step to input `col` at
    /// the start of the step (FOH weight I₁ − I₂/h): ∂y₁/∂u₀.
    pub fn start_sensitivity(&self, row: usize, col: usize) -> f64 {
        self.sensitivity(row, col, |m| m.w0)
    }

    /// Add to the kept state of a [`ChainedStep`] over the same modes, just
    /// advanced over a step, the whole first-order-hold contribution of an
    /// input known at both ends of that step (column `col`, not one of the
    /// chained step's deferred inputs): ζ += b̃_col (w₀ u₀ + w₁ u₁). Its
    /// effect on an output row is [`Self::start_sensitivity`] · u₀ +
    /// [`Self::end_sensitivity`] · u₁.
    pub fn add_known_input(&self, zeta: &mut ChainedState, col: usize, u0: f64, u1: f64) {
        if u0 == 0.0 && u1 == 0.0 {
            return;
        }
        let n = self.len();
        let (g0, g1) = (
            &self.start_gain[col * n..(col + 1) * n],
            &self.end_gain[col * n..(col + 1) * n],
        );
        for ((z, a), b) in zeta.0.iter_mut().zip(g0).zip(g1) {
            *z += a * u0 + b * u1;
        }
    }

    /// An [`OutputTap`] of the output rows `rows`, each differentiated in
    /// time when `differentiate`.
    pub fn tap(&self, rows: &[usize], differentiate: bool) -> OutputTap {
        let n = self.len();
        let weights: Vec<c64> = rows
            .iter()
            .flat_map(|&r| (0..n).map(move |k| (r, k)))
            .map(|(r, k)| {
                let c = self.output[r * n + k];
                if differentiate {
                    c * self.eigenvalues[k]
                } else {
                    c
                }
            })
            .collect();
        let end = (0..rows.len())
            .flat_map(|r| (0..self.inputs).map(move |j| (r, j)))
            .map(|(r, j)| {
                (0..n)
                    .map(|k| {
                        (weights[r * n + k] * self.input[k * self.inputs + j] * self.modes[k].w1).re
                    })
                    .sum()
            })
            .collect();
        OutputTap {
            weights,
            end,
            inputs: self.inputs,
            rows: rows.len(),
        }
    }
}

/// Precomputed exact step terms of a sinusoidal input (see
/// [`Propagator::sinusoid`]).
#[derive(Debug, Clone)]
pub struct SinusoidDrive {
    omega_rad_s: f64,
    plus: Vec<c64>,
    minus: Vec<c64>,
    steady_plus: Vec<c64>,
    steady_minus: Vec<c64>,
}

fn check_finite(m: &Mat<c64>) -> Result<(), PropagatorError> {
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            if !(m[(i, j)].re.is_finite() && m[(i, j)].im.is_finite()) {
                return Err(PropagatorError::Diagonalisation(
                    "eigenvector matrix is singular (defective system)".into(),
                ));
            }
        }
    }
    Ok(())
}

/// E, and the FOH weights (I₁ − I₂/h) and I₂/h, with series expansions where
/// λh is small enough for the closed forms to cancel.
fn step_coefficients(lambda: c64, h: f64, weight: f64) -> ModeStep {
    let x = lambda * h;
    let e = x.exp();
    let (i1, i2) = if x.norm() < 1e-4 {
        // I₁ = h(1 + x/2 + x²/6 + x³/24), I₂ = h²(1/2 + x/6 + x²/24 + x³/120)
        let i1 = h * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x / 24.0)));
        let i2 = h * h * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x / 120.0)));
        (i1, i2)
    } else {
        ((e - 1.0) / lambda, (e - 1.0 - x) / (lambda * lambda))
    };
    ModeStep {
        e,
        w0: i1 - i2 / h,
        w1: i2 / h,
        weight,
    }
}

/// ∫₀ʰ e^{λ(h−s)} e^{σs} ds = (e^{σh} − e^{λh})/(σ − λ), with the limit h·e^{λh}
/// when σ → λ.
fn exact_sine_integral(sigma: c64, lambda: c64, e_lambda: c64, h: f64) -> c64 {
    let d = sigma - lambda;
    if (d * h).norm() < 1e-8 {
        h * e_lambda * (1.0 + 0.5 * d * h)
    } else {
        ((sigma * h).exp() - e_lambda) / d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Single-DOF oscillator ẍ + 2ζω ẋ + ω² x = u/m, with a constant force:
    /// the exact step response x(t) = (u/k)(1 − e^{−ζωt}(cos ω_d t +
    /// ζω/ω_d sin ω_d t)) (any vibrations text) must be reproduced at the step
    /// points to round-off, whatever the step (FOH is exact for constant u).
    #[test]
    fn constant_force_step_response_is_exact() {
        let (m, k, zeta): (f64, f64, f64) = (2.0, 800.0, 0.05);
        let w = (k / m).sqrt();
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-k / m, -2.0 * zeta * w]][i][j]);
        let b = Mat::from_fn(2, 1, |i, _| [0.0, 1.0 / m][i]);
        let c = Mat::from_fn(1, 2, |_, j| [1.0, 0.0][j]);
        let h = 0.013; // deliberately coarse: ≈ 0.04 of a period
        let p = Propagator::new(&a, &b, &c, h).unwrap();
        let mut s = p.zero_state();
        let u = [5.0];
        let wd = w * (1.0 - zeta * zeta).sqrt();
        for n in 1..=200 {
            p.step(&mut s, &[0], &u, &u);
            let t = n as f64 * h;
            let exact = u[0] / k
                * (1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin()));
            assert!((p.output(&s, 0) - exact).abs() < 1e-12, "step {n}");
        }
    }

    /// The state matrix of two masses on springs (ground–m1–m2), each
    /// damped to ground, in z = [x1, x2, v1, v2]; and the masses.
    fn two_masses() -> (Mat<f64>, [f64; 2]) {
        let (m1, m2, k1, k2, c1) = (1.5, 0.7, 900.0, 400.0, 3.0);
        let a = Mat::from_fn(4, 4, |i, j| {
            [
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
                [-(k1 + k2) / m1, k2 / m1, -c1 / m1, 0.0],
                [k2 / m2, -k2 / m2, 0.0, -c1 / m2],
            ][i][j]
        });
        (a, [m1, m2])
    }

    /// A tap of a chained step reads what the propagator's own outputs read,
    /// differentiated rows included (the derivative of a displacement row
    /// is the velocity row, through the free response and the end input).
    #[test]
    fn output_taps_read_the_outputs_and_their_derivatives() {
        let (a, [m1, _]) = two_masses();
        let b = Mat::from_fn(4, 1, |i, _| if i == 2 { 1.0 / m1 } else { 0.0 });
        let c = Mat::from_fn(4, 4, |i, j| f64::from(i == j));
        let p = Propagator::new(&a, &b, &c, 0.004).unwrap();
        let chained = p.chained::<1, 2>().unwrap();
        let (tap, rate) = (p.tap(&[2, 3], false), p.tap(&[0, 1], true));
        let mut eta = p.zero_state();
        let mut zeta = chained.deferred(&eta, [0.0]);
        for n in 0..200 {
            let (u0, u1) = ((0.2 * n as f64).sin(), (0.2 * (n + 1) as f64).sin());
            p.step(&mut eta, &[0], &[u0], &[u1]);
            chained.advance(&mut zeta, [u0]);
            let (v, d) = (tap.read(&zeta), rate.read(&zeta));
            for r in 0..2 {
                let exact = p.output(&eta, r + 2);
                let tapped = v[r] + tap.end_sensitivity(r, 0) * u1;
                // The derivative of a position row is the velocity row (no
                // feedthrough: the input is a force).
                let derived = d[r] + rate.end_sensitivity(r, 0) * u1;
                assert!(
                    (tapped - exact).abs() <= 1e-12 * exact.abs().max(1e-3),
                    "{n} {r}"
                );
                assert!(
                    (derived - exact).abs() <= 1e-9 * exact.abs().max(1e-3),
                    "{n} {r}"
                );
            }
        }
    }

    /// The chained step (one fused pass per step) gives the same predictions
    /// as the propagator's own step, started, read, then completed with the
    /// end input, on a two-mass system with two inputs and four outputs
    /// under a varying input sequence.
    #[test]
    fn chained_step_equals_the_step_in_two_parts() {
        let (a, [m1, m2]) = two_masses();
        let b = Mat::from_fn(4, 2, |i, j| match (i, j) {
            (2, 0) => 1.0 / m1,
            (3, 1) => 1.0 / m2,
            _ => 0.0,
        });
        let c = Mat::from_fn(4, 4, |i, j| f64::from(i == j));
        let p = Propagator::new(&a, &b, &c, 0.004).unwrap();
        let chained = p.chained::<2, 4>().expect("two inputs, four outputs");
        // More inputs or outputs than the system has: none; fewer: the
        // first ones (the rest enter as known inputs or through taps).
        assert!(p.chained::<3, 4>().is_none() && p.chained::<2, 5>().is_none());
        assert!(p.chained::<1, 4>().is_some() && p.chained::<2, 3>().is_some());
        let u = |n: usize| [(0.3 * n as f64).sin() * 5.0, (0.17 * n as f64).cos() - 0.5];
        let mut eta = p.zero_state();
        p.step(&mut eta, &[0, 1], &[1.0, -2.0], &u(0));
        let mut zeta = chained.deferred(&eta, u(0));
        let mut out = [0.0; 4];
        for n in 1..300 {
            p.step_start(&mut eta, &[0, 1], &u(n - 1));
            p.outputs(&eta, &mut out);
            let y = chained.advance(&mut zeta, u(n - 1));
            for r in 0..4 {
                let scale = out.iter().fold(1e-3f64, |m, v| m.max(v.abs()));
                assert!((y[r] - out[r]).abs() <= 1e-12 * scale, "step {n} row {r}");
            }
            p.add_end_input(&mut eta, &[0, 1], &u(n));
        }
    }

    /// A real system state survives the trip to modal coordinates and back
    /// (z → η = W⁻¹ z → Σ weight Re(w η)), for a damped two-mass system
    /// whose modes are conjugate pairs.
    #[test]
    fn system_state_round_trip() {
        let (a, _) = two_masses();
        let b = Mat::from_fn(4, 1, |i, _| f64::from(i == 2));
        let c = Mat::from_fn(1, 4, |_, j| f64::from(j == 0));
        let p = Propagator::new(&a, &b, &c, 0.004).unwrap();
        assert_eq!(p.len(), 2, "two conjugate pairs, one member each");
        let z = [0.013, -0.002, 0.41, 1.7];
        let back = p.system_state(&p.modal_state(&z));
        for (x, y) in z.iter().zip(&back) {
            assert!((x - y).abs() <= 1e-13, "{z:?} -> {back:?}");
        }
        // and the output read from the modal state is z's first entry
        assert!((p.output(&p.modal_state(&z), 0) - z[0]).abs() <= 1e-13);
    }

    /// The exact sinusoid integration started from the steady state stays on
    /// it: x(t) = Re(X e^{iΩt}), X = (F/m)/(ω² − Ω² + 2iζωΩ).
    #[test]
    fn sinusoid_steady_state_is_invariant() {
        let (m, k, zeta): (f64, f64, f64) = (1.0, 400.0, 0.02);
        let w = (k / m).sqrt();
        let a = Mat::from_fn(2, 2, |i, j| [[0.0, 1.0], [-k / m, -2.0 * zeta * w]][i][j]);
        let b = Mat::from_fn(2, 1, |i, _| [0.0, 1.0 / m][i]);
        let c = Mat::from_fn(1, 2, |_, j| [1.0, 0.0][j]);
        let h = 0.01;
        let p = Propagator::new(&a, &b, &c, h).unwrap();
        let omega = 27.0;
        let drive = p.sinusoid(&[c64::new(3.0, 0.0)], omega);
        let x_hat =
            c64::new(3.0 / m, 0.0) / c64::new(w * w - omega * omega, 2.0 * zeta * w * omega);
        let mut s = p.sinusoid_steady_state(&drive, 0.0);
        for n in 0..500 {
            let t = n as f64 * h;
            let exact = (x_hat * c64::from_polar(1.0, omega * t)).re;
            assert!(
                (p.output(&s, 0) - exact).abs() < 1e-12 * x_hat.norm(),
                "step {n}"
            );
            p.step(&mut s, &[], &[0.0], &[0.0]); // free evolution E·η
            p.step_sinusoid(&mut s, &drive, t); // plus the exact forced part
        }
    }
}
