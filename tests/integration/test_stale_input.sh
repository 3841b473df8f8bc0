#!/usr/bin/env bash
# Services do not act on stale inputs: in a real-time flight (4 vehicles) vehicle 1's
# measurement link to the attitude controller loses every sample for 1.5 s (`quadctl fault set
# --topic measurement --reader attitude --vehicle 1 --loss 1`) while its setpoints keep
# coming. The attitude controller stops commanding vehicle 1 (its measurement silent for more
# than a deadline) instead of combining fresh setpoints with an old attitude; the plant's
# failsafe holds vehicle 1 only; once the fault is cleared both resume and the flight
# converges.
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 30 "$port"
sleep 6
"$bin/quadctl" -D "$domain" fault set --topic measurement --reader attitude --vehicle 1 --loss 1 > /dev/null ||
  fail "quadctl fault set failed"
sleep 1.5
"$bin/quadctl" -D "$domain" fault clear > /dev/null || fail "quadctl fault clear failed"
# The steps the frozen link left incomplete are gaps in the recording (exit 5).
wait_expect $EXIT_RECORDING_GAPS $launcher "$work/launch.log"
att="$work/rt/logs/attitude-0.log"
att1() { status "$work/rt" attitude-0 "vehicles.id=1.$1"; }
plant() { status "$work/rt" plant-0 "vehicles.id=$1.$2"; }
[ "$(att1 stale_episodes)" -ge 1 ] && [ "$(att1 stale_inputs_skipped)" -ge 100 ] ||
  fail "the attitude controller acted on a stale measurement: $(att1 stale_inputs_skipped) steps skipped: $(grep -i stale "$att" | head -n 2)"
[ "$(status "$work/rt" attitude-0 vehicles_done)" = 4 ] || fail "vehicle 1's inputs never came back"
[ "$(plant 1 failsafe_entries)" -ge 1 ] || fail "no failsafe for vehicle 1"
[ "$(plant 1 failsafe)" = off ] || fail "vehicle 1 never left the failsafe ($(plant 1 failsafe) at the end)"
# The other vehicles: no failsafe, and no stale input either, but for what a machine stall
# explains: one the attitude controller's stall watch counted (machine_stalls > 0), which
# leaves every vehicle's input late at once and costs each at most the stall's length in
# steps: the longest stall any process of the run noted (its status's short_stalls). A watcher
# woken `late` ms late lost its CPU for up to late + 1 ms (it sleeps 1 ms at a time), and a
# pause of S ms passes over at most floor(S / dt) + 1 step ticks, whatever its phase against
# the steps. (Seen: a 15.8 ms stall, every vehicle stale for 1 step; a 35.6 ms one, 10 steps;
# a 45.7 ms one, 24 steps, at 2 ms: floor(46.7 / 2) + 1 = 24.)
att_stalls=$(status "$work/rt" attitude-0 machine_stalls)
explained=$(python3 - "$work/rt" <<'PY'
import glob, json, math, sys
run = sys.argv[1]
dt_ms = 1e3 * json.load(open(f"{run}/summary.json"))["dt"]
late = [ms for f in glob.glob(f"{run}/logs/*.status.json")
        for ms in (json.load(open(f)).get("short_stalls") or {}).get("late_ms", [])]
worst = max(late, default=None)
print(0 if worst is None else math.floor((worst + 1.0) / dt_ms) + 1)
PY
)
for v in 0 2 3; do
  [ "$(plant $v failsafe_entries)" = 0 ] || fail "vehicle $v went into the failsafe too"
  if [ "$(status "$work/rt" attitude-0 vehicles.id=$v.stale_episodes)" -gt 0 ]; then
    [ "$att_stalls" -gt 0 ] || fail "vehicle $v had stale inputs too, and the machine did not stall"
    worst=$(status "$work/rt" attitude-0 vehicles.id=$v.stale_longest_steps)
    [ "$worst" -le "$explained" ] ||
      fail "vehicle $v had stale inputs for $worst steps (the longest machine stall explains $explained)"
    echo "vehicle $v: stale for at most $worst step(s) during a machine stall ($att_stalls counted; the longest explains $explained)"
  fi
done
converged "$work/rt" 4 0.05
pass "a dead measurement link: no command on stale input, the failsafe for that vehicle only, recovered"
