#!/usr/bin/env python3
"""Compare two rubgen dataset directories cell for cell.

    compare_datasets.py REF DIR

REF is typically an unsharded run and DIR the same recipe run as N shards
(then finalized). Per split, the rows of `features/{split}-*.parquet` and of
`failures/*.parquet` are read from both, sorted by their key columns
(scenario_id, window_idx for features; scenario_id, attempt for failures),
and every column is compared: same names, same types, and every cell equal
(floats by their bits, so NaN equals NaN and -0.0 differs from 0.0; nulls
equal nulls). Dictionary-encoded columns are compared by their values, since
each file has a dictionary of its own.

No column is ignored: a scenario's row depends only on (recipe, seed,
index), not on the shard that made it, and no column names the shard (the
shard is only in the file names and in the Parquet footer's key-value
metadata, `rubgen.shard`, which are not cells). This is the rule of the Rust
test `shards_together_equal_the_unsharded_run`
(tests/generate/determinism.rs), which decodes floats by their bits too.

The combined manifests must agree as well: recipe (name and text), seed,
scenario count, counts and the list of failures (not the file list, which
names the shard files, nor the shard count).

Exit status 0 when everything agrees, 1 otherwise (each difference is
printed, up to a few per column).
"""

import json
import sys
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

SPLITS = ("train", "validation", "test")
FEATURE_KEYS = ("scenario_id", "window_idx")
FAILURE_KEYS = ("scenario_id", "attempt")
MANIFEST_KEYS = ("recipe", "recipe_toml", "seed", "scenarios", "counts", "failures")


def read_table(paths):
    """The rows of some Parquet files, dictionaries decoded."""
    tables = []
    for p in paths:
        t = pq.read_table(p)
        cols = []
        for c in t.columns:
            if pa.types.is_dictionary(c.type):
                c = c.cast(c.type.value_type)
            cols.append(c)
        tables.append(pa.table(cols, names=t.column_names))
    if not tables:
        return None
    return pa.concat_tables(tables)


def sorted_by(table, keys):
    keys = [k for k in keys if k in table.column_names]
    return table.sort_by([(k, "ascending") for k in keys]), keys


def cells_equal(a, b):
    """Element-wise equality of two arrays of one type: a numpy bool array."""
    a, b = a.combine_chunks(), b.combine_chunks()
    null_a = np.asarray(a.is_null())
    null_b = np.asarray(b.is_null())
    if pa.types.is_floating(a.type):
        bits = {16: np.uint16, 32: np.uint32, 64: np.uint64}[a.type.bit_width]
        va = np.asarray(a.fill_null(0)).view(bits)
        vb = np.asarray(b.fill_null(0)).view(bits)
        same = va == vb
    else:
        la, lb = a.to_pylist(), b.to_pylist()
        same = np.fromiter((x == y for x, y in zip(la, lb)), bool, len(la))
    return np.where(null_a | null_b, null_a & null_b, same)


def compare_tables(what, ref, got, keys, problems):
    """Compare two tables cell for cell; return the number of cells."""
    if ref is None and got is None:
        return 0
    if ref is None or got is None:
        problems.append(f"{what}: present in only one of the two datasets")
        return 0
    if ref.column_names != got.column_names:
        problems.append(
            f"{what}: columns differ: {ref.column_names} vs {got.column_names}"
        )
        return 0
    if ref.num_rows != got.num_rows:
        problems.append(f"{what}: {ref.num_rows} rows vs {got.num_rows}")
        return 0
    ref, used = sorted_by(ref, keys)
    got, _ = sorted_by(got, keys)
    if used:
        key_rows = ref.select(used).to_pylist()
        if len({tuple(r.values()) for r in key_rows}) != len(key_rows):
            problems.append(f"{what}: key columns {used} are not unique")
    for name in ref.column_names:
        a, b = ref.column(name), got.column(name)
        if a.type != b.type:
            problems.append(f"{what}.{name}: type {a.type} vs {b.type}")
            continue
        same = cells_equal(a, b)
        bad = np.flatnonzero(~same)
        if bad.size:
            shown = ", ".join(
                f"row {i}: {a[int(i)].as_py()!r} vs {b[int(i)].as_py()!r}"
                for i in bad[:3]
            )
            problems.append(f"{what}.{name}: {bad.size} cells differ ({shown})")
    return ref.num_rows * ref.num_columns


def manifest(d):
    path = d / "manifest.json"
    if not path.exists():
        return None
    return json.loads(path.read_text())


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    ref_dir, got_dir = Path(sys.argv[1]), Path(sys.argv[2])
    problems = []
    feature_cells = 0
    for split in SPLITS:
        ref = read_table(sorted((ref_dir / "features").glob(f"{split}-*.parquet")))
        got = read_table(sorted((got_dir / "features").glob(f"{split}-*.parquet")))
        feature_cells += compare_tables(
            f"features/{split}", ref, got, FEATURE_KEYS, problems
        )
    ref = read_table(sorted((ref_dir / "failures").glob("*.parquet")))
    got = read_table(sorted((got_dir / "failures").glob("*.parquet")))
    failure_cells = compare_tables("failures", ref, got, FAILURE_KEYS, problems)

    mr, mg = manifest(ref_dir), manifest(got_dir)
    if mr is None or mg is None:
        problems.append("manifest.json missing (not finalized?)")
    else:
        for k in MANIFEST_KEYS:
            if mr.get(k) != mg.get(k):
                problems.append(f"manifest.json: {k!r} differs")

    if feature_cells == 0:
        problems.append("no feature cells compared: empty datasets?")
    if problems:
        print(f"DIFFERENT: {ref_dir} vs {got_dir}")
        for p in problems:
            print(f"  {p}")
        return 1
    print(
        f"cell for cell: {feature_cells} feature cells, {failure_cells} failure cells equal"
        f" ({ref_dir} vs {got_dir}); manifests agree on counts and failures"
        f" ({mg['counts'].get('rows')} rows, {len(mg['failures'])} failures,"
        f" {mg.get('shards')} shard(s) vs {mr.get('shards')})"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
