//! The flexible casing as seen by the rub solver.
//!
//! The Craig–Bampton model of the casing (ring DOFs + fixed-interface modes,
//! [`crate::model::casing::ReducedCasing`]) spans frequencies up to tens of
//! kHz. The solver keeps its normal modes below a cut-off as dynamic states,
//! propagated exactly like the rotor, and represents every higher mode by its
//! static response — the *residual flexibility* R = C_ring − Σ φφᵀ/ω² over
//! the kept modes (mode-displacement method with static correction; Craig &
//! Kurdila, *Fundamentals of Structural Dynamics*, 2006, section 14.3;
//! MacNeal 1971). The ring displacement is u = Φ_ring η + R f: exact for
//! static loads at the ring (the static compliance is reproduced exactly),
//! and exact in dynamics below the cut-off. The residual part responds
//! instantaneously, so its velocity is not included in the slip velocity
//! (above the cut-off the casing moves far slower than the disk rim).
//!
//! Each kept mode is a damped oscillator driven by its modal force
//! F_k = φ_kᵀ f (the ring forces projected on the real mode shape), stepped
//! exactly by its own one-mode [`Propagator`]; the ring displacement and
//! velocity are then the real sums Σ_k φ_k Re(c_k η_k). That is the modal
//! system's own structure (real modes, proportional damping), and it costs
//! a quarter of the flops of a general complex input and output map.

use super::error::RubError;
use crate::model::casing::ReducedCasing;
use crate::model::casing::linalg::sym_generalized_eigen;
use crate::solve::dot::{dot, dot2};
use crate::solve::propagator::{ModalState, Propagator, PropagatorError, SingleMode};
use faer::{Mat, c64};

/// The casing plant.
#[derive(Debug, Clone)]
pub struct CasingPlant {
    /// Step coefficients of each kept mode (input: modal force; outputs:
    /// modal displacement and velocity).
    modes: Vec<SingleMode>,
    /// Kept mode shapes at the ring, 2N × K, row-major (a ring DOF's
    /// modal weights are contiguous).
    shapes: Vec<f64>,
    /// Residual flexibility of the truncated modes at the ring, 2N × 2N, m/N,
    /// row-major.
    residual: Vec<f64>,
    /// ∂u_end/∂f_end: modal end sensitivity plus the residual flexibility,
    /// 2N × 2N, row-major (a node's two rows are contiguous for gathers).
    end_displacement: Vec<f64>,
    /// ∂v_end/∂f_end (modal part only), likewise.
    end_velocity: Vec<f64>,
    /// max_i Σ_j |∂v_i,end/∂f_j,end|, (m/s)/N: a bound on the change of any
    /// node velocity component per newton of the largest force change.
    pub end_velocity_row_sum_max: f64,
    /// max_i Σ_j |∂u_i,end/∂f_j,end|, m/N: a bound on any node displacement
    /// component per newton of the largest ring force.
    pub end_displacement_row_sum_max: f64,
    /// Per kept mode, the largest |φ_k| over the ring DOFs (for
    /// [`Self::modal_displacement_bound_m`]).
    shape_abs_max: Vec<f64>,
    /// Undeformed contact positions of the ring nodes, m (casing centre offset included).
    pub nominal_m: Vec<[f64; 2]>,
    /// Number of ring nodes.
    pub nodes: usize,
    /// Dynamic modes kept.
    pub kept_modes: usize,
    /// Natural frequencies of the kept modes, Hz.
    pub kept_freqs_hz: Vec<f64>,
    /// Modal participation of each kept mode in a rigid translation of the
    /// casing, Γ_k = φ_kᵀ Tᵀ M r (x, y), kg^½: the mode's load per unit
    /// frame acceleration is −Γ_k · a.
    base_participation: Vec<[f64; 2]>,
    /// Per kept mode, ∂(modal displacement, velocity)_end/∂(modal force)_end.
    end_gains: [Vec<f64>; 2],
}

