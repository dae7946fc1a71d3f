"""Real clients read a generated dataset: pyarrow and polars.

Run by `.ci/run` after `cargo test`:

    RUBGEN_BIN=target/release/rubgen python -m pytest -q tests/python

The fixture generates the `fixtures` recipe (rigid ring and flexible casing,
every noise model) and the test recipe `small` in two shards + finalize.
"""

import hashlib
import json
import os
import pathlib
import subprocess
import tomllib

import polars as pl
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get(
    "RUBGEN_BIN",
    str(pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")) / "release" / "rubgen"),
)
SPLITS = ("train", "validation", "test")
REGIMES = ["no_rub", "partial_rub", "full_annular_rub", "rub_dominated"]


def rubgen(*args):
    subprocess.run([BIN, *map(str, args)], check=True, capture_output=True)


@pytest.fixture(scope="module")
def datasets(tmp_path_factory):
    base = tmp_path_factory.mktemp("datasets")
    fixtures = base / "fixtures"
    rubgen("generate", "fixtures", "--recipes", ROOT / "datasets.toml", "--out", fixtures, "--threads", "2")
    small = base / "small"
    recipes = ROOT / "tests" / "data" / "generate_small.toml"
    for k in range(2):
        rubgen("generate", "small", "--recipes", recipes, "--out", small, "--shard", f"{k}/2")
    rubgen("finalize", small)
    return {"fixtures": fixtures, "small": small}


def feature_files(d):
    return sorted((d / "features").glob("*.parquet"))


@pytest.mark.parametrize("name", ["fixtures", "small"])
def test_schema_and_label_types(datasets, name):
    for f in feature_files(datasets[name]):
        schema = pq.read_schema(f)
        for col in ("scenario_id", "group_id", "split", "window_idx", "fs_hz", "speed_hz",
                    "regime", "regime_code", "contact_fraction", "impacts_per_rev",
                    "max_penetration_m", "rub_to_unbalance_force_ratio", "whirl_direction",
                    "clearance_config", "periodicity", "disk_white_snr_db",
                    "disk_a_amp_1x_m", "disk_whirl_dir_code", "async_freq_hz", "async_order",
                    "async_amp_m", "async_whirl_direction", "sync_1x_amp_m",
                    "rotor_alpha_per_s", "rotor_beta_s", "rub_class", "rub_class_code",
                    "rub_severity", "rub_severity_code"):
            assert col in schema.names, (f, col)
        for col in ("regime", "split", "whirl_direction", "clearance_config", "periodicity", "model",
                    "async_whirl_direction"):
            assert pa.types.is_dictionary(schema.field(col).type), (f, col)
        assert schema.field("regime_code").type == pa.int64()
        assert schema.field("scenario_id").type == pa.int64()
        assert schema.field("disk_a_amp_1x_m").type == pa.float64()
        for col in ("async_freq_hz", "async_order", "async_amp_m", "sync_1x_amp_m"):
            assert schema.field(col).type == pa.float64(), (f, col)
        table = pq.read_table(f)
        if table.num_rows:
            # Parquet keeps the values, not Arrow's dictionary list: the
            # stable codes are `regime_code` (the taxonomy in the footer).
            regime = table.column("regime").combine_chunks()
            assert set(regime.dictionary.to_pylist()) <= set(REGIMES)
            codes = table.column("regime_code").to_pylist()
            assert [REGIMES[c] for c in codes] == regime.to_pylist()
            # An asynchronous component has a frequency and a radius, or
            # there is none (direction "none", frequency null, radius 0).
            direction = table.column("async_whirl_direction").to_pylist()
            freq = table.column("async_freq_hz").to_pylist()
            amp = table.column("async_amp_m").to_pylist()
            assert set(direction) <= {"forward", "backward", "none"}
            # The literature's classes and the severity agree with the
            # contact state that `regime` reads.
            rub_class = table.column("rub_class").to_pylist()
            severity = table.column("rub_severity").to_pylist()
            regime_values = regime.to_pylist()
            for c, sev, reg in zip(rub_class, severity, regime_values):
                assert (c == "no_rub") == (reg == "no_rub") == (sev == "none"), (c, sev, reg)
                if reg == "rub_dominated":
                    assert sev == "severe", (c, sev, reg)
            for d, fr, a in zip(direction, freq, amp):
                assert (d == "none") == (fr is None), (d, fr)
                assert (a == 0.0) if d == "none" else (a > 0.0 and fr > 0.0)


@pytest.mark.parametrize("name", ["fixtures", "small"])
def test_footer_metadata_holds_the_recipe(datasets, name):
    manifest = json.loads((datasets[name] / "manifest.json").read_text())
    for f in feature_files(datasets[name]):
        md = pq.read_metadata(f).metadata
        recipe = tomllib.loads(md[b"rubgen.recipe_toml"].decode())
        assert recipe["scenarios"] == manifest["scenarios"]
        assert recipe["seed"] == manifest["seed"] == int(md[b"rubgen.seed"])
        assert md[b"rubgen.recipe_name"].decode() == name
        assert md[b"rubgen.schema_version"] == b"5"
        taxonomy = json.loads(md[b"rubgen.label_taxonomy"])
        assert taxonomy["regime"]["values"] == REGIMES
        defs = json.loads(md[b"rubgen.feature_definitions"])
        feature_cols = [c for c in pq.read_schema(f).names if c.startswith(("disk_a_", "casing_node"))]
        assert feature_cols and all(c in defs["features"] for c in feature_cols)


ROLES = {"identifier", "parameter", "sampling", "label", "setting", "indicator"}


@pytest.mark.parametrize("name", ["fixtures", "small"])
def test_column_roles_cover_every_column(datasets, name):
    """The footer's `rubgen.column_roles` names the role of every column, so
    that selecting the indicators leaves out every label and parameter."""
    for f in feature_files(datasets[name]):
        md = pq.read_metadata(f).metadata
        roles = json.loads(md[b"rubgen.column_roles"])
        names = pq.read_schema(f).names
        assert list(roles) == names
        assert set(roles.values()) <= ROLES
        for label in ("regime", "rub_class", "contact_fraction", "max_penetration_m",
                      "mean_rub_force_n", "async_freq_hz", "whirl_direction"):
            assert roles[label] == "label", label
        assert roles["linear_orbit_gap_ratio"] == "sampling"
        assert roles["balance_target"] == "sampling"
        indicators = [c for c, r in roles.items() if r == "indicator"]
        defs = json.loads(md[b"rubgen.feature_definitions"])["features"]
        assert indicators and all(c in defs for c in indicators)


def test_git_hash_comes_from_the_build(datasets):
    """Built from a git checkout (as CI builds), the footer names a commit."""
    head = subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True, text=True)
    if head.returncode != 0:
        pytest.skip("not a git checkout, or git not available")
    md = pq.read_metadata(feature_files(datasets["fixtures"])[0]).metadata
    git_hash = md[b"rubgen.git_hash"].decode()
    assert len(git_hash) == 40 and all(c in "0123456789abcdef" for c in git_hash), git_hash


