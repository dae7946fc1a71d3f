//! Where every file of a dataset directory lives (docs/dataset.md):
//!
//! ```text
//! DIR/features/{train,validation,test}-KKKKK-of-NNNNN.parquet
//! DIR/waveforms/{train,validation,test}-KKKKK-of-NNNNN.parquet   optional
//! DIR/failures/failures-KKKKK-of-NNNNN.parquet
//! DIR/shards/shard-KKKKK-of-NNNNN.json      one per finished shard
//! DIR/manifest.json                         written by finalize
//! DIR/.work/shard-KKKKK-of-NNNNN/           resume state, removed when the shard is done
//! ```

use generators::Split;
use std::path::{Path, PathBuf};

/// Shard K of N.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ShardId {
    /// K, 0-based.
    pub index: u64,
    /// N.
    pub of: u64,
}

impl ShardId {
    /// The whole dataset as one shard.
    pub const WHOLE: ShardId = ShardId { index: 0, of: 1 };

    /// `KKKKK-of-NNNNN`.
    pub fn tag(&self) -> String {
        format!("{:05}-of-{:05}", self.index, self.of)
    }
}

/// Paths inside a dataset directory.
#[derive(Debug, Clone)]
pub struct Layout {
    /// The dataset directory.
    pub root: PathBuf,
}

impl Layout {
    /// Layout of `root`.
    pub fn new(root: &Path) -> Self {
        Layout {
            root: root.to_path_buf(),
        }
    }

    /// Features file of a split, relative to the root.
    pub fn features_rel(split: Split, shard: ShardId) -> String {
        Self::table_rel("features", split, shard)
    }

    /// File of a table (`features`, `waveforms`) and split, relative to the root.
    pub fn table_rel(table: &str, split: Split, shard: ShardId) -> String {
        format!("{table}/{}-{}.parquet", split.as_str(), shard.tag())
    }

    /// Failures table of a shard, relative to the root.
    pub fn failures_rel(shard: ShardId) -> String {
        format!("failures/failures-{}.parquet", shard.tag())
    }

    /// The shard's failure log (JSON Lines), relative to the root.
    pub fn failure_log_rel(shard: ShardId) -> String {
        format!("shards/shard-{}.failures.jsonl", shard.tag())
    }

    /// Shard manifest, relative to the root.
    pub fn shard_manifest_rel(shard: ShardId) -> String {
        format!("shards/shard-{}.json", shard.tag())
    }

    /// The combined manifest.
    pub fn manifest(&self) -> PathBuf {
        self.root.join("manifest.json")
    }

    /// Absolute path of a relative name.
    pub fn path(&self, rel: &str) -> PathBuf {
        self.root.join(rel)
    }

    /// Resume state directory of a shard.
    pub fn work_dir(&self, shard: ShardId) -> PathBuf {
        self.root
            .join(".work")
            .join(format!("shard-{}", shard.tag()))
    }

    /// The directories every shard writes into (`waveforms` too if on).
    pub fn dirs(&self, waveforms: bool) -> Vec<PathBuf> {
        let mut d = vec![
            self.root.join("features"),
            self.root.join("failures"),
            self.root.join("shards"),
        ];
        if waveforms {
            d.push(self.root.join("waveforms"));
        }
        d
    }
}
