//! Output files: Parquet written atomically (temporary name, then rename),
//! so an interrupted or failed run never leaves a half-written file under
//! the final name, all with one writer set-up; and reading Parquet back
//! through one reader ([`parquet_read`]): rubgen's own tables
//! ([`table_read`]) and signal files given to `rubgen features`
//! ([`signal_read`]).

mod atomic;
pub mod checksum;
pub mod data_checksum;
pub mod dataset_parquet;
pub mod history_parquet;
pub mod parquet_read;
mod parquet_write;
pub mod signal_read;
pub mod table_parquet;
pub mod table_read;

pub use atomic::{AtomicFile, IoError};
pub use checksum::{sha256_file, write_text_atomic, write_text_uncommitted};
pub use data_checksum::data_sha256;
pub use dataset_parquet::{DatasetWriter, ROW_GROUP_ROWS, read_batches, write_batch};
pub use history_parquet::write_history;
pub use parquet_read::{ParquetFile, ParquetReadError};
pub use signal_read::{SignalReadError, Signals, read_signals};
pub use table_parquet::{Column, write_table_uncommitted};
pub use table_read::{Table, TableReadError, read_table};
