#!/usr/bin/env bash
# A refactor keeps the trajectories' bytes: run the paper scenario and paper-windy.toml with
# every controller through two `qms` binaries (an earlier build's and this one's) and compare
# each CSV and metrics.json byte for byte (the metrics' compute-time fields, wall-clock
# measurements, are left out), for every controller the earlier build has.
# Usage: bash scripts/same-bytes.sh OLD_QMS NEW_QMS
set -euo pipefail
cd "$(dirname "$0")/.."
old=${1:?usage: same-bytes.sh OLD_QMS NEW_QMS}
new=${2:?usage: same-bytes.sh OLD_QMS NEW_QMS}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for scenario in assets/scenarios/paper.toml assets/scenarios/paper-windy.toml; do
  name=$(basename "$scenario" .toml)
  for side in old new; do
    bin=$old
    [ "$side" = new ] && bin=$new
    "$bin" run "$scenario" --controller all --out "$work/$side-$name" >/dev/null 2>&1 ||
      { echo "$bin run $scenario failed" >&2; exit 2; }
    python3 -c 'import json, sys
for r in json.load(open(sys.argv[1] + "/metrics.json")):
    r.pop("compute_ns_mean_p99", None)
    with open(sys.argv[1] + "/metrics-" + r["controller"] + ".cmp", "w") as f:
        f.write(json.dumps(r, indent=1))' "$work/$side-$name"
  done
  # Every controller the old build flies (a newer build may fly more).
  for file in "$work/old-$name"/*.csv "$work/old-$name"/metrics-*.cmp; do
    base=$(basename "$file")
    if cmp -s "$file" "$work/new-$name/$base"; then
      echo "same bytes: $name/$base ($(wc -c <"$file") bytes)"
    else
      echo "DIFFERENT: $name/$base" >&2
      status=1
    fi
  done
done
exit $status
