//! V1 and gyroscopic behaviour of the default rotor (docs/design.md, section 2).
//!
//! Reference: Liu, Lu & Feng, Aerospace 2026, 13, 298, section 3.1 — the
//! unconstrained rotor's first two critical speeds are 48.1 Hz (disk
//! pitching) and 151.9 Hz (overall bending). These tests ask for 0.5 %
//! (V1's design target in docs/validation.md is 1 %); the paper quotes
//! three significant figures, so 0.5 % is well above its rounding (0.1 %).

use rubgen::model::rotor::Rotor;
use rubgen::solve::{Whirl, campbell, critical_speeds};

const PAPER_CRITICAL_SPEEDS_HZ: [f64; 2] = [48.1, 151.9];

fn assert_within(ours: f64, paper: f64, tol: f64) {
    let err = (ours - paper).abs() / paper;
    assert!(
        err < tol,
        "{ours:.3} Hz vs paper {paper} Hz: {:.3} %",
        100.0 * err
    );
}

#[test]
fn forward_critical_speeds_match_the_paper() {
    let c = critical_speeds(&Rotor::paper_default(), 200.0, 81).unwrap();
    assert!(c.forward.len() >= 2, "{c:?}");
    for (ours, paper) in c.forward.iter().zip(PAPER_CRITICAL_SPEEDS_HZ) {
        assert_within(*ours, paper, 5e-3);
    }
}

/// The paper used four shaft elements, as the default does. The result must
/// not hinge on that: with every element split in eight the critical speeds
/// still match the paper within 0.5 %.
#[test]
fn critical_speeds_are_mesh_converged() {
    let c = critical_speeds(&Rotor::paper_default().refined(8), 200.0, 21).unwrap();
    for (ours, paper) in c.forward.iter().zip(PAPER_CRITICAL_SPEEDS_HZ) {
        assert_within(*ours, paper, 5e-3);
    }
}

/// Gyroscopic splitting (Friswell et al. 2010, section 3.6): with spin the
/// forward branch of each pair stiffens (rises) and the backward branch
/// softens (falls). Checked on every step of a 0–200 Hz grid for the two
/// lowest pairs.
#[test]
fn forward_branches_rise_and_backward_branches_fall() {
    let speeds: Vec<f64> = (0..=40).map(|i| 5.0 * i as f64).collect();
    let diagram = campbell(&Rotor::paper_default(), &speeds, 2).unwrap();
    for b in &diagram.branches {
        let steps: Vec<f64> = b.freq_hz.windows(2).map(|w| w[1] - w[0]).collect();
        match b.whirl {
            Whirl::Forward => assert!(
                steps.iter().all(|&d| d > 0.0),
                "forward {} not rising: {:?}",
                b.index,
                b.freq_hz
            ),
            Whirl::Backward => assert!(
                steps.iter().all(|&d| d < 0.0),
                "backward {} not falling: {:?}",
                b.index,
                b.freq_hz
            ),
            Whirl::Planar => panic!("planar branch in an isotropic rotor"),
        }
    }
    let count = |w| diagram.branches.iter().filter(|b| b.whirl == w).count();
    assert_eq!((count(Whirl::Forward), count(Whirl::Backward)), (2, 2));
}

/// At standstill an isotropic rotor's modes come in equal pairs; at speed
/// the first pair splits and the first mode has the ≈1 % damping ratio that
/// the paper's bearings give (docs/design.md, section 2: 1.14 % at the
/// critical speed; 0.5–2 % accepted).
#[test]
fn first_mode_damping_is_about_one_percent() {
    let modes = rubgen::solve::modes(&Rotor::paper_default(), 48.1).unwrap();
    let first_forward = modes.iter().find(|m| m.whirl == Whirl::Forward).unwrap();
    assert!(
        (0.005..0.02).contains(&first_forward.damping_ratio),
        "{}",
        first_forward.damping_ratio
    );
}
