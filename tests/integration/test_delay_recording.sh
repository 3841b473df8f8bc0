#!/usr/bin/env bash
# A delay within its bounds costs the recording no step. The bound is the loop topics'
# deadline: a delay's onset is a silence as long as the delay, and the attitude controller
# takes a link silent for more than a deadline for a dead one (its stale-input rule: no
# command then). Here the deadline is 16 periods (32 ms) and 20 ms of delay is set on every
# vehicle of one link, held 1 s and cleared, on each of the four links that fly through it
# (docs/operations.md, "Delay and loss margins": the inner loop's two diverge beyond 5 ms), in
# a real-time flight of 4 vehicles at 500 Hz. A sample late is still recorded: the samples a
# cleared delay still held are not overtaken by the ones behind them (which made the services
# drop them as old, and the recorder give 10 steps up at each clear). Expected: the run flown
# whole, no more than 2 steps (a transport loss) missing around any change of the table (20
# ms is 10 steps).
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
QUAD_FLEET4_DEADLINE_PERIODS=16 start_fleet4_dashboard 16 "$port"
sleep 3
for link in measurement:observer estimate:position attitude_setpoint:attitude actuator:observer; do
  "$bin/quadctl" -D "$domain" fault set --topic "${link%%:*}" --reader "${link##*:}" --delay 20ms > /dev/null ||
    fail "quadctl fault set $link failed"
  sleep 1
  "$bin/quadctl" -D "$domain" fault clear > /dev/null || fail "quadctl fault clear failed"
  sleep 0.5
done
wait_realtime $launcher "$work/launch.log" "$work/rt"
python3 "$src/tests/tools/check_delay_recording.py" "$work/rt" 0.002 ||
  fail "a delay set or cleared cost the recording steps"
pass "20 ms on four links, set and cleared in flight: no recorded step lost"