/// The kept modes' displacements and velocities at one instant (computed
/// once per state; the ring DOFs are real combinations of them).
#[derive(Debug, Clone, Default)]
pub struct ModalOutputs {
    displacement: Vec<f64>,
    velocity: Vec<f64>,
}

/// One damped mode ẍ + (α + βω²) ẋ + ω² x = F as a first-order system in
/// [ω x, ẋ] (the scaling keeps both states of one size), stepped exactly.
fn oscillator(omega: f64, damping_per_s: f64, dt_s: f64) -> Result<SingleMode, RubError> {
    let a = Mat::from_fn(2, 2, |i, j| [[0.0, omega], [-omega, -damping_per_s]][i][j]);
    let b = Mat::from_fn(2, 1, |i, _| [0.0, 1.0][i]);
    let c = Mat::from_fn(2, 2, |i, j| [[1.0 / omega, 0.0], [0.0, 1.0]][i][j]);
    let p = Propagator::new(&a, &b, &c, dt_s)?;
    p.single_mode().ok_or_else(|| {
        RubError::Propagator(PropagatorError::Diagonalisation(format!(
            "casing mode at {:.1} Hz is overdamped, not one oscillator mode",
            omega / (2.0 * std::f64::consts::PI)
        )))
    })
}

impl CasingPlant {
    /// Build from the reduced casing, keeping modes up to `cutoff_hz`, with
    /// the casing centre at `centre_m` and step `dt_s`.
    pub fn new(
        casing: &ReducedCasing,
        cutoff_hz: f64,
        centre_m: [f64; 2],
        dt_s: f64,
    ) -> Result<Self, RubError> {
        let (lambda, phi) = sym_generalized_eigen(casing.stiffness.as_ref(), casing.mass.as_ref())?;
        let omega_cut = 2.0 * std::f64::consts::PI * cutoff_hz;
        let kept: Vec<usize> = (0..lambda.len())
            .filter(|&k| lambda[k] > 0.0 && lambda[k].sqrt() <= omega_cut)
            .collect();
        let nb = casing.n_ring_dofs;
        let nk = kept.len();
        let (alpha, beta) = (casing.rayleigh_alpha_per_s, casing.rayleigh_beta_s);
        let mut modes = Vec::with_capacity(nk);
        let mut freqs = Vec::with_capacity(nk);
        for &k in &kept {
            let w = lambda[k].sqrt();
            freqs.push(w / (2.0 * std::f64::consts::PI));
            modes.push(oscillator(w, alpha + beta * w * w, dt_s)?);
        }
        let shapes: Vec<f64> = (0..nb)
            .flat_map(|r| kept.iter().map(move |&k| (r, k)))
            .map(|(r, k)| phi[(r, k)])
            .collect();
        let compliance = casing.ring_compliance()?;
        let row_major = |f: &dyn Fn(usize, usize) -> f64| -> Vec<f64> {
            (0..nb * nb).map(|i| f(i / nb, i % nb)).collect()
        };
        let residual = row_major(&|r, s| {
            compliance[(r, s)]
                - kept
                    .iter()
                    .map(|&k| phi[(r, k)] * phi[(s, k)] / lambda[k])
                    .sum::<f64>()
        });
        // ∂(output o of mode k at the end)/∂(modal force at the end).
        let end_gain = |o: usize| -> Vec<f64> {
            modes
                .iter()
                .map(|m| (m.outputs[o] * m.end_gain).re)
                .collect()
        };
        let (gain_u, gain_v) = (end_gain(0), end_gain(1));
        let modal_sensitivity = |g: &[f64], r: usize, s: usize| -> f64 {
            let (a, b) = (&shapes[r * nk..(r + 1) * nk], &shapes[s * nk..(s + 1) * nk]);
            let ag: Vec<f64> = a.iter().zip(g).map(|(a, g)| a * g).collect();
            dot(&ag, b)
        };
        let end_displacement =
            row_major(&|r, s| modal_sensitivity(&gain_u, r, s) + residual[r * nb + s]);
        let end_velocity = row_major(&|r, s| modal_sensitivity(&gain_v, r, s));
        let row_sum_max = |m: &[f64]| {
            m.chunks_exact(nb)
                .map(|row| row.iter().map(|v| v.abs()).sum::<f64>())
                .fold(0.0, f64::max)
        };
        let end_velocity_row_sum_max = row_sum_max(&end_velocity);
        let end_displacement_row_sum_max = row_sum_max(&end_displacement);
        let shape_abs_max = (0..nk)
            .map(|k| {
                (0..nb)
                    .map(|r| shapes[r * nk + k].abs())
                    .fold(0.0, f64::max)
            })
            .collect();
        let nodes = nb / 2;
        let nominal_m = (0..nodes)
            .map(|i| {
                let (x, y) = casing.ring_node_position_m(i);
                [centre_m[0] + x, centre_m[1] + y]
            })
            .collect();
        Ok(CasingPlant {
            modes,
            shapes,
            residual,
            end_displacement,
            end_velocity,
            end_velocity_row_sum_max,
            end_displacement_row_sum_max,
            shape_abs_max,
            nominal_m,
            nodes,
            kept_modes: nk,
            kept_freqs_hz: freqs,
            base_participation: kept
                .iter()
                .map(|&k| {
                    std::array::from_fn(|c| {
                        (0..casing.n_dofs())
                            .map(|r| phi[(r, k)] * casing.base_load[(r, c)])
                            .sum()
                    })
                })
                .collect(),
            end_gains: [gain_u, gain_v],
        })
    }

