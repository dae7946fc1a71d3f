//! The files of one `rubgen sweep`, beside its driver: the
//! bifurcation points `FILE.parquet` and its companions beside it,
//! `FILE.summary.parquet` (one row per speed) and `FILE.spectra.parquet`
//! (the rotor and casing amplitude spectra of every speed, for waterfall
//! plots). Each table's column names are constants of its module
//! ([`points`], [`summary`], [`spectra`]), which both this writer and the
//! reader (`crate::plot::sweep_data`) use.
//!
//! All three footers carry [`SWEEP_FOOTER_KEY`] (the sweep's parameters
//! as JSON). The three files are encoded under temporary names and
//! published together once all are written.

pub mod points;
pub mod spectra;
pub mod summary;

use super::speed_run::SpeedResult;
use crate::io::{IoError, write_table_uncommitted};
use std::path::{Path, PathBuf};

/// Companion of the per-speed summary table.
pub const SUMMARY_PART: &str = "summary";
/// Companion of the per-speed spectra table.
pub const SPECTRA_PART: &str = "spectra";
/// Footer key of the sweep's parameters (JSON) in all three files.
pub const SWEEP_FOOTER_KEY: &str = "rubgen.sweep";

/// `FILE.<part>.parquet` beside `FILE.parquet`.
pub fn sweep_companion(points: &Path, part: &str) -> PathBuf {
    let stem = points
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    points.with_file_name(format!("{stem}.{part}.parquet"))
}

/// The points file `FILE.parquet` of any file of a sweep (the points file
/// itself, or one of its companions).
pub fn sweep_points_path(any: &Path) -> PathBuf {
    let stem = any
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    for part in [SUMMARY_PART, SPECTRA_PART] {
        if let Some(base) = stem.strip_suffix(&format!(".{part}")) {
            return any.with_file_name(format!("{base}.parquet"));
        }
    }
    any.to_path_buf()
}

/// The three files of a sweep.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SweepFiles {
    /// The bifurcation points, `FILE.parquet`.
    pub points: PathBuf,
    /// The per-speed summary, `FILE.summary.parquet`.
    pub summary: PathBuf,
    /// The per-speed spectra, `FILE.spectra.parquet`.
    pub spectra: PathBuf,
}

impl SweepFiles {
    /// The files of the sweep whose points file is `points`.
    pub fn beside(points: &Path) -> Self {
        SweepFiles {
            points: points.to_path_buf(),
            summary: sweep_companion(points, SUMMARY_PART),
            spectra: sweep_companion(points, SPECTRA_PART),
        }
    }

    /// Writes the three tables of `results` with `parameters_json` under
    /// [`SWEEP_FOOTER_KEY`] in each footer; the files appear under their
    /// names only once all three are encoded.
    pub fn write(&self, results: &[SpeedResult], parameters_json: &str) -> Result<(), IoError> {
        let meta = vec![(SWEEP_FOOTER_KEY.to_string(), parameters_json.to_string())];
        let points = write_table_uncommitted(&self.points, points::columns(results), &meta)?;
        let summary = write_table_uncommitted(&self.summary, summary::columns(results), &meta)?;
        let spectra = write_table_uncommitted(&self.spectra, spectra::columns(results), &meta)?;
        points.commit()?;
        summary.commit()?;
        spectra.commit()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn companions_sit_beside_the_points_file_and_lead_back_to_it() {
        let points = Path::new("out/sweep.parquet");
        let summary = sweep_companion(points, SUMMARY_PART);
        assert_eq!(summary, PathBuf::from("out/sweep.summary.parquet"));
        let spectra = sweep_companion(points, SPECTRA_PART);
        assert_eq!(spectra, PathBuf::from("out/sweep.spectra.parquet"));
        for p in [points, summary.as_path(), spectra.as_path()] {
            assert_eq!(sweep_points_path(p), points);
        }
        let files = SweepFiles::beside(points);
        assert_eq!((files.summary, files.spectra), (summary, spectra));
    }
}
