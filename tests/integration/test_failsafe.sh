#!/usr/bin/env bash
# The plant's failsafe (quad/failsafe.h) in a real-time flight: 4 vehicles; the attitude
# controller is frozen (SIGSTOP) for 1.6 s, so the plant hears no fresh actuator command:
# after 0.25 s (realtime.failsafe.timeout) every vehicle is levelled at hover thrust, after 1 s
# more it descends; once the controller runs again the failsafe ends and the flight finishes
# converged. The monitor shows the failsafe live (/api/fleet) and logs each phase; the
# observer integrates with the failsafe's thrust, not the stale one, meanwhile.
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 30 "$port"
sleep 8
attitude=$(pgrep -f -- "quad_attitude .*--domain $domain( |$)") || fail "no attitude controller"
kill -STOP $attitude
sleep 0.5
fleet_json "$port" > "$work/during.json" || true
sleep 1.1
kill -CONT $attitude
# The steps the frozen link left incomplete are gaps in the recording (exit 5).
wait_expect $EXIT_RECORDING_GAPS $launcher "$work/launch.log"
for v in 0 1 2 3; do
  assert_failsafe_and_back "$work/rt" plant-0 $v
  [ "$(status "$work/rt" plant-0 vehicles.id=$v.failsafe_descents)" -ge 1 ] || fail "vehicle $v did not descend"
  grep -q "vehicle $v: failsafe level" "$work/rt/events.jsonl" || fail "events.jsonl: no failsafe of vehicle $v"
  grep -q "vehicle $v: failsafe off" "$work/rt/events.jsonl" || fail "events.jsonl: vehicle $v never left it"
done
# The observer does not integrate a stale thrust past the plant's failsafe timeout: it uses
# the failsafe law's thrust on its estimate (what that does to its error: the unit test
# ObserverInTheFailsafe; from this test's recording it was 3.6e-4 m against 2.0e-3 m with the
# stale thrust, but the recording does not always go on after the freeze).
obs="$work/rt/logs/observer-0.log"
for v in 0 1 2 3; do
  [ "$(status "$work/rt" observer-0 vehicles.id=$v.failsafe_thrust_entries)" -ge 1 ] ||
    fail "the observer kept vehicle $v's stale thrust: $(grep "vehicle $v:" "$obs" | head -n 2)"
done
# ... and saw every vehicle's thrust again, to the end of the flight.
[ "$(status "$work/rt" observer-0 vehicles_done)" = 4 ] || fail "the observer did not finish every vehicle"
python3 "$src/tests/tools/check_failsafe.py" "$work/during.json" "$work/rt/summary.json" || fail "failsafe not shown live, or the flight did not converge"
pass "stale commands: level, descend, recovered; shown live and logged"
