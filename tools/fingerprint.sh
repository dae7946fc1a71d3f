#!/usr/bin/env bash
# Fingerprints of rubgen's outputs, to show that a refactor changes none:
#   tools/fingerprint.sh BIN OUTDIR     (BIN: a release rubgen binary)
#   tools/fingerprint-compare.sh BASE NEW
# It generates `fixtures` and `quickstart`, runs `simulate --json --out` at
# several speeds (flexible, eccentric, rigid ring), two sweeps (parallel and
# continuation), `modes` and `campbell`, and writes checksums: every Parquet
# file byte for byte (parquet.sha256), the sweep summaries' data without
# their wall-time column (data.sha256), the JSON outputs without wall-clock
# keys (json.sha256), and the manifests without timings. Needs pyarrow.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=$(realpath "$1"); FINAL=$(realpath -m "$2")
# Outputs embed their own paths (the sweep summary names its files), so
# every run writes to the same work directory, one run at a time.
exec 9>/tmp/rubgen-fingerprint.lock; flock 9
OUT=/tmp/rubgen-fingerprint-work; rm -rf "$OUT"; mkdir -p "$OUT"
cd "$ROOT"
"$BIN" generate fixtures --out "$OUT/fixtures" > "$OUT/fixtures.log" 2>&1
"$BIN" generate quickstart --out "$OUT/quickstart" > "$OUT/quickstart.log" 2>&1
for s in 30 47 70 100; do
  "$BIN" simulate --speed-hz $s --json --duration-s 6 --out "$OUT/sim_flex_$s.parquet" > "$OUT/sim_flex_$s.json"
done
"$BIN" simulate --speed-hz 55 --eccentricity-m 0.005 --json --duration-s 6 --out "$OUT/sim_ecc_55.parquet" > "$OUT/sim_ecc_55.json"
"$BIN" simulate --speed-hz 70 --model rigid-ring --ring-stiffness-n-per-m 5e7 --json --out "$OUT/sim_ring_70.parquet" > "$OUT/sim_ring_70.json"
"$BIN" simulate --speed-hz 70 --model rigid-ring --ring-stiffness-n-per-m 5e7 --clearance-m 0.008 --json > "$OUT/sim_ring_70_c8.json"
"$BIN" sweep --from-hz 40 --to-hz 100 --step-hz 10 --model rigid-ring --ring-stiffness-n-per-m 5e7 --out "$OUT/sweep_ring.parquet" --json > "$OUT/sweep_ring.json"
"$BIN" sweep --from-hz 60 --to-hz 80 --step-hz 10 --continuation up --duration-s 4 --out "$OUT/sweep_flex.parquet" --json > "$OUT/sweep_flex.json"
"$BIN" modes --json > "$OUT/modes.json"
"$BIN" campbell --json > "$OUT/campbell.json"
cd "$OUT"
# data checksums: parquet files byte for byte, json outputs without wall-clock keys
find . -name '*.parquet' ! -name '*summary.parquet' | sort | xargs sha256sum > parquet.sha256
# the sweep summaries carry each speed's wall time: compare their data without it
python3 - > data.sha256 <<'PY'
import glob, hashlib, pyarrow as pa, pyarrow.parquet as pq
for f in sorted(glob.glob('*summary.parquet')):
    t = pq.read_table(f)
    t = t.drop_columns([c for c in t.column_names if 'wall' in c])
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, t.schema) as w: w.write_table(t)
    print(hashlib.sha256(sink.getvalue().to_pybytes()).hexdigest(), f)
PY
for f in *.json; do python3 - "$f" <<'PY'
import json,sys,re
def strip(v):
    if isinstance(v,dict): return {k:strip(x) for k,x in v.items() if not re.search(r'wall|elapsed|_file$',k)}
    if isinstance(v,list): return [strip(x) for x in v]
    return v
t=open(sys.argv[1]).read()
try: d=json.loads(t)
except Exception: d=[json.loads(l) for l in t.splitlines() if l.strip()]
open(sys.argv[1]+'.stripped','w').write(json.dumps(strip(d),sort_keys=True,indent=1))
PY
done
sha256sum *.stripped > json.sha256
for m in fixtures quickstart; do python3 -c "
import json,sys; d=json.load(open('$m/manifest.json'))
def strip(v):
    if isinstance(v,dict): return {k:strip(x) for k,x in v.items() if k not in ('created','wall_s','elapsed_s','started','finished','git_hash','rubgen_version') and 'wall' not in k and 'time' not in k}
    if isinstance(v,list): return [strip(x) for x in v]
    return v
print(json.dumps(strip(d),sort_keys=True,indent=1))" > $m.manifest.stripped; done
cd /; rm -rf "$FINAL"; mv "$OUT" "$FINAL"; echo done
