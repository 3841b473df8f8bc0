#!/usr/bin/env python3
"""Compares what a Foxglove client got live (tests/node/check_foxglove.mjs's JSON) with the
run's recording: serverInfo (the "time" capability exactly in lock-step), the channels (each
vehicle's five per-vehicle channels of run.mcap, the run's /events and the 3D scene's two,
whose transforms the client compared with the truth), messages decoded on
every vehicle channel, each vehicle's truth position equal, to the bit, to its CSV row of the
same step, and (lock-step) time frames that only went forward.

  check_foxglove_live.py LIVE_JSON RUN lockstep|realtime [LAYOUT]

With LAYOUT (deploy/foxglove/layout.json), every topic its 3D panel shows and every plot's
message path names a channel the client was given and, for the plots, a field of that
channel's JSON Schema.

Exit 1 naming the first difference."""
import csv
import json
import re
import sys
from pathlib import Path

TOPICS = ("measurement", "truth", "estimate", "attitude_setpoint", "actuator")


def check_layout(layout, channels, vehicles) -> str:
    """The layout's topics and plotted fields against the channels (a plot of a vehicle the
    run does not have, e.g. vehicle 7 of a 4-vehicle fleet, is left out)."""
    by_topic = {c["topic"]: c for c in channels}
    checked = 0
    for panel, config in layout["configById"].items():
        for topic in config.get("topics", {}):
            if topic not in by_topic:
                return f"{panel} shows {topic}, which the run does not have"
        for path in config.get("paths", []):
            topic, _, field = path["value"].partition(".")
            m = re.match(r"^/vehicle_(\d+)/", topic)
            if m and int(m.group(1)) not in vehicles:
                continue
            checked += 1
            channel = by_topic.get(topic)
            if channel is None:
                return f"{panel} plots {path['value']}: no channel {topic}"
            if field not in channel.get("fields", []):
                return f"{panel} plots {path['value']}: {topic} has no field '{field}'"
    return "" if checked > 0 else "no plot of this run's vehicles"


def main() -> int:
    live = json.loads(Path(sys.argv[1]).read_text())
    run, mode = Path(sys.argv[2]), sys.argv[3]
    caps = live["serverInfo"]["capabilities"]
    if ("time" in caps) != (mode == "lockstep"):
        return f"serverInfo capabilities {caps} in {mode}"
    topics = {c["topic"] for c in live["channels"]}
    vehicles = sorted(int(p.stem.split("_")[1]) for p in run.glob("vehicle_*.csv"))
    for v in vehicles:
        for t in TOPICS:
            topic = f"/vehicle_{v}/{t}"
            if topic not in topics:
                return f"{topic}: not advertised (advertised: {sorted(topics)[:12]})"
            if live["messages"].get(topic, 0) == 0:
                return f"{topic}: no message decoded"
    if "/events" not in topics:
        return "/events: not advertised"
    for t in ("/scene/transforms", "/scene/entities"):  # the 3D scene (checked by the client)
        if live["messages"].get(t, 0) == 0:
            return f"{t}: no message decoded"
    if live["scene"]["compared"] < 20:
        return f"only {live['scene']['compared']} transforms compared with their truth"
    compared = 0
    for v in vehicles:
        got = live["truth"].get(str(v), {})
        with (run / f"vehicle_{v}.csv").open() as f:
            rows = {int(r["step"]): r for r in csv.DictReader(f)}
        for step, p in got.items():
            row = rows.get(int(step))
            if row is None:
                continue  # a step the recording gave up (real time) or decimated
            want = [float(row["p_x"]), float(row["p_y"]), float(row["p_z"])]
            if p != want:
                return f"vehicle {v} step {step}: live p_W {p}, recorded {want}"
            compared += 1
    if compared < 100:
        return f"only {compared} truth samples compared"
    if mode == "lockstep" and (live["time_frames"] == 0 or not live["time_forward"]):
        return f"time frames: {live['time_frames']}, forward: {live['time_forward']}"
    if len(sys.argv) > 4:
        why = check_layout(json.loads(Path(sys.argv[4]).read_text()), live["channels"], vehicles)
        if why:
            return f"{sys.argv[4]}: {why}"
    print(f"ok: {len(topics)} channels, {compared} truth positions equal to the CSVs, "
          f"{live['scene']['compared']} 3D transforms equal to the truth, "
          f"{live['time_frames']} time frames")
    return 0


if __name__ == "__main__":
    sys.exit(main())