    /// The modal loads of a frame acceleration `a_m_per_s2` on a casing
    /// mounted on it: −Γ_k · a for each kept mode (base excitation, the
    /// casing's equations being relative to its flange).
    pub fn frame_modal_forces(&self, a_m_per_s2: [f64; 2]) -> Vec<f64> {
        self.base_participation
            .iter()
            .map(|g| -(g[0] * a_m_per_s2[0] + g[1] * a_m_per_s2[1]))
            .collect()
    }

    /// Mount the casing on a frame whose end-of-step acceleration responds
    /// to the end-of-step rub force on the disk F (= Σ_j x_j, the nodes'
    /// forces on the disk) as ∂a/∂F = `sensitivity`: every ring node's end
    /// displacement and velocity then also respond to every node's force,
    /// through the modal loads −Γ_k ∂a/∂F Σ_j x_j, and the end sensitivities
    /// of the contact solve carry that path exactly. (The truncated modes'
    /// static response to the frame's acceleration is left out: it is of
    /// the order of a/ω_cut², below a micrometre at the accelerations of
    /// these runs.)
    pub fn mount_on_frame(&mut self, sensitivity: [[f64; 2]; 2]) {
        let (nb, nk) = (2 * self.nodes, self.kept_modes);
        // ∂(modal force k)/∂F_b = −Σ_c Γ_k,c ∂a_c/∂F_b; the ring feels
        // −x, so ∂u/∂(ring force) picks up the opposite sign.
        let modal: Vec<[f64; 2]> = self
            .base_participation
            .iter()
            .map(|g| std::array::from_fn(|b| g[0] * sensitivity[0][b] + g[1] * sensitivity[1][b]))
            .collect();
        for (matrix, gains) in [
            (&mut self.end_displacement, &self.end_gains[0]),
            (&mut self.end_velocity, &self.end_gains[1]),
        ] {
            for r in 0..nb {
                let shape = &self.shapes[r * nk..(r + 1) * nk];
                let h: [f64; 2] = std::array::from_fn(|b| {
                    shape
                        .iter()
                        .zip(gains)
                        .zip(&modal)
                        .map(|((p, g), m)| p * g * m[b])
                        .sum()
                });
                for (j, v) in matrix[r * nb..(r + 1) * nb].iter_mut().enumerate() {
                    *v += h[j % 2];
                }
            }
        }
        let row_sum_max = |m: &[f64]| {
            m.chunks_exact(nb)
                .map(|row| row.iter().map(|v| v.abs()).sum::<f64>())
                .fold(0.0, f64::max)
        };
        self.end_velocity_row_sum_max = row_sum_max(&self.end_velocity);
        self.end_displacement_row_sum_max = row_sum_max(&self.end_displacement);
    }

