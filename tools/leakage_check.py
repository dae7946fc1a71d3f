#!/usr/bin/env python3
"""Does a sensor's level give the rub label away? A check of a rubgen dataset.

For every feature column of the casing channels (and, for comparison, of the
disk probes), the ROC AUC of that column alone for rub against no rub, taken
as max(AUC, 1 - AUC) so that either direction counts; then a random forest
per sensor group and on every indicator, scored by balanced accuracy on the
dataset's own test split. A real machine's casing always carries the
vibration its frame transmits, so the *level* of a casing sensor (RMS, peak,
noise-floor estimate, 1X amplitude) should not separate rub from no rub by
itself; harmonics and asynchronous lines may, because rub produces them.

    python3 tools/leakage_check.py DIR [--json OUT.json]

DIR is a `rubgen generate` output directory (reads DIR/features/*.parquet).
Needs pandas, pyarrow and scikit-learn.
"""

import argparse
import glob
import json
import sys

import numpy as np
import pandas as pd
from sklearn.ensemble import RandomForestClassifier
from sklearn.metrics import balanced_accuracy_score, roc_auc_score

# The level indicators of a channel (suffixes after the channel prefix).
LEVELS = ("rms", "peak", "noise_floor", "amp_1x")


def load(directory):
    files = sorted(glob.glob(f"{directory}/features/*.parquet"))
    if not files:
        sys.exit(f"{directory}/features: no parquet files")
    return pd.concat([pd.read_parquet(f) for f in files], ignore_index=True)


def indicator_columns(df, prefix):
    """Numeric feature columns of one channel group (e.g. `casing_node`)."""
    cols = [c for c in df.columns if c.startswith(prefix)]
    # Settings of the channel group (SNRs, floors, ADC) are not indicators.
    settings = ("_snr_db", "_pink_low_hz", "floor_rms", "_adc_", "_quantity")
    cols = [c for c in cols if not any(s in c for s in settings)]
    return [c for c in cols if pd.api.types.is_numeric_dtype(df[c])]


def separation_auc(x, y):
    ok = np.isfinite(x)
    if ok.sum() < 10 or len(set(y[ok])) < 2:
        return None
    auc = roc_auc_score(y[ok], x[ok])
    return max(auc, 1.0 - auc)


def is_level(column):
    return any(f"_{level}_" in column or column.endswith(f"_{level}") for level in LEVELS)


def forest_score(df, columns, label):
    train, test = df[df.split == "train"], df[df.split == "test"]
    if len(test) == 0 or not columns:
        return None
    # Ratios of a line to a zero 1X come out infinite: missing, like NaN.
    x_train = train[columns].replace([np.inf, -np.inf], np.nan)
    x_test = test[columns].replace([np.inf, -np.inf], np.nan)
    fill = x_train.median()
    model = RandomForestClassifier(n_estimators=300, random_state=0, n_jobs=-1)
    model.fit(x_train.fillna(fill).fillna(0.0), train[label])
    predicted = model.predict(x_test.fillna(fill).fillna(0.0))
    return balanced_accuracy_score(test[label], predicted)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("--json", help="write the figures here as JSON")
    args = parser.parse_args()
    df = load(args.directory)
    rub = (df.regime != "no_rub").to_numpy()
    report = {"rows": len(df), "rub_rows": int(rub.sum())}
    for group in ("casing_node", "housing", "disk_"):
        cols = indicator_columns(df, group)
        aucs = {c: separation_auc(df[c].to_numpy(float), rub) for c in cols}
        aucs = {c: a for c, a in aucs.items() if a is not None}
        ranked = sorted(aucs.items(), key=lambda kv: -kv[1])
        report[group] = {
            "top5": ranked[:5],
            "levels": {c: a for c, a in ranked if is_level(c)},
            "forest_rub_balanced_accuracy": forest_score(
                df.assign(rub=rub), cols, "rub"
            ),
        }
    every = [c for g in ("casing_node", "housing", "disk_") for c in indicator_columns(df, g)]
    report["all_indicators"] = {
        "forest_regime_balanced_accuracy": forest_score(df, every, "regime"),
        "forest_rub_balanced_accuracy": forest_score(df.assign(rub=rub), every, "rub"),
    }
    no_rub = df[~rub]
    amp = [c for c in df.columns if c.startswith("casing_node") and c.split("_", 2)[2].startswith("amp_1x")]
    floor = [c for c in df.columns if c.startswith("casing_node") and "noise_floor" in c]
    if amp and floor:
        ratio = (no_rub[amp[0]] / no_rub[floor[0]]).to_numpy(float)
        ratio = ratio[np.isfinite(ratio)]
        report["casing_1x_over_floor_no_rub"] = {
            "column": amp[0],
            "rows": int(len(ratio)),
            "share_at_least_10": float((ratio >= 10).mean()) if len(ratio) else None,
            "percentiles_5_25_50_75_95": np.percentile(ratio, [5, 25, 50, 75, 95]).tolist()
            if len(ratio)
            else None,
        }
    print(json.dumps(report, indent=2))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=2)


if __name__ == "__main__":
    main()
