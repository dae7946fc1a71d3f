//! The time histories of one run as a Parquet table: one row per sample,
//! columns named with their units, zstd-compressed, with the run's
//! parameters and summary in the footer key-value metadata.

use super::IoError;
use super::parquet_write::{parquet_error, write_single_batch};
use crate::solve::rub::History;
use arrow_array::{ArrayRef, BooleanArray, Float64Array, Int32Array, RecordBatch};
use arrow_schema::{DataType, Field, Schema};
use std::path::Path;
use std::sync::Arc;

/// Version of the time-history table layout.
pub const HISTORY_SCHEMA_VERSION: &str = "1";

fn f64_column(name: &str, values: &[f64]) -> (Field, ArrayRef) {
    (
        Field::new(name, DataType::Float64, false),
        Arc::new(Float64Array::from(values.to_vec())),
    )
}

/// Write `history` to `path` atomically with `metadata` key-value pairs in
/// the footer (plus `rubgen.schema_version` and `rubgen.version`).
pub fn write_history(
    path: &Path,
    history: &History,
    metadata: &[(String, String)],
) -> Result<(), IoError> {
    let h = history;
    let mut columns = vec![
        f64_column("time_s", &h.time_s),
        f64_column("disk_x_m", &h.disk_x_m),
        f64_column("disk_y_m", &h.disk_y_m),
        f64_column("disk_vx_m_per_s", &h.disk_vx_m_per_s),
        f64_column("disk_vy_m_per_s", &h.disk_vy_m_per_s),
        f64_column("casing_x_m", &h.casing_x_m),
        f64_column("casing_y_m", &h.casing_y_m),
        f64_column("rub_fx_n", &h.rub_fx_n),
        f64_column("rub_fy_n", &h.rub_fy_n),
        f64_column("normal_force_n", &h.normal_force_n),
        f64_column("unbalance_fx_n", &h.unbalance_fx_n),
        f64_column("unbalance_fy_n", &h.unbalance_fy_n),
        f64_column("penetration_m", &h.penetration_m),
    ];
    // The foundation's motion, only for a rotor that stands on one (all
    // zero on rigid ground).
    let moving = |v: &[f64]| v.iter().any(|&x| x != 0.0);
    let foundation = [
        ("frame_x_m", &h.frame_x_m),
        ("frame_y_m", &h.frame_y_m),
        ("housing1_x_m", &h.housing_m[0][0]),
        ("housing1_y_m", &h.housing_m[0][1]),
        ("housing2_x_m", &h.housing_m[1][0]),
        ("housing2_y_m", &h.housing_m[1][1]),
    ];
    if foundation.iter().any(|(_, v)| moving(v)) {
        columns.extend(foundation.iter().map(|(name, v)| f64_column(name, v)));
    }
    let nodes: Vec<i32> = h.nodes_in_contact.iter().map(|&n| n as i32).collect();
    columns.push((
        Field::new("nodes_in_contact", DataType::Int32, false),
        Arc::new(Int32Array::from(nodes)),
    ));
    let in_contact: Vec<bool> = h.nodes_in_contact.iter().map(|&n| n > 0).collect();
    columns.push((
        Field::new("in_contact", DataType::Boolean, false),
        Arc::new(BooleanArray::from(in_contact)),
    ));
    let (fields, arrays): (Vec<Field>, Vec<ArrayRef>) = columns.into_iter().unzip();
    let schema = Arc::new(Schema::new(fields));
    let batch = RecordBatch::try_new(schema, arrays).map_err(|e| parquet_error(path, &e))?;
    let mut footer = vec![
        (
            "rubgen.schema_version".to_string(),
            HISTORY_SCHEMA_VERSION.to_string(),
        ),
        (
            "rubgen.version".to_string(),
            env!("CARGO_PKG_VERSION").to_string(),
        ),
    ];
    footer.extend_from_slice(metadata);
    write_single_batch(path, &batch, &footer)?.commit()
}
