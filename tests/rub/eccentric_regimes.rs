//! V10 (docs/validation.md): the paper's eccentric rows (Liu, Lu & Feng
//! 2026, section 3.4: the casing centre offset by 5 mm, gaps of 15 mm and
//! 5 mm), each asserted on the part the model reproduces. The paper's
//! rotor on its bearings alone (the default machine without its shaft
//! damping), default flexible casing (10 x 64 shell), μ = 0.02, offset
//! along +x, start from rest; the contact stiffness per node k_c and the
//! unbalance U are given per row. These are the settings of calibration
//! study 8, which found the rows below; on the defaults (μ = 0.1, shaft
//! damping β = 1.2e-3 s) the 65 Hz row is the one reproduced (an 83 Hz
//! backward component dominant, study 10) and the 55 and 75 Hz rows are
//! not.
//!
//! | speed | paper | here |
//! |---|---|---|
//! | 55 Hz | rotor components at 18.3, 36.7, 73.3, 91.7 Hz (f/3 multiples), stator also 128.3, 146.7 Hz (Fig. 21) | with k_c = 3.5e6 N/m, U = 0.15 kg·m, asserted: period-3, all six of the paper's frequencies in the rotor spectrum; 1X stays the largest rotor component (the paper: "no longer governed mainly by the synchronous excitation") |
//! | 55 Hz, concentric control | — | same k_c and U without the offset: period-1, no f/3 component (asserted: the family comes from the eccentricity) |
//! | 65 Hz | dominant off-synchronous 77.7 Hz above 1X, stator 12.7, 52.3, 117.3 Hz… (Fig. 22) | not reproduced: 1X-dominated; off-synchronous components at 1.5–1.7X (96–111 Hz, 15–50 % of 1X) |
//! | 75 Hz | 1X with 2X and 3X, the same in the stator (Fig. 23) | with the default k_c = 1e7 N/m and U = 0.2 kg·m, asserted: 1X and 2X lead the rotor, casing 1X–4X, every off-harmonic component below 5 % of 1X |
//! | 90 Hz | clusters at 76.5, 103.5, 117 Hz, stator 13.5, 27.2 Hz… (Fig. 24) | not reproduced: period-1 full annular rub, 1X and 2X only |
//!
//! No single (k_c, U) reproduces both asserted rows: the period-3 family
//! at 55 Hz lives in a window k_c ≈ 3–4e6 N/m, U ≈ 0.125–0.15 kg·m, where
//! 75 Hz carries a 115 Hz component at 25 % of 1X; the synchronous 75 Hz
//! state holds for U ≈ 0.15–0.2 kg·m at 4.5e6–1e7 N/m, where 55 Hz has a
//! half-order family or none. The scan (k_c 1e6–1e7 N/m, U 0.1–0.3 kg·m,
//! 55/65/75/90 Hz) and what each row gives are in docs/calibration.md,
//! study 8 and finding 10.

use crate::common_regimes;

use common_regimes::{amplitude_near, is_synchronous, set_contact_stiffness, summary};
use rubgen::contact::{ClearanceGeometry, Friction};
use rubgen::pipeline::{RunSummary, SpectralPeak};
use rubgen::solve::rub::{
    Periodicity, Regime, RubScenario, Start, Stator, WhirlDirection, defaults,
};

/// Friction of study 8's eccentric scan.
const STUDY_8_FRICTION: f64 = 0.02;

/// The paper's offset: 15 mm and 5 mm gaps around a 10 mm mean clearance.
const ECCENTRICITY_M: f64 = 0.005;

fn scenario(
    speed_hz: f64,
    geometry: ClearanceGeometry,
    contact_stiffness_n_per_m: f64,
    unbalance_kgm: f64,
    duration_s: f64,
) -> RubScenario {
    let mut s = common_regimes::flexible(speed_hz, geometry, Start::Rest);
    set_contact_stiffness(&mut s, contact_stiffness_n_per_m);
    s.rotor.structural_damping = Default::default();
    if let Stator::FlexibleCasing(c) = &mut s.stator {
        c.friction = Friction::coulomb(STUDY_8_FRICTION);
    }
    s.unbalance_kgm = unbalance_kgm;
    s.integration.max_duration_s = duration_s;
    s
}

