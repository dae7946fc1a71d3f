//! Output files: Parquet written atomically (temporary name, then rename),
//! so an interrupted or failed run never leaves a half-written file under
//! the final name, all with one writer set-up; and reading rubgen's own
//! tables back ([`table_read`]).

mod atomic;
pub mod checksum;
pub mod dataset_parquet;
pub mod history_parquet;
mod parquet_write;
pub mod sweep_files;
pub mod table_parquet;
pub mod table_read;

pub use atomic::{AtomicFile, IoError};
pub use checksum::{sha256_file, write_text_atomic, write_text_uncommitted};
pub use dataset_parquet::{DatasetWriter, ROW_GROUP_ROWS, read_batches, write_batch};
pub use history_parquet::write_history;
pub use sweep_files::{
    SPECTRA_PART, SUMMARY_PART, SWEEP_FOOTER_KEY, SweepFiles, sweep_companion, sweep_points_path,
};
pub use table_parquet::{Column, write_table_uncommitted};
pub use table_read::{Table, TableReadError, read_table};
