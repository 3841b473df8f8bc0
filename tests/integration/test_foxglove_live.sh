#!/usr/bin/env bash
# Foxglove live: a flying run's recorder serves it over the Foxglove WebSocket protocol
# (quad_launch --foxglove PORT), and Foxglove's own client library (tests/node/
# check_foxglove.mjs: @foxglove/ws-protocol, @foxglove/omgidl-serialization) connects,
# subscribes to every channel and decodes every message against the advertised schemas:
# - lock-step, the 4-vehicle fleet (the plant started 3 s late, so that the client is there
#   before the first step): the "time" capability and time frames that only go forward, every
#   vehicle's channels, the truth positions equal to the CSVs bit for bit; bad client frames
#   (not JSON, an unknown op, an unknown channel, a binary frame) answered with error statuses
#   and a 100 KiB frame with a close (1009),
#   counted in the recorder's status, and the run unharmed (exit 0);
# - real time, the same fleet: no time capability, the same channels and values;
# - both: the 3D scene's messages valid against Foxglove's published schemas, each transform
#   equal to its truth; deploy/foxglove/layout.json's topics and plotted fields all there.
source "$(dirname "$0")/../lib.sh" "$@"
command -v node > /dev/null || fail "node not found (deploy/setup.sh test installs Node.js)"
[ -d "$src/tests/node/node_modules/@foxglove/ws-protocol" ] ||
  fail "tests/node has no node_modules (deploy/setup.sh test runs npm ci there)"
port=$((19000 + domain))
for mode in lockstep realtime; do
  fleet4 6 "$work/fleet4.yaml"
  "$bin/quad_launch" -s "$work/fleet4.yaml" -m $mode -o "$work/$mode" -D "$domain" --no-figures \
    --view log --foxglove "$port" --start-delay plant=3 --timeout 120 > "$work/$mode.log" 2>&1 &
  launcher=$!
  wait_log "Foxglove WebSocket server on ws://127.0.0.1:$port" "$work/$mode/logs/recorder.log" 30
  bad=$([ $mode = lockstep ] && echo --bad-frames || true)
  node "$src/tests/node/check_foxglove.mjs" "ws://127.0.0.1:$port" --seconds 6 \
    --out "$work/$mode.json" $bad || fail "$mode: the Foxglove client failed"
  if [ $mode = lockstep ]; then
    wait_expect $EXIT_OK $launcher "$work/$mode.log"
    [ "$(status "$work/$mode" recorder foxglove.bad_requests)" -ge 4 ] ||
      fail "the bad frames were not counted: $(status "$work/$mode" recorder foxglove)"
  else
    wait_realtime $launcher "$work/$mode.log" "$work/$mode"
  fi
  python3 "$src/tests/tools/check_foxglove_live.py" "$work/$mode.json" "$work/$mode" $mode \
    "$src/deploy/foxglove/layout.json" ||
    fail "$mode: what Foxglove got is not the recording"
done
pass "Foxglove's client decoded every channel live, equal to the recording, in lock-step and real time"
