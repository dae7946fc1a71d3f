//! What a plot reads: a run or a sweep, recognised from the footer
//! metadata of the file given, and the error a kind of plot gives when the
//! file holds the other.

use super::PlotError;
use super::run_data::RunData;
use super::sweep_data::SweepData;
use crate::io::read_table;
use crate::pipeline::sweep::SWEEP_FOOTER_KEY;
use std::path::Path;

/// The data behind a picture.
#[derive(Debug, Clone)]
pub enum PlotSource {
    /// One run (`rubgen simulate --out`, or simulated on the spot).
    Run(Box<RunData>),
    /// A speed sweep (`rubgen sweep --out`).
    Sweep(Box<SweepData>),
}

impl PlotSource {
    /// Open a rubgen output file: a `simulate` history (footer
    /// `rubgen.parameters` and `rubgen.summary`) or any file of a `sweep`
    /// (footer `rubgen.sweep`).
    pub fn open(path: &Path) -> Result<PlotSource, PlotError> {
        let table = read_table(path)?;
        if table.metadata.contains_key(SWEEP_FOOTER_KEY) {
            return Ok(PlotSource::Sweep(Box::new(SweepData::open(path)?)));
        }
        if table.metadata.contains_key("rubgen.parameters") {
            return Ok(PlotSource::Run(Box::new(RunData::from_table(&table)?)));
        }
        Err(PlotError::NotRubgenOutput {
            path: path.display().to_string(),
            reason: "its footer has neither `rubgen.parameters` (a `rubgen simulate` output) \
                     nor `rubgen.sweep` (a `rubgen sweep` output)"
                .into(),
        })
    }

    /// The run, or the error a `kind` plot gives for a sweep.
    pub fn run(&self, kind: &str) -> Result<&RunData, PlotError> {
        match self {
            PlotSource::Run(r) => Ok(r),
            PlotSource::Sweep(s) => Err(PlotError::MissingData {
                kind: kind.into(),
                path: s.source.clone(),
                missing: "it needs the time histories of one run (a `rubgen simulate --out` \
                          file, or --speed-hz to simulate one); this is a `rubgen sweep` output, \
                          which holds once-per-revolution points and spectra only"
                    .into(),
            }),
        }
    }

    /// The sweep, or the error a `kind` plot gives for a run.
    pub fn sweep(&self, kind: &str) -> Result<&SweepData, PlotError> {
        match self {
            PlotSource::Sweep(s) => Ok(s),
            PlotSource::Run(r) => Err(PlotError::MissingData {
                kind: kind.into(),
                path: r.source.clone(),
                missing: "it needs results over a range of speeds (a `rubgen sweep --out` \
                          file); this is one run at one speed"
                    .into(),
            }),
        }
    }
}
