//! A small column table written to Parquet (zstd, footer key-value
//! metadata) through an [`AtomicFile`], left uncommitted so that a caller
//! writing several files can commit them together once all are encoded.

use super::parquet_write::{parquet_error, write_single_batch};
use super::{AtomicFile, IoError};
use arrow_array::{ArrayRef, BooleanArray, Float64Array, Int64Array, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema};
use std::path::Path;
use std::sync::Arc;

/// One column's values (`Opt*`: nullable).
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// Non-null floats.
    F64(Vec<f64>),
    /// Nullable floats.
    OptF64(Vec<Option<f64>>),
    /// Non-null integers.
    I64(Vec<i64>),
    /// Nullable integers.
    OptI64(Vec<Option<i64>>),
    /// Nullable booleans.
    OptBool(Vec<Option<bool>>),
    /// Non-null strings.
    Str(Vec<String>),
    /// Nullable strings.
    OptStr(Vec<Option<String>>),
}

impl Column {
    fn field_and_array(self, name: &str) -> (Field, ArrayRef) {
        let (dtype, nullable, array): (DataType, bool, ArrayRef) = match self {
            Column::F64(v) => (DataType::Float64, false, Arc::new(Float64Array::from(v))),
            Column::OptF64(v) => (DataType::Float64, true, Arc::new(Float64Array::from(v))),
            Column::I64(v) => (DataType::Int64, false, Arc::new(Int64Array::from(v))),
            Column::OptI64(v) => (DataType::Int64, true, Arc::new(Int64Array::from(v))),
            Column::OptBool(v) => (DataType::Boolean, true, Arc::new(BooleanArray::from(v))),
            Column::Str(v) => (DataType::Utf8, false, Arc::new(StringArray::from(v))),
            Column::OptStr(v) => (DataType::Utf8, true, Arc::new(StringArray::from(v))),
        };
        (Field::new(name, dtype, nullable), array)
    }
}

/// Encode `columns` (equal lengths) with `metadata` in the footer into the
/// temporary file of `path`; commit the returned file to publish it.
pub fn write_table_uncommitted(
    path: &Path,
    columns: Vec<(&str, Column)>,
    metadata: &[(String, String)],
) -> Result<AtomicFile, IoError> {
    let (fields, arrays): (Vec<Field>, Vec<ArrayRef>) = columns
        .into_iter()
        .map(|(name, c)| c.field_and_array(name))
        .unzip();
    let schema = Arc::new(Schema::new(fields));
    let batch = RecordBatch::try_new(schema, arrays).map_err(|e| parquet_error(path, &e))?;
    let mut footer = metadata.to_vec();
    footer.push((
        "rubgen.version".into(),
        env!("CARGO_PKG_VERSION").to_string(),
    ));
    write_single_batch(path, &batch, &footer)
}
