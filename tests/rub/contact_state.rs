//! The recorded contact state of the flexible casing is consistent with the
//! geometry, sample by sample: a step counts casing nodes in contact exactly
//! when some node penetrates the disk rim, and then carries a normal force.
//!
//! Why a test: the contact fraction and the impacts per revolution are
//! ground-truth labels (README, "Labels"), computed from the number of
//! nodes in contact. Until 2026-12-15 a node that had come out of contact
//! could stay in the solver's active set with a force at the Newton
//! tolerance (≈ 1e-5 N) instead of exactly zero, and was counted as a
//! contact: on an eccentric partial rub (paper section 3.4, casing offset
//! 5 mm) that turned a contact fraction of 0.35 into 0.98 and hid the
//! impacts (measured with `rubgen simulate` on one train-10k scenario:
//! 19 106 of 30 001 samples "in contact" with no penetration).

use rubgen::contact::ClearanceGeometry;
use rubgen::model::casing::CasingParams;
use rubgen::model::rotor::Rotor;
use rubgen::solve::rub::{FlexibleCasing, Integration, RubScenario, Start, Stator, simulate};

/// The paper's eccentric geometry (5 mm offset: 15/5 mm largest/smallest
/// gap) below the first critical speed, at 41 Hz with 0.18 kg·m and
/// μ = 0.02: a partial rub with about 1.6 contact onsets per revolution and
/// a quarter of the time in contact (`rubgen simulate --model flexible
/// --speed-hz 41 --eccentricity-m 0.005 --unbalance-kgm 0.18`). The solver
/// before the fix had 370 of its 15 001 samples inconsistent here.
fn eccentric_partial_rub() -> RubScenario {
    let casing = Stator::FlexibleCasing(FlexibleCasing::with_defaults(
        CasingParams::default(),
        0.02,
        ClearanceGeometry::eccentric(0.005, 0.0),
    ));
    RubScenario::builder(Rotor::paper_default(), casing, 41.0)
        .unbalance_kgm(0.18)
        .integration(Integration {
            max_duration_s: 1.5,
            start: Start::LinearSteadyState,
            ..Integration::default()
        })
        .build()
}

#[test]
fn nodes_in_contact_exactly_when_a_node_penetrates() {
    let run = simulate(&eccentric_partial_rub()).unwrap();
    let h = &run.history;
    let mut in_contact = 0;
    for i in 0..h.len() {
        let (n, d, f) = (
            h.nodes_in_contact[i],
            h.penetration_m[i],
            h.normal_force_n[i],
        );
        assert_eq!(
            n > 0,
            d > 0.0,
            "t = {:.4} s: {n} nodes in contact, largest penetration {d:e} m",
            h.time_s[i]
        );
        assert_eq!(
            n > 0,
            f > 0.0,
            "t = {:.4} s: {n} nodes, normal force {f} N",
            h.time_s[i]
        );
        in_contact += usize::from(n > 0);
    }
    // The case is a partial rub: it rubs, and it leaves the casing again.
    let share = in_contact as f64 / h.len() as f64;
    assert!(
        share > 0.05 && share < 0.95,
        "share of samples in contact {share}"
    );
    assert!(
        run.truth.impacts_per_rev > 0.5,
        "impacts per revolution {}",
        run.truth.impacts_per_rev
    );
}
