//! Craig–Bampton reduction of the casing onto the rub ring (Craig & Bampton
//! 1968, AIAA J. 6, 1313–1319).
//!
//! Boundary DOFs: the in-plane (radial, tangential) displacements of the N
//! ring nodes in the disk plane. Interior DOFs: everything else. The
//! reduction basis is [static constraint modes Ψ = −K_ii⁻¹ K_ib | the
//! fixed-interface normal modes Φ below the cut-off], so the reduced
//! stiffness at the ring is the exact Guyan (Schur-complement) condensate:
//! the reduced model's static compliance at the ring equals the full
//! model's. Φ comes from the cyclic solution with the ring fixed (which is
//! cyclically symmetric too), Ψ from one sparse Cholesky of K_ii.
//! Damping is Rayleigh, C = αM + βK, which commutes with the congruence:
//! the reduced C is α M_r + β K_r exactly.

use super::assembly::{Numbering, assemble};
use super::error::CasingError;
use super::linalg::{eigenvalue_to_hz, sparse_times_dense, symmetrised};
use super::mesh::dof;
use super::model::CasingModel;
use super::params::{BoundaryCondition, CasingParams};
use super::split::{SplitSystem, split_ring_interior};
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use std::f64::consts::PI;

/// The casing reduced onto the rub ring, ready for the coupled solver.
///
/// Generalised coordinates q = [ring in-plane displacements; modal
/// amplitudes]: `q[2i]` = x and `q[2i + 1]` = y displacement (m, global frame) of
/// ring node i at angle `ring_angles_rad[i]` (i = 0 at θ = 0 on +x, counter-
/// clockwise), for i < N; then `n_modal` fixed-interface modal amplitudes
/// (mass-normalised, units kg^½·m). Equations of motion:
/// `mass · q̈ + damping · q̇ + stiffness · q = f`, with `f[2i]`, `f[2i + 1]` the x,
/// y force (N) the disk exerts on ring node i and zero on the modal rows.
#[derive(Debug, Clone)]
pub struct ReducedCasing {
    /// Parameters it was built from.
    pub params: CasingParams,
    /// Angle of each ring node, rad (2πi/N).
    pub ring_angles_rad: Vec<f64>,
    /// Contact radius of the ring nodes, m: the casing's inner surface (the
    /// FE nodes are on the mid-surface; the radial displacement is the same).
    pub ring_radius_m: f64,
    /// Mid-surface radius of the FE nodes, m.
    pub mid_surface_radius_m: f64,
    /// Axial position of the ring (disk plane) from the z = 0 end, m.
    pub ring_axial_position_m: f64,
    /// Physical DOFs: 2 per ring node (x, y).
    pub n_ring_dofs: usize,
    /// Fixed-interface modal DOFs kept.
    pub n_modal: usize,
    /// Band of interest, Hz: all casing modes below it are reproduced
    /// (fixed-interface modes are kept to
    /// [`super::params::defaults::FIXED_INTERFACE_FACTOR`] times this).
    pub cutoff_hz: f64,
    /// Fixed-interface modal frequencies, Hz, ascending (one per modal DOF).
    pub modal_freqs_hz: Vec<f64>,
    /// Reduced mass matrix (symmetric positive definite).
    pub mass: Mat<f64>,
    /// Reduced stiffness: ring block = exact condensed stiffness, modal block
    /// = diag(ω²), no coupling.
    pub stiffness: Mat<f64>,
    /// Rayleigh damping α·mass + β·stiffness.
    pub damping: Mat<f64>,
    /// Rayleigh mass coefficient α, 1/s.
    pub rayleigh_alpha_per_s: f64,
    /// Rayleigh stiffness coefficient β, s.
    pub rayleigh_beta_s: f64,
    /// Full-model DOF count (free DOFs) that was reduced.
    pub full_dofs: usize,
    /// Inertial load of a rigid translation of the whole casing, in the
    /// reduced coordinates: Tᵀ M r for the unit translations r in x
    /// (column 0) and y (column 1) of every free DOF, T the reduction basis.
    /// A casing whose flange moves with a frame at acceleration a obeys the
    /// reduced equations relative to the flange with the extra load
    /// −`base_load` · a (base excitation; Craig & Kurdila 2006, section 3.4).
    pub base_load: Mat<f64>,
    /// Mass of the free DOFs in a rigid translation, rᵀ M r, kg (the
    /// clamped line's share of the consistent mass is not in it).
    pub translating_mass_kg: f64,
}

