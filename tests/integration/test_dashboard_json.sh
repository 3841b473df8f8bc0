#!/usr/bin/env bash
# The web dashboard over HTTP, from a real run: 4 vehicles fly in real time with --http; the
# fleet summary shows 4 vehicles and errors that shrink between two reads 4 s apart, a
# vehicle's chart series grows, and the page, its script and Chart.js (from Debian's
# libjs-chart.js, not a CDN) are served; the link table has every (topic, reader, vehicle) of
# the loop as the readers measure it, at the control rate. (The page itself in a browser:
# test_dashboard_browser.)
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 20 "$port"
echo "$(date +%T.%N): the loop is closed; checking the dashboard"
python3 "$src/tests/tools/check_dashboard_json.py" "$port" || fail "dashboard check failed"
kill -INT $launcher; wait $launcher || true
pass "dashboard JSON and page served from a live run"
