//! Complex modes of the damped gyroscopic rotor at a given spin speed.
//!
//! The second-order system `M q̈ + (C + Ω G) q̇ + K q = 0` is written in
//! first-order form with s = [q, q̇]:
//!
//! ```text
//! | 0   I        | s  = λ | I  0 | s
//! | -K  -(C+ΩG)  |        | 0  M |
//! ```
//!
//! and solved as a standard eigenproblem (faer) after an exact change to the
//! undamped modal basis, which keeps it well scaled (see `ModalBasis`).
//! DOFs with no inertia at all (a massless shaft in a Jeffcott model) are
//! first removed by exact static condensation.
//! Each conjugate pair λ = −ζω_n ± iω_d is reported once (Im λ > 0) with the
//! damped natural frequency ω_d/2π, the damping ratio ζ = −Re λ/|λ|, and the
//! whirl direction from the shape (Friswell et al. 2010, section 3.6): the
//! node orbits x = Re(X e^{iω_d t}), y = Re(Y e^{iω_d t}) turn with the spin
//! (forward) when Σ 2·Im(X Ȳ) > 0 over the translational DOFs.

use super::error::{SolveError, check_range};
use crate::model::rotor::{DOFS_PER_NODE, Rotor, RotorMatrices};
use faer::{Mat, c64};

/// Whirl direction of a mode or an orbit, relative to the spin (+z).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Whirl {
    /// The orbit turns in the direction of spin.
    Forward,
    /// The orbit turns against the spin.
    Backward,
    /// Straight-line (planar) motion, or a degenerate pair at standstill.
    Planar,
}

/// One complex mode of the rotor.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Eigenvalue λ in rad/s (Im λ > 0).
    pub eigenvalue: c64,
    /// Damped natural frequency Im(λ)/2π, Hz.
    pub freq_hz: f64,
    /// Undamped-equivalent natural frequency |λ|/2π, Hz.
    pub undamped_freq_hz: f64,
    /// Damping ratio ζ = −Re(λ)/|λ| (negative: unstable).
    pub damping_ratio: f64,
    /// Whirl direction from the mode shape.
    pub whirl: Whirl,
    /// Whirl index Σ 2 Im(X Ȳ) / Σ (|X|² + |Y|²) in [−1, 1]: +1 pure forward
    /// circular, −1 pure backward circular, 0 planar.
    pub whirl_index: f64,
    /// Mode shape on all global DOFs (fixed DOFs are zero), scaled so that the
    /// largest translational component has modulus 1.
    pub shape: Vec<c64>,
}

/// Share of a mode's kinetic energy (ω² φᴴ M φ / 2 at its own frequency,
/// so the ratio φᴴ M_s φ / φᴴ M φ) carried by the pedestal and frame DOFs of
/// `rotor`: near 1 for a support mode (the shaft riding on its supports),
/// near 0 for a shaft bending mode; 0 on rigid ground.
pub fn foundation_energy_share(rotor: &Rotor, mode: &Mode) -> f64 {
    let shaft_dofs = DOFS_PER_NODE * rotor.node_count();
    let m = rotor.matrices();
    let (mut support, mut total) = (0.0, 0.0);
    for (i, &di) in m.dofs.iter().enumerate() {
        for (j, &dj) in m.dofs.iter().enumerate() {
            let e = (mode.shape[di].conj() * mode.shape[dj]).re * m.mass[(i, j)];
            total += e;
            if di >= shaft_dofs && dj >= shaft_dofs {
                support += e;
            }
        }
    }
    if total > 0.0 { support / total } else { 0.0 }
}

/// Damping ratio at and above which a root counts as overdamped and is no
/// mode. Heavy stiffness-proportional damping makes the highest mesh modes
/// so; their roots come out real up to rounding, or with a small imaginary
/// part from the gyroscopic coupling (measured ζ = 1 − 1.6e-6 at 50 Hz with
/// β = 1.2e-3 s). At ζ = 0.999 the damped frequency is 4.5 % of the
/// undamped one and the amplitude falls by e^(−140) per damped period: no
/// oscillation anyone could measure.
pub const OVERDAMPED_RATIO: f64 = 0.999;

