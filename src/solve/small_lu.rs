//! LU factorisation with partial pivoting of a small dense matrix, kept
//! row-major in one buffer (Golub & Van Loan, *Matrix Computations*, 4th ed.,
//! 2013, algorithm 3.4.1).
//!
//! The contact solve factorises a fresh n × n matrix (n ≈ 10–20) at almost
//! every step. A general-purpose LU spends most of that time on its own
//! bookkeeping at this size; here the elimination's inner loop is one
//! contiguous row update, which the compiler vectorises, and the
//! factorisation reuses its buffers.

use super::dot::dot;

/// P A = L U of a square matrix, with L unit lower triangular; L and U share
/// the buffer.
#[derive(Debug, Clone, Default)]
pub struct SmallLu {
    n: usize,
    /// L below the diagonal, U on and above it, row-major.
    lu: Vec<f64>,
    /// The row interchanges: at elimination step k, rows k and `swaps[k]`
    /// were exchanged (LAPACK's ipiv), so that a solve applies them to the
    /// right-hand side in place.
    swaps: Vec<usize>,
    /// A zero pivot was met (A is singular to working precision).
    singular: bool,
}

impl SmallLu {
    /// Factorise the n × n row-major matrix `a` (taken over as the buffer).
    pub fn new(n: usize, a: Vec<f64>) -> Self {
        assert_eq!(a.len(), n * n, "an n × n matrix");
        let mut f = SmallLu {
            n,
            lu: a,
            swaps: (0..n).collect(),
            singular: false,
        };
        f.eliminate();
        f
    }

    fn eliminate(&mut self) {
        let n = self.n;
        for k in 0..n {
            let mut pivot_row = k;
            for i in k + 1..n {
                if self.lu[i * n + k].abs() > self.lu[pivot_row * n + k].abs() {
                    pivot_row = i;
                }
            }
            let pivot = self.lu[pivot_row * n + k];
            if pivot == 0.0 || !pivot.is_finite() {
                self.singular = true;
                return;
            }
            if pivot_row != k {
                let (above, from_pivot) = self.lu.split_at_mut(pivot_row * n);
                above[k * n..(k + 1) * n].swap_with_slice(&mut from_pivot[..n]);
                self.swaps[k] = pivot_row;
            }
            let (upper, lower) = self.lu.split_at_mut((k + 1) * n);
            let row_k = &upper[k * n + k + 1..];
            for row_i in lower.chunks_exact_mut(n) {
                let l = row_i[k] / pivot;
                row_i[k] = l;
                if l != 0.0 {
                    for (a, u) in row_i[k + 1..].iter_mut().zip(row_k) {
                        *a -= l * u;
                    }
                }
            }
        }
    }

    /// Overwrite `b` with A⁻¹ b; false (and `b` unchanged) when A is
    /// singular.
    pub fn solve_in_place(&self, b: &mut [f64]) -> bool {
        if self.singular {
            return false;
        }
        let n = self.n;
        assert_eq!(b.len(), n, "right-hand side of the matrix's size");
        for (k, &p) in self.swaps.iter().enumerate() {
            b.swap(k, p);
        }
        for i in 0..n {
            let (done, rest) = b.split_at_mut(i);
            rest[0] -= dot(&self.lu[i * n..i * n + i], done);
        }
        for i in (0..n).rev() {
            let row = &self.lu[i * n..(i + 1) * n];
            let (head, solved) = b.split_at_mut(i + 1);
            head[i] = (head[i] - dot(&row[i + 1..], solved)) / row[i];
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// A deterministic fill in (−0.5, 0.5) (no RNG needed for fixed cases).
    fn filler(mut seed: f64) -> impl FnMut() -> f64 {
        move || {
            seed = (seed * 997.0 + 0.311).fract();
            seed - 0.5
        }
    }

    /// Solves agree with nalgebra's LU on matrices that need pivoting (a
    /// zero leading entry) and on ones that do not, at every size the
    /// contact solve meets.
    #[test]
    fn solves_like_nalgebra() {
        let mut next = filler(0.123);
        for n in 1..=24 {
            let mut a: Vec<f64> = (0..n * n).map(|_| next()).collect();
            if n > 1 {
                a[0] = 0.0;
            }
            let b: Vec<f64> = (0..n).map(|_| next()).collect();
            let mut x = b.clone();
            assert!(SmallLu::new(n, a.clone()).solve_in_place(&mut x), "n = {n}");
            let reference = DMatrix::from_row_slice(n, n, &a)
                .lu()
                .solve(&DVector::from_column_slice(&b))
                .expect("nonsingular");
            // Both are backward stable; random matrices of this size have
            // condition numbers below ~1e4, so 1e-10 relative is ample.
            for i in 0..n {
                assert!(
                    (x[i] - reference[i]).abs() <= 1e-10 * reference.amax(),
                    "n = {n}, {i}: {} vs {}",
                    x[i],
                    reference[i]
                );
            }
        }
    }

    /// A singular matrix is reported, and the right-hand side left alone.
    #[test]
    fn reports_a_singular_matrix() {
        let a = vec![1.0, 2.0, 2.0, 4.0];
        let mut b = [1.0, 1.0];
        assert!(!SmallLu::new(2, a).solve_in_place(&mut b));
        assert_eq!(b, [1.0, 1.0]);
    }
}
