#!/usr/bin/env python3
"""Checks a real-time run that the machine could not keep: the plant said so (its status
"behind", with the step it fell behind at and the bound), every vehicle was in the plant's
failsafe at the end and none crashed, the window that decided had more than half of its
commands late, and the launcher's verdict names it as the run's failure.

  check_overload.py RUN [DT]   RUN: the run's output folder (RUN/logs/*.status.json);
                               DT: its control period [s] (default 0.002)

Exit 1 naming the first thing that does not hold."""
import json
import sys
from pathlib import Path


def main() -> int:
    run = Path(sys.argv[1])
    dt = float(sys.argv[2]) if len(sys.argv) > 2 else 0.002
    plant = json.loads((run / "logs" / "plant-0.status.json").read_text())
    launch = json.loads((run / "logs" / "launch.status.json").read_text())
    behind = plant.get("behind")
    if not isinstance(behind, str) or not behind.startswith("could not keep real time from step"):
        return f"plant status: behind is {behind!r}, not the loop keeping's verdict"
    if plant["crashed_vehicles"] != 0:
        return f"{plant['crashed_vehicles']} vehicle(s) crashed: {plant['crashes'][:3]}"
    phases = {v["id"]: v["failsafe"] for v in plant["vehicles"]}
    not_failsafe = [i for i, p in phases.items() if p not in ("level", "descend")]
    if not_failsafe:
        return f"vehicle(s) {not_failsafe[:8]} not in the failsafe at the end"
    share = plant["loop_keeping"]["worst_late_share"]
    if not share > 0.5:
        return f"the worst window had {share:.2f} of its commands late: not more than half"
    # The plant flew the failsafe's level time (1 s) after the verdict, then ended the run.
    step = int(behind.split("from step ")[1].split(" ")[0])
    level_steps = round(1.0 / dt)
    if plant["steps"] != step + level_steps:
        return f"the plant ended at step {plant['steps']}, not {step} + {level_steps}"
    verdict = launch["verdict"]
    if verdict["exit_code"] != 1 or not any(f == behind for f in verdict["failures"]):
        return f"the launcher's verdict does not name it: {verdict}"
    print(f"ok: {len(phases)} vehicles in the failsafe, none crashed; {behind[:80]}...")
    return 0


if __name__ == "__main__":
    sys.exit(main())
