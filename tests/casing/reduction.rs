//! V4 (docs/validation.md): the Craig–Bampton reduced casing against the
//! full casing model, default parameters.

use rubgen::model::casing::linalg::{eigenvalue_to_hz, sym_generalized_eigen};
use rubgen::model::casing::stiffness::full_ring_compliance;
use rubgen::model::casing::{
    BoundaryCondition, CasingError, CasingModel, CasingParams, ReducedCasing, reduced_casing,
};
use std::sync::Arc;

/// Full-model frequencies (cyclic solution, each pair counted twice).
fn full_frequencies_hz(p: &CasingParams) -> Vec<f64> {
    let mut f: Vec<f64> = CasingModel::new(p)
        .unwrap()
        .modes(None)
        .unwrap()
        .iter()
        .flat_map(|m| std::iter::repeat_n(m.freq_hz, m.multiplicity))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

/// Every full-model mode below the cut-off is reproduced within 0.5 %
/// (V4, docs/validation.md), matched in ascending order (a missing or spurious mode
/// would shift the order and fail).
#[test]
fn reduced_frequencies_within_half_percent_below_cutoff() {
    check_frequencies(&CasingParams::default());
}

/// The same for a casing clamped at both ends.
#[test]
fn reduced_frequencies_within_half_percent_clamped_clamped() {
    check_frequencies(&CasingParams {
        bc: BoundaryCondition::ClampedClamped,
        ..Default::default()
    });
}

fn check_frequencies(p: &CasingParams) {
    let r = ReducedCasing::build(p).unwrap();
    let (values, _) = sym_generalized_eigen(r.stiffness.as_ref(), r.mass.as_ref()).unwrap();
    let full = full_frequencies_hz(p);
    let below: Vec<f64> = full.iter().copied().filter(|f| *f < p.cutoff_hz).collect();
    assert!(
        below.len() >= 10,
        "expected the band to hold many modes, got {}",
        below.len()
    );
    for (i, f_full) in below.iter().enumerate() {
        let f_red = eigenvalue_to_hz(values[i]);
        let err = f_red / f_full - 1.0;
        assert!(
            err.abs() < 0.005,
            "mode {i}: reduced {f_red:.2} Hz vs full {f_full:.2} Hz ({:.3} %)",
            err * 100.0
        );
        // Craig–Bampton is a Rayleigh–Ritz reduction: never below the full model.
        assert!(err > -1e-9, "mode {i} below the full model: {err:e}");
    }
}

/// The static compliance at the ring equals the full model's to 1e-8
/// (relative, Frobenius): the constraint modes make the ring block the exact
/// Schur complement; the two routes share no factorisation (K_ii versus the
/// whole K), so agreement is to round-off.
#[test]
fn ring_static_compliance_is_exact() {
    let p = CasingParams::default();
    let r = ReducedCasing::build(&p).unwrap();
    let g_red = r.ring_compliance().unwrap();
    let g_full = full_ring_compliance(&p).unwrap();
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..g_full.nrows() {
        for j in 0..g_full.ncols() {
            num += (g_red[(i, j)] - g_full[(i, j)]).powi(2);
            den += g_full[(i, j)].powi(2);
        }
    }
    let rel = (num / den).sqrt();
    assert!(rel < 1e-8, "relative compliance difference {rel:e}");
}

/// Layout promised to the solver: 2 DOFs per ring node, nodes at 2πi/N from
/// +x counter-clockwise, x then y; symmetric matrices; Rayleigh damping; a
/// radial point load moves its node outward (positive compliance along e_r).
#[test]
fn reduced_layout_and_symmetry() {
    let r = ReducedCasing::build(&CasingParams::default()).unwrap();
    assert_eq!(r.n_ring_dofs, 128);
    assert_eq!(r.mass.nrows(), r.n_ring_dofs + r.n_modal);
    for (i, a) in r.ring_angles_rad.iter().enumerate() {
        assert!((a - 2.0 * std::f64::consts::PI * i as f64 / 64.0).abs() < 1e-15);
    }
    let n = r.n_dofs();
    for i in 0..n {
        for j in 0..n {
            for m in [&r.mass, &r.stiffness, &r.damping] {
                assert!(
                    (m[(i, j)] - m[(j, i)]).abs() <= 1e-12 * m[(i, i)].abs().max(m[(j, j)].abs())
                );
            }
            let c =
                r.rayleigh_alpha_per_s * r.mass[(i, j)] + r.rayleigh_beta_s * r.stiffness[(i, j)];
            assert!((r.damping[(i, j)] - c).abs() <= 1e-9 * c.abs().max(1e-30));
        }
    }
    let g = r.ring_compliance().unwrap();
    // Node 16 sits at 90°: its radial direction is +y (DOF 33).
    assert!(g[(33, 33)] > 0.0);
    assert!(
        (g[(0, 0)] - g[(33, 33)]).abs() < 1e-9 * g[(0, 0)],
        "cyclic symmetry of the radial compliance"
    );
}

/// Equal parameters share one cached build; different ones do not.
#[test]
fn reduced_casing_is_cached_by_parameters() {
    let p = CasingParams {
        axial_elements: 4,
        circumferential_elements: 16,
        ..Default::default()
    };
    let a = reduced_casing(&p).unwrap();
    let b = reduced_casing(&p.clone()).unwrap();
    assert!(Arc::ptr_eq(&a, &b));
    let q = CasingParams {
        thickness_m: 0.006,
        ..p
    };
    let c = reduced_casing(&q).unwrap();
    assert!(!Arc::ptr_eq(&a, &c));
}

/// Casings with rigid-body modes have no static compliance: refused.
#[test]
fn unconstrained_casings_are_not_reduced() {
    for bc in [BoundaryCondition::Free, BoundaryCondition::SimplySupported] {
        let p = CasingParams {
            bc,
            ..Default::default()
        };
        assert_eq!(
            ReducedCasing::build(&p).unwrap_err(),
            CasingError::UnconstrainedReduction { bc }
        );
    }
}
