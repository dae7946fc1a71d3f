//! Assembly of the global rotor matrices M, C, G, K.
//!
//! Global DOF `4·node + k` with k = 0..3 for (x, y, θx, θy), then (x, y) of
//! each pedestal and of the frame ([`super::foundation`]). The equation of
//! motion at spin speed Ω (rad/s) is
//! `M q̈ + (C + Ω G) q̇ + K q = f(t)` (Friswell et al. 2010, eq. 5.2).
//! Rigid supports are applied by removing the fixed DOFs
//! ([`RotorMatrices::constrained`]).

use super::structural_damping::modal_damping_matrix;
use super::{Mount, Rotor, ShaftElement, StructuralDamping};
use faer::Mat;

/// Add a 2×2 spring (or damper) `k` between the DOFs `a` and the mount
/// `b` (ground when `None`): [[k, −k], [−k, k]] on (a, b). The force on `a`
/// is −k (u_a − u_b).
fn link(m: &mut Mat<f64>, a: [usize; 2], b: Option<[usize; 2]>, k: [[f64; 2]; 2]) {
    for r in 0..2 {
        for s in 0..2 {
            m[(a[r], a[s])] += k[r][s];
            if let Some(b) = b {
                m[(b[r], b[s])] += k[r][s];
                m[(a[r], b[s])] -= k[r][s];
                m[(b[r], a[s])] -= k[r][s];
            }
        }
    }
}

/// Number of DOFs per shaft node: x, y, θx, θy.
pub const DOFS_PER_NODE: usize = 4;

/// Global matrices of a rotor (dense; rotors have tens of DOFs).
#[derive(Debug, Clone)]
pub struct RotorMatrices {
    /// Mass matrix, symmetric positive definite on the free DOFs.
    pub mass: Mat<f64>,
    /// Damping matrix (bearings, and the shaft's structural damping).
    pub damping: Mat<f64>,
    /// Gyroscopic matrix per unit spin speed (rad/s), skew-symmetric.
    pub gyroscopic: Mat<f64>,
    /// Stiffness matrix (shaft plus bearings).
    pub stiffness: Mat<f64>,
    /// Global indices of the DOFs these matrices act on, ascending.
    pub dofs: Vec<usize>,
}

impl RotorMatrices {
    /// Number of DOFs the matrices act on.
    pub fn size(&self) -> usize {
        self.dofs.len()
    }

    /// The matrices restricted to the DOFs not held by a rigid support.
    pub fn constrained(&self, rotor: &Rotor) -> RotorMatrices {
        let fixed: Vec<usize> = rotor
            .supports
            .iter()
            .flat_map(|s| {
                s.fixed
                    .iter()
                    .map(move |d| DOFS_PER_NODE * s.node + d.offset())
            })
            .collect();
        let keep: Vec<usize> = (0..self.size())
            .filter(|i| !fixed.contains(&self.dofs[*i]))
            .collect();
        let pick =
            |m: &Mat<f64>| Mat::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])]);
        RotorMatrices {
            mass: pick(&self.mass),
            damping: pick(&self.damping),
            gyroscopic: pick(&self.gyroscopic),
            stiffness: pick(&self.stiffness),
            dofs: keep.iter().map(|&i| self.dofs[i]).collect(),
        }
    }
}

impl Rotor {
    /// The shaft elements with their geometry and material.
    pub fn shaft_elements(&self) -> Vec<ShaftElement> {
        self.elements
            .iter()
            .map(|e| ShaftElement {
                length_m: e.length_m,
                outer_diameter_m: e.outer_diameter_m,
                inner_diameter_m: e.inner_diameter_m,
                material: self.material,
            })
            .collect()
    }

