//! An approximate Jacobian of the multi-node contact residual, factorised in
//! n × n for n nodes in contact instead of 2n × 2n.
//!
//! The unknowns are the forces of the active nodes on the disk, x[2l..2l+2]
//! for node l, and the residual is R = x − F(x) (see `flexible::residual`).
//! The relative position of node l and the disk at the end of the step is
//! Δp_l = const − (C x)_l, where the coupling C (2n × 2n) is the casing's
//! end-of-step compliance between the active nodes plus the disk's end
//! sensitivity (the same 2 × 2 block in every column pair, since the disk
//! feels the sum of the forces). The exact Jacobian is
//! J = I + Jp·C − Jv·C_v with the node law's 2 × 2 stiffnesses Jp_l and
//! velocity terms Jv_l (block diagonal).
//!
//! Of Jp_l only its principal dyad p_l q_lᵀ is kept
//! ([`crate::contact::multi_node::node_contact_principal_stiffness`]; the
//! rest is a fraction d/r ≈ 1e-3 of it) and Jv is dropped (it is of order
//! μ N ε²/v_rel³ while the rim slides). With P and Q the 2n × n block
//! diagonals of the p_l and q_l, the approximation is J̃ = I + P Qᵀ C, and
//! the Woodbury identity (Golub & Van Loan, *Matrix Computations*, 4th ed.,
//! 2013, section 2.1.4) gives
//!
//! J̃⁻¹ = I − P (I_n + Qᵀ C P)⁻¹ Qᵀ C,
//!
//! one n × n LU instead of a 2n × 2n one (8× fewer flops) and solves at
//! n·2n + n² instead of 2·(2n)². As a chord Jacobian it contracts the Newton
//! error by about d/r per iteration; where it does not (near sticking, where
//! the dropped slip term matters) the chord solver gives it up and the
//! caller uses the exact Jacobian.

use super::newton::Factorisation;
use crate::solve::dot::dot;
use crate::solve::small_lu::SmallLu;

/// J̃ = I + P Qᵀ C, factorised through the Woodbury identity.
#[derive(Debug, Clone)]
pub struct LowRankJacobian {
    /// p_l per node ([0, 0] for a node out of contact at the factorisation).
    p: Vec<[f64; 2]>,
    /// W = Qᵀ C, n × 2n, row-major.
    w: Vec<f64>,
    /// LU of M = I_n + W P.
    lu: SmallLu,
    /// The solves' buffer for y = M⁻¹ W r (n values).
    y: Vec<f64>,
}

impl LowRankJacobian {
    /// Factorise from the nodes' dyads `dyads[l] = Some((p_l, q_l))` (`None`
    /// out of contact) and the coupling `c` (2n × 2n, row-major), given as
    /// the casing part `casing` plus the disk block `disk` that is added to
    /// every 2 × 2 block: C[2l + a][2k + b] = casing[..] + disk[a][b].
    pub fn new(
        dyads: &[Option<([f64; 2], [f64; 2])>],
        casing: &[f64],
        disk: [[f64; 2]; 2],
    ) -> Self {
        let n = dyads.len();
        let dofs = 2 * n;
        crate::invariant!(casing.len() == dofs * dofs);
        let mut w = Vec::with_capacity(n * dofs);
        let mut p = Vec::with_capacity(n);
        for (l, dyad) in dyads.iter().enumerate() {
            let Some((pl, q)) = *dyad else {
                p.push([0.0; 2]);
                w.resize(w.len() + dofs, 0.0);
                continue;
            };
            p.push(pl);
            let (c0, c1) = (
                &casing[2 * l * dofs..(2 * l + 1) * dofs],
                &casing[(2 * l + 1) * dofs..(2 * l + 2) * dofs],
            );
            let disk_q = [
                q[0] * disk[0][0] + q[1] * disk[1][0],
                q[0] * disk[0][1] + q[1] * disk[1][1],
            ];
            // Row l of Qᵀ C: the casing part in one pass, then the disk
            // block on each column pair (one node's x and y columns).
            let start = w.len();
            w.extend(c0.iter().zip(c1).map(|(a, b)| q[0] * a + q[1] * b));
            for v in w[start..].chunks_exact_mut(2) {
                v[0] += disk_q[0];
                v[1] += disk_q[1];
            }
        }
        let mut m = Vec::with_capacity(n * n);
        for (l, wl) in w.chunks_exact(dofs).enumerate() {
            m.extend(
                wl.chunks_exact(2)
                    .zip(&p)
                    .map(|(wk, pk)| wk[0] * pk[0] + wk[1] * pk[1]),
            );
            m[l * n + l] += 1.0;
        }
        LowRankJacobian {
            p,
            w,
            lu: SmallLu::new(n, m),
            y: Vec::with_capacity(n),
        }
    }
}

