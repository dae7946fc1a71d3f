//! Small Newton solvers (two unknowns, or any size with a Jacobian reused
//! while it contracts) for the
//! implicit contact forces of one time step (a handful of unknowns).

/// Outcome of a Newton solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonReport {
    /// Iterations used.
    pub iterations: usize,
    /// True when the update fell below the tolerance.
    pub converged: bool,
}

/// Iteration cap; the contact residual is smooth inside the contact region
/// and converges in 2–4 iterations, so hitting this means the iterate is
/// switching across the contact boundary (see the caller's handling).
pub const MAX_ITERATIONS: usize = 40;

/// The convergence tolerance of the solvers for unknowns of size `scale`:
/// 1e-10·`scale` on the residual or on the update.
pub fn tolerance(scale: f64) -> f64 {
    1e-10 * scale
}

/// Newton for two unknowns with an analytic Jacobian and no heap allocation
/// (the rigid ring's rub force: one call per time step). `residual` returns
/// R(x) and ∂R/∂x (row-major: `j[a][b]` = ∂R_a/∂x_b).
pub fn solve2(
    x: &mut [f64; 2],
    scale: f64,
    mut residual: impl FnMut(&[f64; 2]) -> ([f64; 2], [[f64; 2]; 2]),
) -> NewtonReport {
    let tol = tolerance(scale);
    let report = |iterations, converged| NewtonReport {
        iterations,
        converged,
    };
    for iteration in 1..=MAX_ITERATIONS {
        let (r, j) = residual(x);
        if r[0].abs() <= tol && r[1].abs() <= tol {
            return report(iteration, true);
        }
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            return report(iteration, false);
        }
        let dx = [
            (-r[0] * j[1][1] + r[1] * j[0][1]) / det,
            (-r[1] * j[0][0] + r[0] * j[1][0]) / det,
        ];
        x[0] += dx[0];
        x[1] += dx[1];
        if dx[0].abs() <= tol && dx[1].abs() <= tol {
            return report(iteration, true);
        }
    }
    report(MAX_ITERATIONS, false)
}

/// The reuse rate of the exact dense Jacobian ([`Factorisation::REUSE_RATE`]):
/// a residual evaluation counts as contracting when it is below this
/// fraction of the previous one; otherwise the next iteration refactorises.
/// Chord iterations (a reused factorisation) converge linearly at the rate
/// ‖I − J_old⁻¹ J‖; requiring ≤ 0.25 keeps the error below a third of the
/// last update, so the update-size stopping test stays meaningful.
pub const CHORD_RATE: f64 = 0.25;

/// A factorised (exact or approximate) Jacobian J of a residual R: solves
/// J z = r.
pub trait Factorisation {
    /// True when the factorisation is of the exact Jacobian. An approximate
    /// one that fails to contract by [`CHORD_RATE`] even when freshly
    /// computed is given up (the caller then falls back to an exact one).
    const EXACT: bool;
    /// A reused factorisation is kept while each iteration reduces the
    /// residual below this fraction of the previous one; otherwise the next
    /// iteration refactorises. The cheaper the factorisation, the smaller.
    const REUSE_RATE: f64;
    /// Overwrite `r` with J⁻¹ r; false when J is singular.
    fn solve_in_place(&mut self, r: &mut [f64]) -> bool;
}

/// The dense LU factorisation of the exact Jacobian (nalgebra; the systems
/// are small: two unknowns per casing node in contact).
#[derive(Debug, Clone)]
pub struct DenseLu(nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>);

impl DenseLu {
    /// Factorise `jacobian`.
    pub fn new(jacobian: nalgebra::DMatrix<f64>) -> Self {
        DenseLu(jacobian.lu())
    }
}

impl Factorisation for DenseLu {
    const EXACT: bool = true;
    const REUSE_RATE: f64 = CHORD_RATE;
    fn solve_in_place(&mut self, r: &mut [f64]) -> bool {
        let mut v = nalgebra::DVectorViewMut::from_slice(r, r.len());
        self.0.solve_mut(&mut v)
    }
}

/// A factorised Jacobian kept between Newton solves, keyed by the set of
/// unknowns it belongs to (the active contact nodes, in order).
///
/// The contact Jacobian changes little from one step to the next (the
/// contact normals turn by ω·dt), so a factorisation from an earlier step
/// or iteration is reused (the chord method, Kelley, *Solving Nonlinear
/// Equations with Newton's Method*, SIAM 2003, section 2.3) as long as it
/// keeps contracting by [`CHORD_RATE`] per iteration; it is refactorised
/// at the current iterate when it does not, which falls back to plain
/// Newton. The converged solution satisfies the same residual tolerance
/// either way; only the cost differs.
#[derive(Debug, Clone)]
pub struct ChordJacobian<F> {
    key: Vec<usize>,
    factor: Option<F>,
}

impl<F> Default for ChordJacobian<F> {
    fn default() -> Self {
        ChordJacobian {
            key: Vec::new(),
            factor: None,
        }
    }
}

impl<F> ChordJacobian<F> {
    fn matches(&self, key: &[usize]) -> bool {
        self.factor.is_some() && self.key == key
    }
}

