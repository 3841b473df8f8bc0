#!/usr/bin/env bash
# A machine that cannot keep real time: 512 vehicles at 1 kHz control, without the recorder:
# four times the vehicle-steps a second of the 512 vehicles at 250 Hz a 2-core machine keeps
# (docs/performance.md). Their commands come back several milliseconds late, beyond three
# quarters of the inner loop's delay margin (3.5 ms), which used to send the whole fleet into
# the ground. The plant's loop keeping must see it within its first 0.1 s window, hand every
# vehicle to the failsafe (none crashes), fly it level for 1 s and end the run: exit 1 with
# "could not keep real time" as the verdict's failure. (It was 500 Hz with a busy loop on
# every CPU until the loop's samples went by shared memory only, not also by UDP: then that
# flew, p99 3.5 ms, docs/performance.md, "A sample sent twice". Busy loops at normal priority
# do not slow the SCHED_FIFO loop, so none here.)
source "$(dirname "$0")/../lib.sh" "$@"
python3 "$src/deploy/fleet_scenario.py" 512 --duration 4 --control-hz 1000 -o "$work/fleet512.yaml" > /dev/null
launch_expect $EXIT_FAILED "$work/launch.log" -s "$work/fleet512.yaml" -m realtime -D "$domain" \
  -o "$work/rt" --no-recorder --no-figures --view log
grep -q "could not keep real time" "$work/launch.log" || fail "the console does not say why: $(tail -n 3 "$work/launch.log")"
python3 "$src/tests/tools/check_overload.py" "$work/rt" 0.001 || fail "the overload was not handled"
pass "an overloaded real-time run ends in the failsafe with the verdict 'could not keep real time'"
