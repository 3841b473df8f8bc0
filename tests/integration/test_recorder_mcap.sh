#!/usr/bin/env bash
# The distributed run's run.mcap, read by the ecosystem's libraries (tests/node/check_mcap.mjs:
# @mcap/core with every CRC and through the index, @foxglove/omgidl-serialization decoding
# every message against the file's IDL schema):
# - lock-step, the fleet for 3 s: every step of measurement, truth, estimate, setpoint and
#   actuator of each vehicle, at simulation time, the numbers equal to the recorder's CSVs
#   (and so to the reference runner's), the control topics (/links, /process_ready) and
#   /events recorded, and the 3D scene (/scene/transforms, /scene/entities) valid against
#   Foxglove's published schemas, each transform equal to its vehicle's truth, and each
#   vehicle's errors (/vehicle_<id>/errors) equal to its CSV's;
# - real time, the paper scenario for 8 s, 20 ms set on the estimate link and cleared: read
#   whole, numbers equal to the CSV, each fault table on /faults, the link reports on /links,
#   and links.csv (and its figure) showing the latency rise and fall;
# - the CSVs made again from the MCAP alone (quad_mcap_csv) equal the recorder's byte for byte
#   (lock-step), and quad_figures draws the figures and the link figure from it (real time).
source "$(dirname "$0")/../lib.sh" "$@"
command -v node > /dev/null || fail "node not found (deploy/setup.sh test installs Node.js)"
[ -d "$src/tests/node/node_modules/@mcap/core" ] ||
  fail "tests/node has no node_modules (deploy/setup.sh test runs npm ci there)"
check() { node "$src/tests/node/check_mcap.mjs" "$@"; }
field() { python3 -c "import json,sys; d=json.load(sys.stdin); print(d$1)"; }

# 3 s of a flight (converge_within widened: the verdict is not this test's subject), with the
# faults given (YAML lines) appended.
short() {  # short SCENARIO OUT [FAULTS...]
  python3 - "$@" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
text = re.sub(r"(?m)^duration: .*$", "duration: 3.0", text)
text = re.sub(r"(?m)^converge_within: .*\n", "", text) + "converge_within: 100.0\n"
if len(sys.argv) > 3:
    text += "faults:\n" + "".join(f"  - {f}\n" for f in sys.argv[3:])
open(sys.argv[2], "w").write(text)
PY
}
short "$src/deploy/scenarios/fleet.yaml" "$work/two.yaml"
launch_expect $EXIT_OK "$work/ls.log" -s "$work/two.yaml" -o "$work/ls" -D "$domain" --no-figures \
  --view none --timeout 120
report=$(check "$work/ls/run.mcap" --csv "$work/ls" --scene) || fail "check_mcap refused the lock-step run.mcap"
echo "$report"
vehicles=$(ls "$work/ls"/vehicle_*.csv | wc -l)
rows=$(($(wc -l < "$work/ls/vehicle_0.csv") - 1))
[ "$(echo "$report" | field "['vehicles']")" -eq "$vehicles" ] || fail "not every vehicle in the MCAP"
# Per CSV row: truth 24, estimate 6, setpoint 7, actuator 7 numbers (check_mcap.mjs).
[ "$(echo "$report" | field "['compared_numbers']")" -eq $((vehicles * rows * 44)) ] ||
  fail "expected $vehicles x $rows x 44 numbers compared with the CSVs"
# The measurements too (record_measurement: in the MCAP only), one a step.
[ "$(echo "$report" | field "['topics'].get('/vehicle_0/measurement', 0)")" -eq "$rows" ] ||
  fail "expected $rows measurements of vehicle 0"
for t in /links /process_ready /events; do
  [ "$(echo "$report" | field "['topics'].get('$t', 0)")" -gt 0 ] || fail "nothing on $t"
done
[ "$(echo "$report" | field "['scene']['transforms']")" -gt 0 ] || fail "no 3D scene in the MCAP"
[ "$(echo "$report" | field "['compared_errors']")" -gt 0 ] || fail "no /vehicle_<id>/errors compared with the CSVs"
pass "lock-step: $vehicles vehicles x $rows steps, every number equal to the CSVs; control topics, events and the 3D scene (each transform its truth's) in"
# The recorder's CSVs made again from its run.mcap alone (quad_mcap_csv): byte for byte.
"$bin/quad_mcap_csv" "$work/ls/run.mcap" --out "$work/ls_again" > "$work/again.log" 2>&1 ||
  fail "quad_mcap_csv on the lock-step run.mcap: $(tail -n 2 "$work/again.log")"
