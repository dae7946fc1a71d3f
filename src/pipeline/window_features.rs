//! The indicators of one analysis window, per sensor, with the unit in
//! every column name.
//!
//! * Disk probes A and B form the feature stage's x/y pair: channel
//!   indicators become `disk_a_…` / `disk_b_…`, pair indicators `disk_…`.
//! * Each casing sensor is one channel: its channel indicators become
//!   `casing_nodeNN_…` (the pair indicators of a single channel mean
//!   nothing and are left out).
//! * Each bearing-housing accelerometer (with
//!   `sensors.housing_accelerometers`) likewise: `housingB_…` for bearing B
//!   (1, 2), in m/s².
//!
//! Indicators in "signal units" get the sensor's unit appended (`_m`, or
//! `_m_per_s2` for casing accelerometers). A window whose signal the
//! feature stage refuses (a constant casing signal of a rigid ring out of
//! contact, for example) has nulls in that sensor's columns.

use features::feature_set::SIGNAL_UNITS;
use features::{AngleReference, FeatureDef, FeatureExtractor, Scope, expanded_features};
use generators::{CasingQuantity, Recipe};

/// Fewest keyphasor pulses in a window for the keyphasor reference (12
/// whole revolutions); with fewer, the nominal speed is used.
pub const MIN_KEYPHASOR_PULSES: usize = 13;

/// Unit suffix of a casing sensor's signal.
pub fn casing_unit(q: CasingQuantity) -> &'static str {
    q.unit()
}

fn with_unit(name: &str, def: &FeatureDef, unit: &str) -> String {
    if def.unit == SIGNAL_UNITS {
        format!("{name}_{unit}")
    } else {
        name.to_string()
    }
}

/// Disk column name of a feature-stage output name.
fn disk_name(name: &str, def: &FeatureDef) -> String {
    let base = if let Some(r) = name.strip_prefix("x_") {
        format!("disk_a_{r}")
    } else if let Some(r) = name.strip_prefix("y_") {
        format!("disk_b_{r}")
    } else {
        format!("disk_{name}")
    };
    with_unit(&base, def, "m")
}

/// Column prefix of the casing sensor at ring node `node`.
pub fn casing_prefix(node: usize) -> String {
    format!("casing_node{node:02}_")
}

/// Column prefix of the accelerometer on bearing `bearing`'s housing (1-based).
pub fn housing_prefix(bearing: usize) -> String {
    format!("housing{bearing}_")
}

/// Unit suffix of the housing accelerometers.
const HOUSING_UNIT: &str = "m_per_s2";

/// Bearings whose housings carry an accelerometer in `recipe` (1-based):
/// the first two bearings, when `sensors.housing_accelerometers` is on.
pub fn housing_bearings(recipe: &Recipe) -> Vec<usize> {
    if recipe.sensors.housing_accelerometers {
        vec![1, 2]
    } else {
        Vec::new()
    }
}