impl ReducedCasing {
    /// Total reduced DOFs.
    pub fn n_dofs(&self) -> usize {
        self.n_ring_dofs + self.n_modal
    }

    /// Index of the x DOF of ring node i.
    pub fn ring_dof_x(&self, node: usize) -> usize {
        2 * node
    }

    /// Index of the y DOF of ring node i.
    pub fn ring_dof_y(&self, node: usize) -> usize {
        2 * node + 1
    }

    /// Undeformed contact position (x, y) of ring node i, m: on the inner
    /// surface, at `ring_angles_rad[i]`. Its deformed position adds
    /// (`q[2i]`, `q[2i + 1]`).
    pub fn ring_node_position_m(&self, node: usize) -> (f64, f64) {
        let (s, c) = self.ring_angles_rad[node].sin_cos();
        (self.ring_radius_m * c, self.ring_radius_m * s)
    }

    /// All natural frequencies of the reduced model, Hz, ascending (the top
    /// one bounds the explicit time step a solver would need).
    pub fn frequencies_hz(&self) -> Result<Vec<f64>, CasingError> {
        let (values, _) =
            super::linalg::sym_generalized_eigen(self.stiffness.as_ref(), self.mass.as_ref())?;
        Ok(values.into_iter().map(eigenvalue_to_hz).collect())
    }

    /// Static compliance at the ring (m/N), x/y frame: the inverse of the
    /// ring block of the stiffness (the modal block is decoupled).
    pub fn ring_compliance(&self) -> Result<Mat<f64>, CasingError> {
        let nb = self.n_ring_dofs;
        let kbb = self.stiffness.submatrix(0, 0, nb, nb).to_owned();
        let llt = kbb.llt(Side::Lower).map_err(|e| CasingError::Linalg {
            what: format!("ring stiffness: {e:?}"),
        })?;
        Ok(llt.solve(Mat::<f64>::identity(nb, nb).as_ref()))
    }

    /// Build the reduced model of validated parameters (not cached; see
    /// [`super::reduced_casing`]).
    pub fn build(params: &CasingParams) -> Result<Self, CasingError> {
        if matches!(
            params.bc,
            BoundaryCondition::Free | BoundaryCondition::SimplySupported
        ) {
            return Err(CasingError::UnconstrainedReduction { bc: params.bc });
        }
        let model = CasingModel::new(params)?;
        let numbering = Numbering::ring_first(&model.mesh, &model.constrained);
        let (k, m) = assemble(&model.mesh, &model.sector, &numbering);
        let sys = split_ring_interior(&k, &m, 2 * model.mesh.n_circ);
        let psi = constraint_modes(&sys)?;
        let kept_hz = params.cutoff_hz * super::params::defaults::FIXED_INTERFACE_FACTOR;
        let (phi, lambdas) = fixed_interface_modes(&model, &numbering, &sys, kept_hz)?;
        let (mass, stiffness) = reduced_matrices(&sys, &psi, &phi, &lambdas);
        let n = model.mesh.n_circ;
        let angles: Vec<f64> = (0..n).map(|s| model.mesh.line_angle_rad(s)).collect();
        let t = ring_to_xy(&angles, lambdas.len());
        let r = rigid_translations(&model, &numbering);
        let (load, translating_mass_kg) = translation_load(&sys, &psi, &phi, &r);
        let base_load = t.transpose() * &load;
        let mass = symmetrised((t.transpose() * &mass * &t).as_ref());
        let stiffness = symmetrised((t.transpose() * &stiffness * &t).as_ref());
        let (alpha, beta) = params.rayleigh_coefficients();
        let damping = &mass * faer::Scale(alpha) + &stiffness * faer::Scale(beta);
        Ok(Self {
            params: params.clone(),
            ring_angles_rad: angles,
            ring_radius_m: params.inner_radius_m,
            mid_surface_radius_m: model.mesh.radius_m,
            ring_axial_position_m: model.mesh.ring_axial_position_m(),
            n_ring_dofs: 2 * n,
            n_modal: lambdas.len(),
            cutoff_hz: params.cutoff_hz,
            modal_freqs_hz: lambdas.iter().map(|&l| eigenvalue_to_hz(l)).collect(),
            mass,
            stiffness,
            damping,
            rayleigh_alpha_per_s: alpha,
            rayleigh_beta_s: beta,
            full_dofs: numbering.n_eq,
            base_load,
            translating_mass_kg,
        })
    }
}