for f in "$work/ls"/vehicle_*.csv "$work/ls/links.csv"; do
  cmp "$f" "$work/ls_again/$(basename "$f")" || fail "$(basename "$f") from run.mcap differs from the recorder's"
done
pass "lock-step: every vehicle_<id>.csv and links.csv made from run.mcap equal the recorder's, byte for byte"

# Real time, 8 s: 20 ms on estimate -> position set at about 2 s (quadctl) and cleared 2.5 s
# later; links.csv and the link figure show it come and go, the MCAP has it on /faults.
short "$src/deploy/scenarios/paper.yaml" "$work/paper8.yaml"
sed -i 's/^duration: .*/duration: 8.0/' "$work/paper8.yaml"
"$bin/quad_launch" -s "$work/paper8.yaml" -o "$work/rt" -D "$domain" -m realtime --no-figures \
  --view none --timeout 120 > "$work/rt.log" 2>&1 &
launcher=$!
wait_log "loop closed" "$work/rt/logs/plant-0.log" 30
sleep 2
"$bin/quadctl" -D "$domain" fault set --topic estimate --reader position --delay 20ms > /dev/null ||
  fail "quadctl fault set failed"
sleep 2.5  # the latency window (512 samples at 500 Hz) turns over in about 1 s
"$bin/quadctl" -D "$domain" fault clear > /dev/null || fail "quadctl fault clear failed"
wait_realtime $launcher "$work/rt.log" "$work/rt"
report=$(check "$work/rt/run.mcap" --csv "$work/rt") || fail "check_mcap refused the real-time run.mcap"
echo "$report"
[ "$(echo "$report" | field "['topics'].get('/faults', 0)")" -ge 2 ] || fail "the fault set and cleared: not 2 tables on /faults"
[ "$(echo "$report" | field "['topics'].get('/links', 0)")" -gt 0 ] || fail "no link reports on /links"
# links.csv: the estimate -> position latency of vehicle 0 under 5 ms before, 20 ms or more in
# the middle of the fault, under 5 ms again at the end.
python3 - "$work/rt/links.csv" <<'PY' || fail "links.csv does not show the fault set and cleared"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if (r["topic"], r["reader"], r["vehicle"]) == ("estimate", "position-0", "0")]
if len(rows) < 6:
    sys.exit(f"FAIL: {len(rows)} rows of estimate -> position-0, vehicle 0 in links.csv")
p50 = [float(r["latency_p50_us"]) for r in rows]
t0 = int(rows[0]["wall_ns"])
print("estimate -> position p50 [us] over time:", [(round((int(r["wall_ns"]) - t0) / 1e9, 1), round(float(r["latency_p50_us"]))) for r in rows])
if not (p50[0] < 5000 and max(p50) >= 20000 and p50[-1] < 5000):
    sys.exit("FAIL: links.csv does not show 20 ms set and cleared")
PY
"$bin/quad_figures" "$work/rt" > "$work/figures.log" 2>&1 || fail "quad_figures: $(tail -n 2 "$work/figures.log")"
[ -s "$work/rt/figures/links.png" ] || fail "no link figure"
changes=$(grep -oE "[0-9]+ fault change" "$work/figures.log" | grep -oE "^[0-9]+" || echo 0)
[ "$changes" -ge 2 ] || fail "the link figure marks $changes fault changes, expected the set and the clear"
pass "real time: read whole, numbers equal to the CSV; the fault set and cleared on /faults, in links.csv and links.png"
# The link figure from the MCAP alone shows the same two fault changes (its /events).
mkdir "$work/rt_mcap"
cp "$work/rt/run.mcap" "$work/rt_mcap/"
"$bin/quad_figures" "$work/rt_mcap/run.mcap" > "$work/figures_mcap.log" 2>&1 ||
  fail "quad_figures run.mcap: $(tail -n 2 "$work/figures_mcap.log")"
[ -s "$work/rt_mcap/figures/links.png" ] && [ -s "$work/rt_mcap/figures/vehicle_0_fig3_errors.png" ] ||
  fail "quad_figures run.mcap drew no link figure or no Fig. 3"
changes=$(grep -oE "[0-9]+ fault change" "$work/figures_mcap.log" | grep -oE "^[0-9]+" || echo 0)
[ "$changes" -ge 2 ] || fail "the link figure from run.mcap marks $changes fault changes, expected 2"
pass "real time: Figs. 2-6 and the link figure, with both fault changes, drawn from run.mcap alone"
