#!/usr/bin/env bash
# A 60-second chaos soak (deploy/chaos.sh): a real-time fleet of 16 with a standby attitude
# controller and a second monitor; six events from 10 s on, every 6 s, one of each kind in a
# seeded order (SIGKILL of the observer, the position controller, the primary attitude
# controller; a link fault set and cleared with quadctl; the second monitor killed and
# restarted; CPU hogs). The report is clean: every vehicle back within 0.1 m within 15 s of
# each event, no process left, memory growth at most 16 MiB per process, gaps in the
# recording only at the events, no torn CSV line, the launcher's verdict 5 (gaps) or 0.
source "$(dirname "$0")/../lib.sh" "$@"
QUAD_BIN="$bin" "$src/deploy/chaos.sh" --duration 60 --first 10 --every 6 --seed 3 \
  --out "$work/chaos" --domain "$domain" > "$work/chaos.log" 2>&1 ||
  { tail -n 12 "$work/chaos.log" >&2; fail "the chaos report is not clean"; }
grep "chaos report:" "$work/chaos.log"
[ "$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['events'])" "$work/chaos/report.json")" = 6 ] ||
  fail "expected 6 events"
[ -s "$work/chaos/chaos.png" ] || fail "no figure"
assert_none_left
pass "60 s of chaos, 6 events: the report is clean"
