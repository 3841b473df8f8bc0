# The Fast DDS hop floors of deploy/bench_scale.sh and deploy/bench_dds.sh, sourced by both
# (needs $bin, $domain and $work set). Each prints a mean [us] of N loops (default 10000):
#   floor_pingpong [N]: the round trip between two processes (ping and pong);
#   floor_ring [N]: the loop time of a ring of four processes placed on the cores as the
#     launcher places the roles (plant and attitude on one core, observer and position on the
#     other): ping stands for the plant, relays 1-3 for the observer, position and attitude.
#     Two of its four hops are within a core, where a hop costs less than across one; both
#     hops of the round trip are across.
floor_pingpong() {
  "$bin/dds_pingpong" pong --domain "$domain" > "$work/pong.log" 2>&1 &
  local pong=$!
  "$bin/dds_pingpong" ping --domain "$domain" -n "${1:-10000}" 2>/dev/null | grep round_trips |
    sed 's/.*mean_us=\([0-9.]*\).*/\1/'
  kill -INT $pong; wait $pong || true
}
floor_ring() {
  local cpu=(0 1 1 0) pids=() i pin
  for i in 1 2 3; do
    pin=(); [ "$(nproc)" -ge 2 ] && pin=(taskset -c "${cpu[$i]}")
    "${pin[@]}" "$bin/dds_pingpong" relay --hop $i --domain "$domain" > "$work/relay$i.log" 2>&1 &
    pids+=($!)
  done
  pin=(); [ "$(nproc)" -ge 2 ] && pin=(taskset -c "${cpu[0]}")
  "${pin[@]}" "$bin/dds_pingpong" ping --hops 4 --domain "$domain" -n "${1:-10000}" 2>/dev/null |
    grep round_trips | sed 's/.*mean_us=\([0-9.]*\).*/\1/'
  kill -INT "${pids[@]}"; wait "${pids[@]}" || true
}
