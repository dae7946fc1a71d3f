//! The optional waveform table (docs/dataset.md): one row per scenario
//! × analysis window with the recorded channels as fixed-size `float32`
//! lists (disk probes A and B, each casing sensor; null for a casing node
//! the solver did not record) and the keyphasor pulse sample indices
//! within the window (a variable-length `int32` list).

use super::rows::SPLIT_VALUES;
use super::table::{ColumnDef, Kind, Row, TableSchema, Value, cell};
use super::window_features::{casing_prefix, casing_unit};
use generators::{Recipe, ScenarioParams, Split};

fn col(name: &str, kind: Kind) -> ColumnDef {
    ColumnDef {
        name: name.into(),
        kind,
    }
}

/// Column of the casing sensor at `node`.
fn casing_column(node: usize, recipe: &Recipe) -> String {
    let prefix = casing_prefix(node);
    format!(
        "{}{}",
        prefix.trim_end_matches('_'),
        format_args!("_{}", casing_unit(recipe.sensors.casing_quantity))
    )
}

/// The waveform table layout of `recipe`.
pub fn waveforms_schema(recipe: &Recipe) -> TableSchema {
    let n = recipe.output_plan().window_samples;
    let mut c = vec![
        col("scenario_id", Kind::Int64),
        col("group_id", Kind::Int64),
        col(
            "split",
            Kind::Dict(SPLIT_VALUES.iter().map(|s| s.to_string()).collect()),
        ),
        col("window_idx", Kind::Int64),
        col("fs_hz", Kind::Float64),
        col("speed_hz", Kind::Float64),
        col("disk_a_m", Kind::F32List(n)),
        col("disk_b_m", Kind::F32List(n)),
    ];
    for &node in &recipe.sensors.casing_nodes {
        c.push(col(&casing_column(node, recipe), Kind::F32List(n)));
    }
    c.push(col("keyphasor_samples", Kind::I32List));
    TableSchema { columns: c }
}

/// One window's signals.
#[derive(Debug)]
pub struct WindowSignals<'a> {
    /// Disk probe A.
    pub disk_a_m: &'a [f64],
    /// Disk probe B.
    pub disk_b_m: &'a [f64],
    /// `(node, signal or None)` per casing sensor of the recipe.
    pub casing: Vec<(usize, Option<&'a [f64]>)>,
    /// Keyphasor pulses, samples from the window start.
    pub keyphasor: Vec<i32>,
}

fn f32s(x: &[f64]) -> Value {
    Value::F32s(Some(x.iter().map(|&v| v as f32).collect()))
}

/// One waveform row.
pub fn waveform_row(
    recipe: &Recipe,
    p: &ScenarioParams,
    split: Split,
    window_idx: usize,
    w: &WindowSignals,
) -> Row {
    let mut row: Row = vec![
        ("scenario_id".into(), cell::i(p.scenario_index as i64)),
        ("group_id".into(), cell::i(p.group_id as i64)),
        ("split".into(), cell::cat(split.as_str())),
        ("window_idx".into(), cell::i(window_idx as i64)),
        ("fs_hz".into(), cell::f(recipe.output.sample_rate_hz)),
        ("speed_hz".into(), cell::f(p.speed_hz)),
        ("disk_a_m".into(), f32s(w.disk_a_m)),
        ("disk_b_m".into(), f32s(w.disk_b_m)),
    ];
    for (node, s) in &w.casing {
        let v = s.map_or(Value::F32s(None), f32s);
        row.push((casing_column(*node, recipe), v));
    }
    row.push(("keyphasor_samples".into(), Value::I32s(w.keyphasor.clone())));
    row
}
