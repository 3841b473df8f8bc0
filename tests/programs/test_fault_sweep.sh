#!/usr/bin/env bash
# The fault sweep command (deploy/fault_sweep.sh) on a small grid: the actuator -> plant link
# fault-free and with 50 % loss (independent, bursty): a CSV row per flight with finite
# errors, the fault-free flight tracking (RMS |dp| after 5 s under 5 cm) and not diverged,
# and the plot written. (The full grid, 48 flights, is the README's table.)
set -euo pipefail
bin=$1 src=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/quad_sweep.XXXXXX")
trap 'rm -rf "$out"' EXIT
BUILD_DIR=$(cd "$bin/.." && pwd) "$src/deploy/fault_sweep.sh" --out "$out" --duration 8 \
  --links actuator:plant --delays 0 --losses 0.5 --domain 39 > "$out/sweep.log" 2>&1 ||
  { cat "$out/sweep.log" >&2; echo "FAIL: the sweep failed" >&2; exit 1; }
[ -s "$out/sweep.png" ] || { echo "FAIL: no plot" >&2; exit 1; }
python3 - "$out/sweep.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [(r["kind"], r["loss"]) for r in rows] == [("delay", "0"), ("independent", "0.5"), ("bursty", "0.5")], rows
clean = rows[0]
# The paper flight settles to 5 cm at ~4.8 s: over 5-8 s its RMS error is ~2 cm.
assert float(clean["rms_err_p_after_5s_m"]) < 0.05 and clean["diverged"] == "0" and clean["failsafe_entries"] == "0", clean
for r in rows:
    assert math.isfinite(float(r["rms_err_p_after_5s_m"])) or r["diverged"] == "1", r
print("ok: %s" % [(r["kind"], r["loss"], r["rms_err_p_after_5s_m"], r["failsafe_entries"]) for r in rows])
PY
echo "ok: fault sweep on a small grid"
