//! V9 (DESIGN.md section 3), the rows the current model reproduces.
//!
//! Paper (Liu, Lu & Feng 2026, section 3.2.1, Figure 9): at 47 Hz, concentric,
//! a weak continuous (full annular) rub; the rotor response is 1X-dominated
//! and nearly sinusoidal, while the casing (stator node) spectrum shows 2X,
//! 3X and 4X components that exceed its 1X component.
//!
//! The other rows of V9 (70, 80, 100 Hz), V10 (eccentric) and V11 (rigid ring
//! at 70 Hz) are not reproduced by the provisional defaults; what the model
//! gives there is recorded in docs/calibration.md and the solver issue's
//! closing note, not asserted here.

use rubgen::contact::{ClearanceGeometry, Friction};
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::pipeline::{RunSummary, SpectralPeak};
use rubgen::solve::rub::{
    FlexibleCasing, Integration, Regime, RubScenario, Stator, WhirlDirection, defaults, simulate,
};

fn amplitude_near(peaks: &[SpectralPeak], freq_hz: f64) -> f64 {
    peaks
        .iter()
        .filter(|p| (p.freq_hz - freq_hz).abs() < 0.5)
        .map(|p| p.amp_m)
        .fold(0.0, f64::max)
}

#[test]
fn v9_47_hz_weak_full_annular_rub_with_casing_harmonics() {
    let speed_hz = 47.0;
    let params = CasingParams::default();
    let scenario = RubScenario {
        rotor: Rotor::paper_default(),
        disk_node: 0,
        speed_hz,
        unbalance_kgm: defaults::UNBALANCE_KGM,
        unbalance_phase_rad: 0.0,
        stator: Stator::FlexibleCasing(FlexibleCasing {
            solver_cutoff_hz: params.cutoff_hz,
            probe_node: 16,
            params,
            contact_stiffness_n_per_m: defaults::CONTACT_STIFFNESS_N_PER_M,
            friction: Friction::coulomb(defaults::FRICTION_COEFFICIENT),
            geometry: ClearanceGeometry::concentric(),
        }),
        integration: Integration {
            max_duration_s: 4.0,
            ..Integration::default()
        },
        breach_penetration_m: 0.010,
    };
    let run = simulate(&scenario).unwrap();
    let s = RunSummary::of(&run, scenario.integration.dt_s);
    let t = &s.truth;
    // Continuous contact, unbalance still dominant (paper: "much smaller";
    // ours is below 1, which is all the regime definition needs).
    assert_eq!(t.regime, Regime::FullAnnularRub, "{t:?}");
    assert_eq!(t.whirl_direction, WhirlDirection::Forward);
    // Rotor: 1X dominant, and every other component below 5 % of it
    // ("nearly sinusoidal").
    let rotor_1x = amplitude_near(&s.rotor_peaks, speed_hz);
    assert!(
        (s.rotor_peaks[0].freq_hz - speed_hz).abs() < 0.5,
        "{:?}",
        s.rotor_peaks
    );
    assert!(
        s.rotor_peaks[1..].iter().all(|p| p.amp_m < 0.05 * rotor_1x),
        "{:?}",
        s.rotor_peaks
    );
    // Casing: 2X, 3X and 4X all present and each above the casing's 1X. The
    // peaks are the 8 largest significant ones; a 1X missing from them is
    // smaller than all 8 (or insignificant), so reading it as 0 keeps the
    // comparison right.
    let casing_1x = amplitude_near(&s.casing_peaks, speed_hz);
    for k in 2..=4 {
        let a = amplitude_near(&s.casing_peaks, k as f64 * speed_hz);
        assert!(
            a > casing_1x,
            "casing {k}X = {a:e} m not above 1X = {casing_1x:e} m: {:?}",
            s.casing_peaks
        );
    }
}
