//! The cyclic-symmetry eigen-solution equals a direct eigen-solution of the
//! assembled (sparse, then densified) full casing: an algebraic identity
//! (Thomas 1979), so the tolerance is round-off (1e-9 relative).
//! Also shows the free casing's six rigid-body modes in the direct solution.

use rubgen::model::casing::assembly::{Numbering, assemble};
use rubgen::model::casing::linalg::{eigenvalue_to_hz, sym_generalized_eigen};
use rubgen::model::casing::{BoundaryCondition, CasingModel, CasingParams};

fn compare(bc: BoundaryCondition) {
    let p = CasingParams {
        bc,
        axial_elements: 4,
        circumferential_elements: 16,
        ..Default::default()
    };
    let model = CasingModel::new(&p).unwrap();
    let numbering = Numbering::natural(&model.mesh, &model.constrained);
    let (k, m) = assemble(&model.mesh, &model.sector, &numbering);
    let (direct, _) = sym_generalized_eigen(k.to_dense().as_ref(), m.to_dense().as_ref()).unwrap();
    let mut cyclic: Vec<f64> = model
        .modes(None)
        .unwrap()
        .iter()
        .flat_map(|md| std::iter::repeat_n(md.freq_hz, md.multiplicity))
        .collect();
    cyclic.sort_by(f64::total_cmp);
    assert_eq!(cyclic.len(), direct.len());
    for (i, (c, d)) in cyclic.iter().zip(&direct).enumerate().take(60) {
        let d = eigenvalue_to_hz(*d);
        // Relative round-off, plus 1 mHz absolute for the rigid-body modes,
        // which both solutions only resolve to round-off (~1e-4 Hz).
        assert!(
            (c - d).abs() < 1e-9 * d.abs() + 1e-3,
            "{bc}: mode {i}: cyclic {c} vs direct {d}"
        );
    }
}

#[test]
fn cyclic_equals_direct_clamped_free() {
    compare(BoundaryCondition::ClampedFree);
}

#[test]
fn cyclic_equals_direct_free() {
    compare(BoundaryCondition::Free);
}
