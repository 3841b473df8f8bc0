#!/usr/bin/env bash
# DDS status events reach the monitor per link and per vehicle: 4 vehicles fly in real time;
# the observer is frozen (SIGSTOP) for 0.8 s, longer than the estimate deadline (8 control
# periods, 16 ms) and the loop writers' liveliness lease (MANUAL_BY_TOPIC, asserted by every
# write, 0.1 s: AUTOMATIC liveliness would not do, Fast DDS ties it to the participant's 2 s
# lease, and a 2 s freeze showed no change at all). The position controller, which
# reads estimate, reports deadline misses on every vehicle's instance and the observer's
# writer losing liveliness on every vehicle it served; the monitor shows them in its link
# table (/api/fleet) and writes them in events.jsonl. The plant's measurement links, which
# the pause does not touch, show none (at most a stray miss from a machine stall).
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 16 "$port"
sleep 3
observer=$(pgrep -f -- "quad_observer .*--domain $domain( |$)") || fail "no observer process"
kill -STOP $observer
sleep 0.8
kill -CONT $observer
sleep 1.5
python3 "$src/tests/tools/check_link_events.py" "$port" || fail "the monitor does not show the frozen observer's events per vehicle"
kill -INT $launcher; wait $launcher || true
events="$work/rt/events.jsonl"
for v in 0 1 2 3; do
  grep -q "vehicle $v at position-0: requested deadline missed.*\"topic\":\"estimate\"" "$events" ||
    fail "events.jsonl has no deadline miss of vehicle $v's estimate"
  grep -q "vehicle $v at position-0: writer lost liveliness.*\"topic\":\"estimate\"" "$events" ||
    fail "events.jsonl has no liveliness loss of vehicle $v's estimate writer"
done
pass "a frozen observer shows per vehicle in the monitor: deadline misses and liveliness loss of estimate"
