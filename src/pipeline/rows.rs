//! The features table: one row per scenario × analysis window
//! (docs/dataset.md lists every column). [`features_schema`] is the layout, [`feature_row`] builds
//! one row in the same column order.
//!
//! Columns, in order: identifiers (`scenario_id`, `group_id`, `split`,
//! `window_idx`, `attempt`, `source_slot`, `fs_hz`, `speed_hz`, `window_start_s`); every
//! sampled parameter (SI, unit in the name) and the categorical ones
//! (`model`, `casing_boundary_condition`, `clearance_config`) and balance
//! bookkeeping; the labels of the window (`regime` + `regime_code`,
//! `rub_class` + `rub_class_code`, `rub_severity` + `rub_severity_code`, the
//! continuous labels, `whirl_direction`, `periodicity`, the largest
//! asynchronous component `async_*` and `sync_1x_amp_m`) and of the whole
//! record (`scenario_regime`, `steady_state_reached`); the measurement and
//! noise settings; every indicator per sensor.

use super::labels::{
    ASYNC_WHIRL_VALUES, CLEARANCE_CONFIG_VALUES, REGIME_VALUES, RUB_CLASS_VALUES,
    RUB_SEVERITY_VALUES, WHIRL_VALUES, periodicity_values, whirl_label,
};
use super::table::{ColumnDef, Kind, Row, TableSchema, Value, cell};
use super::window_features::feature_columns;
use crate::solve::rub::GroundTruth;
use generators::{Columns, Measurement, Recipe, Sampler, ScenarioParams, Split};

/// Version of the features-table layout (footer `rubgen.schema_version`).
/// 2: the literature's rub classes `rub_class` + `rub_class_code` and the
/// ordinal `rub_severity` + `rub_severity_code` after `regime_code`; the
/// largest asynchronous component's labels (`async_freq_hz`, `async_order`,
/// `async_amp_m`, `async_whirl_direction`) and `sync_1x_amp_m` after
/// `periodicity`; the shaft damping parameters `rotor_alpha_per_s`,
/// `rotor_beta_s`.
/// 5: `source_slot` after `attempt` (rejection balancing's `keep_any`).
pub const FEATURES_SCHEMA_VERSION: &str = "5";

/// Continuous label columns, in order (see [`label_values`]).
pub const LABEL_FLOATS: [&str; 12] = [
    "contact_fraction",
    "impacts_per_rev",
    "max_penetration_m",
    "rub_to_unbalance_force_ratio",
    "peak_rub_to_unbalance_force_ratio",
    "mean_rub_force_n",
    "peak_rub_force_n",
    "unbalance_force_n",
    "mean_nodes_in_contact",
    "forward_whirl_share",
    "max_whirl_radius_m",
    "mean_whirl_radius_m",
];

fn label_values(t: &GroundTruth) -> [f64; 12] {
    [
        t.contact_fraction,
        t.impacts_per_rev,
        t.max_penetration_m,
        t.rub_to_unbalance_force_ratio,
        t.peak_rub_to_unbalance_force_ratio,
        t.mean_rub_force_n,
        t.peak_rub_force_n,
        t.unbalance_force_n,
        t.mean_nodes_in_contact,
        t.forward_whirl_share,
        t.max_whirl_radius_m,
        t.mean_whirl_radius_m,
    ]
}

fn dict(values: &[&str]) -> Kind {
    Kind::Dict(values.iter().map(|s| s.to_string()).collect())
}

fn def(name: &str, kind: Kind) -> ColumnDef {
    ColumnDef {
        name: name.to_string(),
        kind,
    }
}

/// `split` dictionary values.
pub const SPLIT_VALUES: [&str; 3] = ["train", "validation", "test"];
/// `model` dictionary values.
pub const MODEL_VALUES: [&str; 2] = ["flexible", "rigid-ring"];
/// `casing_boundary_condition` dictionary values.
pub const BC_VALUES: [&str; 3] = ["clamped-free", "clamped-clamped", "simply-supported"];
/// Dictionary of the `mounting` column.
pub const MOUNTING_VALUES: [&str; 2] = ["rigid-ground", "pedestals-on-frame"];
/// `angle_reference` dictionary values.
pub const ANGLE_REFERENCE_VALUES: [&str; 2] = ["keyphasor", "speed"];
/// `casing_quantity` dictionary values.
pub const CASING_QUANTITY_VALUES: [&str; 2] = ["displacement", "acceleration"];

/// Numeric parameter columns (the identifier `speed_hz` excluded).
fn parameter_columns(p: &ScenarioParams) -> Vec<(String, f64)> {
    p.columns("")
        .into_iter()
        .filter(|(n, _)| n != "speed_hz")
        .collect()
}

/// The features table layout of `recipe`.
pub fn features_schema(recipe: &Recipe) -> TableSchema {
    TableSchema {
        columns: features_columns(recipe)
            .into_iter()
            .map(|(_, c)| c)
            .collect(),
    }
}