/// Outcome of [`solve_chord`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChordReport {
    /// Residual evaluations after the first (the Newton updates taken).
    pub iterations: usize,
    /// Jacobian factorisations.
    pub factorisations: usize,
    /// True when the residual or the update fell below the tolerance.
    pub converged: bool,
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Solve R(x) = 0 in place, reusing `cache`'s factorisation while it
/// contracts: `residual(x, r)` writes R(x), `factorise(x)` factorises the
/// Jacobian ∂R/∂x at x (or an approximation of it, see
/// [`Factorisation::EXACT`]). `key` names the unknowns (a cached
/// factorisation of other unknowns is never used). The tolerance is
/// 1e-10·`scale` on the residual or on the update.
pub fn solve_chord<F: Factorisation>(
    x: &mut [f64],
    scale: f64,
    key: &[usize],
    cache: &mut ChordJacobian<F>,
    mut residual: impl FnMut(&[f64], &mut [f64]),
    mut factorise: impl FnMut(&[f64]) -> F,
) -> ChordReport {
    let n = x.len();
    let tol = tolerance(scale);
    if !cache.matches(key) {
        cache.key = key.to_vec();
        cache.factor = None;
    }
    let mut report = ChordReport {
        iterations: 0,
        factorisations: 0,
        converged: false,
    };
    let mut r = vec![0.0; n];
    let mut dx = vec![0.0; n];
    residual(x, &mut r);
    let mut r_norm = max_abs(&r);
    while report.iterations < MAX_ITERATIONS {
        if r_norm <= tol {
            report.converged = true;
            return report;
        }
        let (mut factor, fresh) = match cache.factor.take() {
            Some(f) => (f, false),
            None => {
                report.factorisations += 1;
                (factorise(x), true)
            }
        };
        report.iterations += 1;
        dx.copy_from_slice(&r);
        if !factor.solve_in_place(&mut dx) {
            if fresh {
                return report;
            }
            continue; // a stale singular factorisation: refactorise here
        }
        let mut biggest = 0.0f64;
        for (xi, d) in x.iter_mut().zip(&dx) {
            if d.is_finite() {
                *xi -= d;
                biggest = biggest.max(d.abs());
            }
        }
        residual(x, &mut r);
        let previous = r_norm;
        r_norm = max_abs(&r);
        let contracted = r_norm <= F::REUSE_RATE * previous;
        if contracted {
            cache.factor = Some(factor);
        }
        if biggest <= tol || r_norm <= tol {
            report.converged = true;
            return report;
        }
        if fresh && r_norm > CHORD_RATE * previous && !F::EXACT {
            return report; // the approximation is not good enough here
        }
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two-unknown solver agrees with the general one on the same system.
    #[test]
    fn two_unknown_solver_matches() {
        let mut x = [1.0, 1.0];
        let rep = solve2(&mut x, 1.0, |v| {
            (
                [v[0] * v[0] - 2.0, v[1] - v[0].powi(3)],
                [[2.0 * v[0], 0.0], [-3.0 * v[0] * v[0], 1.0]],
            )
        });
        assert!(rep.converged && rep.iterations < 10, "{rep:?}");
        assert!((x[0] - 2f64.sqrt()).abs() < 1e-9 && (x[1] - 2.0 * 2f64.sqrt()).abs() < 1e-8);
    }

    fn residual(v: &[f64], r: &mut [f64]) {
        r[0] = v[0] * v[0] - 2.0;
        r[1] = v[1] - v[0].powi(3);
    }

    fn jacobian(v: &[f64]) -> DenseLu {
        DenseLu::new(nalgebra::DMatrix::from_row_slice(
            2,
            2,
            &[2.0 * v[0], 0.0, -3.0 * v[0] * v[0], 1.0],
        ))
    }

    /// x² = 2, y = x³ with its analytic Jacobian: converges to (√2, 2√2).
    #[test]
    fn solves_a_small_nonlinear_system() {
        let mut x = [1.0, 1.0];
        let mut cache = ChordJacobian::default();
        let rep = solve_chord(&mut x, 1.0, &[0], &mut cache, residual, jacobian);
        assert!(rep.converged && rep.iterations < 10, "{rep:?}");
        assert!((x[0] - 2f64.sqrt()).abs() < 1e-9 && (x[1] - 2.0 * 2f64.sqrt()).abs() < 1e-8);
    }

    /// A second solve from a nearby start reuses the cached factorisation
    /// (no new one) and reaches the same root; a different key does not
    /// reuse it.
    #[test]
    // The second and third starts are a rounded √2 on purpose (a start
    // near the root), not an approximation of the constant.
    #[allow(clippy::approx_constant)]
    fn reuses_the_factorisation_while_it_contracts() {
        let mut cache = ChordJacobian::default();
        let mut x = [1.4, 2.8];
        let first = solve_chord(&mut x, 1.0, &[7], &mut cache, residual, jacobian);
        assert!(first.converged && first.factorisations >= 1, "{first:?}");
        let mut y = [1.4142, 2.8284];
        let second = solve_chord(&mut y, 1.0, &[7], &mut cache, residual, jacobian);
        assert!(second.converged && second.factorisations == 0, "{second:?}");
        assert!((y[0] - 2f64.sqrt()).abs() < 1e-9 && (y[1] - 2.0 * 2f64.sqrt()).abs() < 1e-8);
        let mut z = [1.4142, 2.8284];
        let third = solve_chord(&mut z, 1.0, &[8], &mut cache, residual, jacobian);
        assert!(third.converged && third.factorisations == 1, "{third:?}");
    }
}
