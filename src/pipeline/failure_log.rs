//! The failed candidates of a shard as JSON Lines (one [`Failure`] per
//! line, `shards/shard-KKKKK-of-NNNNN.failures.jsonl`), and their streaming
//! into the `failures` array of `manifest.json`.
//!
//! A large recipe records thousands of failed candidates (train-10k: 7 421
//! casing breaches with its ranges of 2026-12-17, 1 359 with those of
//! 2026-12-21 on pedestals on a frame; about 1.4 kB of JSON each). Holding them until the manifest is
//! written would make the run's memory grow with the scenario count; here
//! they go from the chunk records to the log one chunk at a time, and from
//! the logs to the manifest one line at a time.

use super::error::PipelineError;
use super::failures::Failure;
use crate::io::AtomicFile;
use serde::ser::{Error as _, SerializeSeq};
use serde::{Serialize, Serializer};
use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

/// A failure log being written; it appears under its name on
/// [`FailureLog::commit`].
pub struct FailureLog {
    path: PathBuf,
    atomic: AtomicFile,
    out: BufWriter<File>,
}

impl FailureLog {
    /// Start the log at `path`.
    pub fn create(path: &Path) -> Result<Self, PipelineError> {
        let (atomic, file) = AtomicFile::create(path)?;
        Ok(FailureLog {
            path: path.to_path_buf(),
            atomic,
            out: BufWriter::new(file),
        })
    }

    /// Append one failure as a line.
    pub fn push(&mut self, f: &Failure) -> Result<(), PipelineError> {
        serde_json::to_writer(&mut self.out, f).map_err(PipelineError::json)?;
        self.out
            .write_all(b"\n")
            .map_err(|e| PipelineError::io(&self.path, e))
    }

    /// Flush, sync and publish the log.
    pub fn commit(self) -> Result<(), PipelineError> {
        let file = self
            .out
            .into_inner()
            .map_err(|e| PipelineError::io(&self.path, e.into_error()))?;
        file.sync_all()
            .map_err(|e| PipelineError::io(&self.path, e))?;
        Ok(self.atomic.commit()?)
    }
}

/// The failures of the logs `paths`, in order, serialised as one JSON array
/// without holding more than one of them in memory.
pub struct StreamedFailures(pub Vec<PathBuf>);

impl Serialize for StreamedFailures {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut seq = serializer.serialize_seq(None)?;
        for path in &self.0 {
            let file = File::open(path)
                .map_err(|e| S::Error::custom(format!("{}: {e}", path.display())))?;
            for line in BufReader::new(file).lines() {
                let line =
                    line.map_err(|e| S::Error::custom(format!("{}: {e}", path.display())))?;
                let f: Failure = serde_json::from_str(&line)
                    .map_err(|e| S::Error::custom(format!("{}: {e}", path.display())))?;
                seq.serialize_element(&f)?;
            }
        }
        seq.end()
    }
}