/// What a column of the features table is, for a user choosing what to
/// train on (`rubgen.column_roles` in the footer, docs/dataset.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnRole {
    /// Names a row: scenario, group, split, window.
    Identifier,
    /// A sampled or fixed scenario parameter (speed, geometry, friction, ...).
    Parameter,
    /// How the scenario was drawn (balancing stratum and target, the
    /// pre-simulation screen): no machine has it, and it tells the label.
    Sampling,
    /// Ground truth from the simulation's contact state.
    Label,
    /// How the signals were measured (sample rate, noise, sensor kind).
    Setting,
    /// An indicator computed from the noisy sensor signals, as on a real
    /// machine: what a classifier should read.
    Indicator,
}

impl ColumnRole {
    /// The role's name in the footer.
    pub fn as_str(self) -> &'static str {
        match self {
            ColumnRole::Identifier => "identifier",
            ColumnRole::Parameter => "parameter",
            ColumnRole::Sampling => "sampling",
            ColumnRole::Label => "label",
            ColumnRole::Setting => "setting",
            ColumnRole::Indicator => "indicator",
        }
    }
}

/// Each features column's role, in column order.
pub fn features_column_roles(recipe: &Recipe) -> Vec<(String, ColumnRole)> {
    features_columns(recipe)
        .into_iter()
        .map(|(r, c)| (c.name, r))
        .collect()
}

/// The features table's columns, in order, each with its role.
fn features_columns(recipe: &Recipe) -> Vec<(ColumnRole, ColumnDef)> {
    use ColumnRole::*;
    let sampler = Sampler::new(recipe);
    let (p, m) = (sampler.sample(0), sampler.measurement(0, 0));
    let per = periodicity_values();
    let floats = |names: Vec<String>| names.into_iter().map(|n| def(&n, Kind::Float64));
    let mut c: Vec<(ColumnRole, ColumnDef)> = Vec::new();
    let mut add = |role: ColumnRole, defs: Vec<ColumnDef>| {
        c.extend(defs.into_iter().map(|d| (role, d)));
    };
    add(
        Identifier,
        vec![
            def("scenario_id", Kind::Int64),
            def("group_id", Kind::Int64),
            def("split", dict(&SPLIT_VALUES)),
            def("window_idx", Kind::Int64),
            def("attempt", Kind::Int64),
            def("source_slot", Kind::Int64),
        ],
    );
    add(Setting, vec![def("fs_hz", Kind::Float64)]);
    add(Parameter, vec![def("speed_hz", Kind::Float64)]);
    add(Identifier, vec![def("window_start_s", Kind::Float64)]);
    let params = parameter_columns(&p).into_iter().map(|(n, _)| n).collect();
    add(Parameter, floats(params).collect());
    add(
        Parameter,
        vec![
            def("model", dict(&MODEL_VALUES)),
            def("casing_boundary_condition", dict(&BC_VALUES)),
            def("clearance_config", dict(&CLEARANCE_CONFIG_VALUES)),
            def("mounting", dict(&MOUNTING_VALUES)),
        ],
    );
    add(
        Sampling,
        vec![
            def("balance_stratum", Kind::Int64),
            def("balance_target", dict(&REGIME_VALUES)),
            def("linear_orbit_gap_ratio", Kind::Float64),
        ],
    );
    let mut labels = vec![
        def("regime", dict(&REGIME_VALUES)),
        def("regime_code", Kind::Int64),
        def("rub_class", dict(&RUB_CLASS_VALUES)),
        def("rub_class_code", Kind::Int64),
        def("rub_severity", dict(&RUB_SEVERITY_VALUES)),
        def("rub_severity_code", Kind::Int64),
    ];
    labels.extend(LABEL_FLOATS.iter().map(|n| def(n, Kind::Float64)));
    labels.extend([
        def("max_nodes_in_contact", Kind::Int64),
        def("whirl_direction", dict(&WHIRL_VALUES)),
        def("periodicity", Kind::Dict(per)),
        def("async_freq_hz", Kind::Float64),
        def("async_order", Kind::Float64),
        def("async_amp_m", Kind::Float64),
        def("async_whirl_direction", dict(&ASYNC_WHIRL_VALUES)),
        def("sync_1x_amp_m", Kind::Float64),
        def("scenario_regime", dict(&REGIME_VALUES)),
        def("steady_state_reached", Kind::Bool),
    ]);
    add(Label, labels);
    let mut settings: Vec<ColumnDef> =
        floats(m.columns("").into_iter().map(|(n, _)| n).collect()).collect();
    settings.extend([
        def("casing_quantity", dict(&CASING_QUANTITY_VALUES)),
        def("angle_reference", dict(&ANGLE_REFERENCE_VALUES)),
        def("clipped_samples", Kind::Int64),
    ]);
    add(Setting, settings);
    add(Indicator, floats(feature_columns(recipe)).collect());
    c
}

