//! A checksum of a Parquet file's data alone: its column names and types
//! and every cell's value, in row order, and nothing of the footer (the
//! rubgen version, the git hash) nor of the encoding (page layout,
//! compression, the writer's version). Two files with the same table
//! have the same data checksum; the file checksum changes with any byte.
//! This is what the fixtures' pins compare (README, "Fixtures for other
//! projects' tests").
//!
//! Each cell is hashed in a fixed binary form: a tag byte (null or
//! present), then the value: integers and floats as little-endian bytes
//! (floats by their bit pattern, so −0.0, NaN payloads and every last bit
//! count), booleans as one byte, strings (also dictionary-encoded ones,
//! by value) as length and UTF-8 bytes, lists as length and elements.

use super::IoError;
use super::parquet_read::ParquetFile;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float32Type, Float64Type, Int32Type, Int64Type};
use arrow_array::{Array, ArrayRef};
use arrow_schema::DataType;
use sha2::{Digest, Sha256};
use std::path::Path;

/// Hex SHA-256 of the data of the Parquet file at `path`.
pub fn data_sha256(path: &Path) -> Result<String, IoError> {
    let err = |message: String| IoError::File {
        path: path.display().to_string(),
        message,
    };
    let file = ParquetFile::open(path).map_err(|e| err(e.to_string()))?;
    let mut h = Sha256::new();
    for f in file.schema().fields() {
        bytes(&mut h, f.name().as_bytes());
        bytes(&mut h, f.data_type().to_string().as_bytes());
    }
    for batch in file.batches().map_err(|e| err(e.to_string()))? {
        let batch = batch.map_err(|e| err(e.to_string()))?;
        for row in 0..batch.num_rows() {
            for col in batch.columns() {
                cell(&mut h, col, row).map_err(&err)?;
            }
        }
    }
    Ok(format!("{:x}", h.finalize()))
}

fn bytes(h: &mut Sha256, b: &[u8]) {
    h.update((b.len() as u64).to_le_bytes());
    h.update(b);
}

/// Hashes cell `i` of `a`.
fn cell(h: &mut Sha256, a: &ArrayRef, i: usize) -> Result<(), String> {
    if a.is_null(i) {
        h.update([0u8]);
        return Ok(());
    }
    h.update([1u8]);
    match a.data_type() {
        DataType::Int64 => h.update(a.as_primitive::<Int64Type>().value(i).to_le_bytes()),
        DataType::Int32 => h.update(a.as_primitive::<Int32Type>().value(i).to_le_bytes()),
        DataType::Float64 => h.update(a.as_primitive::<Float64Type>().value(i).to_le_bytes()),
        DataType::Float32 => h.update(a.as_primitive::<Float32Type>().value(i).to_le_bytes()),
        DataType::Boolean => h.update([u8::from(a.as_boolean().value(i))]),
        DataType::Utf8 => bytes(h, a.as_string::<i32>().value(i).as_bytes()),
        DataType::Dictionary(k, _) if **k == DataType::Int32 => {
            let d = a.as_dictionary::<Int32Type>();
            let k = d.keys().value(i) as usize;
            bytes(h, d.values().as_string::<i32>().value(k).as_bytes());
        }
        DataType::FixedSizeList(_, _) => list(h, &a.as_fixed_size_list().value(i))?,
        DataType::List(_) => list(h, &a.as_list::<i32>().value(i))?,
        other => return Err(format!("data checksum: column type {other} not supported")),
    }
    Ok(())
}

fn list(h: &mut Sha256, values: &ArrayRef) -> Result<(), String> {
    h.update((values.len() as u64).to_le_bytes());
    // A waveform cell holds hundreds of floats: the same bytes as one
    // `cell` each (tag 1, then the value), hashed in one update.
    if values.null_count() == 0 {
        if let Some(v) = values.as_primitive_opt::<Float32Type>() {
            h.update(tagged(v.values().iter().map(|x| x.to_le_bytes())));
            return Ok(());
        }
        if let Some(v) = values.as_primitive_opt::<Float64Type>() {
            h.update(tagged(v.values().iter().map(|x| x.to_le_bytes())));
            return Ok(());
        }
    }
    (0..values.len()).try_for_each(|j| cell(h, values, j))
}

/// Each value's bytes after the "present" tag, concatenated.
fn tagged<const N: usize>(values: impl ExactSizeIterator<Item = [u8; N]>) -> Vec<u8> {
    let mut buf = Vec::with_capacity(values.len() * (N + 1));
    for b in values {
        buf.push(1u8);
        buf.extend_from_slice(&b);
    }
    buf
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::write_batch;
    use arrow_array::{Float64Array, RecordBatch, StringArray};
    use arrow_schema::{Field, Schema};
    use std::sync::Arc;

    fn batch(last: f64) -> RecordBatch {
        let schema = Arc::new(Schema::new(vec![
            Field::new("a_m", DataType::Float64, true),
            Field::new("s", DataType::Utf8, false),
        ]));
        RecordBatch::try_new(
            schema,
            vec![
                Arc::new(Float64Array::from(vec![Some(1.5), None, Some(last)])),
                Arc::new(StringArray::from(vec!["x", "y", "z"])),
            ],
        )
        .unwrap()
    }

    /// The same table under two footers (another version string, another
    /// git hash) has one data checksum and two file checksums; one bit of
    /// one value changes the data checksum.
    #[test]
    fn data_checksum_ignores_the_footer_and_sees_every_bit() {
        let dir = std::env::temp_dir().join(format!("rubgen-data-sha-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (a, b, c) = (
            dir.join("a.parquet"),
            dir.join("b.parquet"),
            dir.join("c.parquet"),
        );
        let meta = |v: &str| vec![("rubgen.version".to_string(), v.to_string())];
        write_batch(&a, &batch(2.0), &meta("0.1.0")).unwrap();
        write_batch(&b, &batch(2.0), &meta("9.9.9")).unwrap();
        write_batch(
            &c,
            &batch(f64::from_bits(2f64.to_bits() + 1)),
            &meta("0.1.0"),
        )
        .unwrap();
        assert_eq!(data_sha256(&a).unwrap(), data_sha256(&b).unwrap());
        assert_ne!(
            crate::io::sha256_file(&a).unwrap().0,
            crate::io::sha256_file(&b).unwrap().0
        );
        assert_ne!(data_sha256(&a).unwrap(), data_sha256(&c).unwrap());
        let _ = std::fs::remove_dir_all(dir);
    }
}
