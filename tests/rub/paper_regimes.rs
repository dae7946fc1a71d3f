//! V9 and V11 (docs/validation.md): the rows of the paper's concentric
//! regime sequence (Liu, Lu & Feng 2026, section 3.2) and its rigid-ring
//! comparison (section 3.5), on the defaults: the default machine (the
//! paper's rotor with shaft damping β = 1.2e-3 s, ζ₁ = 5.4 %), the default
//! flexible casing (10 x 64 shell), k_c = 1e7 N/m, the paper's μ = 0.1,
//! 0.25 kg·m, the default start (`Start::Auto`). Each row is asserted on the
//! part it reproduces; the rows the physics cannot give are asserted on
//! what it gives instead, with the reason (docs/calibration.md, study 10).
//!
//! | speed | paper | here |
//! |---|---|---|
//! | 30 Hz (0.62 of the 48.1 Hz first critical) | no rub well below the critical speed | asserted: no contact, 1X only |
//! | 47 Hz | weak continuous rub, 1X-dominated rotor, casing 2X–4X above 1X (Fig. 9) | asserted: light rub, 1X-dominated, casing 2X–4X above 1X; the contact is intermittent (0.57), not continuous |
//! | 70 Hz | intermittent rub, asynchronous 78.7 Hz above 1X (Fig. 10) | asserted whole: intermittent, 81 Hz backward, twice 1X, casing sidebands |
//! | 80 Hz | continuous contact, 1X and an off-synchronous 82.4 Hz (Fig. 11) | not reproduced: the linear orbit (9.4 mm) clears the 10 mm gap, no contact; asserted: the contact-free orbit |
//! | 100 Hz | rub force above the unbalance force, dominant 80.7 Hz (Fig. 12) | not reproduced: linear orbit 7.7 mm, no contact; asserted as at 80 Hz |
//! | V11: rigid ring, 70 Hz | non-synchronous whirl (section 3.5, Fig. 27) | asserted: 77.6 Hz backward beside 1X, with the breach bound raised (the 1e7 N/m ring gives way by 27 mm) |
//!
//! Why 80 and 100 Hz give no rub: far above the first critical speed the
//! orbit tends to U/m, and the paper's figures must sit on a rubbing branch
//! that coexists with the contact-free one. On the default machine that
//! branch is not bounded there: a start from rest or a run-up past 76 Hz
//! ends in a friction-driven backward whirl that runs away (study 10).
//! V10, the eccentric rows, is in `tests/rub/eccentric_regimes.rs`.

use crate::common_regimes;

use common_regimes::{amplitude_near, summary};
use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::rotor::Rotor;
use rubgen::solve::rub::{
    Integration, Regime, RotorPlant, RubScenario, Start, Stator, WhirlDirection, defaults,
};

/// The default concentric flexible-casing scenario at `speed_hz`.
fn concentric(speed_hz: f64, start: Start) -> RubScenario {
    common_regimes::flexible(speed_hz, ClearanceGeometry::concentric(), start)
}

/// Paper section 3.2: below the first critical speed the orbit stays well
/// inside the 10 mm clearance (ours: 3.8 mm linear orbit at 30 Hz): no
/// contact at all, and a purely synchronous rotor response.
#[test]
fn v9_30_hz_no_rub_well_below_the_critical_speed() {
    let s = summary(&concentric(30.0, Start::Auto));
    let t = &s.truth;
    assert_eq!(t.regime, Regime::NoRub, "{t:?}");
    assert_eq!(t.contact_fraction, 0.0);
    assert!(t.max_whirl_radius_m < 0.5 * 0.010, "{t:?}");
    let rotor_1x = amplitude_near(&s.rotor_peaks, 30.0);
    assert!(
        s.rotor_peaks.iter().all(|p| p.amp_m <= rotor_1x),
        "{:?}",
        s.rotor_peaks
    );
}

/// Paper sections 3.2.3 and 3.2.4 (Figures 11 and 12): continuous contact
/// at 80 Hz and strong rub at 100 Hz. Not reproduced on the default
/// machine: there the linear unbalance orbit (V5's harmonic solution) stays
/// inside the 10 mm gap, 9.4 mm at 80 Hz and 7.7 mm at 100 Hz, and the
/// default start, which begins on it, never touches the casing. Asserted:
/// no contact, and the orbit is the linear one (within 0.5 %: the window's
/// sampling of a circular orbit), so nothing but the gap decides the row.
#[test]
fn v9_80_and_100_hz_the_linear_orbit_clears_the_gap() {
    for speed_hz in [80.0, 100.0] {
        let scenario = concentric(speed_hz, Start::Auto);
        let s = summary(&scenario);
        let t = &s.truth;
        assert_eq!(t.regime, Regime::NoRub, "{speed_hz} Hz: {t:?}");
        assert_eq!(t.contact_fraction, 0.0, "{speed_hz} Hz: {t:?}");
        let linear = RotorPlant::of(&scenario)
            .unwrap()
            .linear_orbit_radius_m(256);
        assert!(linear < defaults::CLEARANCE_M, "{speed_hz} Hz: {linear}");
        assert!(
            (t.max_whirl_radius_m / linear - 1.0).abs() < 5e-3,
            "{speed_hz} Hz: {} vs linear {linear}",
            t.max_whirl_radius_m
        );
    }
}

