//! The dot product of the solver's inner loops, written so that it
//! vectorises.
//!
//! A plain `iter().zip().map().sum()` over f64 is a single dependency chain:
//! IEEE addition is not associative, so the compiler must keep the order and
//! cannot use SIMD lanes. Four independent partial sums let it (the lanes
//! are combined at the end). The result differs from the sequential sum by
//! rounding only, and is the same on every call for the same input, so runs
//! stay bit-for-bit reproducible.

/// Σ a_i b_i over the common length of `a` and `b`.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (a4.remainder(), b4.remainder());
    for (x, y) in a4.zip(b4) {
        for i in 0..4 {
            acc[i] += x[i] * y[i];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// [Σ a_i v_i, Σ b_i v_i] in one pass over `v`, each exactly as [`dot`]
/// computes it (the same partial sums in the same order, so the same bits):
/// the two rows of a ring node share their loads of `v`.
#[inline]
pub fn dot2(a: &[f64], b: &[f64], v: &[f64]) -> [f64; 2] {
    let n = a.len().min(b.len()).min(v.len());
    let (a, b, v) = (&a[..n], &b[..n], &v[..n]);
    let (mut acc_a, mut acc_b) = ([0.0f64; 4], [0.0f64; 4]);
    let (a4, b4, v4) = (a.chunks_exact(4), b.chunks_exact(4), v.chunks_exact(4));
    let (ra, rb, rv) = (a4.remainder(), b4.remainder(), v4.remainder());
    for ((x, y), w) in a4.zip(b4).zip(v4) {
        for i in 0..4 {
            acc_a[i] += x[i] * w[i];
            acc_b[i] += y[i] * w[i];
        }
    }
    let tail_a: f64 = ra.iter().zip(rv).map(|(x, w)| x * w).sum();
    let tail_b: f64 = rb.iter().zip(rv).map(|(y, w)| y * w).sum();
    [
        (acc_a[0] + acc_a[1]) + (acc_a[2] + acc_a[3]) + tail_a,
        (acc_b[0] + acc_b[1]) + (acc_b[2] + acc_b[3]) + tail_b,
    ]
}

#[cfg(test)]
mod tests {
    use super::{dot, dot2};

    /// dot2 gives dot's bits for both rows, for every length (with and
    /// without a remainder) and for values whose sums round.
    #[test]
    fn dot2_is_two_dots_bit_for_bit() {
        let mut seed = 0.377_f64;
        let mut next = move || {
            seed = (seed * 997.0 + 0.311).fract();
            (seed - 0.5) * 1e3f64.powf(seed - 0.5)
        };
        for n in 0..23 {
            let a: Vec<f64> = (0..n).map(|_| next()).collect();
            let b: Vec<f64> = (0..n).map(|_| next()).collect();
            let v: Vec<f64> = (0..n).map(|_| next()).collect();
            let [da, db] = dot2(&a, &b, &v);
            assert_eq!(da.to_bits(), dot(&a, &v).to_bits(), "n = {n}");
            assert_eq!(db.to_bits(), dot(&b, &v).to_bits(), "n = {n}");
        }
    }

    /// Integers are exact in f64, so every length (with and without a
    /// remainder) must give the exact sum of products.
    #[test]
    fn exact_on_integers_for_every_length() {
        for n in 0..23 {
            let a: Vec<f64> = (0..n).map(|i| (i as f64) - 5.0).collect();
            let b: Vec<f64> = (0..n).map(|i| (2 * i + 1) as f64).collect();
            let exact: i64 = (0..n as i64).map(|i| (i - 5) * (2 * i + 1)).sum();
            assert_eq!(dot(&a, &b), exact as f64, "n = {n}");
        }
    }

    /// Unequal lengths use the common prefix.
    #[test]
    fn uses_the_common_length() {
        assert_eq!(dot(&[1.0, 2.0, 3.0], &[4.0, 5.0]), 14.0);
    }
}