/// The single-channel features (`x_…` channel-scope definitions) under the
/// column prefix `prefix` in `unit`, with their definitions.
fn channel_defs<'a>(
    defs: &'a [(String, &'a FeatureDef)],
    prefix: &'a str,
    unit: &'a str,
) -> impl Iterator<Item = (usize, String, &'a FeatureDef)> + 'a {
    defs.iter()
        .enumerate()
        .filter(|(_, (n, d))| d.scope == Scope::Channel && n.starts_with("x_"))
        .map(move |(k, (n, d))| (k, with_unit(&format!("{prefix}{}", &n[2..]), d, unit), *d))
}

/// Every feature column of `recipe`'s rows, in order.
pub fn feature_columns(recipe: &Recipe) -> Vec<String> {
    let defs = expanded_features();
    let mut out: Vec<String> = defs.iter().map(|(n, d)| disk_name(n, d)).collect();
    let channels = channel_prefixes(recipe);
    for (prefix, unit) in &channels {
        out.extend(channel_defs(&defs, prefix, unit).map(|(_, name, _)| name));
    }
    out
}

/// The single-channel sensors of `recipe`, in column order: each casing
/// sensor, then each housing accelerometer, as (column prefix, unit).
fn channel_prefixes(recipe: &Recipe) -> Vec<(String, &'static str)> {
    let unit = casing_unit(recipe.sensors.casing_quantity);
    let casing = recipe
        .sensors
        .casing_nodes
        .iter()
        .map(|&node| (casing_prefix(node), unit));
    let housing = housing_bearings(recipe)
        .into_iter()
        .map(|b| (housing_prefix(b), HOUSING_UNIT));
    casing.chain(housing).collect()
}

/// Feature definitions as JSON (name → unit, scope, formula), with the
/// analysis settings: the footer's `rubgen.feature_definitions`.
pub fn definitions_json(recipe: &Recipe) -> serde_json::Value {
    let defs = expanded_features();
    let describe = |d: &FeatureDef, unit: &str| {
        serde_json::json!({
            "unit": if d.unit == SIGNAL_UNITS { unit } else { d.unit },
            "scope": match d.scope { Scope::Channel => "channel", Scope::Pair => "pair" },
            "definition": d.definition,
        })
    };
    let mut map = serde_json::Map::new();
    for (n, d) in &defs {
        map.insert(disk_name(n, d), describe(d, "m"));
    }
    for (prefix, unit) in &channel_prefixes(recipe) {
        let shown = unit.replace("_per_", "/");
        for (_, name, d) in channel_defs(&defs, prefix, unit) {
            map.insert(name, describe(d, &shown));
        }
    }
    let plan = recipe.output_plan();
    serde_json::json!({
        "analysis": features::feature_set::ANALYSIS,
        "window_s": recipe.output.window_s,
        "window_samples": plan.window_samples,
        "sample_rate_hz": recipe.output.sample_rate_hz,
        "resolution_hz": 1.0 / recipe.output.window_s,
        "angle_reference": format!("keyphasor pulses when recorded and >= {MIN_KEYPHASOR_PULSES} in the window, else the nominal speed"),
        "disk_probes": "disk_a = probe at disk_probe_angle_rad, disk_b = probe at +90 degrees (the feature stage's x and y)",
        "features": serde_json::Value::Object(map),
    })
}

/// The angle reference of a window: keyphasor pulses (sample indices
/// relative to the window start) when there are enough, else the speed.
pub fn reference(pulses: &[f64], speed_hz: f64) -> AngleReference<'_> {
    if pulses.len() >= MIN_KEYPHASOR_PULSES {
        AngleReference::Keyphasor {
            pulse_samples: pulses,
        }
    } else {
        AngleReference::Speed { speed_hz }
    }
}

/// Disk features of one window: `(column, value or null)`.
pub fn disk_features(
    ex: &mut FeatureExtractor,
    a: &[f64],
    b: &[f64],
    fs_hz: f64,
    reference: AngleReference<'_>,
) -> Vec<(String, Option<f64>)> {
    let defs = expanded_features();
    let values = ex.compute(a, b, fs_hz, reference).ok();
    defs.iter()
        .enumerate()
        .map(|(k, (n, d))| (disk_name(n, d), values.as_ref().map(|v| v.entries[k].1)))
        .collect()
}

/// Features of the casing sensor at `node` for one window; `signal` is
/// `None` when the solver did not record that node.
pub fn casing_features(
    ex: &mut FeatureExtractor,
    node: usize,
    unit: &str,
    signal: Option<&[f64]>,
    fs_hz: f64,
    reference: AngleReference<'_>,
) -> Vec<(String, Option<f64>)> {
    channel_features(ex, &casing_prefix(node), unit, signal, fs_hz, reference)
}

/// The single-channel features of one window of `signal` under the column
/// prefix `prefix` in `unit` (nulls when `signal` is `None` or refused).
fn channel_features(
    ex: &mut FeatureExtractor,
    prefix: &str,
    unit: &str,
    signal: Option<&[f64]>,
    fs_hz: f64,
    reference: AngleReference<'_>,
) -> Vec<(String, Option<f64>)> {
    let defs = expanded_features();
    let values = signal.and_then(|s| ex.compute(s, s, fs_hz, reference).ok());
    channel_defs(&defs, prefix, unit)
        .map(|(k, name, _)| (name, values.as_ref().map(|v| v.entries[k].1)))
        .collect()
}

/// Features of the accelerometer on bearing `bearing`'s housing for one
/// window (m/s²).
pub fn housing_features(
    ex: &mut FeatureExtractor,
    bearing: usize,
    signal: &[f64],
    fs_hz: f64,
    reference: AngleReference<'_>,
) -> Vec<(String, Option<f64>)> {
    let prefix = housing_prefix(bearing);
    channel_features(ex, &prefix, HOUSING_UNIT, Some(signal), fs_hz, reference)
}