    /// The longest decay time 1/|Re λ| of the kept modes, s (from each
    /// mode's step factor e^{λh}).
    pub fn slowest_decay_s(&self, dt_s: f64) -> f64 {
        self.modes
            .iter()
            .map(|m| dt_s / m.e.norm().ln().abs())
            .fold(0.0, f64::max)
    }

    /// The casing at rest.
    pub fn rest(&self) -> ModalState {
        ModalState(vec![c64::new(0.0, 0.0); self.kept_modes])
    }

    /// Modal forces of the contacts, F_k = −Σ_j φ_k(j)·f_j: `contacts` are
    /// (ring node, force of the node on the disk); the ring feels the
    /// opposite. The forces at the end of one step are those at the start
    /// of the next, so the stepper computes them once for both.
    pub fn modal_forces(&self, contacts: &[(usize, [f64; 2])]) -> Vec<f64> {
        let nk = self.kept_modes;
        let mut f = vec![0.0; nk];
        for &(j, force) in contacts {
            for (a, fa) in force.iter().enumerate() {
                let row = &self.shapes[(2 * j + a) * nk..(2 * j + a + 1) * nk];
                for (fk, phi) in f.iter_mut().zip(row) {
                    *fk -= phi * fa;
                }
            }
        }
        f
    }

    /// Advance the modal states over a step with the modal forces
    /// `modal_forces` ([`Self::modal_forces`]) at its start.
    pub fn predict(&self, state: &mut ModalState, modal_forces: &[f64]) {
        for ((eta, m), fk) in state.0.iter_mut().zip(&self.modes).zip(modal_forces) {
            *eta = m.e * *eta + m.start_gain * fk;
        }
    }

    /// Add the contribution of the end-of-step modal forces
    /// ([`Self::modal_forces`]) to the modal states.
    pub fn add_end_forces(&self, state: &mut ModalState, modal_forces: &[f64]) {
        for ((eta, m), fk) in state.0.iter_mut().zip(&self.modes).zip(modal_forces) {
            *eta += m.end_gain * fk;
        }
    }

    /// The modal displacements and velocities of `state`.
    pub fn outputs(&self, state: &ModalState) -> ModalOutputs {
        let re = |o: usize| -> Vec<f64> {
            self.modes
                .iter()
                .zip(&state.0)
                .map(|(m, eta)| (m.outputs[o] * eta).re)
                .collect()
        };
        ModalOutputs {
            displacement: re(0),
            velocity: re(1),
        }
    }

    /// Modal (dynamic) displacement of node i, m.
    pub fn modal_displacement(&self, out: &ModalOutputs, i: usize) -> [f64; 2] {
        let (x, y) = self.node_shapes(i);
        dot2(x, y, &out.displacement)
    }

    /// The kept mode shapes of node i's x and y DOFs.
    fn node_shapes(&self, i: usize) -> (&[f64], &[f64]) {
        let nk = self.kept_modes;
        self.shapes[2 * i * nk..(2 * i + 2) * nk].split_at(nk)
    }

    /// A bound on the modal displacement of every ring node, m:
    /// |u_i| ≤ √2 · max(|u_ix|, |u_iy|) ≤ √2 · Σ_k max_r |φ_k(r)| · |q_k|
    /// for the modal displacements q = `out`. O(modes), where the
    /// displacements themselves are O(modes) per node.
    pub fn modal_displacement_bound_m(&self, out: &ModalOutputs) -> f64 {
        let sum: f64 = self
            .shape_abs_max
            .iter()
            .zip(&out.displacement)
            .map(|(s, q)| s * q.abs())
            .sum();
        std::f64::consts::SQRT_2 * sum
    }

    /// Velocity of node i, m/s.
    pub fn velocity(&self, out: &ModalOutputs, i: usize) -> [f64; 2] {
        let (x, y) = self.node_shapes(i);
        dot2(x, y, &out.velocity)
    }

