#!/usr/bin/env bash
# Faults set and cleared from the dashboard page in a real browser (headless Chromium,
# tests/tools/browser_faults.py), through the launcher's fault table: 4 vehicles fly in real
# time with --http; the page, opened with the token quad_launch wrote to OUT/dashboard.token,
# sets 20 ms on estimate -> position with its form and sees that link's latency reach 20 ms,
# clears it and sees it fall; a write from the page without the token gets 401 and changes
# nothing. The launcher's log and the recorder's events.jsonl record both changes as coming
# from the dashboard (the recorder's name), as they record quadctl's. The token file is mode 0600.
source "$(dirname "$0")/../lib.sh" "$@"
need_browser
port=$((18000 + domain))
artefacts="$bin/../test-artefacts"
mkdir -p "$artefacts"
start_fleet4_dashboard 60 "$port"
token_file=$work/rt/dashboard.token
[ "$(stat -c %a "$token_file")" = 600 ] || fail "dashboard.token has mode $(stat -c %a "$token_file"), expected 600"
/usr/bin/python3 "$src/tests/tools/browser_faults.py" "http://127.0.0.1:$port/" "$(cat "$token_file")" \
  "$artefacts/dashboard_faults.png" || fail "the faults panel failed in the browser"
kill -INT $launcher
wait $launcher || true
grep -q "faults (version [0-9]*, from recorder@.*): estimate -> position, every vehicle: delay 20 ms" \
  "$work/launch.log" || fail "the launcher did not log the fault set from the dashboard"
grep -q "faults (version [0-9]*, from recorder@.*): none" "$work/launch.log" ||
  fail "the launcher did not log the clear from the dashboard"
python3 - "$work/rt/events.jsonl" << 'PY' || fail "events.jsonl does not record the two changes"
import json, sys
faults = [json.loads(l)["event"] for l in open(sys.argv[1]) if json.loads(l)["topic"] == "faults"]
assert any("delay 20 ms" in e for e in faults), faults
assert faults[-1].endswith("): none"), faults
print("events.jsonl: %d fault tables, the last: %s" % (len(faults), faults[-1]))
PY
pass "faults set and cleared from the page through the launcher; a write without the token refused"
