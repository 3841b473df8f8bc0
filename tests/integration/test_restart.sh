#!/usr/bin/env bash
# Kill and restart: in a real-time flight (4 vehicles, the launcher with --respawn 1) each
# service in turn is killed with SIGKILL mid-flight; the launcher starts it again, it rejoins
# (mission and faults by durability; a restarted observer starts at the measured position),
# the plant's failsafe holds the vehicles meanwhile, and the flight finishes converged; the
# recording has a gap at each kill (exit 5, the gaps named in the verdict).
source "$(dirname "$0")/../lib.sh" "$@"
fleet4 40 "$work/fleet4.yaml"
"$bin/quad_launch" -s "$work/fleet4.yaml" -o "$work/rt" -D "$domain" -m realtime --no-figures \
  --respawn 1 --timeout 160 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "loop closed" "$work/rt/logs/plant-0.log" 30
for role in observer position attitude; do
  sleep 6
  pkill -KILL -f -- "quad_$role .*--domain $domain( |$)" || fail "no $role to kill"
  wait_log "$role-0 killed by signal 9 .*restarting it in 0.5 s" "$work/launch.log" 10
  wait_log "started $role-0" "$work/launch.log" 10
done
wait_expect $EXIT_RECORDING_GAPS $launcher "$work/launch.log"
[ "$(status "$work/rt" launch verdict.gaps | python3 -c 'import json,sys; print(len(json.load(sys.stdin)))')" -ge 1 ] ||
  fail "no gap named in the verdict: $(status "$work/rt" launch verdict)"
[ "$(status "$work/rt" observer-0 vehicles.id=0.joined_at_step)" -ge 1 ] ||
  fail "the restarted observer did not start at the measured position (joined at step $(status "$work/rt" observer-0 vehicles.id=0.joined_at_step))"
converged "$work/rt" 4 0.05
pass "observer, position and attitude controller each killed and restarted in flight: converged"
