# Helpers for the shell tests (tests/programs, tests/integration): fail loudly, clean up always.
# Usage: source lib.sh [BIN SRC DOMAIN]
# - with a DOMAIN (the multi-process tests): every test runs on its own DDS domain id (given by
#   CMake); on exit, always, every process started with that domain is killed, and the Fast DDS
#   shared-memory files the test left in /dev/shm (created since it started and mapped by no
#   process: a crashed process's leftovers, including the _sl lock files that `fastdds shm
#   clean` misses, and the port semaphores) are removed;
# - a failed test keeps its work folder and prints the tail of every process log in it.
set -euo pipefail
bin=${1:-} src=${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)} domain=${3:-}
# The programs' exit codes as EXIT_OK, EXIT_BAD_INPUT, EXIT_RECORDING_GAPS, ... from the one
# table the programs use (services/cli/include/quad/cli/exit_code.h).
eval "$(sed -nE 's/^  ([A-Za-z]+) = ([0-9]+),.*/\1 \2/p' "$src/services/cli/include/quad/cli/exit_code.h" |
  while read -r name value; do
    printf 'EXIT_%s=%s\n' "$(echo "$name" | sed -E 's/([a-z])([A-Z])/\1_\2/g' | tr a-z A-Z)" "$value"
  done)"
[ -n "${EXIT_RECORDING_GAPS:-}" ] && [ -n "${EXIT_OK:-}" ] || { echo "FAIL: lib.sh could not read the exit codes" >&2; exit 1; }
fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "ok: $*"; }
work=$(mktemp -d "${TMPDIR:-/tmp}/quad_it.XXXXXX")
marker=$work/.started
touch "$marker"
[ -z "$domain" ] || source "$src/deploy/shm_cleanup.sh"

cleanup() {
  local rc=$?
  if [ -n "$domain" ]; then
    stop_domain "$domain" "$marker"
  fi
  if [ $rc -ne 0 ] && [ -d "$work" ]; then
    echo "--- logs of the failed run (kept in $work) ---" >&2
    for l in "$work"/*/logs/*.log; do [ -f "$l" ] || continue; echo "== $l" >&2; grep -v RTPS_ "$l" | tail -n 15 >&2; done
  else
    rm -rf "$work"
  fi
  exit $rc
}
trap cleanup EXIT

# Runs quad_launch and fails unless it exits with CODE (deploy/launcher/verdict.h: 0 flown whole
# and converged, 1 failed, 4 flown whole but not converged, 5 gaps in the recording), naming
# the launcher's last lines. Its output goes to LOG.
launch_expect() {  # launch_expect CODE LOG QUAD_LAUNCH_ARGS...
  local want=$1 log=$2; shift 2
  set +e; "$bin/quad_launch" "$@" > "$log" 2>&1; local rc=$?; set -e
  [ "$rc" = "$want" ] || fail "quad_launch $*: exit $rc, expected $want: $(grep -v RTPS_ "$log" | tail -n 5)"
}

# Waits for a launcher started in the background and fails unless it exits with CODE.
wait_expect() {  # wait_expect CODE PID LOG
  set +e; wait "$2"; local rc=$?; set -e
  [ "$rc" = "$1" ] || fail "the launcher exited $rc, expected $1: $(grep -v RTPS_ "$3" | tail -n 5)"
}

# Waits for a real-time launcher that should fly whole: exit 0, or 5 when the only gaps are the
# machine's own stalls - every vehicle recorded to the last step, at most 1 % of its steps given
# up (tests/tools/check_small_gaps.py). Anything else fails.
wait_realtime() {  # wait_realtime PID LOG RUN
  set +e; wait "$1"; local rc=$?; set -e
  [ "$rc" = 0 ] && return 0
  [ "$rc" = 5 ] || fail "the launcher exited $rc, expected 0 (or 5 for the machine's stalls): $(grep -v RTPS_ "$2" | tail -n 5)"
  python3 "$src/tests/tools/check_small_gaps.py" "$3/summary.json" 0.01 ||
    fail "the recording has more than the machine's stalls' gaps"
}

# A field of a process's final status (RUN/logs/NAME.status.json; tests/tools/status.py).
status() {  # status RUN NAME PATH, e.g. status "$work/rt" plant-0 digest
  python3 "$src/tests/tools/status.py" "$1/logs/$2.status.json" "$3"
}

# The plant's state digest of a run (FNV-1a over every state it published: two lock-step runs flew
# the same trajectories exactly when their digests agree).
digest() {  # digest RUN
  status "$1" plant-0 digest
}

# Fails unless every vehicle of RUN converged (tests/tools/converged.py), printing the errors.
converged() {  # converged RUN VEHICLES MAX_FINAL_ERR_P [MORE converged.py OPTIONS]
  local run=$1 n=$2 err=$3; shift 3
  python3 "$src/tests/tools/converged.py" "$run/summary.json" --vehicles "$n" --err-p "$err" "$@" ||
    fail "the flight in $run did not converge"
}

# Succeeds when the number A is at least B (decimals).
at_least() {  # at_least A B
  awk -v a="$1" -v b="$2" 'BEGIN {exit !(a + 0 >= b + 0)}'
}

# A copy of a scenario with another duration [s].
shortened() {  # shortened SCENARIO SECONDS OUT
  sed "s/^duration: .*/duration: $2/" "$1" > "$3"
}

