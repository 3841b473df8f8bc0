#!/usr/bin/env bash
# A finished run in the dashboard (quad_launch --replay, which runs quad_replay): 4 vehicles fly
# 10 s in lock-step; the page then opened on the replay in headless Chromium
# (tests/tools/browser_replay.py) shows every vehicle's final ||dp|| exactly as summary.json has
# it, and its time slider moves the tables and charts to the middle of the run. A damaged file is
# refused (exit 1, naming the byte), a folder without run.mcap too (exit 2).
source "$(dirname "$0")/../lib.sh" "$@"
need_browser
port=$((18000 + domain))
artefacts="$bin/../test-artefacts"
mkdir -p "$artefacts"
fleet4 10 "$work/fleet4.yaml"
launch_expect $EXIT_OK "$work/ls.log" -s "$work/fleet4.yaml" -o "$work/ls" -D "$domain" --no-figures
"$bin/quad_launch" --replay "$work/ls" --http "$port" > "$work/replay.log" 2>&1 &
replay=$!
wait_log "replay on http://127.0.0.1:$port/" "$work/replay.log" 30
/usr/bin/python3 "$src/tests/tools/browser_replay.py" "http://127.0.0.1:$port/" "$work/ls/summary.json" \
  "$artefacts/dashboard_replay.png" || fail "the replay page failed in the browser"
kill -INT $replay
wait $replay || fail "quad_replay did not exit 0 on SIGINT"
# Bad input: a folder without a recording; a damaged one.
cp "$work/ls/run.mcap" "$work/bad.mcap"
printf 'XXXXXXXX' | dd of="$work/bad.mcap" bs=1 seek=4000 conv=notrunc 2> /dev/null
set +e
timeout 30 "$bin/quad_replay" "$work" --http "$port" > "$work/none.log" 2>&1
rc_none=$?
timeout 30 "$bin/quad_replay" "$work/bad.mcap" --http "$port" > "$work/bad.log" 2>&1
rc_bad=$?
set -e
[ $rc_none = 2 ] && grep -q "run.mcap: no such file" "$work/none.log" || fail "a folder without run.mcap: $(cat "$work/none.log")"
[ $rc_bad = 1 ] && grep -q "bad.mcap" "$work/bad.log" || fail "a damaged file: $(cat "$work/bad.log")"
pass "a finished run replays in the page with its final errors; the slider moves it; bad files refused"