/// The 55 Hz rows' k_c (N/m) and U (kg·m): inside the window where the
/// period-3 family appears (docs/calibration.md, study 8).
const PERIOD_3_CONTACT_N_PER_M: f64 = 3.5e6;
const PERIOD_3_UNBALANCE_KGM: f64 = 0.15;
/// The family has settled by 6 s (its components move by < 0.05 mm from
/// 4 to 12 s); the run is not periodic enough before that for the
/// once-per-revolution test.
const PERIOD_3_DURATION_S: f64 = 8.0;

fn run_55_hz(geometry: ClearanceGeometry) -> RunSummary {
    summary(&scenario(
        55.0,
        geometry,
        PERIOD_3_CONTACT_N_PER_M,
        PERIOD_3_UNBALANCE_KGM,
        PERIOD_3_DURATION_S,
    ))
}

/// True when `freq_hz` lies on the f/3 grid of `speed_hz` but not on a
/// harmonic: k·f/3 with k not a multiple of 3, within 0.3 Hz (a tenth of
/// the analysis window's bin).
fn is_third_order(freq_hz: f64, speed_hz: f64) -> bool {
    let k = (3.0 * freq_hz / speed_hz).round();
    k >= 1.0 && k % 3.0 != 0.0 && (freq_hz - k * speed_hz / 3.0).abs() < 0.3
}

fn non_synchronous(peaks: &[SpectralPeak], speed_hz: f64, floor_m: f64) -> Vec<SpectralPeak> {
    peaks
        .iter()
        .filter(|p| p.amp_m >= floor_m && !is_synchronous(p.freq_hz, speed_hz))
        .copied()
        .collect()
}

/// Paper section 3.4.1 (Figure 21): at 55 Hz with the eccentric casing the
/// rotor spectrum has "several distinct components at 18.3 Hz, 36.7 Hz,
/// 73.3 Hz, and 91.7 Hz", the stator also 128.3 and 146.7 Hz — multiples of
/// f/3 = 18.33 Hz, a period-3 response. Ours (measured): period-3,
/// contact 0.81, one impact every 1.5 revolutions, the six frequencies in
/// the rotor spectrum at 0.25, 0.83, 1.25, 0.83, 0.11 and 0.14 mm beside
/// 11.5 mm of 1X; the casing probe's f/3 components are higher orders
/// (183.3, 201.7, 238.3, 256.7 Hz). The same state at dt = 5e-5 s and from
/// the linear steady state.
///
/// Asserted: the once-per-revolution samples repeat every three
/// revolutions; each of the paper's six frequencies is a rotor peak of at
/// least 0.5 % of 1X (the smallest of ours is 0.9 %; the peaks listed are
/// the significant ones, so a missing one fails); every non-synchronous
/// rotor peak above 1 % of 1X, and every one of the casing above 1 % of its
/// largest peak, is on the f/3 grid, and the
/// casing has at least two of them.
#[test]
fn v10_55_hz_period_3_family() {
    let speed_hz = 55.0;
    let s = run_55_hz(ClearanceGeometry::eccentric(ECCENTRICITY_M, 0.0));
    let t = &s.truth;
    assert_eq!(t.periodicity, Periodicity::Period(3), "{t:?}");
    assert_eq!(t.regime, Regime::RubDominated, "{t:?}");
    assert_eq!(t.whirl_direction, WhirlDirection::Forward, "{t:?}");
    let rotor_1x = amplitude_near(&s.rotor_peaks, speed_hz);
    for paper_hz in [18.3, 36.7, 73.3, 91.7, 128.3, 146.7] {
        let a = amplitude_near(&s.rotor_peaks, paper_hz);
        assert!(
            a >= 0.005 * rotor_1x,
            "{paper_hz} Hz: {a:e} m against 1X {rotor_1x:e} m: {:?}",
            s.rotor_peaks
        );
    }
    for p in non_synchronous(&s.rotor_peaks, speed_hz, 0.01 * rotor_1x) {
        assert!(
            is_third_order(p.freq_hz, speed_hz),
            "{p:?} off the f/3 grid"
        );
    }
    // (relative to the casing's largest peak: its 1X is small, 0.05 mm)
    let casing_largest = s.casing_peaks[0].amp_m;
    let casing_family = non_synchronous(&s.casing_peaks, speed_hz, 0.01 * casing_largest);
    assert!(
        casing_family
            .iter()
            .all(|p| is_third_order(p.freq_hz, speed_hz)),
        "{:?}",
        s.casing_peaks
    );
    assert!(casing_family.len() >= 2, "{:?}", s.casing_peaks);
}

