//! Jeffcott rotor: a disk at mid-span of a massless, simply supported shaft.
//!
//! Closed forms (Jeffcott 1919; Friswell et al. 2010, section 3.3; Genta,
//! *Dynamics of Rotating Systems*, 2005, section 4.2):
//! * shaft stiffness at mid-span k = 48EI/L³ (pinned–pinned, central load);
//! * natural frequency ω_n = √(k/m), damping ratio ζ = c/(2√(km));
//! * steady unbalance response |r| = UΩ² / √((k − mΩ²)² + (cΩ)²), lagging the
//!   unbalance by atan2(cΩ, k − mΩ²).
//!
//! Model: two shaft elements of zero density (massless, condensed exactly),
//! pinned at both ends, a point disk (no tilt inertia: at mid-span of a
//! symmetric shaft the first mode has no tilt anyway) and an external damper
//! c at the disk, entered as a zero-stiffness "bearing". The only
//! approximation left is round-off, so the tolerance is 1e-6 relative.

use crate::common;
use common::*;
use rubgen::model::rotor::{Bearing, Disk, Rotor};
use rubgen::solve::{Unbalance, modes, unbalance_response};
use std::f64::consts::PI;

const L: f64 = 0.6;
const D: f64 = 0.03;
const MASS_KG: f64 = 12.0;
const C_NS_PER_M: f64 = 150.0;

fn jeffcott() -> Rotor {
    let mut r = uniform_beam(L, D, 2, vec![pinned(0), pinned(2)]);
    r.material.density_kg_m3 = 0.0;
    r.disks.push(Disk {
        node: 1,
        mass_kg: MASS_KG,
        diametral_inertia_kgm2: 0.0,
        polar_inertia_kgm2: 0.0,
        radius_m: 0.1,
    });
    r.bearings.push(Bearing::isotropic(1, 0.0, C_NS_PER_M));
    r
}

/// k = 48EI/L³ of the massless shaft at mid-span. Euler–Bernoulli and
/// Timoshenko differ here by the shear deflection PL/(4κGA); include it so
/// the reference is the exact Timoshenko central stiffness.
fn shaft_stiffness() -> f64 {
    let m = rubgen::model::Material::STEEL;
    let (a, i) = (PI * D * D / 4.0, PI * D.powi(4) / 64.0);
    let kappa = 6.0 * (1.0 + m.poisson_ratio) / (7.0 + 6.0 * m.poisson_ratio);
    let bending = L.powi(3) / (48.0 * m.youngs_modulus_pa * i);
    let shear = L / (4.0 * kappa * m.shear_modulus_pa() * a);
    1.0 / (bending + shear)
}

#[test]
fn natural_frequency_and_damping_ratio() {
    let k = shaft_stiffness();
    let wn = (k / MASS_KG).sqrt();
    let zeta = C_NS_PER_M / (2.0 * (k * MASS_KG).sqrt());
    for spin_hz in [0.0, 30.0] {
        let m = modes(&jeffcott(), spin_hz).unwrap();
        // one forward and one backward (or two planar) modes: the disk's x, y
        assert_eq!(m.len(), 2, "{spin_hz} Hz: {m:?}");
        for mode in &m {
            assert!(
                rel(mode.undamped_freq_hz, wn / (2.0 * PI)) < 1e-6,
                "{}",
                mode.undamped_freq_hz
            );
            assert!(
                rel(mode.damping_ratio, zeta) < 1e-6,
                "{}",
                mode.damping_ratio
            );
        }
    }
    // No polar inertia: spin cannot split the pair.
    let m = modes(&jeffcott(), 30.0).unwrap();
    assert!(rel(m[0].freq_hz, m[1].freq_hz) < 1e-9);
}

#[test]
fn unbalance_response_at_and_away_from_resonance() {
    let k = shaft_stiffness();
    let wn = (k / MASS_KG).sqrt();
    let u = Unbalance {
        node: 1,
        magnitude_kgm: 1e-3,
        phase_rad: 0.3,
    };
    let speeds: Vec<f64> = [0.5, 1.0, 2.0]
        .iter()
        .map(|r| r * wn / (2.0 * PI))
        .collect();
    let response = unbalance_response(&jeffcott(), &u, 1, &speeds).unwrap();
    for r in &response {
        let w = 2.0 * PI * r.speed_hz;
        let amp = u.magnitude_kgm * w * w
            / ((k - MASS_KG * w * w).powi(2) + (C_NS_PER_M * w).powi(2)).sqrt();
        let lag = (C_NS_PER_M * w).atan2(k - MASS_KG * w * w);
        assert!(
            rel(r.forward_amp_m, amp) < 1e-6,
            "{} Hz: {} vs {amp}",
            r.speed_hz,
            r.forward_amp_m
        );
        assert!(
            r.backward_amp_m < 1e-9 * amp,
            "isotropic rotor must whirl forward"
        );
        let phase_err = (r.x_phase_rad - (u.phase_rad - lag)).rem_euclid(2.0 * PI);
        assert!(
            phase_err.min(2.0 * PI - phase_err) < 1e-6,
            "{} Hz: phase {}",
            r.speed_hz,
            r.x_phase_rad
        );
    }
}
