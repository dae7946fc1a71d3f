//! Pedestals and a frame under the bearings (docs/validation.md, V13):
//! the assembled rotor on its foundation against closed forms and against
//! an independent lumped model.
//!
//! The reference machine is the Jeffcott rotor of the V6/V7 tests (disk M
//! on a massless pinned–pinned shaft of mid-span stiffness K, no disk
//! inertia, so no gyroscopic coupling) with a bearing k_b at the disk that
//! links it to a support mass. On its own ground-mounted pedestal (m_p,
//! k_p), the x motion is the textbook two-degree-of-freedom system
//! (Den Hartog, *Mechanical Vibrations*, 1956, section 3.2):
//!
//! ```text
//!   | K + k_b − Mω²     −k_b           | |X|   |UΩ²|
//!   | −k_b              k_b + k_p − m_pω² | |P| = | 0 |
//! ```
//!
//! whose natural frequencies solve
//! M m_p ω⁴ − [M(k_b + k_p) + m_p(K + k_b)] ω² + (K + k_b)(k_b + k_p) − k_b² = 0.

use crate::common::jeffcott::{K, M, jeffcott};
use crate::common::rel;
use nalgebra::{DMatrix, SymmetricEigen};
use rubgen::model::rotor::{Bearing, Rotor, RotorError, SupportMass};
use rubgen::solve::harmonic::unbalance_response_dofs;
use rubgen::solve::{Unbalance, modes};
use std::f64::consts::TAU;

/// Bearing between the disk and its support mass, N/m.
const K_B: f64 = 4e6;
/// Support mass, kg (of the order of the disk's, as a real pedestal).
const M_P: f64 = 25.0;
/// Support stiffness to its mount, N/m.
const K_P: f64 = 2.5e7;

/// The Jeffcott rotor with an undamped bearing k_b at the disk on one
/// support mass: its own pedestal on the ground (`on_frame` false), or the
/// frame (`on_frame` true, the bearing without a pedestal).
fn on_support(on_frame: bool) -> Rotor {
    let mut r = jeffcott();
    let disk_node = r.disks[0].node;
    r.bearings = vec![Bearing::isotropic(disk_node, K_B, 0.0)];
    let support = SupportMass::isotropic(M_P, K_P, 0.0);
    if on_frame {
        r.frame = Some(support);
    } else {
        r.pedestals = vec![support];
        r.bearings[0].pedestal = Some(0);
    }
    r
}

/// The two natural frequencies of the closed form, Hz, ascending.
fn two_dof_freqs_hz() -> [f64; 2] {
    let a = M * M_P;
    let b = M * (K_B + K_P) + M_P * (K + K_B);
    let c = (K + K_B) * (K_B + K_P) - K_B * K_B;
    let disc = (b * b - 4.0 * a * c).sqrt();
    [(b - disc) / (2.0 * a), (b + disc) / (2.0 * a)].map(|w2| w2.sqrt() / TAU)
}

/// Both mountings (a pedestal on the ground, the frame) give the closed
/// form's two frequencies, each twice (x and y planes), within 1e-6: the
/// assembly is exact for a lumped system, so only the eigen-solver's
/// rounding separates them.
#[test]
fn rotor_on_a_flexible_support_has_the_two_dof_frequencies() {
    let exact = two_dof_freqs_hz();
    for on_frame in [false, true] {
        let f: Vec<f64> = modes(&on_support(on_frame), 0.0)
            .unwrap()
            .iter()
            .map(|m| m.freq_hz)
            .collect();
        eprintln!("on_frame {on_frame}: {f:?} vs {exact:?}");
        assert_eq!(f.len(), 4, "two modes per plane: {f:?}");
        for (pair, e) in f.chunks(2).zip(exact) {
            for v in pair {
                assert!(rel(*v, e) < 1e-6, "{v} Hz vs {e} Hz");
            }
        }
    }
}

/// The harmonic unbalance response of disk and support equals the 2×2
/// solve above (undamped, away from resonance) within 1e-9.
#[test]
fn unbalance_response_on_a_support_matches_the_two_dof_solution() {
    let rotor = on_support(false);
    let speed_hz = 25.0;
    let w = TAU * speed_hz;
    let u = Unbalance {
        node: rotor.disks[0].node,
        magnitude_kgm: 1e-3,
        phase_rad: 0.0,
    };
    let q = unbalance_response_dofs(&rotor, &rotor.matrices(), &u, speed_hz).unwrap();
    let (a11, a12, a22) = (K + K_B - M * w * w, -K_B, K_B + K_P - M_P * w * w);
    let det = a11 * a22 - a12 * a12;
    let f = u.magnitude_kgm * w * w;
    let (x, p) = (a22 * f / det, -a12 * f / det);
    let disk_x = q[4 * u.node].re;
    let pedestal_x = q[rotor.pedestal_x_dof(0)].re;
    eprintln!("disk {disk_x:e} vs {x:e}, pedestal {pedestal_x:e} vs {p:e}");
    assert!(rel(disk_x, x) < 1e-9);
    assert!(rel(pedestal_x, p) < 1e-9);
}