/// Below this |whirl index| a mode is classified as planar.
pub const PLANAR_WHIRL_INDEX: f64 = 1e-6;

/// All oscillatory modes of `rotor` at spin speed `spin_hz`, ascending in
/// frequency.
pub fn modes(rotor: &Rotor, spin_hz: f64) -> Result<Vec<Mode>, SolveError> {
    rotor.validate("rotor")?;
    check_range("spin_hz", spin_hz, -1e6, 1e6)?;
    let matrices = rotor.matrices();
    modes_of(&matrices, rotor.node_count(), spin_hz)
}

/// Modes of already-assembled matrices (see [`modes`]).
pub fn modes_of(
    m: &RotorMatrices,
    node_count: usize,
    spin_hz: f64,
) -> Result<Vec<Mode>, SolveError> {
    let condensed = condense_massless(m, spin_hz)?;
    let basis = ModalBasis::new(&condensed.matrices, spin_hz)?;
    let a = basis.state_matrix(&condensed.matrices, 2.0 * std::f64::consts::PI * spin_hz);
    let evd = a.eigen().map_err(|e| SolveError::Eigen {
        speed_hz: spin_hz,
        message: format!("{e:?}"),
    })?;
    let (s, u) = (evd.S(), evd.U());
    let n = basis.size();
    let mut out = Vec::new();
    for k in 0..2 * n {
        let lambda = s[k];
        if lambda.im <= 1e-9 * lambda.norm().max(1.0) {
            continue; // the conjugate partner, or an overdamped real root
        }
        if -lambda.re >= OVERDAMPED_RATIO * lambda.norm() {
            continue; // an overdamped pair that rounding or the gyroscopic
            // coupling leaves a tiny imaginary part: no vibration mode
        }
        // Lower half of the state is η̇ = λη.
        let eta: Vec<c64> = (0..n).map(|i| u[(n + i, k)] / lambda).collect();
        let full = condensed.expand(&basis.to_physical(&eta));
        // Shaft DOFs first, then any pedestal and frame DOFs.
        let dofs = m
            .dofs
            .iter()
            .map(|d| d + 1)
            .fold(DOFS_PER_NODE * node_count, usize::max);
        let mut shape = vec![c64::new(0.0, 0.0); dofs];
        for (i, &dof) in m.dofs.iter().enumerate() {
            shape[dof] = full[i];
        }
        out.push(mode_from(lambda, shape, node_count));
    }
    out.sort_by(|p, q| p.freq_hz.total_cmp(&q.freq_hz));
    Ok(out)
}

/// Mass-normalised undamped modes Φ of the symmetric part of K
/// (Φᵀ M Φ = I, Φᵀ K_sym Φ = Λ), the basis in which the first-order problem
/// is well scaled.
///
/// A first-order matrix built from M⁻¹K directly is badly scaled (shaft
/// rotary inertias are tiny next to the disk mass) and its non-symmetric
/// eigen-solve loses accuracy, even producing spurious damping in an undamped
/// shaft. In the modal basis, with the state z = [S η, η̇] and S = Λ^½, the
/// undamped part of the state matrix is skew-symmetric (normal), so its
/// eigenvalues are perfectly conditioned; damping, gyroscopic coupling and
/// any skew stiffness (cross-coupled bearings) enter as Φᵀ(·)Φ. Using the
/// complete basis, this is an exact similarity transformation.
struct ModalBasis {
    phi: Mat<f64>,
    lambda: Vec<f64>,
    scale: Vec<f64>,
}

