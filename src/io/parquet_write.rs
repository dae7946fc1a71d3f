//! The one writer set-up of rubgen's Parquet files: zstd at its default
//! level, dictionary encoding, the footer key-value metadata, optionally a
//! fixed row-group size, written into an [`AtomicFile`].

use super::{AtomicFile, IoError};
use arrow_array::RecordBatch;
use arrow_schema::SchemaRef;
use parquet::arrow::ArrowWriter;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use std::fs::File;
use std::path::Path;

/// The Parquet encoder's error at `path`.
pub(super) fn parquet_error(path: &Path, e: &dyn std::fmt::Display) -> IoError {
    IoError::Parquet {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Writer properties: zstd, dictionary encoding, `metadata` in the footer
/// in this order, and row groups of at most `row_group_rows` rows (`None`:
/// the Parquet default).
fn writer_properties(
    metadata: &[(String, String)],
    row_group_rows: Option<usize>,
) -> WriterProperties {
    let kv: Vec<KeyValue> = metadata
        .iter()
        .map(|(k, v)| KeyValue::new(k.clone(), v.clone()))
        .collect();
    let builder = WriterProperties::builder()
        .set_compression(Compression::ZSTD(ZstdLevel::default()))
        .set_dictionary_enabled(true)
        .set_key_value_metadata(Some(kv));
    match row_group_rows {
        Some(n) => builder.set_max_row_group_row_count(Some(n)),
        None => builder,
    }
    .build()
}

/// Starts `path` (as a temporary file beside it) with `schema`, the footer
/// `metadata` and row groups of at most `row_group_rows` rows (`None`: the
/// Parquet default); commit the [`AtomicFile`] once the writer is closed.
pub(super) fn create_writer(
    path: &Path,
    schema: SchemaRef,
    metadata: &[(String, String)],
    row_group_rows: Option<usize>,
) -> Result<(AtomicFile, ArrowWriter<File>), IoError> {
    let props = writer_properties(metadata, row_group_rows);
    let (atomic, file) = AtomicFile::create(path)?;
    let writer =
        ArrowWriter::try_new(file, schema, Some(props)).map_err(|e| parquet_error(path, &e))?;
    Ok((atomic, writer))
}

/// Encodes `batch` with the footer `metadata` into the temporary file of
/// `path`, closed but uncommitted: commit it to publish the file.
pub(super) fn write_single_batch(
    path: &Path,
    batch: &RecordBatch,
    metadata: &[(String, String)],
) -> Result<AtomicFile, IoError> {
    let (atomic, mut writer) = create_writer(path, batch.schema(), metadata, None)?;
    writer.write(batch).map_err(|e| parquet_error(path, &e))?;
    writer.close().map_err(|e| parquet_error(path, &e))?;
    Ok(atomic)
}