    /// Residual (quasi-static) displacement of node i under ring forces
    /// `forces` = [(node, force on the ring)], m.
    pub fn residual_displacement(&self, i: usize, forces: &[(usize, [f64; 2])]) -> [f64; 2] {
        let nb = 2 * self.nodes;
        let mut u = [0.0; 2];
        for (a, ua) in u.iter_mut().enumerate() {
            let row = &self.residual[(2 * i + a) * nb..(2 * i + a + 1) * nb];
            for &(j, f) in forces {
                *ua += row[2 * j] * f[0] + row[2 * j + 1] * f[1];
            }
        }
        u
    }

    /// Σ_l ∂u_i,end/∂f_{active[l]},end · x_l: the end-of-step displacement of
    /// node i under end-of-step ring forces x (x[2l..2l+2] on node
    /// `active[l]`, the set given as its [`NodeRuns`]). Four independent
    /// partial sums (x and y components of both rows), so the loop is not
    /// one chain of dependent additions; within a run the columns are
    /// contiguous.
    pub fn end_displacement_response(&self, i: usize, active: &NodeRuns, x: &[f64]) -> [f64; 2] {
        let nb = 2 * self.nodes;
        let r0 = &self.end_displacement[2 * i * nb..(2 * i + 1) * nb];
        let r1 = &self.end_displacement[(2 * i + 1) * nb..(2 * i + 2) * nb];
        let mut acc = [0.0; 4];
        for &(first, offset, len) in &active.0 {
            let columns = 2 * first..2 * (first + len);
            let (a, b) = (&r0[columns.clone()], &r1[columns]);
            let xs = &x[2 * offset..2 * (offset + len)];
            for ((a, b), xl) in a
                .chunks_exact(2)
                .zip(b.chunks_exact(2))
                .zip(xs.chunks_exact(2))
            {
                acc[0] += a[0] * xl[0];
                acc[1] += a[1] * xl[1];
                acc[2] += b[0] * xl[0];
                acc[3] += b[1] * xl[1];
            }
        }
        [acc[0] + acc[1], acc[2] + acc[3]]
    }

    /// ∂u_i,end/∂f_j,end (2×2 block, row a of node i, column b of node j).
    pub fn end_displacement_sensitivity(&self, i: usize, a: usize, j: usize, b: usize) -> f64 {
        self.end_displacement[(2 * i + a) * 2 * self.nodes + 2 * j + b]
    }

    /// ∂v_i,end/∂f_j,end.
    pub fn end_velocity_sensitivity(&self, i: usize, a: usize, j: usize, b: usize) -> f64 {
        self.end_velocity[(2 * i + a) * 2 * self.nodes + 2 * j + b]
    }

    /// The end-of-step sensitivities between the nodes `active` (rows and
    /// columns in that order, two per node), appended row-major to
    /// `displacement` and `velocity`.
    pub fn gather_end_sensitivities(
        &self,
        active: &[usize],
        displacement: &mut Vec<f64>,
        velocity: &mut Vec<f64>,
    ) {
        let nb = 2 * self.nodes;
        // The active nodes are mostly consecutive (a contact arc), so each
        // row is copied as a few runs of columns rather than node by node.
        let runs = NodeRuns::of(active);
        for &i in active {
            for row in [2 * i, 2 * i + 1] {
                let (u, v) = (
                    &self.end_displacement[row * nb..(row + 1) * nb],
                    &self.end_velocity[row * nb..(row + 1) * nb],
                );
                for &(first, _, len) in &runs.0 {
                    displacement.extend_from_slice(&u[2 * first..2 * (first + len)]);
                    velocity.extend_from_slice(&v[2 * first..2 * (first + len)]);
                }
            }
        }
    }
}

/// A set of ring nodes as runs of consecutive indices, in the set's order:
/// (first node, its position in the set, length). A contact arc is one run,
/// or two where it crosses node 0 or grew at its trailing end:
/// [3, 4, 5, 9, 10] is (3, 0, 3), (9, 3, 2).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NodeRuns(Vec<(usize, usize, usize)>);

