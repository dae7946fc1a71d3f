//! From a simulated run to the numbers users read, and the dataset
//! pipeline: recipe → scenarios → simulate → sensors → features → rows →
//! Parquet.
//!
//! * [`peaks`], [`run_summary`]: one run's spectral peaks and summary
//!   (`rubgen simulate`);
//! * [`sweep`]: a speed sweep, in parallel or by continuation
//!   (`rubgen sweep`);
//! * [`panic_guard`]: a scenario that panics is a recorded failure, in a
//!   sweep as in a dataset;
//! * [`built_in_recipes`]: the recipes compiled into the binary, with a
//!   user's file over them;
//! * [`scenario_build`]: sampled parameters → solver scenario;
//! * [`bench_scenarios`]: the two scenarios `rubgen bench` times;
//! * [`run_scenario`]: one slot end to end (rejection candidates, chain,
//!   windows, [`labels`], [`window_features`], [`rows`]) or [`failures`];
//! * [`split_plan`]: the split of a slot, known before it runs;
//! * [`dataset`]: the generate driver ([`chunks`] for resume, [`layout`]
//!   of the output directory, [`out_dir_guard`] (one dataset per
//!   directory), [`footer`] metadata, [`manifest`] and
//!   finalize), built on the generic [`table`]; the optional
//!   [`waveforms`] table.
//!
//! Known limitation: the solver records the casing at one ring node, so on
//! the flexible casing only the first casing sensor has a signal; the
//! feature columns of further casing sensors are null for flexible
//! scenarios (the rigid ring moves as a whole, so every node is known).

pub mod bench_scenarios;
pub mod built_in_recipes;
pub mod chunks;
pub mod dataset;
pub mod error;
pub mod failure_log;
pub mod failures;
pub mod footer;
pub mod labels;
pub mod layout;
pub mod manifest;
pub mod out_dir_guard;
pub mod panic_guard;
pub mod peaks;
pub mod rows;
pub mod run_scenario;
pub mod run_summary;
pub mod scenario_build;
pub mod severity;
pub mod slot_group;
pub mod slot_pool;
pub mod split_plan;
pub mod sweep;
pub mod table;
pub mod waveforms;
pub mod window_features;

pub use dataset::{DEFAULT_CHUNK_SCENARIOS, GenerateOptions, Generated, Job, Resumed, generate};
pub use error::PipelineError;
pub use layout::{Layout, ShardId};
pub use manifest::{DatasetManifest, ShardManifest, finalize};
pub use peaks::{SpectralPeak, centred_spectrum, spectral_peaks, spectrum_up_to};
pub use run_summary::RunSummary;
