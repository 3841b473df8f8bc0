#!/usr/bin/env bash
# Hot standby: 4 vehicles in real time with a second attitude controller (--standby: the
# same inputs, its own adaptation, ownership strength 5 against the primary's 10). The
# primary is killed (SIGKILL) mid-flight: the plant's actuator link of every vehicle changes
# writer, with no gap longer than the liveliness lease plus a period and a margin (0.1 +
# 0.002 + 0.05 s), the plant and the observer notice the kill within 200 ms (liveliness lost),
# the failsafe never starts, the attitude error ‖Δε‖ stays below 0.01 in
# the 3 s after the kill, and the flight finishes converged (the launcher exits 1: a child
# died, its standby flew on).
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
fleet4 25 "$work/fleet4.yaml"
"$bin/quad_launch" -s "$work/fleet4.yaml" -o "$work/rt" -D "$domain" -m realtime --no-figures \
  --standby --http "$port" --timeout 150 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "loop closed" "$work/rt/logs/plant-0.log" 30
sleep 8
primary=$(pgrep -f -- "quad_attitude .*--name attitude-0 ") || fail "no primary attitude controller"
t_kill=$(date +%T.%N)
kill -KILL $primary
sleep 3
fleet_json "$port" > "$work/after.json"
set +e; wait $launcher; rc=$?; set -e
[ $rc = 1 ] || fail "launcher exit $rc, expected 1 (a child died, the standby flew on)"
grep -q "attitude-0 killed by signal 9 .*its hot standby flies on" "$work/launch.log" || fail "no failover in the launcher's log"
[ "$(status "$work/rt" plant-0 failsafe_entries)" = 0 ] ||
  fail "the failsafe started: $(grep "failsafe:" "$work/rt/logs/plant-0.log" | head -n 2)"
# A killed process is noticed within 200 ms: the actuator writers' liveliness lease is 0.1 s,
# so its readers (plant, observer) report the primary's loss 0.1 s after its last command.
for r in plant-0 observer-0; do
  t_lost=$(grep -m1 "actuator: 1 writer(s) lost liveliness" "$work/rt/logs/$r.log" | grep -o '^\[[0-9:.]*\]' | tr -d '[]')
  [ -n "$t_lost" ] || fail "$r never reported the killed primary's liveliness lost"
  python3 -c "
import sys
s = lambda t: sum(float(x) * f for x, f in zip(t.split(':'), (3600, 60, 1)))
dt = s(sys.argv[2]) - s(sys.argv[1])
assert 0.0 < dt < 0.2, 'killed at %s, liveliness lost at %s: %.3f s' % (sys.argv[1], sys.argv[2], dt)
print('$r: the killed primary noticed after %.0f ms' % (dt * 1e3))" "$t_kill" "$t_lost" || fail "$r did not notice the kill within 200 ms"
done
python3 - "$work/after.json" "$work/rt" <<'PY' || fail "the standby did not take over cleanly"
import csv, json, sys
j = json.load(open(sys.argv[1]))
act = [l for l in j["links"] if l["topic"] == "actuator" and l["reader"] == "plant-0"]
assert len(act) == 4, act
for l in act:
    assert l["writer_changes"] >= 1 and l["gap_max_s"] < 0.152, l
s = json.load(open(sys.argv[2] + "/summary.json"))
finals = [v["err_p"]["final"] for v in s["vehicles"]]
assert all(f < 0.05 for f in finals), finals
# The attitude error after the kill (8 s into the 25 s flight: t in [8, 12] covers it).
worst = 0.0
for v in range(4):
    rows = list(csv.DictReader(open("%s/vehicle_%d.csv" % (sys.argv[2], v))))
    worst = max(worst, max(float(r["dq_eps"]) for r in rows if 8.0 <= float(r["t"]) <= 14.0))
assert worst < 0.01, worst
print("ok: gaps %s s, writer changes %s, worst |de| after the kill %.1e, final |dp| %s m"
      % (["%.3f" % l["gap_max_s"] for l in act], [l["writer_changes"] for l in act], worst,
         ["%.1e" % f for f in finals]))
PY
pass "primary attitude controller killed: the standby took over without a failsafe, converged"
