//! Shared builders for the physics tests.
#![allow(dead_code)]

use rubgen::model::Material;

pub mod jeffcott;
use rubgen::model::rotor::{Dof, ElementSpec, Rotor, Support};

/// A uniform solid shaft of `elements` equal elements with rigid supports.
pub fn uniform_beam(
    length_m: f64,
    diameter_m: f64,
    elements: usize,
    supports: Vec<Support>,
) -> Rotor {
    Rotor {
        material: Material::STEEL,
        elements: vec![
            ElementSpec {
                length_m: length_m / elements as f64,
                outer_diameter_m: diameter_m,
                inner_diameter_m: 0.0,
            };
            elements
        ],
        disks: vec![],
        bearings: vec![],
        supports,
        structural_damping: Default::default(),
    }
}

/// Pinned (x, y held) support at `node`.
pub fn pinned(node: usize) -> Support {
    Support {
        node,
        fixed: vec![Dof::X, Dof::Y],
    }
}

/// Clamped (all four DOFs held) support at `node`.
pub fn clamped(node: usize) -> Support {
    Support {
        node,
        fixed: vec![Dof::X, Dof::Y, Dof::ThetaX, Dof::ThetaY],
    }
}

/// Distinct natural frequencies at standstill: every bending frequency of an
/// axisymmetric shaft appears twice (x and y planes); keep one of each pair.
pub fn standstill_pairs_hz(rotor: &Rotor, count: usize) -> Vec<f64> {
    let modes = rubgen::solve::modes(rotor, 0.0).expect("modes");
    let f: Vec<f64> = modes.iter().map(|m| m.freq_hz).collect();
    assert!(f.len() >= 2 * count, "only {} modes", f.len());
    for pair in f.chunks(2).take(count) {
        assert!(
            (pair[0] - pair[1]).abs() <= 1e-9 * pair[0],
            "pair not degenerate: {pair:?}"
        );
    }
    f.chunks(2).take(count).map(|p| p[0]).collect()
}

/// Relative error |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}
