//! V2: the shaft element against closed-form beam frequencies.
//!
//! References:
//! * Euler–Bernoulli pinned–pinned: ω_n = (nπ/L)² √(EI/ρA);
//!   cantilever: ω_n = (β_n L)² √(EI/(ρA L⁴)) with β_n L = 1.875104, 4.694091,
//!   7.854757 (Blevins, *Formulas for Natural Frequency and Mode Shape*, 1979,
//!   Table 8-1; Rao, *Vibration of Continuous Systems*, 2007, section 11.5).
//! * Timoshenko pinned–pinned (Timoshenko 1921; Han, Benaroya & Wei,
//!   J. Sound Vib. 225 (1999) 935–988, eq. 62): for k = nπ/L the frequencies
//!   solve (ρ²I/(κG)) ω⁴ − (ρA + ρI k² + ρIk² E/(κG)) ω² + EI k⁴ = 0; the
//!   lower root is the bending mode.

use crate::common;
use common::*;
use rubgen::model::Material;
use std::f64::consts::PI;

const D: f64 = 0.02;

fn section(d: f64) -> (f64, f64) {
    (PI * d * d / 4.0, PI * d.powi(4) / 64.0)
}

fn eb_pinned_hz(l: f64, d: f64, n: usize) -> f64 {
    let (a, i) = section(d);
    let m = Material::STEEL;
    let k = n as f64 * PI / l;
    k * k * (m.youngs_modulus_pa * i / (m.density_kg_m3 * a)).sqrt() / (2.0 * PI)
}

fn eb_cantilever_hz(l: f64, d: f64, n: usize) -> f64 {
    let beta_l = [1.875_104_068_7, 4.694_091_132_9, 7.854_757_438_2][n - 1];
    let (a, i) = section(d);
    let m = Material::STEEL;
    beta_l * beta_l * (m.youngs_modulus_pa * i / (m.density_kg_m3 * a * l.powi(4))).sqrt()
        / (2.0 * PI)
}

fn timoshenko_pinned_hz(l: f64, d: f64, n: usize) -> f64 {
    let (a, i) = section(d);
    let m = Material::STEEL;
    let (e, rho, nu) = (m.youngs_modulus_pa, m.density_kg_m3, m.poisson_ratio);
    let kappa_g = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu) * m.shear_modulus_pa();
    let k = n as f64 * PI / l;
    let qa = rho * rho * i / kappa_g;
    let qb = -(rho * a + rho * i * k * k + rho * i * k * k * e / kappa_g);
    let qc = e * i * k.powi(4);
    let w2 = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
    w2.sqrt() / (2.0 * PI)
}

/// Slender (L/d = 100) pinned–pinned shaft. At L/d = 100 shear and rotary
/// inertia lower mode n by ≈ (nπ r_g/L)²(1 + E/κG) with r_g = d/4, i.e.
/// 0.02 % for n = 1 and 0.2 % for n = 3 — inside the 0.5 % tolerance of
/// V2 (docs/validation.md), so Euler–Bernoulli is the reference at this slenderness.
/// Convergence is checked against the exact Timoshenko value (the theory the
/// element implements): the error must fall with every refinement.
#[test]
fn pinned_pinned_slender_converges_to_euler_bernoulli() {
    let l = 100.0 * D;
    let mut previous_error = f64::INFINITY;
    for elements in [4, 8, 16, 32] {
        let rotor = uniform_beam(l, D, elements, vec![pinned(0), pinned(elements)]);
        let f = standstill_pairs_hz(&rotor, 3);
        let vs_timoshenko: f64 = (1..=3)
            .map(|n| rel(f[n - 1], timoshenko_pinned_hz(l, D, n)))
            .fold(0.0, f64::max);
        assert!(
            vs_timoshenko < previous_error,
            "{elements} elements: {vs_timoshenko:e} !< {previous_error:e}"
        );
        previous_error = vs_timoshenko;
        if elements == 32 {
            let vs_eb: f64 = (1..=3)
                .map(|n| rel(f[n - 1], eb_pinned_hz(l, D, n)))
                .fold(0.0, f64::max);
            assert!(vs_eb < 5e-3, "fine mesh vs Euler-Bernoulli: {vs_eb:e}");
            assert!(
                vs_timoshenko < 1e-4,
                "fine mesh vs Timoshenko: {vs_timoshenko:e}"
            );
        }
    }
}

/// Slender cantilever (clamped at z = 0): first three modes against EB at the
/// fine mesh (0.5 %, same shear argument as above), and Cauchy convergence:
/// the change between successive meshes shrinks with every refinement.
#[test]
fn cantilever_slender_converges_to_euler_bernoulli() {
    let l = 100.0 * D;
    let meshes = [4, 8, 16, 32];
    let freqs: Vec<Vec<f64>> = meshes
        .iter()
        .map(|&e| standstill_pairs_hz(&uniform_beam(l, D, e, vec![clamped(0)]), 3))
        .collect();
    let fine = &freqs[3];
    for n in 1..=3 {
        let err = rel(fine[n - 1], eb_cantilever_hz(l, D, n));
        assert!(
            err < 5e-3,
            "mode {n}: {} vs EB {} ({err:e})",
            fine[n - 1],
            eb_cantilever_hz(l, D, n)
        );
    }
    let steps: Vec<f64> = freqs.windows(2).map(|w| rel(w[0][2], w[1][2])).collect();
    assert!(
        steps.windows(2).all(|s| s[1] < s[0]),
        "mode 3 not converging: {steps:?}"
    );
}

/// Short, thick (L/d = 5) pinned–pinned shaft: against the exact Timoshenko
/// frequencies to 0.5 %, while Euler–Bernoulli is off by more than 4 % —
/// the shear correction is both needed and right.
#[test]
fn short_beam_matches_timoshenko_and_not_euler_bernoulli() {
    let l = 5.0 * D;
    let rotor = uniform_beam(l, D, 32, vec![pinned(0), pinned(32)]);
    let f = standstill_pairs_hz(&rotor, 3);
    for n in 1..=3 {
        let exact = timoshenko_pinned_hz(l, D, n);
        let eb = eb_pinned_hz(l, D, n);
        assert!(
            rel(f[n - 1], exact) < 5e-3,
            "mode {n}: {} vs Timoshenko {exact}",
            f[n - 1]
        );
        assert!(
            rel(eb, exact) > 0.04,
            "mode {n}: EB {eb} too close to Timoshenko {exact}"
        );
    }
}