impl ReducedCasing {
    /// This reduction with the Rayleigh damping of `params` (which must
    /// differ from [`Self::params`] in the damping parameters only: the
    /// reduction basis does not depend on damping).
    pub fn with_damping(&self, params: &CasingParams) -> ReducedCasing {
        let (alpha, beta) = params.rayleigh_coefficients();
        ReducedCasing {
            params: params.clone(),
            damping: &self.mass * faer::Scale(alpha) + &self.stiffness * faer::Scale(beta),
            rayleigh_alpha_per_s: alpha,
            rayleigh_beta_s: beta,
            ..self.clone()
        }
    }
}

/// Ψ = −K_ii⁻¹ K_ib by one sparse Cholesky factorisation.
fn constraint_modes(sys: &SplitSystem) -> Result<Mat<f64>, CasingError> {
    let llt = sys
        .k_ii
        .sp_cholesky(Side::Lower)
        .map_err(|e| CasingError::Linalg {
            what: format!("sparse Cholesky of K_ii: {e:?}"),
        })?;
    let mut psi = llt.solve(sys.k_ib.as_ref());
    psi *= faer::Scale(-1.0);
    Ok(psi)
}

/// Fixed-interface modes below the cut-off, as physical interior vectors,
/// M_ii-normalised, ascending; with their eigenvalues ω².
fn fixed_interface_modes(
    model: &CasingModel,
    numbering: &Numbering,
    sys: &SplitSystem,
    kept_hz: f64,
) -> Result<(Mat<f64>, Vec<f64>), CasingError> {
    let ring = [
        6 * model.mesh.ring_node + dof::UR,
        6 * model.mesh.ring_node + dof::UT,
    ];
    let lambda_max = (2.0 * PI * kept_hz).powi(2);
    let (d, nb) = (model.mesh.dofs_per_line(), sys.nb);
    let mut cols: Vec<(f64, Vec<f64>)> = Vec::new();
    for n in 0..=model.mesh.n_circ / 2 {
        let h = model.harmonic(n, &ring)?;
        for col in (0..h.values.len()).filter(|&c| h.values[c] <= lambda_max) {
            let shape = h.line_shape(col);
            let mut v = vec![0.0; sys.ni];
            for s in 0..model.mesh.n_circ {
                let line = h.physical_line(s, &shape);
                for (local, val) in line.into_iter().enumerate() {
                    if let Some(eq) = numbering.eq_of_dof[s * d + local] {
                        crate::invariant!(eq >= nb || val == 0.0);
                        if eq >= nb {
                            v[eq - nb] = val;
                        }
                    }
                }
            }
            cols.push((h.values[col], v));
        }
    }
    cols.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut phi = Mat::from_fn(sys.ni, cols.len(), |i, j| cols[j].1[i]);
    let mphi = sparse_times_dense(&sys.m_ii, phi.as_ref());
    for j in 0..cols.len() {
        let mm: f64 = (0..sys.ni).map(|i| phi[(i, j)] * mphi[(i, j)]).sum();
        let scale = 1.0 / mm.sqrt();
        phi.col_mut(j).iter_mut().for_each(|x| *x *= scale);
    }
    Ok((phi, cols.into_iter().map(|c| c.0).collect()))
}

/// The unit rigid translations in x and y (columns) of every free DOF, in
/// the equation numbering: at a node of the line at angle θ,
/// (u_r, u_θ) = (cos θ, −sin θ) for x and (sin θ, cos θ) for y; the axial
/// translation and the rotations stay zero.
fn rigid_translations(model: &CasingModel, numbering: &Numbering) -> Mat<f64> {
    let d = model.mesh.dofs_per_line();
    let mut r = Mat::<f64>::zeros(numbering.n_eq, 2);
    for (g, eq) in numbering.eq_of_dof.iter().enumerate() {
        let Some(eq) = *eq else { continue };
        let (line, k) = (g / d, (g % d) % 6);
        let (sn, cs) = model.mesh.line_angle_rad(line).sin_cos();
        let (x, y) = match k {
            dof::UR => (cs, sn),
            dof::UT => (-sn, cs),
            _ => (0.0, 0.0),
        };
        r[(eq, 0)] = x;
        r[(eq, 1)] = y;
    }
    r
}