impl NodeRuns {
    /// The runs of `nodes`.
    pub fn of(nodes: &[usize]) -> Self {
        let mut runs: Vec<(usize, usize, usize)> = Vec::new();
        for (position, &j) in nodes.iter().enumerate() {
            match runs.last_mut() {
                Some((first, _, len)) if *first + *len == j => *len += 1,
                _ => runs.push((j, position, 1)),
            }
        }
        NodeRuns(runs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::casing::{CasingParams, reduced_casing};

    #[test]
    fn node_runs_split_where_the_index_jumps() {
        let runs = |n: &[usize]| NodeRuns::of(n).0;
        assert_eq!(runs(&[3, 4, 5, 9, 10]), vec![(3, 0, 3), (9, 3, 2)]);
        assert_eq!(runs(&[7, 6]), vec![(7, 0, 1), (6, 1, 1)]);
        assert_eq!(runs(&[]), vec![]);
    }

    /// The default casing hit by a sequence of rub-like forces on a few
    /// neighbouring nodes (a travelling contact arc), stepped at 1e-4 s.
    fn driven_plant() -> (CasingPlant, Vec<ModalState>) {
        let params = CasingParams::default();
        let reduced = reduced_casing(&params).unwrap();
        let plant = CasingPlant::new(&reduced, params.cutoff_hz, [0.0, 0.0], 1e-4).unwrap();
        let mut state = plant.rest();
        let mut states = Vec::new();
        for k in 0..400 {
            let centre = (k / 10) % plant.nodes;
            let contacts: Vec<(usize, [f64; 2])> = (0..4)
                .map(|l| {
                    let j = (centre + l) % plant.nodes;
                    let a = 2.0 * std::f64::consts::PI * j as f64 / plant.nodes as f64;
                    // The ring pushes the disk inwards (force on the disk).
                    let n = 800.0 + 100.0 * l as f64;
                    (
                        j,
                        [-n * a.cos() + 20.0 * a.sin(), -n * a.sin() - 20.0 * a.cos()],
                    )
                })
                .collect();
            let f = plant.modal_forces(&contacts);
            plant.predict(&mut state, &f);
            plant.add_end_forces(&mut state, &f);
            states.push(state.clone());
        }
        (plant, states)
    }

    /// The contact search rests on these two bounds (flexible/search.rs):
    /// the modal displacement bound is never below any node's modal
    /// displacement, and the end-response row sum bounds every node's
    /// response to the forces. Measured on this drive: the modal bound is at
    /// most 2.7× the largest node displacement; the test allows 10× (a bound
    /// that loose would still keep the search to the nodes near the rim).
    #[test]
    fn displacement_bounds_hold_for_a_driven_ring() {
        let (plant, states) = driven_plant();
        let mut worst_ratio = 0.0f64;
        for s in &states {
            let out = plant.outputs(s);
            let bound = plant.modal_displacement_bound_m(&out);
            let largest = (0..plant.nodes)
                .map(|i| {
                    let u = plant.modal_displacement(&out, i);
                    (u[0] * u[0] + u[1] * u[1]).sqrt()
                })
                .fold(0.0f64, f64::max);
            assert!(
                largest <= bound,
                "node displacement {largest} m above the bound {bound} m"
            );
            worst_ratio = worst_ratio.max(bound / largest);
        }
        assert!(
            worst_ratio < 10.0,
            "modal bound {worst_ratio}x the displacement"
        );
        let active = [3usize, 4, 5, 6, 40];
        let x: [f64; 10] = [
            120.0, -35.0, 900.0, 10.0, -400.0, 70.0, 5.0, 600.0, -1.0, 2.0,
        ];
        let largest_x = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let bound = std::f64::consts::SQRT_2 * plant.end_displacement_row_sum_max * largest_x;
        for i in 0..plant.nodes {
            let u = plant.end_displacement_response(i, &NodeRuns::of(&active), &x);
            assert!((u[0] * u[0] + u[1] * u[1]).sqrt() <= bound);
        }
    }
}