@pytest.mark.parametrize("name", ["fixtures", "small"])
def test_polars_reads_categoricals_and_splits_are_by_group(datasets, name):
    d = datasets[name]
    frames = []
    for f in feature_files(d):
        df = pl.read_parquet(f)
        assert isinstance(df.schema["regime"], pl.Categorical) or df.schema["regime"] == pl.Categorical
        split = f.name.split("-")[0]
        assert split in SPLITS
        assert df["split"].cast(pl.Utf8).eq(split).all()
        ids = df["scenario_id"].to_list()
        assert ids == sorted(ids), f"{f.name}: rows not sorted by scenario_id"
        frames.append(df.with_columns(pl.col("split").cast(pl.Utf8), pl.col("regime").cast(pl.Utf8)))
    all_rows = pl.concat(frames, how="vertical_relaxed")
    assert all_rows.height > 0
    per_group = all_rows.group_by("group_id").agg(pl.col("split").n_unique().alias("n"))
    assert per_group["n"].max() == 1, "a group_id appears in two splits"


@pytest.mark.parametrize("name", ["fixtures", "small"])
def test_manifest_checksums_and_counts(datasets, name):
    d = datasets[name]
    m = json.loads((d / "manifest.json").read_text())
    for f in m["files"]:
        data = (d / f["path"]).read_bytes()
        assert hashlib.sha256(data).hexdigest() == f["sha256"]
        assert len(data) == f["bytes"]
        assert pq.read_metadata(d / f["path"]).num_rows == f["rows"]
    rows = sum(pq.read_metadata(f).num_rows for f in feature_files(d))
    assert rows == m["counts"]["rows"]
    assert sum(m["counts"]["class_counts"].values()) == m["counts"]["scenarios_with_rows"]
    failures = pl.concat([pl.read_parquet(f) for f in sorted((d / "failures").glob("*.parquet"))])
    assert failures.height == len(m["failures"]) == m["counts"]["failed_candidates"]


def test_waveforms_match_the_feature_rows(datasets):
    d = datasets["fixtures"]  # the recipe has output.waveforms = true
    m = json.loads((d / "manifest.json").read_text())
    recipe = tomllib.loads(m["recipe_toml"])
    n = round(recipe["output"]["window_s"] * recipe["output"]["sample_rate_hz"])
    for split in SPLITS:
        (wf,) = (d / "waveforms").glob(f"{split}-*.parquet")
        (ff,) = (d / "features").glob(f"{split}-*.parquet")
        w, f = pq.read_table(wf), pq.read_table(ff)
        assert w.schema.field("disk_a_m").type == pa.list_(pa.float32(), n)
        assert pa.types.is_list(w.schema.field("keyphasor_samples").type)
        keys = lambda t: list(zip(t.column("scenario_id").to_pylist(), t.column("window_idx").to_pylist()))
        assert keys(w) == keys(f)
