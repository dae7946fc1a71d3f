//! Errors of the plot module.

use crate::io::{IoError, TableReadError};

/// Why a picture could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The output path's extension names no supported format.
    #[error("{path}: unknown picture format: expected a .png or .svg file name")]
    UnknownFormat {
        /// The output path.
        path: String,
    },
    /// An option is outside its range.
    #[error("{name} = {value} is not allowed: expected {allowed}")]
    InvalidOption {
        /// The option.
        name: String,
        /// The offending value.
        value: String,
        /// The allowed range.
        allowed: String,
    },
    /// The input could not be read as a table.
    #[error(transparent)]
    Table(#[from] TableReadError),
    /// The input is a Parquet file, but not one rubgen wrote.
    #[error("{path} is not a rubgen output: {reason}")]
    NotRubgenOutput {
        /// The input path.
        path: String,
        /// What is missing or wrong.
        reason: String,
    },
    /// The input lacks the data this kind of plot needs.
    #[error("`{kind}` cannot be drawn from {path}: {missing}")]
    MissingData {
        /// The plot kind.
        kind: String,
        /// The input path.
        path: String,
        /// What the kind needs and the file lacks.
        missing: String,
    },
    /// The output file could not be written.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The drawing library failed.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

impl PlotError {
    /// True when the error is caused by the user's input (exit code 2):
    /// bad options, unreadable or foreign input, data the kind needs but
    /// the file lacks, an unwritable output path.
    pub fn is_invalid_input(&self) -> bool {
        !matches!(self, PlotError::Draw(_) | PlotError::Encode(_))
    }
}

impl<E: std::error::Error + Send + Sync> From<plotters::drawing::DrawingAreaErrorKind<E>>
    for PlotError
{
    fn from(e: plotters::drawing::DrawingAreaErrorKind<E>) -> Self {
        PlotError::Draw(e.to_string())
    }
}
