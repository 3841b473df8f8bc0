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
python3 - "$port" <<'PY' || fail "the monitor does not show the frozen observer's events per vehicle"
import json, sys, urllib.request
j = json.loads(urllib.request.urlopen("http://127.0.0.1:%s/api/fleet" % sys.argv[1], timeout=5).read())
est = {l["vehicle"]: l for l in j["links"] if l["topic"] == "estimate"}
assert sorted(est) == [0, 1, 2, 3], sorted(est)
# 0.8 s of silence at a 16 ms deadline: about 50 misses per vehicle (at least 20 counted here,
# whatever the timer's granularity); one liveliness loss per vehicle (its writer's).
for v, l in est.items():
    assert l["deadline_missed"] >= 20 and l["liveliness_lost"] >= 1, l
# The plant's measurement links, untouched: at most a stray miss from a machine stall.
others = [l for l in j["links"] if l["topic"] == "measurement" and l["reader"].startswith("attitude")]
assert len(others) == 4 and all(l["deadline_missed"] <= 2 and l["liveliness_lost"] == 0 for l in others), others
print("ok: estimate at position: deadline misses %s, liveliness lost %s (vehicles 0-3)"
      % ([est[v]["deadline_missed"] for v in range(4)], [est[v]["liveliness_lost"] for v in range(4)]))
PY
kill -INT $launcher; wait $launcher || true
events="$work/rt/events.jsonl"
for v in 0 1 2 3; do
  grep -q "vehicle $v at position-0: requested deadline missed.*\"topic\":\"estimate\"" "$events" ||
    fail "events.jsonl has no deadline miss of vehicle $v's estimate"
  grep -q "vehicle $v at position-0: writer lost liveliness.*\"topic\":\"estimate\"" "$events" ||
    fail "events.jsonl has no liveliness loss of vehicle $v's estimate writer"
done
pass "a frozen observer shows per vehicle in the monitor: deadline misses and liveliness loss of estimate"