/// Everything one row is made of.
#[derive(Debug)]
pub struct WindowRecord<'a> {
    /// The scenario (kept candidate).
    pub params: &'a ScenarioParams,
    /// Its measurement settings.
    pub measurement: &'a Measurement,
    /// Its split.
    pub split: Split,
    /// Window number within the scenario.
    pub window_idx: usize,
    /// Simulated time of the window's first sample, s.
    pub window_start_s: f64,
    /// Labels of the window.
    pub truth: &'a GroundTruth,
    /// Labels of the solver's whole analysis window.
    pub scenario_truth: &'a GroundTruth,
    /// Solver reached steady state.
    pub steady_state_reached: bool,
    /// Keyphasor or speed reference.
    pub angle_reference: &'static str,
    /// Samples clipped by the ADCs over the record.
    pub clipped_samples: usize,
    /// Indicator columns (see [`feature_columns`]).
    pub features: Vec<(String, Option<f64>)>,
    /// Linear orbit-to-gap ratio ρ of the scenario (NaN if unknown).
    pub linear_orbit_gap_ratio: f64,
    /// The slot whose parameter stream drew the candidate (`scenario_id`
    /// unless rejection balancing kept it for another slot of its group).
    pub source_slot: u64,
}

/// One features row.
pub fn feature_row(r: &WindowRecord) -> Row {
    let p = r.params;
    let mut row: Row = vec![
        ("scenario_id".into(), cell::i(p.scenario_index as i64)),
        ("group_id".into(), cell::i(p.group_id as i64)),
        ("split".into(), cell::cat(r.split.as_str())),
        ("window_idx".into(), cell::i(r.window_idx as i64)),
        ("attempt".into(), cell::i(i64::from(p.attempt))),
        ("source_slot".into(), cell::i(r.source_slot as i64)),
        ("fs_hz".into(), cell::f(r.measurement.sample_rate_hz)),
        ("speed_hz".into(), cell::f(p.speed_hz)),
        ("window_start_s".into(), cell::f(r.window_start_s)),
    ];
    row.extend(
        parameter_columns(p)
            .into_iter()
            .map(|(n, v)| (n, cell::f(v))),
    );
    for (n, v) in p.categorical_columns() {
        row.push((n.to_string(), cell::cat(v)));
    }
    row.push((
        "balance_stratum".into(),
        Value::Int(p.balance_stratum.map(i64::from)),
    ));
    row.push((
        "balance_target".into(),
        Value::Cat(p.balance_target.clone()),
    ));
    row.push((
        "linear_orbit_gap_ratio".into(),
        Value::Float(
            r.linear_orbit_gap_ratio
                .is_finite()
                .then_some(r.linear_orbit_gap_ratio),
        ),
    ));
    let t = r.truth;
    row.push(("regime".into(), cell::cat(t.regime.as_str())));
    row.push(("regime_code".into(), cell::i(t.regime.code())));
    row.push(("rub_class".into(), cell::cat(t.rub_class.as_str())));
    row.push(("rub_class_code".into(), cell::i(t.rub_class.code())));
    row.push(("rub_severity".into(), cell::cat(t.rub_severity.as_str())));
    row.push(("rub_severity_code".into(), cell::i(t.rub_severity.code())));
    row.extend(
        LABEL_FLOATS
            .iter()
            .zip(label_values(t))
            .map(|(n, v)| (n.to_string(), cell::f(v))),
    );
    row.push((
        "max_nodes_in_contact".into(),
        cell::i(i64::from(t.max_nodes_in_contact)),
    ));
    row.push(("whirl_direction".into(), cell::cat(whirl_label(t))));
    row.push(("periodicity".into(), cell::cat(&t.periodicity.label())));
    let a = &t.async_component;
    row.push(("async_freq_hz".into(), Value::Float(a.freq_hz)));
    row.push(("async_order".into(), Value::Float(a.order)));
    row.push(("async_amp_m".into(), cell::f(a.amp_m)));
    row.push((
        "async_whirl_direction".into(),
        cell::cat(a.direction_label()),
    ));
    row.push(("sync_1x_amp_m".into(), cell::f(a.sync_amp_m)));
    row.push((
        "scenario_regime".into(),
        cell::cat(r.scenario_truth.regime.as_str()),
    ));
    row.push((
        "steady_state_reached".into(),
        Value::Bool(r.steady_state_reached),
    ));
    row.extend(
        r.measurement
            .columns("")
            .into_iter()
            .map(|(n, v)| (n, cell::f(v))),
    );
    let q = match r.measurement.casing_quantity {
        generators::CasingQuantity::Displacement => "displacement",
        generators::CasingQuantity::Acceleration => "acceleration",
    };
    row.push(("casing_quantity".into(), cell::cat(q)));
    row.push(("angle_reference".into(), cell::cat(r.angle_reference)));
    row.push(("clipped_samples".into(), cell::i(r.clipped_samples as i64)));
    row.extend(
        r.features
            .iter()
            .map(|(n, v)| (n.clone(), Value::Float(*v))),
    );
    row
}