    /// Assemble the unconstrained global matrices (rigid supports not applied).
    pub fn assemble(&self) -> RotorMatrices {
        let n = self.dof_count();
        let mut out = RotorMatrices {
            mass: Mat::zeros(n, n),
            damping: Mat::zeros(n, n),
            gyroscopic: Mat::zeros(n, n),
            stiffness: Mat::zeros(n, n),
            dofs: (0..n).collect(),
        };
        for (i, element) in self.shaft_elements().iter().enumerate() {
            let e = element.matrices();
            let base = DOFS_PER_NODE * i;
            for a in 0..8 {
                for b in 0..8 {
                    out.mass[(base + a, base + b)] += e.mass[(a, b)];
                    out.stiffness[(base + a, base + b)] += e.stiffness[(a, b)];
                    out.gyroscopic[(base + a, base + b)] += e.gyroscopic[(a, b)];
                }
            }
            let StructuralDamping {
                alpha_per_s,
                beta_s,
                ..
            } = self.structural_damping;
            if alpha_per_s != 0.0 || beta_s != 0.0 {
                for a in 0..8 {
                    for b in 0..8 {
                        out.damping[(base + a, base + b)] +=
                            alpha_per_s * e.mass[(a, b)] + beta_s * e.stiffness[(a, b)];
                    }
                }
            }
        }
        for disk in &self.disks {
            let base = DOFS_PER_NODE * disk.node;
            let (m, g) = (disk.mass_matrix(), disk.gyroscopic_matrix());
            for a in 0..4 {
                for b in 0..4 {
                    out.mass[(base + a, base + b)] += m[a][b];
                    out.gyroscopic[(base + a, base + b)] += g[a][b];
                }
            }
        }
        for bearing in &self.bearings {
            let shaft = [
                DOFS_PER_NODE * bearing.node,
                DOFS_PER_NODE * bearing.node + 1,
            ];
            let (k, c) = (bearing.stiffness_matrix(), bearing.damping_matrix());
            let mount = self.bearing_mount(bearing).dofs();
            link(&mut out.stiffness, shaft, mount, k);
            link(&mut out.damping, shaft, mount, c);
        }
        let masses = self
            .pedestals
            .iter()
            .enumerate()
            .map(|(p, s)| (s, self.pedestal_x_dof(p), self.frame_mount()))
            .chain(
                self.frame
                    .iter()
                    .zip(self.frame_x_dof())
                    .map(|(s, x)| (s, x, Mount::Ground)),
            );
        for (s, x, mount) in masses {
            out.mass[(x, x)] += s.mass_kg;
            out.mass[(x + 1, x + 1)] += s.mass_kg;
            let k = [[s.kxx_n_per_m, 0.0], [0.0, s.kyy_n_per_m]];
            let c = [[s.cxx_ns_per_m, 0.0], [0.0, s.cyy_ns_per_m]];
            link(&mut out.stiffness, [x, x + 1], mount.dofs(), k);
            link(&mut out.damping, [x, x + 1], mount.dofs(), c);
        }
        out
    }

    /// Assemble and apply the rigid supports: the matrices the solvers use.
    /// The modal part of the structural damping is added here, on the free
    /// DOFs (its modes are those of the supported rotor).
    pub fn matrices(&self) -> RotorMatrices {
        let mut m = self.assemble().constrained(self);
        let zeta = self.structural_damping.modal_ratio;
        if zeta > 0.0 {
            m.damping = &m.damping + modal_damping_matrix(&m.mass, &m.stiffness, zeta);
        }
        m
    }

    /// A copy with every shaft element split into `parts` equal elements
    /// (for mesh-convergence studies). Disk, bearing and support node indices
    /// are renumbered to the same physical stations.
    pub fn refined(&self, parts: usize) -> Rotor {
        let parts = parts.max(1);
        let mut r = self.clone();
        r.elements = self
            .elements
            .iter()
            .flat_map(|e| {
                let mut piece = *e;
                piece.length_m /= parts as f64;
                std::iter::repeat_n(piece, parts)
            })
            .collect();
        r.disks.iter_mut().for_each(|d| d.node *= parts);
        r.bearings.iter_mut().for_each(|b| b.node *= parts);
        r.supports.iter_mut().for_each(|s| s.node *= parts);
        r
    }
}
