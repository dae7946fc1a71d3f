//! Ground-truth labels per analysis window (from the solver's contact
//! state, never from the features) and the label taxonomy written into
//! every Parquet footer.

use crate::solve::rub::async_component::{
    ASYNC_MIN_AMP_M, ASYNC_MIN_SHARE, NO_COMPONENT, SYNC_EXCLUSION_BINS,
};
use crate::solve::rub::periodicity::MAX_PERIOD;
use crate::solve::rub::regime::{FULL_ANNULAR_CONTACT_FRACTION, RUB_DOMINATED_FORCE_RATIO};
use crate::solve::rub::rub_class::{LIGHT_FORCE_RATIO, SEVERE_FORCE_RATIO};
use crate::solve::rub::{
    GroundTruth, History, Regime, WHIRL_DIRECTION_SHARE, WhirlDirection, ground_truth,
};
use crate::solve::rub::{RubClass, RubSeverity};
use std::ops::Range;

/// `regime` dictionary values, in code order (`regime_code` = index): the
/// one list of class names, which [`Regime::as_str`] reads too.
pub const REGIME_VALUES: [&str; 4] = generators::defaults::REGIME_CLASSES;
/// `whirl_direction` dictionary values, in [`WhirlDirection::ALL`] order.
pub const WHIRL_VALUES: [&str; 3] = [
    WhirlDirection::ALL[0].as_str(),
    WhirlDirection::ALL[1].as_str(),
    WhirlDirection::ALL[2].as_str(),
];
/// `rub_class` dictionary values, in code order (`rub_class_code` = index).
pub const RUB_CLASS_VALUES: [&str; 4] = [
    RubClass::ALL[0].as_str(),
    RubClass::ALL[1].as_str(),
    RubClass::ALL[2].as_str(),
    RubClass::ALL[3].as_str(),
];
/// `rub_severity` dictionary values, in rank order (`rub_severity_code` = index).
pub const RUB_SEVERITY_VALUES: [&str; 4] = [
    RubSeverity::ALL[0].as_str(),
    RubSeverity::ALL[1].as_str(),
    RubSeverity::ALL[2].as_str(),
    RubSeverity::ALL[3].as_str(),
];
/// `async_whirl_direction` dictionary values.
pub const ASYNC_WHIRL_VALUES: [&str; 3] = [
    WhirlDirection::Forward.as_str(),
    WhirlDirection::Backward.as_str(),
    NO_COMPONENT,
];
/// `clearance_config` dictionary values.
pub const CLEARANCE_CONFIG_VALUES: [&str; 2] = ["concentric", "eccentric"];

/// `periodicity` dictionary values: `period-1` .. `period-MAX_PERIOD`,
/// `quasi-periodic`, `irregular`.
pub fn periodicity_values() -> Vec<String> {
    let mut v: Vec<String> = (1..=MAX_PERIOD).map(|n| format!("period-{n}")).collect();
    v.push("quasi-periodic".into());
    v.push("irregular".into());
    v
}

/// The samples `range` of `h` as a history of their own.
pub fn slice_history(h: &History, range: Range<usize>) -> History {
    let s = |v: &[f64]| v[range.clone()].to_vec();
    History {
        time_s: s(&h.time_s),
        disk_x_m: s(&h.disk_x_m),
        disk_y_m: s(&h.disk_y_m),
        disk_vx_m_per_s: s(&h.disk_vx_m_per_s),
        disk_vy_m_per_s: s(&h.disk_vy_m_per_s),
        casing_x_m: s(&h.casing_x_m),
        casing_y_m: s(&h.casing_y_m),
        rub_fx_n: s(&h.rub_fx_n),
        rub_fy_n: s(&h.rub_fy_n),
        normal_force_n: s(&h.normal_force_n),
        unbalance_fx_n: s(&h.unbalance_fx_n),
        unbalance_fy_n: s(&h.unbalance_fy_n),
        penetration_m: s(&h.penetration_m),
        nodes_in_contact: h.nodes_in_contact[range.clone()].to_vec(),
        frame_x_m: s(&h.frame_x_m),
        frame_y_m: s(&h.frame_y_m),
        housing_m: h.housing_m.each_ref().map(|xy| xy.each_ref().map(|v| s(v))),
    }
}

