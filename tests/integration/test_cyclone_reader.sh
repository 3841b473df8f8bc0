#!/usr/bin/env bash
# Another DDS implementation joins a run: a reader written with Eclipse Cyclone DDS
# (tests/interop/cyclone_truth.c; Debian's cyclonedds, types by its idlc from idl/Quad.idl),
# configured as deploy/interop/cyclonedds_localhost.xml says, reads `truth` from a real-time
# run (4 vehicles) in the run's partition, quad.<run id>: every state it read equals the
# recording's. In another run's partition it reads nothing.
source "$(dirname "$0")/../lib.sh" "$@"
fleet4 12 "$work/fleet4.yaml"
"$bin/quad_launch" -s "$work/fleet4.yaml" -o "$work/rt" -D "$domain" -m realtime --run-id lab1 \
  --no-figures --timeout 120 > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "loop closed" "$work/rt/logs/plant-0.log" 30
export CYCLONEDDS_URI="file://$src/deploy/interop/cyclonedds_localhost.xml"
"$bin/cyclone_truth" "$domain" lab1 400 8 > "$work/truth.txt" 2> "$work/cyclone.log" ||
  fail "the Cyclone reader got too few samples: $(tail -n 2 "$work/cyclone.log")"
set +e; "$bin/cyclone_truth" "$domain" other 1 3 > "$work/other.txt" 2> "$work/other.log"; rc=$?; set -e
[ $rc = $EXIT_FAILED ] && [ ! -s "$work/other.txt" ] && grep -q "0 of 1 samples" "$work/other.log" ||
  fail "a reader in another run's partition: exit $rc, $(wc -l < "$work/other.txt") samples: $(tail -n 1 "$work/other.log")"
wait_realtime $launcher "$work/launch.log" "$work/rt"
python3 "$src/tests/tools/check_cyclone_truth.py" "$work/truth.txt" "$work/rt" 400 4 ||
  fail "what the Cyclone reader read differs from the recording"
pass "a Cyclone DDS reader in partition quad.lab1 read 400 truth states equal to the recording; in another partition none"
