#!/usr/bin/env bash
# Compare two fingerprint directories of tools/fingerprint.sh; exit 1 on any difference.
set -uo pipefail
status=0
for f in parquet.sha256 data.sha256 json.sha256 fixtures.manifest.stripped quickstart.manifest.stripped; do
  if diff -q "$1/$f" "$2/$f" >/dev/null; then echo "same: $f"; else echo "DIFFERENT: $f"; diff "$1/$f" "$2/$f" | head -20; status=1; fi
done
exit $status
