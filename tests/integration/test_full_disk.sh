#!/usr/bin/env bash
# A full disk while recording, made with a file-size limit on the recorder (prlimit --fsize: a
# write past it fails as one on a full disk does): the recorder reports it when it happens, naming the file
# and the reason, and stops with status 6; the launcher ends the run at once with exit 1; the
# CSV it was writing holds whole lines of consecutive steps.
source "$(dirname "$0")/../lib.sh" "$@"
command -v prlimit > /dev/null || fail "needs prlimit (util-linux)"
shortened "$src/deploy/scenarios/paper.yaml" 20.0 "$work/paper20.yaml"
# 20 s of the paper's flight is 20 001 rows of about 450 bytes; the limit, 2 MB, is set on the
# recorder alone once it runs (every DDS process sizes shared-memory files at its start, which
# a limit from the beginning would refuse).
"$bin/quad_launch" -s "$work/paper20.yaml" -o "$work/run" -D "$domain" --no-figures --timeout 120 \
  > "$work/launch.log" 2>&1 &
launcher=$!
wait_log "recording 1 vehicle" "$work/run/logs/recorder.log" 30
prlimit --fsize=2000000 --pid "$(pgrep -f -- "quad_recorder .*--domain $domain( |$)")" ||
  fail "could not set the recorder's file-size limit"
set +e; wait $launcher; rc=$?; set -e
[ $rc = $EXIT_FAILED ] || fail "the launcher exited $rc, expected 1: $(grep -v RTPS_ "$work/launch.log" | tail -n 3)"
grep -q "error writing $work/run/vehicle_0.csv: File too large" "$work/run/logs/recorder.log" ||
  fail "the recorder did not name the failed write: $(grep -v RTPS_ "$work/run/logs/recorder.log" | tail -n 2)"
# The console says why, naming the file (not only "exited with status 6").
grep -q "recorder exited with status 6 (log: .*): error writing $work/run/vehicle_0.csv: File too large" "$work/launch.log" ||
  fail "the launcher's console does not give the recorder's cause: $(grep -v RTPS_ "$work/launch.log" | grep error | head -n 3)"
! grep -q "summary.json: missing" "$work/launch.log" ||
  fail "the console names a consequence beside the cause: $(grep "summary.json" "$work/launch.log")"
! ls "$work/run/logs/"*.tmp > /dev/null 2>&1 || fail "part files left: $(ls "$work/run/logs/"*.tmp)"
[ "$(status "$work/run" launch children.name=recorder.exit_code)" = 6 ] ||
  fail "the recorder's exit status: $(status "$work/run" launch children.name=recorder.exit_code)"
steps=$(status "$work/run" plant-0 steps)
[ "$steps" -lt 20000 ] || fail "the run was not ended: the plant flew all $steps steps"
python3 "$src/tests/tools/check_whole_lines.py" "$work/run/vehicle_0.csv" || fail "the CSV is torn"
assert_none_left
pass "full disk: reported at once by the recorder (exit 6), the run ended at step $steps (exit 1), the CSV whole"