impl ModalBasis {
    fn new(m: &RotorMatrices, spin_hz: f64) -> Result<Self, SolveError> {
        let n = m.size();
        let eigen_err = |message: String| SolveError::Eigen {
            speed_hz: spin_hz,
            message,
        };
        let llt = m
            .mass
            .llt(faer::Side::Lower)
            .map_err(|e| eigen_err(format!("mass matrix is not positive definite: {e:?}")))?;
        let l = llt.L();
        let k_sym = Mat::from_fn(n, n, |i, j| {
            0.5 * (m.stiffness[(i, j)] + m.stiffness[(j, i)])
        });
        // K̃ = L⁻¹ K L⁻ᵀ, computed as two triangular solves.
        let mut left = k_sym.clone();
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(
            l,
            left.as_mut(),
            faer::Par::Seq,
        );
        let mut k_tilde = left.transpose().to_owned();
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(
            l,
            k_tilde.as_mut(),
            faer::Par::Seq,
        );
        let k_tilde = Mat::from_fn(n, n, |i, j| 0.5 * (k_tilde[(i, j)] + k_tilde[(j, i)]));
        let evd = k_tilde
            .self_adjoint_eigen(faer::Side::Lower)
            .map_err(|e| eigen_err(format!("{e:?}")))?;
        // Φ = L⁻ᵀ V
        let mut phi = evd.U().to_owned();
        faer::linalg::triangular_solve::solve_upper_triangular_in_place(
            l.transpose(),
            phi.as_mut(),
            faer::Par::Seq,
        );
        let lambda: Vec<f64> = (0..n).map(|i| evd.S()[i].max(0.0)).collect();
        let top = lambda.iter().copied().fold(0.0, f64::max);
        // S = Λ^½ where Λ is clearly non-zero; rigid-body modes keep S = 1
        // (any invertible S gives an exact similarity transformation).
        let scale = lambda
            .iter()
            .map(|&v| if v > 1e-14 * top { v.sqrt() } else { 1.0 })
            .collect();
        Ok(ModalBasis { phi, lambda, scale })
    }

    fn size(&self) -> usize {
        self.lambda.len()
    }

    /// [[0, S], [−(Λ + P) S⁻¹, −D]] with D = Φᵀ(C + ΩG)Φ, P = Φᵀ K_skew Φ.
    fn state_matrix(&self, m: &RotorMatrices, omega_rad_s: f64) -> Mat<f64> {
        let n = self.size();
        let d_phys = Mat::from_fn(n, n, |i, j| {
            m.damping[(i, j)] + omega_rad_s * m.gyroscopic[(i, j)]
        });
        let k_skew = Mat::from_fn(n, n, |i, j| {
            0.5 * (m.stiffness[(i, j)] - m.stiffness[(j, i)])
        });
        let d = self.phi.transpose() * &d_phys * &self.phi;
        let p = self.phi.transpose() * &k_skew * &self.phi;
        Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => {
                if i + n == j {
                    self.scale[i]
                } else {
                    0.0
                }
            }
            (false, true) => {
                let r = i - n;
                let lam = if r == j { self.lambda[r] } else { 0.0 };
                -(lam + p[(r, j)]) / self.scale[j]
            }
            (false, false) => -d[(i - n, j - n)],
        })
    }

    /// Physical DOF amplitudes q = Φ η.
    fn to_physical(&self, eta: &[c64]) -> Vec<c64> {
        let n = self.size();
        (0..n)
            .map(|i| (0..n).map(|j| eta[j] * self.phi[(i, j)]).sum())
            .collect()
    }
}

/// The system with massless DOFs removed by exact static condensation
/// (Guyan 1965): a DOF with no mass, damping or gyroscopic coupling carries
/// no inertia or dissipative force, so q_s = −K_ss⁻¹ K_sm q_m holds at every
/// instant and K_red = K_mm − K_ms K_ss⁻¹ K_sm is exact.
struct Condensed {
    matrices: RotorMatrices,
    /// Positions (within the input matrices) of the kept and condensed DOFs.
    kept: Vec<usize>,
    slaved: Vec<usize>,
    /// −K_ss⁻¹ K_sm, to recover the condensed DOFs of a mode shape.
    recovery: Mat<f64>,
}

impl Condensed {
    fn expand(&self, kept_values: &[c64]) -> Vec<c64> {
        let n = self.kept.len() + self.slaved.len();
        let mut out = vec![c64::new(0.0, 0.0); n];
        for (i, &p) in self.kept.iter().enumerate() {
            out[p] = kept_values[i];
        }
        for (r, &p) in self.slaved.iter().enumerate() {
            out[p] = (0..self.kept.len())
                .map(|j| kept_values[j] * self.recovery[(r, j)])
                .sum();
        }
        out
    }
}

