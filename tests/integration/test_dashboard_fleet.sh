#!/usr/bin/env bash
# The dashboard with 64 vehicles in a real browser (headless Chromium, tests/tools/browser_fleet.py):
# 64 vehicles fly in real time (250 Hz control, one process per role) with --http; the page shows the
# fleet's highest and median error instead of 64 lines, stays responsive (its event-loop lag,
# drawing and series times measured for 15 s, written to build/test-artefacts/dashboard_fleet64.json
# and quoted in docs/operations.md), and one vehicle focused from the selector gets its Figs. 2-6.
source "$(dirname "$0")/../lib.sh" "$@"
need_browser
port=$((18000 + domain))
artefacts="$bin/../test-artefacts"
mkdir -p "$artefacts"
python3 "$src/deploy/fleet_scenario.py" 64 --duration 90 --control-hz 250 --physics-hz 1000 -o "$work/fleet64.yaml"
"$bin/quad_launch" -s "$work/fleet64.yaml" -o "$work/rt" -D "$domain" -m realtime -n 0 --no-figures \
  --decimate 10 --http "$port" --timeout 300 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "dashboard on http://127.0.0.1:$port/" "$work/rt/logs/recorder.log" 60
wait_log "loop closed" "$work/rt/logs/plant-0.log" 60
/usr/bin/python3 "$src/tests/tools/browser_fleet.py" "http://127.0.0.1:$port/" 64 \
  "$artefacts/dashboard_fleet64.json" "$artefacts/dashboard_fleet64.png" ||
  fail "the dashboard was not usable with 64 vehicles"
kill -INT $launcher
wait $launcher || true
pass "64 vehicles on the page: responsive, the fleet drawn as two lines, one vehicle in focus"