impl Factorisation for LowRankJacobian {
    const EXACT: bool = false;
    /// A fresh factorisation contracts by ~1e-4 per iteration; one kept
    /// while the contact normals turn (ω_whirl·dt ≈ 0.04 rad per step at
    /// 70 Hz) degrades to ~0.15, and refactorising (about the cost of three
    /// iterations) is then cheaper than iterating on.
    const REUSE_RATE: f64 = 0.01;

    /// z = r − P y with y = M⁻¹ W r.
    fn solve_in_place(&mut self, r: &mut [f64]) -> bool {
        let dofs = 2 * self.p.len();
        let y = &mut self.y;
        y.clear();
        y.extend(self.w.chunks_exact(dofs).map(|wl| dot(wl, r)));
        if !self.lu.solve_in_place(y) {
            return false;
        }
        for ((rl, pl), yl) in r.chunks_exact_mut(2).zip(&self.p).zip(y.iter()) {
            rl[0] -= pl[0] * yl;
            rl[1] -= pl[1] * yl;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// The Woodbury solve equals a dense solve of I + P Qᵀ C on a random
    /// well-conditioned example, including a node out of contact.
    #[test]
    fn woodbury_solve_equals_the_dense_solve() {
        let n = 5;
        let dofs = 2 * n;
        // A deterministic pseudo-random fill (no RNG needed for a fixed case).
        let mut seed = 0.123_f64;
        let mut next = || {
            seed = (seed * 997.0 + 0.311).fract();
            seed - 0.5
        };
        let casing: Vec<f64> = (0..dofs * dofs).map(|_| 1e-7 * next()).collect();
        let disk = [[2e-7, 1e-8], [-1e-8, 2e-7]];
        let dyads: Vec<Option<([f64; 2], [f64; 2])>> = (0..n)
            .map(|l| {
                (l != 2).then(|| {
                    let a = next() * 6.0;
                    ([1e7 * a.cos(), 1e7 * a.sin()], [a.cos(), a.sin()])
                })
            })
            .collect();
        let mut jac = LowRankJacobian::new(&dyads, &casing, disk);
        let dense = DMatrix::from_fn(dofs, dofs, |i, j| {
            let Some((p, q)) = dyads[i / 2] else {
                return f64::from(i == j);
            };
            let l = i / 2;
            let qc: f64 = (0..2)
                .map(|a| q[a] * (casing[(2 * l + a) * dofs + j] + disk[a][j % 2]))
                .sum();
            f64::from(i == j) + p[i % 2] * qc
        });
        let r: Vec<f64> = (0..dofs).map(|_| next()).collect();
        let mut z = r.clone();
        assert!(jac.solve_in_place(&mut z));
        let expected = dense.lu().solve(&DVector::from_column_slice(&r)).unwrap();
        for i in 0..dofs {
            assert!(
                (z[i] - expected[i]).abs() <= 1e-10 * expected.amax(),
                "{i}: {} vs {}",
                z[i],
                expected[i]
            );
        }
    }
}
