#!/usr/bin/env python3
"""check_deadline_misses.py on made-up status files: which misses a stall explains.

D = 16 ms, so a miss at t is explained by a stall overlapping [t - 32 ms, t + 8 ms]; a stall noted
at `at` that came `late` ms late spans [at - late - 1 ms, at]."""
import json
import os
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_deadline_misses.py")
MS = 1_000_000
T0 = 1_700_000_000_000_000_000  # a wall-clock time [ns]


def status(misses_ms=(), stalls=(), count=None):
    """A process's status: one reader with misses at T0 + each ms, stalls as (at ms, late ms)."""
    return {"readers": [{"topic": "actuator", "deadline_missed": len(misses_ms) if count is None else count,
                         "deadline_missed_ns": [T0 + int(m * MS) for m in misses_ms]}],
            "short_stalls": {"min_late_ms": 2.0, "count": len(stalls),
                             "at_ns": [T0 + int(a * MS) for a, _ in stalls],
                             "late_ms": [late for _, late in stalls]}}


def check(processes):
    with tempfile.TemporaryDirectory() as run:
        os.mkdir(os.path.join(run, "logs"))
        for name, st in processes.items():
            with open(os.path.join(run, "logs", name + ".status.json"), "w") as f:
                json.dump(st, f)
        p = subprocess.run([sys.executable, TOOL, run, "--deadline-s", "0.016"],
                           capture_output=True, text=True)
        return p.returncode, (json.loads(p.stdout) if p.returncode in (0, 1) else p.stderr)


failures = []


def expect(what, processes, rc, explained=None):
    got_rc, report = check(processes)
    ok = got_rc == rc and (explained is None or report["explained"] == explained)
    print(("ok" if ok else "FAIL") + f": {what}: exit {got_rc}, {report}")
    if not ok:
        failures.append(what)


expect("no misses, no stalls", {"plant-0": status()}, 0, 0)
# A stall on another process, ending 10 ms before the miss: within the 32 ms before it.
expect("a stall on another process just before the miss",
       {"observer-0": status(misses_ms=[100]), "plant-0": status(stalls=[(90, 3.0)])}, 0, 1)
# A stall of 3 ms ending 40 ms before the miss spans [36, 40] ms before: outside [-32, +8].
expect("a stall ending 40 ms before the miss", {"observer-0": status(misses_ms=[100], stalls=[(60, 3.0)])}, 1, 0)
# A stall of 100 ms (a process stopped) ending 50 ms after the miss spans [51 ms before, 50 ms
# after]: its end is outside the window, it overlaps the window all the same.
expect("a miss during a long stall",
       {"observer-0": status(misses_ms=[100]), "attitude-0": status(stalls=[(150, 100.0)])}, 0, 1)
# The timer reporting the miss is held up by the stall: the stall ends 5 ms after the miss.
expect("a stall ending 5 ms after the miss", {"observer-0": status(misses_ms=[100], stalls=[(105, 2.5)])}, 0, 1)
expect("a stall ending 12 ms after the miss (beyond +8 ms)",
       {"observer-0": status(misses_ms=[100], stalls=[(112, 2.0)])}, 1, 0)
# Two misses, one explained and one 1 s later without a stall: the run fails, naming it.
expect("one miss explained, one not",
       {"observer-0": status(misses_ms=[100, 1100]), "plant-0": status(stalls=[(95, 4.0)])}, 1, 1)
expect("more misses than the times kept", {"observer-0": status(misses_ms=[100] * 64, count=65,
                                                               stalls=[(100, 3.0)])}, 1, 0)
rc, err = check({"observer-0": {"readers": []}})
print(("ok" if rc == 2 else "FAIL") + f": a status without a stall watch: exit {rc}, {err.strip()}")
if rc != 2:
    failures.append("no stall watch")
sys.exit(1 if failures else 0)