/// The control for the row above: the same contact, unbalance and speed
/// with the casing concentric gives synchronous full annular rub, period-1,
/// with no component of 1 % of 1X off the harmonics (measured: the rotor
/// spectrum is 1X alone, 11.8 mm; contact 1.0). The f/3 family is the
/// eccentricity's doing, as the paper says of its eccentric spectra
/// ("more complex", section 3.4 and conclusion 4).
#[test]
fn v10_55_hz_family_comes_from_the_eccentricity() {
    let speed_hz = 55.0;
    let s = run_55_hz(ClearanceGeometry::concentric());
    let t = &s.truth;
    assert_eq!(t.periodicity, Periodicity::Period(1), "{t:?}");
    assert_eq!(t.contact_fraction, 1.0, "{t:?}");
    let rotor_1x = amplitude_near(&s.rotor_peaks, speed_hz);
    assert!(
        non_synchronous(&s.rotor_peaks, speed_hz, 0.01 * rotor_1x).is_empty(),
        "{:?}",
        s.rotor_peaks
    );
}

/// Paper section 3.4.3 (Figure 23): at 75 Hz "the orbit becomes more
/// regular … the rotor spectrum is dominated by the 1X component at 75 Hz
/// and its 2X and 3X harmonics", the stator the same. Ours, with the
/// default contact and U = 0.2 kg·m (at the default 0.25 kg·m 75 Hz
/// carries a 1/2X family instead, study 4): continuous forward rub; rotor
/// 12.8 mm of 1X, 0.72 mm of 2X, 3X only 0.02 mm; casing 3X, 4X, 2X, 1X
/// (0.63, 0.43, 0.40, 0.22 mm). Off the harmonics, a 161 Hz component (the
/// contact-constrained mode, as in the concentric V8 case) decays slowly:
/// 2.4 % of 1X at 3 s, 1.7 % at 6 s, 1.5 % at 12 s.
///
/// Asserted: the two largest rotor peaks are 1X and 2X, every
/// off-harmonic rotor peak is below 5 % of 1X (against the 25–80 % of the
/// fractional families at 55–75 Hz with other settings), and the casing's
/// four largest peaks are its 1X to 4X. Not reproduced: a rotor 3X of the
/// paper's size (ours is 0.15 % of 1X; the casing carries the 3X).
#[test]
fn v10_75_hz_synchronous_harmonics() {
    let speed_hz = 75.0;
    let s = summary(&scenario(
        speed_hz,
        ClearanceGeometry::eccentric(ECCENTRICITY_M, 0.0),
        defaults::CONTACT_STIFFNESS_N_PER_M,
        0.2,
        6.0,
    ));
    let t = &s.truth;
    assert!(t.contact_fraction > 0.5, "{t:?}");
    assert_eq!(t.whirl_direction, WhirlDirection::Forward, "{t:?}");
    let leading: Vec<f64> = s.rotor_peaks[..2].iter().map(|p| p.freq_hz).collect();
    assert!(
        (leading[0] - speed_hz).abs() < 0.5 && (leading[1] - 2.0 * speed_hz).abs() < 0.5,
        "{:?}",
        s.rotor_peaks
    );
    let rotor_1x = s.rotor_peaks[0].amp_m;
    assert!(
        non_synchronous(&s.rotor_peaks, speed_hz, 0.05 * rotor_1x).is_empty(),
        "{:?}",
        s.rotor_peaks
    );
    let mut casing_orders: Vec<f64> = s.casing_peaks[..4]
        .iter()
        .map(|p| p.freq_hz / speed_hz)
        .collect();
    casing_orders.sort_by(f64::total_cmp);
    for (k, order) in casing_orders.iter().enumerate() {
        assert!(
            (order - (k + 1) as f64).abs() < 0.5 / speed_hz,
            "casing's four largest peaks are not 1X-4X: {:?}",
            s.casing_peaks
        );
    }
}