/// Paper section 3.2.1 (Figure 9): at 47 Hz a weak rub, the rotor nearly
/// sinusoidal (1X), the casing's response richer: 2X, 3X and 4X above its
/// 1X. Ours: a light rub (the mean rub force below the unbalance force),
/// 1X-dominated, every other rotor component below 15 % of 1X (the largest
/// is a weak backward whirl near 100 Hz, 11 %), casing 2X–4X above 1X. One
/// departure, stated: the contact is intermittent (fraction ≈ 0.57), where
/// the paper describes it as continuous.
#[test]
fn v9_47_hz_light_rub_with_casing_harmonics() {
    let speed_hz = 47.0;
    let s = summary(&concentric(speed_hz, Start::Auto));
    let t = &s.truth;
    assert!(t.contact_fraction > 0.0, "{t:?}");
    assert!(t.rub_to_unbalance_force_ratio < 1.0, "{t:?}");
    let rotor_1x = amplitude_near(&s.rotor_peaks, speed_hz);
    assert!(
        (s.rotor_peaks[0].freq_hz - speed_hz).abs() < 0.5,
        "{:?}",
        s.rotor_peaks
    );
    assert!(
        s.rotor_peaks[1..].iter().all(|p| p.amp_m < 0.15 * rotor_1x),
        "{:?}",
        s.rotor_peaks
    );
    // The peaks are the 8 largest significant ones; a 1X missing from them
    // is smaller than all 8 (or insignificant), so reading it as 0 keeps
    // the comparison right.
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

/// Paper section 3.2.2 (Figure 10): at 70 Hz the rub turns intermittent —
/// "the rotor repeatedly contacts and separates from the stator" — with an
/// asynchronous rotor component at 78.7 Hz above 1X, and a stator spectrum
/// with sidebands. Ours, with the defaults: contact fraction ≈ 0.45, about
/// two impacts per revolution, an 81.2 Hz component of 9.1 mm against 1X's
/// 4.6 mm, whirling backward (the friction-driven whirl of the
/// whirl-balance law: f_a/f₁ − f₁/f_a = 2ζ₁/μ gives 80 Hz for ζ₁ = 5.4 %,
/// μ = 0.1), and casing components at f_a − 1X and 2X − f_a. The band
/// 76–83 Hz is the spread of the paper's asynchronous peaks (78.7–82.4 Hz)
/// widened by the 1 Hz spectral resolution of its plots.
#[test]
fn v9_70_hz_intermittent_rub_with_a_backward_asynchronous_component() {
    let speed_hz = 70.0;
    let s = summary(&concentric(speed_hz, Start::Auto));
    let t = &s.truth;
    assert!(
        t.contact_fraction > 0.2 && t.contact_fraction < 0.8,
        "{t:?}"
    );
    assert!(t.impacts_per_rev >= 1.0, "{t:?}");
    let f_a = &t.async_component;
    let freq_hz = f_a.freq_hz.expect("an asynchronous component");
    assert!((76.0..=83.0).contains(&freq_hz), "{f_a:?}");
    assert_eq!(f_a.direction, Some(WhirlDirection::Backward), "{f_a:?}");
    assert!(f_a.amp_m > f_a.sync_amp_m, "{f_a:?}");
    let casing_has = |f: f64| amplitude_near(&s.casing_peaks, f) > 0.0;
    let sidebands = [freq_hz - speed_hz, 2.0 * speed_hz - freq_hz];
    assert!(
        sidebands.iter().all(|&f| casing_has(f)),
        "{:?}",
        s.casing_peaks
    );
}

/// V11, paper section 3.5 (Figure 27): the rigid ring (massless, on an
/// elastic support of 1e7 N/m, r0 = 10 mm, μ = 0.1) at 70 Hz "exhibit[s]
/// non-synchronous whirl trajectories and corresponding harmonic frequency
/// components". Ours, on the default machine: 1X plus a backward component
/// at 77.6 Hz of about the same size (18.8 and 18.0 mm) and the
/// combinations 2X + f_a, 3X + f_a; contact fraction ≈ 0.82.
///
/// The departure, stated: the ring gives way by up to 27 mm, so the breach
/// bound (by default the clearance) is raised to 100 mm. A backward whirl
/// at f_a pressing on a support of stiffness k settles at the radius
/// r = k·r0 / (k − m(ω_a² − ω₁²)) (docs/design.md, section 3): for
/// k = 1e7 N/m, m ≈ 38.5 kg and f_a ≈ 78 Hz that is ≈ 23 mm, more than
/// twice the gap — the paper's ring is a spring with nothing behind it.
#[test]
fn v11_rigid_ring_70_hz_non_synchronous_whirl() {
    let ring = Stator::RigidRing(RigidRing {
        stiffness_n_per_m: defaults::RING_STIFFNESS_N_PER_M,
        clearance_m: defaults::CLEARANCE_M,
        friction: Friction::coulomb(defaults::FRICTION_COEFFICIENT),
        geometry: ClearanceGeometry::concentric(),
    });
    let scenario = RubScenario::builder(Rotor::default_machine(), ring, 70.0)
        .integration(Integration::up_to(10.0))
        .breach_penetration_m(0.1)
        .build();
    let s = summary(&scenario);
    let t = &s.truth;
    let f_a = &t.async_component;
    let freq_hz = f_a.freq_hz.expect("an asynchronous component");
    assert!((76.0..=83.0).contains(&freq_hz), "{f_a:?}");
    assert_eq!(f_a.direction, Some(WhirlDirection::Backward), "{f_a:?}");
    assert!(f_a.amp_m >= 0.5 * f_a.sync_amp_m, "{f_a:?}");
    assert!(
        t.contact_fraction > 0.5 && t.contact_fraction < 1.0,
        "{t:?}"
    );
}
