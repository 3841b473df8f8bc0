#!/usr/bin/env bash
# The dashboard cannot be starved: during a real-time flight (4 vehicles) 100 event-stream
# clients and 300 sockets that connect and send nothing (tests/tools/dashboard_load.py):
# 64 streams are served (the cap), the other 36 refused with 503; /api/fleet answers every
# poll, in 100 ms or less at the median; the half-open sockets are closed by the server
# (after its 2 s I/O time-out); and the flight records every step and converges (exit 0).
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 30 "$port"
python3 "$src/tests/tools/dashboard_load.py" "$port" --events 100 --half-open 300 --polls 40 \
  --seconds 8 > "$work/load.json" || fail "the load tool failed"
cat "$work/load.json"
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$work/load.json" "$1"; }
[ "$(field event_clients_accepted)" = 64 ] && [ "$(field event_clients_refused)" = 36 ] ||
  fail "expected 64 event streams served and 36 refused"
[ "$(field fleet_failures)" = 0 ] || fail "/api/fleet failed $(field fleet_failures) of 40 times"
at_least 100 "$(field fleet_ms_median)" || fail "/api/fleet took $(field fleet_ms_median) ms at the median"
[ "$(field half_open)" = 300 ] && [ "$(field half_open_closed_by_server)" = 300 ] ||
  fail "the server did not close the half-open sockets: $(field half_open_closed_by_server) of $(field half_open)"
at_least "$(field events_read)" 64 || fail "the streams carried no events"
wait_realtime $launcher "$work/launch.log" "$work/rt"
converged "$work/rt" 4 0.05
pass "100 event clients (64 served, 36 refused), 300 half-open sockets: /api/fleet median $(field fleet_ms_median) ms, max $(field fleet_ms_max) ms; every step recorded, converged"
