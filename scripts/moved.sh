#!/usr/bin/env bash
# A change to the numerics says how far it moved each trajectory: run the paper scenario and
# paper-windy.toml with every controller through two `qms` binaries (an earlier build's and
# this one's) and print, per scenario and controller, the largest difference over the whole
# run of the position (m) and of the angles (rad), and each headline metric before and after.
# Usage: bash scripts/moved.sh OLD_QMS NEW_QMS
set -euo pipefail
cd "$(dirname "$0")/.."
old=${1:?usage: moved.sh OLD_QMS NEW_QMS}
new=${2:?usage: moved.sh OLD_QMS NEW_QMS}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scenario in assets/scenarios/paper.toml assets/scenarios/paper-windy.toml; do
  name=$(basename "$scenario" .toml)
  "$old" run "$scenario" --controller all --out "$work/old-$name" >/dev/null 2>&1 ||
    { echo "$old run $scenario failed" >&2; exit 2; }
  "$new" run "$scenario" --controller all --out "$work/new-$name" >/dev/null 2>&1 ||
    { echo "$new run $scenario failed" >&2; exit 2; }
  python3 - "$work/old-$name" "$work/new-$name" "$name" <<'PY'
import csv, json, sys
old_dir, new_dir, name = sys.argv[1:]
def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))
positions = ["x_m", "y_m", "z_m"]
angles = ["phi_rad", "theta_rad", "psi_rad", "theta1_rad", "theta2_rad"]
old_metrics = {r["controller"]: r for r in json.load(open(old_dir + "/metrics.json"))}
new_metrics = {r["controller"]: r for r in json.load(open(new_dir + "/metrics.json"))}
print(f"## {name}")
print("| controller | largest change of position (m) | of angles (rad) | hold error rms (mm) | hold error max (mm) | total variation phi, theta (rad) |")
print("|---|---|---|---|---|---|")
for controller, om in old_metrics.items():
    a, b = rows(f"{old_dir}/{controller}.csv"), rows(f"{new_dir}/{controller}.csv")
    n = min(len(a), len(b))
    dp = max(abs(float(a[i][c]) - float(b[i][c])) for i in range(n) for c in positions)
    da = max(abs(float(a[i][c]) - float(b[i][c])) for i in range(n) for c in angles)
    nm = new_metrics[controller]
    rms = " -> ".join(f"{m['hold_ee_position_error_rms_m'] * 1e3:.4f}" for m in (om, nm))
    peak = " -> ".join(f"{m['hold_ee_position_error_max_m'] * 1e3:.4f}" for m in (om, nm))
    tv = " -> ".join(", ".join(f"{x:.5f}" for x in m["total_variation_phi_theta_rad"]) for m in (om, nm))
    extra = "" if len(a) == len(b) else f" (samples {len(a)} -> {len(b)})"
    print(f"| {controller} | {dp:.3e} | {da:.3e} | {rms} | {peak} | {tv} |{extra}")
PY
done
