#!/usr/bin/env bash
# A machine that cannot keep real time: 512 vehicles at 500 Hz control (twice the 250 Hz
# fleet a 2-core machine keeps, docs/performance.md), without the recorder, and a busy loop
# pinned to each of the machine's CPUs (so that a faster machine is overloaded too). Their commands come
# back several milliseconds late, beyond three quarters of the inner loop's delay margin (3.2 ms), which
# used to send the whole fleet into the ground around step 190. The plant's loop keeping
# must see it within its first 0.1 s window, hand every vehicle to the failsafe (none
# crashes), fly it level for 1 s and end the run: exit 1 with "could not keep real time"
# as the verdict's failure.
source "$(dirname "$0")/../lib.sh" "$@"
hogs=()
trap 'rc=$?; kill "${hogs[@]}" 2> /dev/null || true; (exit $rc); cleanup' EXIT
for cpu in $(seq 0 $(($(nproc) - 1))); do
  taskset -c "$cpu" bash -c 'while :; do :; done' &
  hogs+=($!)
done
python3 "$src/deploy/fleet_scenario.py" 512 --duration 4 --control-hz 500 -o "$work/fleet512.yaml" > /dev/null
launch_expect $EXIT_FAILED "$work/launch.log" -s "$work/fleet512.yaml" -m realtime -D "$domain" \
  -o "$work/rt" --no-recorder --no-figures --view log
grep -q "could not keep real time" "$work/launch.log" || fail "the console does not say why: $(tail -n 3 "$work/launch.log")"
python3 "$src/tests/tools/check_overload.py" "$work/rt" || fail "the overload was not handled"
pass "an overloaded real-time run ends in the failsafe with the verdict 'could not keep real time'"
