//! Flat-plate limit of the facet element: a simply supported square plate
//! against the exact Navier solution of Reissner–Mindlin plate theory (the
//! theory the element discretises; `validation::ss_mindlin_plate_frequency_hz`),
//! and the reference itself against Kirchhoff's f_mn =
//! (π/2)((m/a)² + (n/a)²)√(D/(ρt)) (Leissa 1969, *Vibration of Plates*,
//! NASA SP-160, §4.1) for a thin plate. The facet's
//! bending part alone is exercised (membrane DOFs fixed: they decouple in a
//! flat plate). Hard simple support: w and the rotation about the edge
//! normal fixed on each edge.

use faer::Mat;
use nalgebra::Vector3;
use rubgen::model::Material;
use rubgen::model::casing::element::{MassMatrix, SHEAR_CORRECTION, ShellSection, facet_matrices};
use rubgen::model::casing::linalg::{eigenvalue_to_hz, sym_generalized_eigen};
use rubgen::model::casing::validation::ss_mindlin_plate_frequency_hz;

const SIDE_M: f64 = 0.2;
const THICKNESS_M: f64 = 0.005;

/// Lowest bending frequencies (Hz) of an n x n mesh of the plate.
fn plate_frequencies_hz(n: usize, mass: MassMatrix) -> Vec<f64> {
    let section = ShellSection {
        thickness_m: THICKNESS_M,
        material: Material::STEEL,
        mass,
    };
    let h = SIDE_M / n as f64;
    let node = |i: usize, j: usize| i + (n + 1) * j;
    // Keep only w, θx, θy of nodes not fixed by the support.
    let mut eq = vec![None; 6 * (n + 1) * (n + 1)];
    let mut count = 0;
    for j in 0..=n {
        for i in 0..=n {
            for (k, fixed) in [
                (2, i == 0 || i == n || j == 0 || j == n),
                (3, i == 0 || i == n),
                (4, j == 0 || j == n),
            ] {
                if !fixed {
                    eq[6 * node(i, j) + k] = Some(count);
                    count += 1;
                }
            }
        }
    }
    let mut k = Mat::<f64>::zeros(count, count);
    let mut m = Mat::<f64>::zeros(count, count);
    for j in 0..n {
        for i in 0..n {
            let ids = [
                node(i, j),
                node(i + 1, j),
                node(i + 1, j + 1),
                node(i, j + 1),
            ];
            let xyz = ids
                .map(|id| Vector3::new((id % (n + 1)) as f64 * h, (id / (n + 1)) as f64 * h, 0.0));
            let f = facet_matrices(&xyz, &section);
            for (a, &ia) in ids.iter().enumerate() {
                for (b, &ib) in ids.iter().enumerate() {
                    for r in 0..6 {
                        for c in 0..6 {
                            if let (Some(er), Some(ec)) = (eq[6 * ia + r], eq[6 * ib + c]) {
                                k[(er, ec)] += f.stiffness[(6 * a + r, 6 * b + c)];
                                m[(er, ec)] += f.mass[(6 * a + r, 6 * b + c)];
                            }
                        }
                    }
                }
            }
        }
    }
    let (values, _) = sym_generalized_eigen(k.as_ref(), m.as_ref()).unwrap();
    values.into_iter().take(4).map(eigenvalue_to_hz).collect()
}

const MODES: [(usize, usize); 4] = [(1, 1), (1, 2), (2, 1), (2, 2)];

/// Kirchhoff frequency of mode (m, n).
fn kirchhoff_hz(m: usize, n: usize, thickness_m: f64) -> f64 {
    let mat = Material::STEEL;
    let d =
        mat.youngs_modulus_pa * thickness_m.powi(3) / (12.0 * (1.0 - mat.poisson_ratio.powi(2)));
    let k2 = ((m * m + n * n) as f64) * (std::f64::consts::PI / SIDE_M).powi(2);
    k2 * (d / (mat.density_kg_m3 * thickness_m)).sqrt() / (2.0 * std::f64::consts::PI)
}

fn mindlin_hz(m: usize, n: usize, thickness_m: f64) -> f64 {
    ss_mindlin_plate_frequency_hz(
        SIDE_M,
        SIDE_M,
        thickness_m,
        &Material::STEEL,
        SHEAR_CORRECTION,
        m,
        n,
    )
}

/// The Mindlin reference tends to Kirchhoff as t/a → 0 (within 1e-4 at
/// t/a = 1e-3, where the correction is about 1.5e-5),
/// and at t/a = 1/40 sits below it by the shear + rotary-inertia correction,
/// about (kt)²(1 + 2/(κ(1−ν)))/24 (0.2 % for (1,1), 0.9 % for (2,2)).
#[test]
fn mindlin_reference_tends_to_kirchhoff() {
    for (m, n) in MODES {
        let thin = 1e-3 * SIDE_M;
        assert!((mindlin_hz(m, n, thin) / kirchhoff_hz(m, n, thin) - 1.0).abs() < 1e-4);
        let r = mindlin_hz(m, n, THICKNESS_M) / kirchhoff_hz(m, n, THICKNESS_M) - 1.0;
        println!("({m},{n}): Mindlin/Kirchhoff - 1 = {:.3} %", r * 100.0);
        assert!(r < 0.0 && r > -0.015, "({m},{n}): {r}");
    }
}

/// 16 x 16 mesh against Mindlin for the four lowest modes: lumped mass
/// within 1 %, consistent mass (an upper bound, 6.5 % at 8 x 8) within 2 %;
/// for both the worst error at least halves from the 8 x 8 mesh (a
/// second-order element: about 4x per halving).
#[test]
fn simply_supported_square_plate_matches_mindlin_theory() {
    let exact: Vec<f64> = MODES
        .iter()
        .map(|&(m, n)| mindlin_hz(m, n, THICKNESS_M))
        .collect();
    for mass in [MassMatrix::Lumped, MassMatrix::Consistent] {
        let err = |n| -> Vec<f64> {
            plate_frequencies_hz(n, mass)
                .iter()
                .zip(&exact)
                .map(|(f, e)| f / e - 1.0)
                .collect()
        };
        let (coarse, fine) = (err(8), err(16));
        println!("{mass:?}: 8x8 errors {coarse:?}, 16x16 errors {fine:?}");
        let worst = |e: &[f64]| e.iter().fold(0.0_f64, |w, x| w.max(x.abs()));
        let tol = if mass == MassMatrix::Lumped {
            0.01
        } else {
            0.02
        };
        assert!(worst(&fine) < tol, "{mass:?}: {fine:?}");
        assert!(
            worst(&fine) < 0.5 * worst(&coarse),
            "{mass:?}: {coarse:?} -> {fine:?}"
        );
    }
}
