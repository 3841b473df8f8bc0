#!/usr/bin/env bash
# The fault sweep command (deploy/fault_sweep.py) on a small grid: the measurement ->
# observer link fault-free and with 30 % loss (independent, bursty): a CSV row per flight,
# the plot written, and every flight tracking (RMS |dp| after 5 s under 5 cm, no failsafe,
# not diverged). With 30 % loss on this link the observer once fell a step behind for good
# at every lost sample and the flight diverged. A flight that failed while the machine
# stalled (its processes' stall watch) is flown once more, the sweep again: a loop that loses
# the CPU past its deadline rightly goes into the failsafe, and that is the machine's doing,
# not a fault of the loop; a failure without a stall fails at once. A failed sweep keeps its
# folder (the failed flights' logs in it). A panel whose flights all diverged is drawn with a
# note. (The full grid, 72 flights: docs/operations.md.)
set -euo pipefail
bin=$1 src=$2 domain=$3
out=$(mktemp -d "${TMPDIR:-/tmp}/quad_sweep.XXXXXX")
sweep() {
  rm -rf "$out/sweep.csv" "$out/sweep.png"
  BUILD_DIR=$(cd "$bin/.." && pwd) "$src/deploy/fault_sweep.py" --out "$out" --duration 8 \
    --links measurement:observer --delays 0 --losses 0.3 --domain "$domain" > "$out/sweep.log" 2>&1 ||
    { cat "$out/sweep.log" >&2; echo "FAIL: the sweep failed (kept: $out)" >&2; exit 1; }
  [ -s "$out/sweep.png" ] || { echo "FAIL: no plot (kept: $out)" >&2; exit 1; }
}
sweep
set +e
python3 "$src/tests/tools/check_fault_sweep.py" "$out/sweep.csv"
rc=$?
set -e
if [ $rc = 3 ]; then
  echo "the machine stalled during a failed flight: the sweep once more"
  cp "$out/sweep.csv" "$out/sweep_first.csv"
  sweep
  rc=0
  python3 "$src/tests/tools/check_fault_sweep.py" "$out/sweep.csv" || rc=$?
fi
[ $rc = 0 ] || { echo "FAIL: a flight of the sweep failed (kept: $out)" >&2; exit 1; }
# A panel whose flights all diverged (here: the delay panel's one flight marked so) is drawn
# with a note: gnuplot refuses a plot without a single point, which ended the sweep after its
# CSV was written.
awk -F, -v OFS=, 'NR > 1 && $2 == "delay" { $8 = 1 } { print }' "$out/sweep.csv" > "$out/div.csv"
mv "$out/div.csv" "$out/sweep.csv"
rm -f "$out/sweep.png"
"$src/deploy/fault_sweep.py" --out "$out" --plot-only > "$out/plot.log" 2>&1 ||
  { cat "$out/plot.log" >&2; echo "FAIL: --plot-only with every delay flight diverged (kept: $out)" >&2; exit 1; }
[ -s "$out/sweep.png" ] || { echo "FAIL: no plot with an empty panel (kept: $out)" >&2; exit 1; }
rm -rf "$out"
echo "ok: fault sweep on a small grid; a panel whose flights all diverged is drawn with a note"
