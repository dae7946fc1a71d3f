//! The 4-node flat facet shell element (24 DOF: 3 translations and 3
//! rotations per node, global axes).
//!
//! **Why a flat facet.** The casing mesh is a cylinder cut into
//! axial x circumferential panels whose four corners are exactly coplanar
//! (rectangles), so a flat element has no warping to correct, and with 64
//! panels round the circumference the facet angle is 5.6°, whose geometric
//! error in frequency is of order (π/64)² ≈ 0.2 %. A facet keeps membrane and
//! bending uncoupled in its own plane, so each part can use a proven
//! formulation:
//! * membrane: [`membrane`] — QM6 incompatible-mode quadrilateral (Taylor,
//!   Beresford & Wilson 1976), which removes the parasitic shear of the
//!   bilinear element in in-plane bending, plus a drilling rotation θz tied to
//!   the in-plane rotation of the displacement field (Hughes & Brezzi 1989),
//!   so that facets meeting at an angle couple all six DOFs and the free
//!   element still has exactly six rigid-body modes;
//! * bending: [`plate`] — Reissner–Mindlin plate with the MITC4 assumed
//!   transverse-shear field (Bathe & Dvorkin 1985), free of shear locking for
//!   thin casings.
//!
//! Mass: translational ρt∫NᵢNⱼ dA and rotary inertia ρt³/12∫NᵢNⱼ dA for all
//! three rotations (for the drilling rotation a small fictitious inertia that
//! keeps M positive definite), row-sum lumped by default ([`MassMatrix`]).

pub mod membrane;
pub mod plate;
pub mod quad;

use crate::model::Material;
use nalgebra::{Matrix3, SMatrix, Vector3};
use quad::{Quad, gauss_2x2};
use serde::{Deserialize, Serialize};

/// 24 x 24 element matrix.
pub type Mat24 = SMatrix<f64, 24, 24>;

/// Transverse shear correction factor of a homogeneous plate (Reissner), 5/6.
pub const SHEAR_CORRECTION: f64 = 5.0 / 6.0;

/// Drilling penalty γ as a multiple of the shear modulus G: Hughes & Brezzi
/// (1989) show the formulation is stable and convergent for γ of order G and
/// recommend γ = G.
pub const DRILLING_PENALTY_OVER_G: f64 = 1.0;

/// Mass matrix form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MassMatrix {
    /// Row-sum lumped (for the bilinear element identical to HRZ lumping:
    /// a quarter of the element's mass and rotary inertia at each node).
    /// Default: its frequency under-estimate offsets the stiffness
    /// over-estimate of a low-order element, which at the paper's 10 x 64 mesh
    /// brings the simply supported default cylinder's ten lowest modes within
    /// 1.6 % of Sanders shell theory instead of 6.8 % (the V3 convergence
    /// table in `tests/casing/shell_theory.rs`). Standard practice for
    /// bilinear elements (Hughes, *The Finite Element Method*, 1987, §7.3).
    #[default]
    Lumped,
    /// Consistent (ρt∫NᵢNⱼ dA): frequencies converge monotonically from above.
    Consistent,
}

/// Through-thickness data of a homogeneous shell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellSection {
    /// Shell thickness t in m.
    pub thickness_m: f64,
    /// The shell material.
    pub material: Material,
    /// Lumped or consistent mass.
    pub mass: MassMatrix,
}

/// Stiffness and mass of one facet, global frame.
#[derive(Debug, Clone)]
pub struct FacetMatrices {
    /// Stiffness matrix (N/m, N, N·m per unit DOF).
    pub stiffness: Mat24,
    /// Mass matrix (kg, kg·m, kg·m²).
    pub mass: Mat24,
}

