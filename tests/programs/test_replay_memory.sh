#!/usr/bin/env bash
# quad_replay streams a recording larger than the memory it is given: 16 vehicles fly 20 s at
# 1 kHz in the reference runner (320 016 steps; a run.mcap of ~85 MB, ~260 MB as steps held in
# memory, ~800 B each); quad_replay, its data limited to 48 MiB (prlimit --data: the heap and
# every private mapping), reads it, its cursor goes to the middle, to the end, back near the
# start and to the end again, and at each stop every vehicle's time is the cursor's; at the end
# every vehicle's ||dp|| (current, max) is summary.json's final one, the same doubles; the steps
# it held at once stay under 1 % of the run.
source "$(dirname "$0")/../lib.sh" "$@"
command -v prlimit > /dev/null || fail "prlimit not found (util-linux)"
port=$((18000 + domain))
limit=$((48 << 20))
python3 "$src/deploy/fleet_scenario.py" 16 --duration 20 --control-hz 1000 -o "$work/s.yaml" > /dev/null
"$bin/quad_reference" -s "$work/s.yaml" -o "$work/run" --no-csv -l warn > "$work/ref.log" 2>&1 ||
  fail "quad_reference exited $?: $(tail -n 3 "$work/ref.log")"
size=$(stat -c %s "$work/run/run.mcap")
[ "$size" -gt "$limit" ] || fail "run.mcap is $size bytes, not larger than the limit $limit"
prlimit --data=$limit "$bin/quad_replay" "$work/run" --http "$port" > "$work/replay.log" 2>&1 &
replay=$!
# On any exit the replay goes too (lib.sh's cleanup then reports with the status kept).
stop_replay() {
  local rc=$?
  set +e
  kill $replay 2> /dev/null
  (exit $rc)
  cleanup
}
trap stop_replay EXIT
wait_log "replay on http://" "$work/replay.log" 60
python3 - "http://127.0.0.1:$port" "$work/run/summary.json" << 'EOF' || fail "the replay under the limit"
import json, sys, urllib.request
base, summary = sys.argv[1], json.load(open(sys.argv[2]))
def get(path):
    with urllib.request.urlopen(base + path, timeout=60) as r:
        return json.loads(r.read())
for at in (10.0, 20.0, 0.5, 20.0):
    info = get("/api/replay?at=%g" % at)
    fleet = get("/api/fleet")
    ts = {round(v["t"], 9) for v in fleet["vehicles"]}
    assert info["at"] == at and ts == {at}, "cursor %g: the vehicles at %s" % (at, sorted(ts))
    print("cursor %5.1f s: 16 vehicles at t = %g, held at most %d of %d steps"
          % (at, at, info["held_steps_max"], info["steps"]))
assert info["steps"] == 16 * 20001, info
assert info["held_steps_max"] < info["steps"] / 100, info
final = {v["id"]: v["err_p"] for v in summary["vehicles"]}
for v in fleet["vehicles"]:
    want = final[v["id"]]
    assert v["err_p"]["current"] == want["final"] and v["err_p"]["max"] == want["max"], \
        "vehicle %d: %s against summary.json's %s" % (v["id"], v["err_p"], want)
print("the end: every vehicle's ||dp|| is summary.json's")
EOF
kill -0 $replay 2> /dev/null || fail "quad_replay died: $(tail -n 3 "$work/replay.log")"
kill -INT $replay
wait $replay || fail "quad_replay did not exit 0 on SIGINT: $(tail -n 3 "$work/replay.log")"
pass "a $((size >> 20)) MiB recording replays within a $((limit >> 20)) MiB data limit"