fn condense_massless(m: &RotorMatrices, spin_hz: f64) -> Result<Condensed, SolveError> {
    let n = m.size();
    let row_is_zero =
        |mat: &Mat<f64>, i: usize| (0..n).all(|j| mat[(i, j)] == 0.0 && mat[(j, i)] == 0.0);
    let (slaved, kept): (Vec<usize>, Vec<usize>) = (0..n).partition(|&i| {
        row_is_zero(&m.mass, i) && row_is_zero(&m.damping, i) && row_is_zero(&m.gyroscopic, i)
    });
    let pick = |mat: &Mat<f64>, rows: &[usize], cols: &[usize]| {
        Mat::from_fn(rows.len(), cols.len(), |i, j| mat[(rows[i], cols[j])])
    };
    let k_mm = pick(&m.stiffness, &kept, &kept);
    if slaved.is_empty() {
        return Ok(Condensed {
            matrices: m.clone(),
            kept,
            slaved,
            recovery: Mat::zeros(0, n),
        });
    }
    let k_ss = pick(&m.stiffness, &slaved, &slaved);
    let k_sm = pick(&m.stiffness, &slaved, &kept);
    use faer::linalg::solvers::Solve;
    let llt = k_ss.llt(faer::Side::Lower).map_err(|e| SolveError::Eigen {
        speed_hz: spin_hz,
        message: format!("massless DOFs are not restrained (singular stiffness): {e:?}"),
    })?;
    let recovery = -llt.solve(&k_sm);
    let k_red = &k_mm + pick(&m.stiffness, &kept, &slaved) * &recovery;
    Ok(Condensed {
        matrices: RotorMatrices {
            mass: pick(&m.mass, &kept, &kept),
            damping: pick(&m.damping, &kept, &kept),
            gyroscopic: pick(&m.gyroscopic, &kept, &kept),
            stiffness: k_red,
            dofs: kept.iter().map(|&i| m.dofs[i]).collect(),
        },
        kept,
        slaved,
        recovery,
    })
}

fn mode_from(lambda: c64, mut shape: Vec<c64>, node_count: usize) -> Mode {
    normalise_translations(&mut shape, node_count);
    let whirl_index = whirl_index(&shape, node_count);
    let whirl = if whirl_index > PLANAR_WHIRL_INDEX {
        Whirl::Forward
    } else if whirl_index < -PLANAR_WHIRL_INDEX {
        Whirl::Backward
    } else {
        Whirl::Planar
    };
    let two_pi = 2.0 * std::f64::consts::PI;
    Mode {
        eigenvalue: lambda,
        freq_hz: lambda.im / two_pi,
        undamped_freq_hz: lambda.norm() / two_pi,
        damping_ratio: -lambda.re / lambda.norm(),
        whirl,
        whirl_index,
        shape,
    }
}

/// Σ 2 Im(X Ȳ) / Σ (|X|² + |Y|²) over the nodes' translations.
pub fn whirl_index(shape: &[c64], node_count: usize) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for node in 0..node_count {
        let (x, y) = (shape[DOFS_PER_NODE * node], shape[DOFS_PER_NODE * node + 1]);
        num += 2.0 * (x * y.conj()).im;
        den += x.norm_sqr() + y.norm_sqr();
    }
    if den > 0.0 { num / den } else { 0.0 }
}

fn normalise_translations(shape: &mut [c64], node_count: usize) {
    let biggest = (0..node_count)
        .flat_map(|n| [DOFS_PER_NODE * n, DOFS_PER_NODE * n + 1])
        .map(|i| shape[i])
        .max_by(|a, b| a.norm().total_cmp(&b.norm()));
    let scale = match biggest {
        Some(v) if v.norm() > 0.0 => v,
        _ => shape
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(c64::new(1.0, 0.0)),
    };
    if scale.norm() > 0.0 {
        shape.iter_mut().for_each(|v| *v /= scale);
    }
}

