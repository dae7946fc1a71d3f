//! V9 and V11 (README, "Validation"): the rows of the paper's concentric
//! regime sequence (Liu, Lu & Feng 2026, section 3.2) that the model
//! reproduces, each asserted on the part it reproduces, and the rigid-ring
//! comparison of section 3.5 (last test). Default rotor, default flexible
//! casing (10 x 64 shell), the provisional rub defaults (k_c = 1e7 N/m,
//! μ = 0.02, 0.25 kg·m; `src/solve/rub/defaults.rs`).
//!
//! | speed | paper | here |
//! |---|---|---|
//! | 30 Hz (0.62 of the 48.1 Hz first critical) | no rub well below the critical speed | asserted: no contact, 1X only |
//! | 47 Hz | weak continuous rub, 1X-dominated rotor, casing 2X–4X above 1X (Fig. 9) | asserted whole |
//! | 70 Hz | intermittent rub, asynchronous 78.7 Hz (Fig. 10) | not with the defaults (continuous contact, 1X + weak 160 Hz); with a contact 10× softer and the breach bound raised, asserted: intermittent, 82.5 Hz |
//! | 80 Hz | continuous contact, orbit close to the clearance circle (Fig. 11); rub force comparable to unbalance, off-synchronous 82.4 Hz | contact and orbit asserted; rub force 2.4× unbalance, no 82.4 Hz component |
//! | 100 Hz | rub force above the unbalance force (Fig. 12), dominant peak 80.7 Hz below 1X | force ratio asserted; our rotor stays 1X-dominated |
//! | V11: rigid ring, 70 Hz | non-synchronous whirl (section 3.5, Fig. 27) | with μ = 0.02 (not the paper's 0.1) and the breach bound raised, asserted: 81.0 Hz at 60 % of 1X |
//!
//! At 80 and 100 Hz the linear orbit (9.3 and 7.6 mm) clears the 10 mm gap
//! and a rubbing branch coexists with the contact-free one
//! (docs/calibration.md, finding 5): the paper's figures are on the rubbing
//! branch, which a start from rest reaches, and so does a run-up (`sweep
//! --continuation up`, the same 13.4 mm and force ratios 2.44 and 3.00;
//! calibration study 7, `tests/cli/sweep.rs`). Their spectra are not
//! reproduced on 75 run-ups over contact stiffness, friction and unbalance
//! either (study 9, finding 11: where the 76–83 Hz component appears at
//! 80 Hz it whirls backward and displaces 1X). What the model gives on the
//! rows it does not reproduce is in docs/calibration.md, not asserted
//! here; V10, the eccentric rows, is in
//! `tests/rub/eccentric_regimes.rs`.

use crate::common_regimes;

