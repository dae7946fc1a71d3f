//! The one Parquet reader: a file opened with its footer (key-value
//! metadata and schema) known, then its record batches, all columns or a
//! projection. The dataset assembler, the table reader, the indicator
//! benchmark and the `features` command's input all read through it; each
//! turns [`ParquetReadError`] into its own error.

use super::IoError;
use arrow_array::RecordBatch;
use arrow_schema::SchemaRef;
use parquet::arrow::ProjectionMask;
use parquet::arrow::arrow_reader::{ParquetRecordBatchReader, ParquetRecordBatchReaderBuilder};
use std::collections::BTreeMap;
use std::fs::File;
use std::path::{Path, PathBuf};

/// Why a Parquet file could not be read; each variant keeps the path and
/// the underlying message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParquetReadError {
    /// The file could not be opened.
    #[error("{path}: cannot open: {message}")]
    Open {
        /// The file.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The footer could not be read: not a Parquet file.
    #[error("{path}: not a readable Parquet file: {message}")]
    NotParquet {
        /// The file.
        path: String,
        /// The decoder's message.
        message: String,
    },
    /// The batch reader could not be set up (e.g. a bad projection).
    #[error("{path}: cannot set up the Parquet reader: {message}")]
    Reader {
        /// The file.
        path: String,
        /// The decoder's message.
        message: String,
    },
    /// A record batch could not be decoded.
    #[error("{path}: cannot decode Parquet data: {message}")]
    Decode {
        /// The file.
        path: String,
        /// The decoder's message.
        message: String,
    },
}

impl ParquetReadError {
    /// The file involved.
    pub fn path(&self) -> &str {
        match self {
            ParquetReadError::Open { path, .. }
            | ParquetReadError::NotParquet { path, .. }
            | ParquetReadError::Reader { path, .. }
            | ParquetReadError::Decode { path, .. } => path,
        }
    }

    /// The underlying message (operating system or decoder).
    pub fn message(&self) -> &str {
        match self {
            ParquetReadError::Open { message, .. }
            | ParquetReadError::NotParquet { message, .. }
            | ParquetReadError::Reader { message, .. }
            | ParquetReadError::Decode { message, .. } => message,
        }
    }
}

impl From<ParquetReadError> for IoError {
    /// A file that cannot be opened is a file error, anything else a
    /// Parquet error.
    fn from(e: ParquetReadError) -> Self {
        match e {
            ParquetReadError::Open { path, message } => IoError::File { path, message },
            other => IoError::Parquet {
                path: other.path().to_string(),
                message: other.message().to_string(),
            },
        }
    }
}

/// A Parquet file opened for reading: footer known, batches not read yet.
pub struct ParquetFile {
    path: PathBuf,
    builder: ParquetRecordBatchReaderBuilder<File>,
}

impl std::fmt::Debug for ParquetFile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ParquetFile({})", self.path.display())
    }
}

impl ParquetFile {
    /// Opens `path` and reads its footer.
    pub fn open(path: &Path) -> Result<Self, ParquetReadError> {
        let file = File::open(path).map_err(|e| ParquetReadError::Open {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let builder = ParquetRecordBatchReaderBuilder::try_new(file).map_err(|e| {
            ParquetReadError::NotParquet {
                path: path.display().to_string(),
                message: e.to_string(),
            }
        })?;
        Ok(ParquetFile {
            path: path.to_path_buf(),
            builder,
        })
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The Arrow schema of the file.
    pub fn schema(&self) -> &SchemaRef {
        self.builder.schema()
    }

    /// The footer's key-value metadata (keys without a value left out).
    pub fn footer(&self) -> BTreeMap<String, String> {
        self.builder
            .metadata()
            .file_metadata()
            .key_value_metadata()
            .map(|kv| {
                kv.iter()
                    .filter_map(|e| e.value.clone().map(|v| (e.key.clone(), v)))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// The footer value of `key`, if present.
    pub fn footer_value(&self, key: &str) -> Option<String> {
        let kv = self
            .builder
            .metadata()
            .file_metadata()
            .key_value_metadata()?;
        kv.iter()
            .find(|k| k.key == key)
            .and_then(|k| k.value.clone())
    }

    /// The record batches of every column.
    pub fn batches(self) -> Result<Batches, ParquetReadError> {
        let reader = self.builder.build().map_err(|e| ParquetReadError::Reader {
            path: self.path.display().to_string(),
            message: e.to_string(),
        });
        Ok(Batches {
            path: self.path,
            reader: reader?,
        })
    }

    /// The record batches of the top-level columns at `indices` (schema
    /// order) only.
    pub fn batches_of(mut self, indices: Vec<usize>) -> Result<Batches, ParquetReadError> {
        let mask = ProjectionMask::roots(self.builder.parquet_schema(), indices);
        self.builder = self.builder.with_projection(mask);
        self.batches()
    }

    /// Every record batch of every column.
    pub fn read_all(self) -> Result<Vec<RecordBatch>, ParquetReadError> {
        self.batches()?.collect()
    }
}

/// The record batches of a [`ParquetFile`], decoded one at a time.
pub struct Batches {
    path: PathBuf,
    reader: ParquetRecordBatchReader,
}

impl Iterator for Batches {
    type Item = Result<RecordBatch, ParquetReadError>;

    fn next(&mut self) -> Option<Self::Item> {
        let batch = self.reader.next()?;
        Some(batch.map_err(|e| ParquetReadError::Decode {
            path: self.path.display().to_string(),
            message: e.to_string(),
        }))
    }
}
