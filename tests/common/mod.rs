//! Shared builders for the physics tests.
#![allow(dead_code)]

use rubgen::model::Material;
use std::f64::consts::PI;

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
        pedestals: vec![],
        frame: None,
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

/// 1X complex amplitude of a signal sampled at `t` over whole revolutions:
/// X = (2/N) Σ x e^{−iΩt} (exact for a pure 1X signal sampled uniformly over
/// an integer number of periods).
pub fn one_x(t: &[f64], x: &[f64], speed_hz: f64) -> (f64, f64) {
    let w = 2.0 * PI * speed_hz;
    let (mut re, mut im) = (0.0, 0.0);
    for (ti, xi) in t.iter().zip(x) {
        re += xi * (w * ti).cos();
        im -= xi * (w * ti).sin();
    }
    let n = t.len() as f64;
    ((2.0 / n) * re.hypot(im), im.atan2(re))
}
