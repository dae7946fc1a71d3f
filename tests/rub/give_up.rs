//! Stopping a run that can no longer be kept (`Integration::give_up_unless`,
//! rejection balancing's early stop): the analysis window rules out
//! `no_rub` at its first sample in contact, and `full_annular_rub` once
//! more than 1 % of the longest possible window is out of contact
//! (`src/solve/rub/regime.rs`). The reference is the same run without the
//! stop: the stop must come exactly at the first window sample where the
//! rule holds in the full run's own history, and a run whose regime is
//! wanted must be the full run bit for bit.

use rubgen::contact::{ClearanceGeometry, Friction, RigidRing};
use rubgen::model::rotor::Rotor;
use rubgen::solve::rub::{
    Integration, Regime, RegimeSet, RubError, RubRun, RubScenario, Stator, defaults, simulate,
};

/// The paper's rotor at 47 Hz in a 1e8 N/m rigid ring offset by 4 mm,
/// μ = 0.02: an intermittent rub on the near side (contact in about a
/// fifth of the samples; `rubgen simulate --model rigid-ring --speed-hz 47
/// --friction 0.02 --ring-stiffness-n-per-m 1e8 --eccentricity-m 0.004`).
fn scenario(wanted: RegimeSet) -> RubScenario {
    let ring = RigidRing {
        stiffness_n_per_m: 1e8,
        clearance_m: defaults::CLEARANCE_M,
        friction: Friction::coulomb(0.02),
        geometry: ClearanceGeometry::eccentric(0.004, 0.0),
    };
    RubScenario::builder(Rotor::paper_default(), Stator::RigidRing(ring), 47.0)
        .integration(Integration {
            max_duration_s: 3.0,
            give_up_unless: wanted,
            ..Integration::default()
        })
        .build()
}

/// The time of the first window sample of `run` (from its window start)
/// at which `rule(in contact so far, out of contact so far)` holds.
fn first_window_time(run: &RubRun, rule: impl Fn(usize, usize) -> bool) -> f64 {
    let h = &run.history;
    let (mut c, mut nc) = (0, 0);
    for i in run.window_start..h.len() {
        if h.nodes_in_contact[i] > 0 {
            c += 1;
        } else {
            nc += 1;
        }
        if rule(c, nc) {
            return h.time_s[i];
        }
    }
    panic!("the rule never holds in the window");
}

fn stop_time(wanted: RegimeSet) -> f64 {
    match simulate(&scenario(wanted)) {
        Err(RubError::NotWanted { time_s }) => time_s,
        other => panic!("expected a stop, got {other:?}"),
    }
}

#[test]
fn a_run_stops_where_its_window_rules_out_every_wanted_regime() {
    let full = simulate(&scenario(RegimeSet::ALL)).unwrap();
    let r = full.truth.regime;
    let f = full.truth.contact_fraction;
    assert!(
        f > 0.0 && f < 0.9,
        "the reference case rubs intermittently: {f}"
    );
    let h = &full.history;
    let end_s = h.time_s[h.len() - 1];
    let window_s = end_s - h.time_s[full.window_start];
    let max_samples = (window_s / 1e-4).ceil() + 2.0;

    let no_rub = first_window_time(&full, |c, _| c > 0);
    assert_eq!(stop_time(RegimeSet::of(&[Regime::NoRub])), no_rub);
    let annular = first_window_time(&full, |_, nc| nc as f64 > 0.01 * max_samples);
    assert_eq!(stop_time(RegimeSet::of(&[Regime::FullAnnularRub])), annular);
    assert_eq!(
        stop_time(RegimeSet::of(&[Regime::NoRub, Regime::FullAnnularRub])),
        no_rub.max(annular)
    );
    assert!(
        annular < end_s - 0.5 * window_s,
        "stops early: {annular} of {end_s} s"
    );

    // Wanted regimes are never stopped: the run is the full one.
    for wanted in [
        RegimeSet::of(&[r]),
        RegimeSet::of(&[Regime::NoRub, r]),
        RegimeSet::of(&[Regime::FullAnnularRub, r]),
    ] {
        let run = simulate(&scenario(wanted)).unwrap();
        assert_eq!(run.history.disk_x_m, full.history.disk_x_m);
        assert_eq!(run.truth.regime, r);
        assert_eq!(run.truth.contact_fraction, full.truth.contact_fraction);
    }
}
