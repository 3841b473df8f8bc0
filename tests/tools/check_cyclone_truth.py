#!/usr/bin/env python3
"""Checks what the Cyclone DDS reader (tests/interop/cyclone_truth.c) printed against the
recording: every "vehicle,step,p_x,p_y,p_z" line equals the row of that step in
RUN/vehicle_<vehicle>.csv exactly (the doubles as text, both in round-trip form), and at least
MIN lines came, of every vehicle.

  check_cyclone_truth.py LINES RUN MIN VEHICLES"""
import csv
import sys


def main():
    lines_path, run, least, vehicles = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    rows = {}
    seen = set()
    n = 0
    for line in open(lines_path):
        vid, step, *p = line.strip().split(",")
        if vid not in rows:
            with open(f"{run}/vehicle_{vid}.csv") as f:
                rows[vid] = {r["step"]: r for r in csv.DictReader(f)}
        row = rows[vid].get(step)
        if row is None:
            print(f"vehicle {vid} step {step}: not in the recording")
            return 1
        want = [float(row["p_x"]), float(row["p_y"]), float(row["p_z"])]
        if [float(x) for x in p] != want:
            print(f"vehicle {vid} step {step}: read {p}, recorded {want}")
            return 1
        seen.add(vid)
        n += 1
    if n < least or len(seen) != vehicles:
        print(f"{n} samples of {len(seen)} vehicles, expected at least {least} of {vehicles}")
        return 1
    print(f"ok: {n} samples of {len(seen)} vehicles equal the recording")
    return 0


if __name__ == "__main__":
    sys.exit(main())
