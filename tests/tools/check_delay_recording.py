#!/usr/bin/env python3
"""Checks that delays set and cleared in flight cost the recording no step: for every change
of the fault table the monitor logged (events.jsonl, topic "faults", with its wall time),
no vehicle's CSV misses more than 2 steps from 0.1 s before it to 0.4 s after it (a delay of
20 ms is 10 steps at 500 Hz; a cleared delay whose held samples were overtaken lost them all;
a transport's loss of one sample costs a step now and then in any real-time run).
The step of a wall time comes from the plant's status: clock_start_wall_ns + k control_dt.
Gaps elsewhere are printed, not judged here; so are those near a change that a machine stall
explains (a process of the run held up 10 ms or more within 50 ms of the missing steps: its
status's short_stalls), which no fault rule causes.

  check_delay_recording.py RUN CONTROL_DT      RUN: the run's output folder

Exit 1 naming the vehicle, the change and the steps missing."""
import csv
import json
import sys
from pathlib import Path

ALLOWED = 2  # missing steps around a change: a transport's own loss, not the change's


def main() -> int:
    run, dt = Path(sys.argv[1]), float(sys.argv[2])
    start = json.loads((run / "logs" / "plant-0.status.json").read_text())["clock_start_wall_ns"]
    changes = []
    for line in (run / "events.jsonl").read_text().splitlines():
        e = json.loads(line)
        if e.get("topic") == "faults" and "version" in e["event"]:
            changes.append((round((e["wall_ns"] - start) * 1e-9 / dt), e["event"]))
    changes = [c for c in changes if c[0] > 0]  # the table at the start came before step 0
    if len(changes) < 2:
        return f"events.jsonl: {len(changes)} fault change(s) in flight, expected the test's"
    stalls = []  # (wall ns, ms late) of every process's stalls of 10 ms or more
    for f in (run / "logs").glob("*.status.json"):
        short = json.loads(f.read_text()).get("short_stalls") or {}
        stalls += [(at, late) for at, late in zip(short.get("at_ns", []), short.get("late_ms", []))
                   if late >= 10.0]
    bad = []
    for f in sorted(run.glob("vehicle_*.csv")):
        with f.open() as fh:
            steps = {int(row["step"]) for row in csv.DictReader(fh)}
        missing = sorted(set(range(max(steps) + 1)) - steps)
        print(f"{f.name}: {len(missing)} step(s) missing")
        for at, what in changes:
            near = [k for k in missing if at - round(0.1 / dt) <= k <= at + round(0.4 / dt)]
            # A single sample lost by the transport costs a step now and then in any real-time
            # run (seen once here: one measurement lost at the attitude controller, 76 ms after
            # a change); what a delay set or cleared must not cost is its held samples, 10 steps
            # for 20 ms at 500 Hz.
            if len(near) <= ALLOWED:
                continue
            wall = [start + round(k * dt * 1e9) for k in (near[0], near[-1])]
            stalled = [s for s in stalls if wall[0] - 50e6 <= s[0] <= wall[1] + 50e6]
            message = f"{f.name}: steps {near[:10]} missing around step {at} ({what})"
            if stalled:
                print(f"{message}: explained by a machine stall of {max(s[1] for s in stalled):.1f} ms")
            else:
                bad.append(message)
    for b in bad:
        print(b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