/// Modal assurance criterion |aᴴb|² / ((aᴴa)(bᴴb)) in [0, 1].
pub fn mac(a: &[c64], b: &[c64]) -> f64 {
    let dot: c64 = a.iter().zip(b).map(|(p, q)| p.conj() * q).sum();
    let na: f64 = a.iter().map(|p| p.norm_sqr()).sum();
    let nb: f64 = b.iter().map(|p| p.norm_sqr()).sum();
    if na > 0.0 && nb > 0.0 {
        dot.norm_sqr() / (na * nb)
    } else {
        0.0
    }
}

/// What a state-space output measures at a DOF.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measured {
    /// The DOF's displacement (m or rad).
    Displacement,
    /// The DOF's velocity (m/s or rad/s).
    Velocity,
}

/// A first-order linear system ż = A z + B u, y = C z.
#[derive(Debug, Clone)]
pub struct FirstOrderSystem {
    /// State matrix.
    pub a: Mat<f64>,
    /// Input matrix: one column per force input.
    pub b: Mat<f64>,
    /// Output matrix: one row per output.
    pub c: Mat<f64>,
}

/// The rotor at spin speed `spin_hz` as a well-scaled first-order system
/// (state z = [Λ^½ η, η̇] in the undamped modal basis, see `ModalBasis`),
/// with force inputs at the global DOFs `input_dofs` and the requested
/// outputs. Massless DOFs are condensed out first; inputs and outputs must
/// sit on DOFs that carry inertia.
pub fn rotor_first_order(
    m: &RotorMatrices,
    spin_hz: f64,
    input_dofs: &[usize],
    outputs: &[(usize, Measured)],
) -> Result<FirstOrderSystem, SolveError> {
    let inputs: Vec<Vec<(usize, f64)>> = input_dofs.iter().map(|&d| vec![(d, 1.0)]).collect();
    let outputs: Vec<(Vec<(usize, f64)>, Measured)> =
        outputs.iter().map(|&(d, w)| (vec![(d, 1.0)], w)).collect();
    rotor_first_order_combined(m, spin_hz, &inputs, &outputs)
}

/// [`rotor_first_order`] with each input a force pattern over several DOFs
/// (input j puts `weight · u_j` on each of its `(dof, weight)` pairs: a rub
/// force on the disk with its reaction on the frame is
/// `[(disk_x, 1), (frame_x, −1)]`) and each output a weighted sum of DOFs
/// (the disk relative to the frame is `[(disk_x, 1), (frame_x, −1)]`).
pub fn rotor_first_order_combined(
    m: &RotorMatrices,
    spin_hz: f64,
    inputs: &[Vec<(usize, f64)>],
    outputs: &[(Vec<(usize, f64)>, Measured)],
) -> Result<FirstOrderSystem, SolveError> {
    let condensed = condense_massless(m, spin_hz)?;
    let basis = ModalBasis::new(&condensed.matrices, spin_hz)?;
    let a = basis.state_matrix(&condensed.matrices, 2.0 * std::f64::consts::PI * spin_hz);
    let n = basis.size();
    let position = |dof: usize| -> Result<usize, SolveError> {
        condensed
            .matrices
            .dofs
            .iter()
            .position(|&d| d == dof)
            .ok_or_else(|| SolveError::InvalidArgument {
                name: "dof".into(),
                value: dof.to_string(),
                allowed: "a free DOF that carries mass".into(),
            })
    };
    let mut b = Mat::zeros(2 * n, inputs.len());
    for (col, pattern) in inputs.iter().enumerate() {
        for &(dof, weight) in pattern {
            let p = position(dof)?;
            for k in 0..n {
                b[(n + k, col)] += weight * basis.phi[(p, k)];
            }
        }
    }
    let mut c = Mat::zeros(outputs.len(), 2 * n);
    for (row, (pattern, what)) in outputs.iter().enumerate() {
        for &(dof, weight) in pattern {
            let p = position(dof)?;
            for k in 0..n {
                match what {
                    Measured::Displacement => {
                        c[(row, k)] += weight * basis.phi[(p, k)] / basis.scale[k]
                    }
                    Measured::Velocity => c[(row, n + k)] += weight * basis.phi[(p, k)],
                }
            }
        }
    }
    Ok(FirstOrderSystem { a, b, c })
}
