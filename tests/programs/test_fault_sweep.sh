#!/usr/bin/env bash
# The fault sweep command (deploy/fault_sweep.sh) on a small grid: the measurement ->
# observer link fault-free and with 30 % loss (independent, bursty): a CSV row per flight,
# the plot written, and every flight tracking (RMS |dp| after 5 s under 5 cm, no failsafe,
# not diverged). With 30 % loss on this link the observer once fell a step behind for good
# at every lost sample and the flight diverged. (The full grid, 48 flights: docs/operations.md.)
set -euo pipefail
bin=$1 src=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/quad_sweep.XXXXXX")
trap 'rm -rf "$out"' EXIT
BUILD_DIR=$(cd "$bin/.." && pwd) "$src/deploy/fault_sweep.sh" --out "$out" --duration 8 \
  --links measurement:observer --delays 0 --losses 0.3 --domain 39 > "$out/sweep.log" 2>&1 ||
  { cat "$out/sweep.log" >&2; echo "FAIL: the sweep failed" >&2; exit 1; }
[ -s "$out/sweep.png" ] || { echo "FAIL: no plot" >&2; exit 1; }
python3 "$src/tests/tools/check_fault_sweep.py" "$out/sweep.csv"
echo "ok: fault sweep on a small grid"