# Waits until FILE has a line matching PATTERN, at most SECONDS.
wait_log() {  # wait_log PATTERN FILE SECONDS
  local end=$((SECONDS + $3))
  while [ $SECONDS -lt $end ]; do
    grep -qE -- "$1" "$2" 2>/dev/null && return 0
    sleep 0.1
  done
  fail "no line matching '$1' in $2 after $3 s"
}

# Prints the dashboard's fleet JSON (GET /api/fleet on 127.0.0.1:PORT); a failure says when.
fleet_json() {  # fleet_json PORT
  python3 -c "import sys, time, urllib.request
try: print(urllib.request.urlopen('http://127.0.0.1:%s/api/fleet' % sys.argv[1], timeout=5).read().decode())
except OSError as e: sys.exit('%s GET /api/fleet: %s' % (time.strftime('%H:%M:%S'), e))" "$1"
}

# Fails unless the plant of RUN (status NAME) took vehicle V into the failsafe once its last
# command was 0.25 s old (before 0.3 s: a physics tick or two later) and out of it again when
# commands came back.
assert_failsafe_and_back() {  # assert_failsafe_and_back RUN PLANT VEHICLE
  local age
  age=$(status "$1" "$2" "vehicles.id=$3.first_failsafe_age_s")
  at_least "$age" 0.25 && ! at_least "$age" 0.3 ||
    fail "vehicle $3 did not enter the failsafe after 0.25 s (command age at entry: $age s)"
  [ "$(status "$1" "$2" "vehicles.id=$3.failsafe_exits")" -ge 1 ] &&
    [ "$(status "$1" "$2" "vehicles.id=$3.failsafe")" = off ] || fail "vehicle $3 did not leave the failsafe"
}

# Fails unless no process of this test's domain is left.
assert_none_left() {
  sleep 0.3
  if pgrep -f -- "--domain $domain( |$)" >/dev/null; then
    pgrep -af -- "--domain $domain( |$)" >&2
    fail "processes of domain $domain are still running"
  fi
}

# Same numbers, bit for bit: every vehicle CSV of run A equals run B's.
# Flies SCENARIO in the reference runner ($work/NAME_ref) and in lock-step ($work/NAME, log
# $work/NAME.log, exit 0 expected) and prints how many vehicles' CSVs are the same bit for bit
# (fails when any differs).
lockstep_vs_reference() {  # lockstep_vs_reference NAME SCENARIO [QUAD_LAUNCH ARGS...]
  "$bin/quad_reference" -s "$2" -o "$work/$1_ref" -l warn >&2
  launch_expect 0 "$work/$1.log" -s "$2" -o "$work/$1" -D "$domain" --no-figures --timeout 240 "${@:3}"
  assert_same_csvs "$work/$1_ref" "$work/$1"
}

assert_same_csvs() {  # assert_same_csvs DIR_A DIR_B
  local n=0 a
  for a in "$1"/vehicle_*.csv; do
    cmp -s "$a" "$2/$(basename "$a")" || fail "$(basename "$a") differs between $1 and $2 ($(cmp "$a" "$2/$(basename "$a")" 2>&1 | head -n 1))"
    n=$((n + 1))
  done
  [ $n -gt 0 ] || fail "no vehicle CSV in $1"
  echo "$n"
}

# The fleet's first 4 vehicles (its first 55 lines), flying SECONDS, as scenario OUT.
# Headless Chromium and its DevTools client, or the test fails (never skips): deploy/setup.sh
# test installs both.
need_browser() {
  command -v chromium > /dev/null || fail "chromium not installed (Debian package chromium; deploy/setup.sh installs it)"
  /usr/bin/python3 -c "import websocket" 2> /dev/null || fail "python3-websocket not installed (deploy/setup.sh installs it)"
}

fleet4() {  # fleet4 SECONDS OUT   (QUAD_FLEET4_DEADLINE_PERIODS: another deadline)
  sed -n '1,55p' "$src/deploy/scenarios/fleet.yaml" |
    sed "s/^duration: .*/duration: $1/; s/^name: .*/name: fleet4/" |
    sed "s/^  deadline_periods: .*/  deadline_periods: ${QUAD_FLEET4_DEADLINE_PERIODS:-8}/" > "$2"
  grep -q "^  deadline_periods: ${QUAD_FLEET4_DEADLINE_PERIODS:-8}\$" "$2" || fail "fleet.yaml changed: no realtime.deadline_periods"
  [ "$(grep -c '^  - id:' "$2")" = 4 ] || fail "fleet.yaml changed: its first 55 lines are not 4 vehicles"
}

# The first 4 vehicles of the fleet flying SECONDS in real time with the dashboard on PORT;
# sets $launcher, returns once the dashboard listens and the loop is closed.
# QUAD_IT_LAUNCH_ARGS: extra launcher options for a run by hand (e.g. "-l debug": every HTTP
# request in the recorder's log, with the time it took).
start_fleet4_dashboard() {  # start_fleet4_dashboard SECONDS PORT
  fleet4 "$1" "$work/fleet4.yaml"
  "$bin/quad_launch" -s "$work/fleet4.yaml" -o "$work/rt" -D "$domain" -m realtime --no-figures \
    --http "$2" ${QUAD_IT_LAUNCH_ARGS:-} --timeout $(($1 + 120)) > "$work/launch.log" 2>&1 &
  launcher=$!
  wait_log "dashboard on http://127.0.0.1:$2/" "$work/rt/logs/recorder.log" 30
  wait_log "loop closed" "$work/rt/logs/plant-0.log" 30
}
