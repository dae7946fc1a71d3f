//! Property tests of the shaft element for random valid geometry:
//! M symmetric positive definite, K symmetric positive semi-definite with
//! exactly four rigid-body modes (two translations, two rotations), G
//! skew-symmetric. These are structural facts of any consistent
//! beam element (Friswell et al. 2010, section 5.4), not tuned numbers.

use nalgebra::SymmetricEigen;
use proptest::prelude::*;
use rubgen::model::Material;
use rubgen::model::rotor::ShaftElement;

fn element() -> impl Strategy<Value = ShaftElement> {
    (0.01f64..2.0, 0.005f64..0.5, 0.0f64..0.9, 0.0f64..0.49).prop_map(
        |(length_m, d, hollow, nu)| ShaftElement {
            length_m,
            outer_diameter_m: d,
            inner_diameter_m: hollow * d,
            material: Material {
                poisson_ratio: nu,
                ..Material::STEEL
            },
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn matrices_have_the_right_structure(e in element()) {
        let m = e.matrices();
        let scale_m = m.mass.norm();
        let scale_k = m.stiffness.norm();
        prop_assert!((m.mass - m.mass.transpose()).norm() <= 1e-12 * scale_m);
        prop_assert!((m.stiffness - m.stiffness.transpose()).norm() <= 1e-12 * scale_k);
        prop_assert!((m.gyroscopic + m.gyroscopic.transpose()).norm() <= 1e-12 * m.gyroscopic.norm());

        let mass_eig = SymmetricEigen::new(m.mass).eigenvalues;
        prop_assert!(mass_eig.min() > 0.0, "mass not positive definite: {:?}", mass_eig);

        // Stiffness: 4 zero eigenvalues (to round-off relative to the largest)
        // and 4 strictly positive ones.
        let mut k_eig: Vec<f64> = SymmetricEigen::new(m.stiffness).eigenvalues.iter().copied().collect();
        k_eig.sort_by(f64::total_cmp);
        let top = k_eig[7];
        prop_assert!(k_eig[..4].iter().all(|v| v.abs() <= 1e-9 * top), "{:?}", k_eig);
        prop_assert!(k_eig[4] > 1e-9 * top, "{:?}", k_eig);
    }

    /// The total translational mass of the consistent matrix is the element
    /// mass ρAL: a unit rigid translation u gives uᵀ M u = ρAL.
    #[test]
    fn mass_matrix_carries_the_element_mass(e in element()) {
        let m = e.matrices().mass;
        let u = nalgebra::SVector::<f64, 8>::from_row_slice(&[1., 0., 0., 0., 1., 0., 0., 0.]);
        let total = (u.transpose() * m * u)[(0, 0)];
        prop_assert!((total - e.mass_kg()).abs() <= 1e-10 * e.mass_kg());
    }
}