/// Unbalance force U·ω², N.
pub fn unbalance_force_n(unbalance_kgm: f64, speed_hz: f64) -> f64 {
    let w = std::f64::consts::TAU * speed_hz;
    unbalance_kgm * w * w
}

/// Ground truth over the simulation samples `range` of `h`, with the
/// solver's own rules ([`ground_truth`]).
pub fn window_truth(
    h: &History,
    range: Range<usize>,
    speed_hz: f64,
    unbalance_kgm: f64,
) -> GroundTruth {
    ground_truth(
        &slice_history(h, range),
        0,
        speed_hz,
        unbalance_force_n(unbalance_kgm, speed_hz),
    )
}

/// The `whirl_direction` label.
pub fn whirl_label(t: &GroundTruth) -> &'static str {
    t.whirl_direction.as_str()
}

/// The label taxonomy as JSON: classes, codes and thresholds (the footer's
/// `rubgen.label_taxonomy`).
pub fn taxonomy_json() -> serde_json::Value {
    serde_json::json!({
        "regime": {
            "values": REGIME_VALUES,
            "codes": Regime::ALL.iter().map(|r| (r.as_str(), r.code())).collect::<std::collections::BTreeMap<_, _>>(),
            "rules": [
                "no_rub: no sample of the window in contact",
                format!("rub_dominated: mean rub force >= {RUB_DOMINATED_FORCE_RATIO} x unbalance force U*omega^2"),
                format!("full_annular_rub: contact in >= {FULL_ANNULAR_CONTACT_FRACTION} of the samples"),
                "partial_rub: any other window with contact",
            ],
            "order": "rules applied in the order listed",
            "source": "solver contact state over the analysis window (never the features)",
        },
        "whirl_direction": {
            "values": WHIRL_VALUES,
            "rule": format!("direction of the net orbit: forward / backward when >= {WHIRL_DIRECTION_SHARE} of the window's samples turn that way about the orbit's mean centre, else mixed (async_whirl_direction gives the largest asynchronous component's own direction)"),
        },
        "rub_class": {
            "values": RUB_CLASS_VALUES,
            "rules": [
                "no_rub: no sample of the window in contact",
                format!("partial_rub: contact in fewer than {FULL_ANNULAR_CONTACT_FRACTION} of the samples (intermittent rub)"),
                "full_annular_backward: continuous contact and the largest asynchronous component whirls backward with a larger radius than the forward 1X (friction-driven backward precession)",
                "full_annular_forward: any other continuous contact (forward, synchronous precession)",
            ],
            "order": "rules applied in the order listed; codes (rub_class_code) are the indices of values",
            "note": "contact continuity and precession direction, severity kept apart (rub_severity); regime stays the recipes' balancing class",
        },
        "rub_severity": {
            "values": RUB_SEVERITY_VALUES,
            "rule": format!("none without contact; else by the mean rub force over U*omega^2: light below {LIGHT_FORCE_RATIO}, moderate below {SEVERE_FORCE_RATIO}, severe at or above; rub_severity_code is the rank 0..3"),
        },
        "async_whirl_direction": {
            "values": ASYNC_WHIRL_VALUES,
            "rule": format!("the largest line of the full spectrum of the clean disk motion x + i y (Hann window over the analysis window) outside DC and the forward integer orders +1X, +2X, ... (+-{SYNC_EXCLUSION_BINS} bins each; backward integer orders and fractional orders count): forward at positive, backward at negative frequency; none when below {ASYNC_MIN_SHARE} x the forward 1X radius or {ASYNC_MIN_AMP_M} m. async_freq_hz (Hz) and async_order (over the spin speed) are null and async_amp_m (its radius, m) 0 when none; sync_1x_amp_m is the forward 1X radius, m"),
        },
        "periodicity": {
            "values": periodicity_values(),
            "rule": "once-per-revolution disk positions: period-n for the smallest n repeating within tolerance, quasi-periodic on a closed curve, else irregular",
        },
        "clearance_config": {
            "values": CLEARANCE_CONFIG_VALUES,
            "rule": "concentric when eccentricity_m == 0, else eccentric",
        },
        "continuous": {
            "contact_fraction": "share of window samples with at least one contact, [0, 1]",
            "impacts_per_rev": "contact onsets per revolution",
            "max_penetration_m": "largest penetration in the window, m (negative: the smallest gap)",
            "rub_to_unbalance_force_ratio": "mean |rub force| / (U omega^2)",
        },
    })
}
