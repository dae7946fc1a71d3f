//! Typed errors of the speed sweep.

use crate::io::IoError;

/// Why a sweep could not be run or written.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The speed range is malformed or too long (bad input).
    #[error("{0}")]
    Range(String),
    /// The thread pool could not be built.
    #[error(transparent)]
    Threads(#[from] rayon::ThreadPoolBuildError),
    /// A sweep file could not be written.
    #[error(transparent)]
    Io(#[from] IoError),
}

impl SweepError {
    /// True when the error is caused by the user's input (exit code 2).
    pub fn is_invalid_input(&self) -> bool {
        matches!(self, SweepError::Range(_))
    }
}
