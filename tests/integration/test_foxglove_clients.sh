#!/usr/bin/env bash
# Foxglove clients that misbehave cost the fleet nothing and leave nothing behind
# (tests/node/foxglove_clients.mjs, Foxglove's own client library): in a real-time flight of
# the 4-vehicle fleet with the Foxglove server on,
# - one client subscribes to every channel and then never reads for 12 s (12 s of every
#   channel: more than its queue and the kernel's socket buffers hold; 6 s sometimes was
#   not): the server drops its messages beyond its queue (counted in the recorder's status),
#   and the run is flown and recorded whole all the same;
# - meanwhile 100 clients connect one after another, subscribe to everything and drop their
#   connections without a close handshake: afterwards the recorder holds no more file
#   descriptors than before, and at the end no client is left connected.
source "$(dirname "$0")/../lib.sh" "$@"
command -v node > /dev/null || fail "node not found (deploy/setup.sh test installs Node.js)"
[ -d "$src/tests/node/node_modules/@foxglove/ws-protocol" ] ||
  fail "tests/node has no node_modules (deploy/setup.sh test runs npm ci there)"
port=$((19000 + domain))
url=ws://127.0.0.1:$port
fleet4 18 "$work/fleet4.yaml"
"$bin/quad_launch" -s "$work/fleet4.yaml" -m realtime -o "$work/rt" -D "$domain" --no-figures \
  --view log --foxglove "$port" --timeout 120 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "Foxglove WebSocket server on" "$work/rt/logs/recorder.log" 30
wait_log "matched;" "$work/rt/logs/plant-0.log" 30
sleep 1  # every channel has had its first message, so is advertised
recorder=$(pgrep -f -- "quad_recorder .*--domain $domain( |$)") || fail "no recorder running"
fds() { ls "/proc/$recorder/fd" | wc -l; }
before=$(fds)
node "$src/tests/node/foxglove_clients.mjs" stall "$url" --seconds 12 > "$work/stall.json" &
stall=$!
sleep 0.5
node "$src/tests/node/foxglove_clients.mjs" churn "$url" --count 100 > "$work/churn.json" ||
  fail "the 100 clients: $(cat "$work/churn.json")"
wait $stall || fail "the stalled client failed"
sleep 1.5  # the server's side of the last connections closed
after=$(fds)
[ "$after" -le "$before" ] ||
  fail "the recorder holds $after file descriptors after 101 clients came and went, $before before"
wait_realtime $launcher "$work/launch.log" "$work/rt"
[ "$(status "$work/rt" recorder foxglove.connections)" -ge 101 ] ||
  fail "connections counted: $(status "$work/rt" recorder foxglove)"
[ "$(status "$work/rt" recorder foxglove.clients)" = 0 ] ||
  fail "clients still connected at the end: $(status "$work/rt" recorder foxglove)"
dropped=$(status "$work/rt" recorder foxglove.dropped)
[ "$dropped" -gt 0 ] || fail "the client that never read lost nothing: its queue is not bounded"
pass "a client that never read lost $dropped messages and the fleet none; 100 dropped connections left $after file descriptors ($before before)"
