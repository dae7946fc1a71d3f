//! The dataset's Parquet files: zstd, Parquet dictionary encoding (and
//! Arrow dictionary columns for categoricals), footer key-value metadata,
//! row groups streamed one batch at a time so memory stays flat, written
//! under a temporary name and renamed into place when complete.

use super::parquet_read::ParquetFile;
use super::parquet_write::{create_writer, parquet_error};
use super::{AtomicFile, IoError};
use arrow_array::RecordBatch;
use arrow_schema::SchemaRef;
use parquet::arrow::ArrowWriter;
use std::fs::File;
use std::path::{Path, PathBuf};

/// Rows per row group. Row groups are cut at this size whatever the
/// batches written: memory holds at most one row group of rows, and the
/// footer (which Parquet keeps in memory until the file is closed: one
/// metadata entry per row group and column) grows by one entry per 4096
/// rows rather than per batch.
pub const ROW_GROUP_ROWS: usize = 4096;

/// A Parquet file being written in row groups of [`ROW_GROUP_ROWS`].
pub struct DatasetWriter {
    atomic: AtomicFile,
    writer: ArrowWriter<File>,
    path: PathBuf,
    rows: usize,
}

impl std::fmt::Debug for DatasetWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "DatasetWriter({}, {} rows)",
            self.path.display(),
            self.rows
        )
    }
}

impl DatasetWriter {
    /// Starts `path` (as a temporary file beside it) with `schema` and the
    /// footer `metadata`.
    pub fn create(
        path: &Path,
        schema: SchemaRef,
        metadata: &[(String, String)],
    ) -> Result<Self, IoError> {
        let (atomic, writer) = create_writer(path, schema, metadata, Some(ROW_GROUP_ROWS))?;
        Ok(DatasetWriter {
            atomic,
            writer,
            path: path.to_path_buf(),
            rows: 0,
        })
    }

    /// Appends `batch` (a row group is written each time
    /// [`ROW_GROUP_ROWS`] rows are buffered).
    pub fn write(&mut self, batch: &RecordBatch) -> Result<(), IoError> {
        if batch.num_rows() == 0 {
            return Ok(());
        }
        self.writer
            .write(batch)
            .map_err(|e| parquet_error(&self.path, &e))?;
        self.rows += batch.num_rows();
        Ok(())
    }

    /// Closes the file and renames it into place; returns its row count.
    pub fn finish(self) -> Result<usize, IoError> {
        let file = self
            .writer
            .into_inner()
            .map_err(|e| parquet_error(&self.path, &e))?;
        file.sync_all().map_err(|e| IoError::File {
            path: self.path.display().to_string(),
            message: e.to_string(),
        })?;
        self.atomic.commit()?;
        Ok(self.rows)
    }
}

/// Every record batch of a Parquet file.
pub fn read_batches(path: &Path) -> Result<Vec<RecordBatch>, IoError> {
    Ok(ParquetFile::open(path)?.read_all()?)
}

/// Writes `batch` to `path` atomically in one go.
pub fn write_batch(
    path: &Path,
    batch: &RecordBatch,
    metadata: &[(String, String)],
) -> Result<usize, IoError> {
    let mut w = DatasetWriter::create(path, batch.schema(), metadata)?;
    w.write(batch)?;
    w.finish()
}
