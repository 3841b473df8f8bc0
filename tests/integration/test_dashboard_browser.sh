#!/usr/bin/env bash
# The dashboard page in a real browser (Debian's chromium, headless, driven over the DevTools
# protocol by tests/tools/browser_check.py): 4 vehicles fly in real time with --http; the page
# shows 4 vehicle rows, its charts' data grow between two reads 3 to 20 s apart, and a screenshot
# is saved as a test artefact (build/test-artefacts/dashboard.png). Without chromium (or
# python3-websocket) the test FAILS: deploy/setup.sh installs both.
# The loop keeps the launcher's SCHED_FIFO priorities: under normal scheduling Chromium's start
# starves it past the inner loop's ~5 ms delay margin and the vehicles diverge (seen). The
# monitor and the browser then run on what is left of 2 cores (the page came up in 8 s here;
# 11 to 46 s while the monitor still read every loop sample itself): the flight lasts 60 s.
source "$(dirname "$0")/../lib.sh" "$@"
need_browser
port=$((18000 + domain))
artefacts="$bin/../test-artefacts"
mkdir -p "$artefacts"
start_fleet4_dashboard 60 "$port"
/usr/bin/python3 "$src/tests/tools/browser_check.py" "http://127.0.0.1:$port/" "$artefacts/dashboard.png" 4 ||
  fail "the dashboard page failed in the browser"
[ -s "$artefacts/dashboard.png" ] || fail "no screenshot"
kill -INT $launcher; wait $launcher || true
pass "dashboard renders 4 vehicles live in headless chromium; screenshot $artefacts/dashboard.png"