/// Local orthonormal frame of a planar 4-node facet: rows are the local
/// x, y, z (normal) axes in global coordinates; plus local node coordinates.
pub fn local_frame(nodes: &[Vector3<f64>; 4]) -> (Matrix3<f64>, Quad) {
    let normal = (nodes[2] - nodes[0])
        .cross(&(nodes[3] - nodes[1]))
        .normalize();
    let a = nodes[1] - nodes[0];
    let e1 = (a - normal * a.dot(&normal)).normalize();
    let e2 = normal.cross(&e1);
    let centre = (nodes[0] + nodes[1] + nodes[2] + nodes[3]) / 4.0;
    let lambda = Matrix3::from_rows(&[e1.transpose(), e2.transpose(), normal.transpose()]);
    let rel = nodes.map(|p| p - centre);
    let quad = Quad {
        x: rel.map(|r| r.dot(&e1)),
        y: rel.map(|r| r.dot(&e2)),
    };
    (lambda, quad)
}

/// Stiffness and mass of a planar facet with nodes listed counter-clockwise
/// about the intended outward normal.
pub fn facet_matrices(nodes: &[Vector3<f64>; 4], section: &ShellSection) -> FacetMatrices {
    let (lambda, quad) = local_frame(nodes);
    let k_local = local_stiffness(&quad, section);
    let m_local = local_mass(&quad, section);
    let mut t = Mat24::zeros();
    for b in 0..8 {
        t.fixed_view_mut::<3, 3>(3 * b, 3 * b).copy_from(&lambda);
    }
    FacetMatrices {
        stiffness: symmetrise(t.transpose() * k_local * t),
        mass: symmetrise(t.transpose() * m_local * t),
    }
}

fn symmetrise(m: Mat24) -> Mat24 {
    (m + m.transpose()) * 0.5
}

/// Local stiffness, DOFs per node (u, v, w, θx, θy, θz).
pub fn local_stiffness(q: &Quad, s: &ShellSection) -> Mat24 {
    let (e, nu, t) = (
        s.material.youngs_modulus_pa,
        s.material.poisson_ratio,
        s.thickness_m,
    );
    let iso = Matrix3::new(1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu));
    let d_membrane = iso * (e * t / (1.0 - nu * nu));
    let d_bending = iso * (e * t.powi(3) / (12.0 * (1.0 - nu * nu)));
    let g = s.material.shear_modulus_pa();
    let km = membrane::membrane_stiffness(q, &d_membrane, DRILLING_PENALTY_OVER_G * g * t);
    let kp = plate::plate_stiffness(q, &d_bending, SHEAR_CORRECTION * g * t);
    let mut k = Mat24::zeros();
    let mem_map = [0, 1, 5];
    let plate_map = [2, 3, 4];
    for a in 0..4 {
        for b in 0..4 {
            for r in 0..3 {
                for c in 0..3 {
                    k[(6 * a + mem_map[r], 6 * b + mem_map[c])] += km[(3 * a + r, 3 * b + c)];
                    k[(6 * a + plate_map[r], 6 * b + plate_map[c])] += kp[(3 * a + r, 3 * b + c)];
                }
            }
        }
    }
    k
}

/// Local consistent mass, DOFs per node (u, v, w, θx, θy, θz).
pub fn local_mass(q: &Quad, s: &ShellSection) -> Mat24 {
    let rho = s.material.density_kg_m3;
    let t = s.thickness_m;
    let mut m = Mat24::zeros();
    for (xi, eta) in gauss_2x2() {
        let det = q.jacobian(xi, eta).determinant();
        let n = Quad::shape(xi, eta);
        for a in 0..4 {
            for b in 0..4 {
                let nn = n[a] * n[b] * det;
                for k in 0..3 {
                    m[(6 * a + k, 6 * b + k)] += rho * t * nn;
                    m[(6 * a + 3 + k, 6 * b + 3 + k)] += rho * t.powi(3) / 12.0 * nn;
                }
            }
        }
    }
    if s.mass == MassMatrix::Consistent {
        return m;
    }
    let mut lumped = Mat24::zeros();
    for r in 0..24 {
        lumped[(r, r)] = (0..24).map(|c| m[(r, c)]).sum::<f64>();
    }
    lumped
}
