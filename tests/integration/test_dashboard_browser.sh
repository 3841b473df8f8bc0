#!/usr/bin/env bash
# The dashboard page in a real browser (Debian's chromium, headless, driven over the DevTools
# protocol by tests/tools/browser_check.py): 4 vehicles fly in real time with --http; the page
# shows 4 vehicle rows, its charts' data grow between two reads 3 s apart, and a screenshot
# is saved as a test artefact (build/test-artefacts/dashboard.png). Without chromium (or
# python3-websocket) the test FAILS: deploy/setup.sh installs both.
# The loop keeps the launcher's SCHED_FIFO priorities: under normal scheduling Chromium's start
# starves it past the inner loop's ~5 ms delay margin and the vehicles diverge (seen). The
# monitor and the browser then run on what is left of 2 cores, so the page comes up slowly
# (up to ~20 s): the flight lasts 45 s.
source "$(dirname "$0")/lib.sh" "$@"
command -v chromium > /dev/null || fail "chromium not installed (Debian package chromium; deploy/setup.sh installs it)"
/usr/bin/python3 -c "import websocket" 2> /dev/null || fail "python3-websocket not installed (deploy/setup.sh installs it)"
port=$((18000 + domain))
artefacts="$bin/../test-artefacts"
mkdir -p "$artefacts"
sed -n '1,55p' "$src/deploy/scenarios/fleet.yaml" | sed "s/^duration: .*/duration: 45.0/; s/^name: .*/name: fleet4/" > "$work/fleet4.yaml"
"$bin/quad_launch" -s "$work/fleet4.yaml" -o "$work/rt" -D "$domain" -m realtime --no-figures \
  --http "$port" --timeout 150 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "dashboard on http://127.0.0.1:$port/" "$work/rt/logs/recorder.log" 30
wait_log "loop closed" "$work/rt/logs/plant-0.log" 30
/usr/bin/python3 "$src/tests/tools/browser_check.py" "http://127.0.0.1:$port/" "$artefacts/dashboard.png" 4 ||
  fail "the dashboard page failed in the browser"
[ -s "$artefacts/dashboard.png" ] || fail "no screenshot"
kill -INT $launcher; wait $launcher || true
pass "dashboard renders 4 vehicles live in headless chromium; screenshot $artefacts/dashboard.png"
