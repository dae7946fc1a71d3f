#!/usr/bin/env bash
# Regenerates every picture of docs/gallery.md from scratch: the paper's
# cases simulated with the current defaults, a concentric sweep, and the
# Campbell diagram, all through the rubgen command line.
#
#     docs/gallery/generate.sh          # from anywhere in the repository
#
# Needs only a Rust toolchain (the first release build compiles the
# dependencies). JOBS=N runs N simulations at a time (default: 2).
# The time it took on two cores is recorded in docs/gallery.md.
set -euo pipefail

cd "$(dirname "$0")/../.."
out=docs/gallery
jobs_max=${JOBS:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cargo build --release --locked --quiet
rubgen=target/release/rubgen
start=$SECONDS

# Every paper case runs on the defaults (the default machine, mu = 0.1, the
# auto start) for at most 4 s, unless its line says otherwise. Two cases
# keep the settings under which the earlier defaults reproduced a row (the
# paper's rotor without shaft damping, mu = 0.02, from rest: the V10 rows
# of calibration study 8), and the rigid ring of V11 runs with its breach
# bound raised. The eccentric 90 Hz row breaches on the defaults (whirl
# 22.5 mm at 0.29 s), so it has no picture.
earlier=(--friction 0.02 --rotor-beta-s 0 --start rest)

# name and flags of each case (paper sections 3.2, 3.4, 3.5).
cases=(
  "concentric-47    --speed-hz 47 --duration-s 4"
  "concentric-70    --speed-hz 70 --duration-s 4"
  "concentric-80    --speed-hz 80 --duration-s 4"
  "concentric-100   --speed-hz 100 --duration-s 4"
  "eccentric-55     --speed-hz 55 --eccentricity-m 0.005 --duration-s 4"
  "eccentric-65     --speed-hz 65 --eccentricity-m 0.005 --duration-s 4"
  "eccentric-75     --speed-hz 75 --eccentricity-m 0.005 --duration-s 4"
  "eccentric-55-period-3 --speed-hz 55 --eccentricity-m 0.005 --contact-stiffness-n-per-m 3.5e6 --unbalance-kgm 0.15 --duration-s 8 ${earlier[*]}"
  "eccentric-75-synchronous --speed-hz 75 --eccentricity-m 0.005 --unbalance-kgm 0.2 --duration-s 6 ${earlier[*]}"
  "rigid-ring-70    --speed-hz 70 --model rigid-ring --ring-stiffness-n-per-m 1e8 --duration-s 4"
  "rigid-ring-70-v11 --speed-hz 70 --model rigid-ring --breach-penetration-m 0.1 --duration-s 10"
)

# Start "$@" in the background, first waiting for the oldest job while
# $jobs_max run; `finish` waits for all. A failed job stops the script.
pids=()
limited() {
  if ((${#pids[@]} >= jobs_max)); then
    wait "${pids[0]}"
    pids=("${pids[@]:1}")
  fi
  "$@" &
  pids+=($!)
}
finish() {
  for p in "${pids[@]}"; do wait "$p"; done
  pids=()
}

simulate() {
  local name=$1
  shift
  "$rubgen" simulate "$@" --out "$work/$name.parquet" >"$work/$name.txt"
}

for c in "${cases[@]}"; do
  # shellcheck disable=SC2086 # the flags are meant to split
  limited simulate $c
done
finish
"$rubgen" sweep --from-hz 20 --to-hz 110 --step-hz 2.5 --duration-s 4 \
  --threads "$jobs_max" --out "$work/sweep.parquet" >"$work/sweep.txt"
# The same range as a run-down from the contact-free orbit at 110 Hz (auto
# start), each speed from the end of the one above: the other branch.
"$rubgen" sweep --from-hz 20 --to-hz 110 --step-hz 2.5 --continuation down \
  --start auto --duration-s 4 --out "$work/sweep-down.parquet" >"$work/sweep-down.txt"

plot() { "$rubgen" plot "$@" >/dev/null; }

summary=$out/summary.txt
echo "# rubgen simulate and sweep output behind the pictures (generate.sh)" >"$summary"
for c in "${cases[@]}"; do
  name=${c%% *}
  run=$work/$name.parquet
  plot orbit --input "$run" --out "$out/$name-orbit.png"
  plot spectrum --input "$run" --out "$out/$name-rotor-spectrum.png"
  plot spectrum --input "$run" --channel casing --out "$out/$name-casing-spectrum.png"
  { echo; echo "## $name"; grep -v "time histories" "$work/$name.txt"; } >>"$summary"
done
plot forces --input "$work/concentric-47.parquet" --out "$out/concentric-47-forces.png"
plot polar --input "$work/concentric-70.parquet" --out "$out/concentric-70-polar.png"
plot polar --input "$work/concentric-100.parquet" --out "$out/concentric-100-polar.png"
plot full-spectrum --input "$work/eccentric-65.parquet" --out "$out/eccentric-65-full-spectrum.png"
for name in concentric-70 concentric-80 concentric-100; do
  plot full-spectrum --input "$work/$name.parquet" --out "$out/$name-full-spectrum.png"
done
plot spectrum --db --input "$work/concentric-70.parquet" --out "$out/concentric-70-rotor-spectrum-db.png"
plot spectrum --db --input "$work/concentric-100.parquet" --out "$out/concentric-100-rotor-spectrum-db.png"
plot bifurcation --input "$work/sweep.parquet" --out "$out/concentric-bifurcation.png"
plot bifurcation --input "$work/sweep-down.parquet" --out "$out/concentric-bifurcation-run-down.png"
plot waterfall --input "$work/sweep.parquet" --channel casing --out "$out/concentric-waterfall-casing.png"
plot campbell --out "$out/campbell.png"
{ echo; echo "## concentric sweep"; grep -v "^  points:" "$work/sweep.txt"; } >>"$summary"
{ echo; echo "## concentric run-down"; grep -v "^  points:" "$work/sweep-down.txt"; } >>"$summary"

echo "gallery regenerated in $((SECONDS - start)) s (after the build)"
