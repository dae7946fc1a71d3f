//! Reading back the small column tables rubgen writes (time histories,
//! sweep tables): every column of a Parquet file plus its footer
//! key-value metadata, with typed column access that names the file and
//! the column when something is missing.

use super::parquet_read::{ParquetFile, ParquetReadError};
use arrow_array::{Array, BooleanArray, Float64Array, Int32Array, Int64Array, StringArray};
use arrow_schema::DataType;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Why a table could not be read or lacks a column.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableReadError {
    /// The file could not be opened.
    #[error("{path}: cannot open: {message}")]
    Open {
        /// The file.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// The file is not a readable Parquet file.
    #[error("{path}: not a readable Parquet file: {message}")]
    NotParquet {
        /// The file.
        path: String,
        /// The decoder's message.
        message: String,
    },
    /// A required column is absent.
    #[error("{path}: no column `{column}` (columns: {found})")]
    MissingColumn {
        /// The file.
        path: String,
        /// The column looked for.
        column: String,
        /// The columns the file has.
        found: String,
    },
    /// A column has another type than expected.
    #[error("{path}: column `{column}` is {found}, expected {expected}")]
    WrongType {
        /// The file.
        path: String,
        /// The column.
        column: String,
        /// Its type.
        found: String,
        /// The type expected.
        expected: &'static str,
    },
}

/// One column's values, nulls kept as `None` (NaN for floats).
#[derive(Debug, Clone, PartialEq)]
enum Values {
    F64(Vec<f64>),
    I64(Vec<i64>),
    Bool(Vec<bool>),
    Str(Vec<Option<String>>),
    Other(String),
}

/// A whole Parquet table in memory with its footer metadata.
#[derive(Debug, Clone)]
pub struct Table {
    path: PathBuf,
    columns: BTreeMap<String, Values>,
    /// Footer key-value metadata.
    pub metadata: BTreeMap<String, String>,
    rows: usize,
}

/// Read every column of `path` (float, integer, boolean and string columns;
/// others are kept by name only).
pub fn read_table(path: &Path) -> Result<Table, TableReadError> {
    let file = ParquetFile::open(path)?;
    let metadata = file.footer();
    let schema = file.schema().clone();
    let mut columns: BTreeMap<String, Values> = schema
        .fields()
        .iter()
        .map(|f| (f.name().clone(), empty_values(f.data_type())))
        .collect();
    let mut rows = 0;
    for batch in file.batches()? {
        let batch = batch?;
        rows += batch.num_rows();
        for (field, array) in schema.fields().iter().zip(batch.columns()) {
            if let Some(values) = columns.get_mut(field.name()) {
                append(values, array.as_ref());
            }
        }
    }
    Ok(Table {
        path: path.to_path_buf(),
        columns,
        metadata,
        rows,
    })
}

impl From<ParquetReadError> for TableReadError {
    /// Anything but a file that cannot be opened reads as "not a readable
    /// Parquet file".
    fn from(e: ParquetReadError) -> Self {
        match e {
            ParquetReadError::Open { path, message } => TableReadError::Open { path, message },
            other => TableReadError::NotParquet {
                path: other.path().to_string(),
                message: other.message().to_string(),
            },
        }
    }
}

fn empty_values(t: &DataType) -> Values {
    match t {
        DataType::Float64 => Values::F64(Vec::new()),
        DataType::Int64 | DataType::Int32 => Values::I64(Vec::new()),
        DataType::Boolean => Values::Bool(Vec::new()),
        DataType::Utf8 => Values::Str(Vec::new()),
        other => Values::Other(other.to_string()),
    }
}

fn append(values: &mut Values, array: &dyn Array) {
    let any = array.as_any();
    let valid = |i: usize| array.is_valid(i);
    match values {
        Values::F64(v) => {
            if let Some(a) = any.downcast_ref::<Float64Array>() {
                v.extend((0..a.len()).map(|i| if valid(i) { a.value(i) } else { f64::NAN }));
            }
        }
        Values::I64(v) => {
            if let Some(a) = any.downcast_ref::<Int64Array>() {
                v.extend((0..a.len()).map(|i| a.value(i)));
            } else if let Some(a) = any.downcast_ref::<Int32Array>() {
                v.extend((0..a.len()).map(|i| i64::from(a.value(i))));
            }
        }
        Values::Bool(v) => {
            if let Some(a) = any.downcast_ref::<BooleanArray>() {
                v.extend((0..a.len()).map(|i| valid(i) && a.value(i)));
            }
        }
        Values::Str(v) => {
            if let Some(a) = any.downcast_ref::<StringArray>() {
                v.extend((0..a.len()).map(|i| valid(i).then(|| a.value(i).to_string())));
            }
        }
        Values::Other(_) => {}
    }
}

impl Table {
    /// The file the table was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// True when the table has a column of this name.
    pub fn has(&self, name: &str) -> bool {
        self.columns.contains_key(name)
    }

    fn get(&self, name: &str) -> Result<&Values, TableReadError> {
        self.columns
            .get(name)
            .ok_or_else(|| TableReadError::MissingColumn {
                path: self.path.display().to_string(),
                column: name.to_string(),
                found: self.columns.keys().cloned().collect::<Vec<_>>().join(", "),
            })
    }

    fn wrong_type(&self, name: &str, v: &Values, expected: &'static str) -> TableReadError {
        let found = match v {
            Values::F64(_) => "float64".to_string(),
            Values::I64(_) => "integer".to_string(),
            Values::Bool(_) => "boolean".to_string(),
            Values::Str(_) => "string".to_string(),
            Values::Other(t) => t.clone(),
        };
        TableReadError::WrongType {
            path: self.path.display().to_string(),
            column: name.to_string(),
            found,
            expected,
        }
    }

    /// A float column (nulls read as NaN).
    pub fn f64s(&self, name: &str) -> Result<&[f64], TableReadError> {
        match self.get(name)? {
            Values::F64(v) => Ok(v),
            other => Err(self.wrong_type(name, other, "float64")),
        }
    }

    /// An integer column.
    pub fn i64s(&self, name: &str) -> Result<&[i64], TableReadError> {
        match self.get(name)? {
            Values::I64(v) => Ok(v),
            other => Err(self.wrong_type(name, other, "integer")),
        }
    }

    /// A boolean column (nulls read as false).
    pub fn bools(&self, name: &str) -> Result<&[bool], TableReadError> {
        match self.get(name)? {
            Values::Bool(v) => Ok(v),
            other => Err(self.wrong_type(name, other, "boolean")),
        }
    }

    /// A string column (nulls as `None`).
    pub fn strs(&self, name: &str) -> Result<&[Option<String>], TableReadError> {
        match self.get(name)? {
            Values::Str(v) => Ok(v),
            other => Err(self.wrong_type(name, other, "string")),
        }
    }
}