/// Tᵀ M r in (ring r/θ, modal) coordinates, and the translating mass
/// rᵀ M r (x direction), for the basis T = [[I, 0], [Ψ, Φ]] and the rigid
/// translations `r` (ring rows first, as the split numbers them).
fn translation_load(
    sys: &SplitSystem,
    psi: &Mat<f64>,
    phi: &Mat<f64>,
    r: &Mat<f64>,
) -> (Mat<f64>, f64) {
    let nb = sys.nb;
    let (r_b, r_i) = (
        r.submatrix(0, 0, nb, 2).to_owned(),
        r.submatrix(nb, 0, sys.ni, 2).to_owned(),
    );
    // M r, split: (M r)_b = M_bb r_b + M_ibᵀ r_i, (M r)_i = M_ib r_b + M_ii r_i.
    let mr_b = &sys.m_bb * &r_b + sys.m_ib.transpose() * &r_i;
    let mr_i = &sys.m_ib * &r_b + sparse_times_dense(&sys.m_ii, r_i.as_ref());
    let nq = phi.ncols();
    let mut load = Mat::<f64>::zeros(nb + nq, 2);
    load.submatrix_mut(0, 0, nb, 2)
        .copy_from(&mr_b + psi.transpose() * &mr_i);
    load.submatrix_mut(nb, 0, nq, 2)
        .copy_from(phi.transpose() * &mr_i);
    let mass: f64 = (0..nb).map(|i| r_b[(i, 0)] * mr_b[(i, 0)]).sum::<f64>()
        + (0..sys.ni).map(|i| r_i[(i, 0)] * mr_i[(i, 0)]).sum::<f64>();
    (load, mass)
}

/// Reduced (mass, stiffness) in (ring r/θ, modal) coordinates.
fn reduced_matrices(
    sys: &SplitSystem,
    psi: &Mat<f64>,
    phi: &Mat<f64>,
    lambdas: &[f64],
) -> (Mat<f64>, Mat<f64>) {
    let (nb, nq) = (sys.nb, lambdas.len());
    let n = nb + nq;
    let kbb = &sys.k_bb + sys.k_ib.transpose() * psi;
    let mpsi = sparse_times_dense(&sys.m_ii, psi.as_ref());
    let mbb = &sys.m_bb
        + sys.m_ib.transpose() * psi
        + psi.transpose() * &sys.m_ib
        + psi.transpose() * &mpsi;
    let mbq = (sys.m_ib.transpose() + mpsi.transpose()) * phi;
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut stiff = Mat::<f64>::zeros(n, n);
    mass.submatrix_mut(0, 0, nb, nb).copy_from(&mbb);
    mass.submatrix_mut(0, nb, nb, nq).copy_from(&mbq);
    mass.submatrix_mut(nb, 0, nq, nb).copy_from(mbq.transpose());
    stiff.submatrix_mut(0, 0, nb, nb).copy_from(&kbb);
    for (q, &l) in lambdas.iter().enumerate() {
        mass[(nb + q, nb + q)] = 1.0;
        stiff[(nb + q, nb + q)] = l;
    }
    (mass, stiff)
}

/// q_(r,θ) = T q_(x,y): per ring node [u_r; u_θ] = Rᵀ [u_x; u_y] with
/// R = [e_r e_θ] in the x/y plane; identity on the modal DOFs.
fn ring_to_xy(angles: &[f64], n_modal: usize) -> Mat<f64> {
    let nb = 2 * angles.len();
    let mut t = Mat::<f64>::identity(nb + n_modal, nb + n_modal);
    for (i, th) in angles.iter().enumerate() {
        let (s, c) = th.sin_cos();
        t[(2 * i, 2 * i)] = c;
        t[(2 * i, 2 * i + 1)] = s;
        t[(2 * i + 1, 2 * i)] = -s;
        t[(2 * i + 1, 2 * i + 1)] = c;
    }
    t
}
