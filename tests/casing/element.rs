//! Properties of the facet element (MITC4 bending + QM6 membrane + Hughes–
//! Brezzi drilling) on random planar convex quadrilaterals in random
//! orientations: K and M symmetric, M positive definite, K positive
//! semidefinite with exactly six zero eigenvalues (the rigid-body modes of a
//! free element; fewer would mean the element resists rigid motion, more
//! would be spurious mechanisms).

use nalgebra::{Rotation3, Vector3};
use proptest::prelude::*;
use rubgen::model::Material;
use rubgen::model::casing::element::{MassMatrix, ShellSection, facet_matrices};

fn quad(
    corner_jitter: [(f64, f64); 4],
    size_m: f64,
    axis: (f64, f64, f64),
    angle: f64,
) -> [Vector3<f64>; 4] {
    let base = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    let rot = Rotation3::from_axis_angle(
        &nalgebra::Unit::new_normalize(Vector3::new(axis.0, axis.1, axis.2 + 1e-3)),
        angle,
    );
    let mut out = [Vector3::zeros(); 4];
    for i in 0..4 {
        let p = Vector3::new(
            size_m * (base[i].0 + corner_jitter[i].0),
            0.7 * size_m * (base[i].1 + corner_jitter[i].1),
            0.0,
        );
        out[i] = rot * p + Vector3::new(0.3, -0.1, 0.2);
    }
    out
}

fn jitter() -> impl Strategy<Value = [(f64, f64); 4]> {
    // ±0.3 of the half-size keeps the quadrilateral convex.
    prop::array::uniform4((-0.3..0.3f64, -0.3..0.3f64))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn element_matrices_are_symmetric_definite_with_six_rigid_modes(
        j in jitter(),
        size_m in 0.005..0.05f64,
        thickness_m in 0.001..0.02f64,
        axis in (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64),
        angle in 0.0..std::f64::consts::TAU,
        consistent in any::<bool>(),
        nu in 0.0..0.45f64,
    ) {
        let material = Material { poisson_ratio: nu, ..Material::STEEL };
        let mass = if consistent { MassMatrix::Consistent } else { MassMatrix::Lumped };
        let f = facet_matrices(&quad(j, size_m, axis, angle), &ShellSection { thickness_m, material, mass });
        let (k, m) = (f.stiffness, f.mass);
        let kmax = k.abs().max();
        prop_assert!((k - k.transpose()).abs().max() <= 1e-12 * kmax);
        prop_assert!((m - m.transpose()).abs().max() <= 1e-12 * m.abs().max());
        let mev = m.symmetric_eigenvalues();
        prop_assert!(mev.min() > 0.0, "M not positive definite: {}", mev.min());
        let mut kev: Vec<f64> = k.symmetric_eigenvalues().iter().copied().collect();
        kev.sort_by(f64::total_cmp);
        let lmax = kev[23];
        // Zero to round-off: below 1e-9 of the largest eigenvalue. The
        // smallest genuine one (bending of a 20:1 slender or thin element,
        // or the weak drilling coupling) stays above 1e-8 over this range.
        prop_assert!(kev[0] > -1e-9 * lmax, "negative eigenvalue {}", kev[0]);
        let zeros = kev.iter().filter(|&&l| l.abs() < 1e-9 * lmax).count();
        prop_assert_eq!(zeros, 6, "eigenvalues {:?}", &kev[..8]);
    }
}