/// Pedestals on a frame against an independent model of point masses on
/// springs, assembled here by hand (the way ROSS models supports: point
/// masses that the bearings link to, each linked to its mount). The rotor
/// is the Jeffcott disk on a free shaft made rigid (E × 1e6), in bearings
/// at both ends, each bearing in its own pedestal, both pedestals on one
/// frame. Its translational family is then exactly the chain disk —
/// 2 k_b — pedestal pair — 2 k_p — frame — k_f — ground (the pedestals move
/// together; the pitching family does not load the frame). The shaft's
/// residual flexibility, 1e-6 of the bearings', bounds the difference.
#[test]
fn pedestals_on_a_frame_match_an_independent_lumped_model() {
    let mut r = jeffcott();
    r.supports.clear();
    r.material.youngs_modulus_pa *= 1e6;
    let (k_b, m_ped, k_ped, m_frame, k_frame) = (5e6, 30.0, 4e7, 120.0, 6e7);
    r.bearings = vec![
        Bearing {
            pedestal: Some(0),
            ..Bearing::isotropic(0, k_b, 0.0)
        },
        Bearing {
            pedestal: Some(1),
            ..Bearing::isotropic(2, k_b, 0.0)
        },
    ];
    r.pedestals = vec![SupportMass::isotropic(m_ped, k_ped, 0.0); 2];
    r.frame = Some(SupportMass::isotropic(m_frame, k_frame, 0.0));
    // A pitching inertia for the rigid rotor's rotation (its own family).
    r.disks[0].diametral_inertia_kgm2 = 1.0;
    // The chain: (disk, pedestal pair, frame).
    let mass = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![M, 2.0 * m_ped, m_frame]));
    let (kb, kp) = (2.0 * k_b, 2.0 * k_ped);
    let stiffness = DMatrix::from_row_slice(
        3,
        3,
        &[kb, -kb, 0.0, -kb, kb + kp, -kp, 0.0, -kp, kp + k_frame],
    );
    let m_inv_sqrt = mass.map(|v| if v > 0.0 { 1.0 / v.sqrt() } else { 0.0 });
    let a = &m_inv_sqrt * &stiffness * &m_inv_sqrt;
    let mut lumped: Vec<f64> = SymmetricEigen::new(a)
        .eigenvalues
        .iter()
        .map(|l| l.sqrt() / TAU)
        .collect();
    lumped.sort_by(f64::total_cmp);
    let fe: Vec<f64> = modes(&r, 0.0).unwrap().iter().map(|m| m.freq_hz).collect();
    eprintln!("FE {fe:?}\nlumped {lumped:?}");
    // Each lumped frequency is an FE pair (x and y).
    for f in lumped {
        let near = fe.iter().filter(|v| rel(**v, f) < 1e-5).count();
        assert!(near >= 2, "{f} Hz: not an x/y pair of the FE model {fe:?}");
    }
}

/// A bearing pointing at a pedestal that does not exist is refused with
/// the key and the allowed range; so is a massless support.
#[test]
fn foundation_descriptions_are_validated() {
    let mut r = Rotor::default_machine();
    r.bearings[1].pedestal = Some(0);
    let err = r.validate("rotor.toml").unwrap_err();
    assert!(
        matches!(&err, RotorError::InvalidParameter { key, .. } if key == "bearings[1].pedestal"),
        "{err}"
    );
    r.pedestals = vec![SupportMass::isotropic(0.0, 1e8, 0.0)];
    let err = r.validate("rotor.toml").unwrap_err();
    assert!(err.to_string().contains("pedestals[0].mass_kg"), "{err}");
    let text = "[[elements]]\nlength_m = 0.5\nouter_diameter_m = 0.05\n\
                [[bearings]]\nnode = 0\nkxx_n_per_m = 1e7\nkyy_n_per_m = 1e7\n\
                cxx_ns_per_m = 0.0\ncyy_ns_per_m = 0.0\npedestal = 0\n\
                [[pedestals]]\nmass_kg = 20.0\nkxx_n_per_m = 1e8\nkyy_n_per_m = 1e8\n\
                cxx_ns_per_m = 0.0\ncyy_ns_per_m = 0.0\n\
                [frame]\nmass_kg = 100.0\nkxx_n_per_m = 1e8\nkyy_n_per_m = 1e8\n\
                cxx_ns_per_m = 0.0\ncyy_ns_per_m = 0.0\n";
    let parsed = Rotor::from_toml_str(text, "t.toml").unwrap();
    assert_eq!(parsed.dof_count(), 4 * 2 + 2 + 2);
    assert_eq!(parsed.frame_x_dof(), Some(10));
}
