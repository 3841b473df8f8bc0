#!/usr/bin/env bash
# A machine stall is not a loop that cannot keep real time: 4 vehicles in real time, and 150 ms
# mid-flight in which every CPU is taken from every process (tests/tools/machine_stall.py: a
# busy loop at the highest SCHED_FIFO priority on each CPU, as a hypervisor's pause looks from
# inside). The commands on their way then, or whose step came due then, come back up to
# 150 ms late: more than half of a 0.1 s window, which ended the run with "could not keep real
# time" (a 60 ms stall did). The plant's stall watch saw the stall, so the loop keeping leaves
# them out (quad/roles/loop_keeping.h): the run flies on, no failsafe, no verdict's failure.
source "$(dirname "$0")/../lib.sh" "$@"
fleet4 10 "$work/fleet4.yaml"
"$bin/quad_launch" -s "$work/fleet4.yaml" -o "$work/rt" -D "$domain" -m realtime --no-figures \
  --view log --timeout 130 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "loop closed" "$work/rt/logs/plant-0.log" 30
sleep 3
python3 "$src/tests/tools/machine_stall.py" 0.15 || fail "could not stall the machine"
set +e; wait $launcher; rc=$?; set -e
behind=$(status "$work/rt" plant-0 behind)
[ "$behind" = null ] || fail "the plant took the stall for a loop that cannot keep real time: $behind"
stalls=$(status "$work/rt" plant-0 machine_stalls)
[ "$stalls" -ge 1 ] || fail "the plant's stall watch saw no stall ($stalls)"
left_out=$(status "$work/rt" plant-0 loop_keeping.commands_in_stalls)
[ "$left_out" -gt 0 ] || fail "no command was left out of the loop keeping for the stall"
[ "$(status "$work/rt" plant-0 failsafe_entries)" = 0 ] ||
  fail "the failsafe started: $(grep "failsafe:" "$work/rt/logs/plant-0.log" | head -n 2)"
failures=$(status "$work/rt" launch verdict.failures)
[ "$failures" = "[]" ] || fail "the launcher's verdict has failures: $failures (exit $rc)"
# The recording may miss the steps the controllers skipped in the stall (exit 5, named);
# nothing else may fail.
[ $rc = 0 ] || [ $rc = $EXIT_RECORDING_GAPS ] || fail "launcher exit $rc"
converged "$work/rt" 4 0.1
pass "a 150 ms machine stall: $stalls stall(s) seen, $left_out command(s) left out, the fleet flew on (exit $rc)"