use common_regimes::{amplitude_near, largest_asynchronous, set_contact_stiffness, summary};
use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::rotor::Rotor;
use rubgen::solve::rub::{
    Integration, Regime, RubScenario, Start, Stator, WhirlDirection, defaults,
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

/// Paper section 3.2.3 (Figure 11): at 80 Hz "the system enters a
/// continuous-contact regime", the orbit close to the clearance circle and
/// the rub force comparable to the unbalance force. Ours, on the rubbing
/// branch: contact in every sample of the window and the orbit just beyond
/// the clearance circle (within 5 mm of it: the casing gives way). Not
/// reproduced, so not asserted: the off-synchronous 82.4 Hz component of
/// the rotor spectrum (ours is 1X with harmonics below 0.1 %), and our rub
/// force is 2.4 times the unbalance force, more than "comparable".
#[test]
fn v9_80_hz_continuous_contact() {
    let s = summary(&concentric(80.0, Start::Rest));
    let t = &s.truth;
    assert_eq!(t.contact_fraction, 1.0, "{t:?}");
    assert!(
        t.mean_whirl_radius_m > 0.010 && t.mean_whirl_radius_m < 0.015,
        "{t:?}"
    );
}

/// Paper section 3.2.4 (Figure 12): at 100 Hz "the rubbing force becomes
/// larger than the unbalance force", a strong-rubbing regime. Ours, on the
/// rubbing branch: rub-dominated, continuous, forward. Not reproduced: the
/// paper's dominant rotor component at 80.7 Hz below 1X (ours stays
/// 1X-dominated; docs/calibration.md, finding 3).
#[test]
fn v9_100_hz_rub_force_above_the_unbalance_force() {
    let s = summary(&concentric(100.0, Start::Rest));
    let t = &s.truth;
    assert_eq!(t.regime, Regime::RubDominated, "{t:?}");
    assert!(t.rub_to_unbalance_force_ratio > 1.0, "{t:?}");
    assert_eq!(t.contact_fraction, 1.0, "{t:?}");
    assert_eq!(t.whirl_direction, WhirlDirection::Forward);
}

#[test]
fn v9_47_hz_weak_full_annular_rub_with_casing_harmonics() {
    let speed_hz = 47.0;
    let s = summary(&concentric(speed_hz, Start::Auto));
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

/// Paper section 3.2.2 (Figure 10): at 70 Hz the rub turns intermittent —
/// "the rotor repeatedly contacts and separates from the stator" — with an
/// asynchronous rotor component at 78.7 Hz above 1X, and a stator spectrum
/// with 1X, 2X and sidebands around them. Not with the default contact
/// (1e7 N/m per node: continuous contact, docs/calibration.md finding 2).
/// With k_c = 1e6 N/m, the softer contact docs/calibration.md points to (the
/// first mode stiffened by the contact near 80 Hz), and the breach bound
/// raised to 50 mm, the run from rest settles within 6 s into forward
/// quasi-periodic whirl: contact fraction 0.81, 2.2 impacts per revolution,
/// 82.5 Hz at 71 % of 1X (2X + f_a = 222.5 Hz beside it), and casing
/// components at f_a − 1X = 12.5 Hz and 2X − f_a = 57.5 Hz around 1X and
/// 2X. The price, stated: the rim penetrates the nodes' contact springs by
/// 22 mm, twice the clearance, which no real casing allows (the paper gives
/// no k_c for its flexible casing), and the same contact overshoots at 80
/// and 90 Hz (study 5).
#[test]
fn v9_70_hz_intermittent_rub_with_a_soft_contact() {
    let speed_hz = 70.0;
    let mut scenario = concentric(speed_hz, Start::Rest);
    set_contact_stiffness(&mut scenario, 1e6);
    scenario.breach_penetration_m = 0.05;
    // Quasi-periodic: the steady-state test never passes, so the run goes
    // to the end; the state has settled by 6 s (85.9 Hz at 4 s, 82.6 Hz at
    // 6 s, 82.5 Hz at 10 and 15 s).
    scenario.integration.max_duration_s = 8.0;
    let s = summary(&scenario);
    let t = &s.truth;
    assert!(
        t.contact_fraction > 0.5 && t.contact_fraction < 0.95,
        "{t:?}"
    );
    assert!(t.impacts_per_rev >= 1.0, "{t:?}");
    assert_eq!(t.whirl_direction, WhirlDirection::Forward, "{t:?}");
    let (rotor_1x, f_a) = (
        amplitude_near(&s.rotor_peaks, speed_hz),
        largest_asynchronous(&s.rotor_peaks, speed_hz),
    );
    assert!(f_a.amp_m >= 0.3 * rotor_1x, "{:?}", s.rotor_peaks);
    assert!((76.0..=83.0).contains(&f_a.freq_hz), "{:?}", s.rotor_peaks);
    // Casing: 1X, 2X and a sideband k·1X ± f_a among its peaks.
    let casing_has = |f: f64| amplitude_near(&s.casing_peaks, f) > 0.0;
    assert!(
        casing_has(speed_hz) && casing_has(2.0 * speed_hz),
        "{:?}",
        s.casing_peaks
    );
    let sideband = [f_a.freq_hz - speed_hz, 2.0 * speed_hz - f_a.freq_hz];
    assert!(
        sideband.iter().any(|&f| casing_has(f)),
        "{:?}",
        s.casing_peaks
    );
}

/// V11, paper section 3.5 (Figure 27): the rigid ring (massless, on an
/// elastic support of 1e7 N/m, r0 = 10 mm) at 70 Hz "exhibit[s]
/// non-synchronous whirl trajectories and corresponding harmonic frequency
/// components". Ours, with the paper's ring and the default rotor,
/// unbalance and μ = 0.02, settles after about 20 s into a forward
/// quasi-periodic whirl: 1X plus a self-excited component at 81.0 Hz of
/// 60 % of 1X (in the 76–83 Hz band of the paper's asynchronous peaks,
/// the first mode stiffened by the contact, docs/calibration.md) and its
/// combination 2X + f_a; the disk leaves and meets the ring about twice
/// per revolution (contact fraction 0.94). Both starts reach the same
/// state (docs/calibration.md, finding 6).
///
/// Two departures from the paper, both stated: μ = 0.1 (the paper's)
/// whips into diverging backward whirl, as does any μ ≥ 0.03, while
/// μ = 0.01 stays synchronous; and the orbit reaches 39 mm, deflecting the
/// ring's support by 29 mm, so the breach bound (by default the clearance)
/// is raised to 50 mm — the paper's ring is a spring with nothing behind it.
#[test]
fn v11_rigid_ring_70_hz_non_synchronous_whirl() {
    let ring = Stator::RigidRing(RigidRing {
        stiffness_n_per_m: defaults::RING_STIFFNESS_N_PER_M,
        clearance_m: defaults::CLEARANCE_M,
        friction: Friction::coulomb(defaults::FRICTION_COEFFICIENT),
        geometry: ClearanceGeometry::concentric(),
    });
    let scenario = RubScenario::builder(Rotor::paper_default(), ring, 70.0)
        .integration(Integration {
            // The self-excited component grows for about 20 s (3.2 mm at
            // 3 s, 9.4 mm at 12 s, 14.5 mm from 24 s on); a quasi-periodic
            // run never meets the steady-state test, so it runs to the end.
            max_duration_s: 30.0,
            start: Start::Rest,
            ..Integration::default()
        })
        .breach_penetration_m(0.05)
        .build();
    let s = summary(&scenario);
    let t = &s.truth;
    let speed_hz = scenario.speed_hz;
    let rotor_1x = amplitude_near(&s.rotor_peaks, speed_hz);
    let asynchronous = largest_asynchronous(&s.rotor_peaks, speed_hz);
    // Non-synchronous whirl: a component off every harmonic, of at least a
    // tenth of 1X, in the paper's 76–83 Hz band.
    assert!(asynchronous.amp_m >= 0.1 * rotor_1x, "{:?}", s.rotor_peaks);
    assert!(
        (76.0..=83.0).contains(&asynchronous.freq_hz),
        "{:?}",
        s.rotor_peaks
    );
    // Rubbing, not clear of the ring, and not in continuous contact.
    assert!(
        t.contact_fraction > 0.5 && t.contact_fraction < 1.0,
        "{t:?}"
    );
    assert_eq!(t.whirl_direction, WhirlDirection::Forward, "{t:?}");
}
