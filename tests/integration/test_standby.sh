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
t_kill=$(date +%s%N)
kill -KILL $primary
sleep 3
fleet_json "$port" > "$work/after.json"
set +e; wait $launcher; rc=$?; set -e
[ $rc = $EXIT_FAILED ] || fail "launcher exit $rc, expected 1 (a child died, the standby flew on)"
[ "$(status "$work/rt" launch failed_over)" = attitude-0 ] && [ "$(status "$work/rt" launch children.name=attitude-0.signal)" = 9 ] ||
  fail "no failover in the launcher's status: $(grep attitude-0 "$work/launch.log" | tail -n 1)"
[ "$(status "$work/rt" plant-0 failsafe_entries)" = 0 ] ||
  fail "the failsafe started: $(grep "failsafe:" "$work/rt/logs/plant-0.log" | head -n 2)"
# A killed process is noticed within 200 ms: the actuator writers' liveliness lease is 0.1 s,
# so its readers (plant, observer) report the primary's loss 0.1 s after its last command.
# The first loss at or after the kill: a machine stall before it (every process's writers
# late at once) may have been reported as a loss already, and is not the kill's.
for r in plant-0 observer-0; do
  t_lost=$(status "$work/rt" $r readers.topic=actuator.liveliness_lost_ns |
    python3 -c "import json, sys; t = [x for x in json.load(sys.stdin) if x >= $t_kill]; print(t[0] if t else 'null')")
  [ "$t_lost" != null ] || fail "$r never reported the killed primary's liveliness lost"
  dt_ms=$(( (t_lost - t_kill) / 1000000 ))
  [ "$dt_ms" -gt 0 ] && [ "$dt_ms" -lt 200 ] || fail "$r did not notice the kill within 200 ms ($dt_ms ms)"
  echo "$r: the killed primary noticed after $dt_ms ms"
done
python3 "$src/tests/tools/check_standby.py" "$work/after.json" "$work/rt" || fail "the standby did not take over cleanly"
pass "primary attitude controller killed: the standby took over without a failsafe, converged"
