#!/usr/bin/env python3
"""After-transient errors of a run: for each vehicle_N.csv of a run folder, the RMS and the
worst of the tracking error |p_d - p| (err_p), the observer's position and velocity errors
(err_p_obs, err_v_obs) over the samples at t >= --after, as a table or JSON.

  deploy/tail_errors.py RUN_DIR [--after S] [--json]
"""
import argparse
import csv
import json
import math
import pathlib
import sys

COLUMNS = ("err_p", "err_p_obs", "err_v_obs")


def tail(path, after):
    sums = {c: 0.0 for c in COLUMNS}
    worst = {c: 0.0 for c in COLUMNS}
    n = 0
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in ("t",) + COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"{path}: no column {', '.join(missing)} (not a vehicle recording?)")
        for row in reader:
            if float(row["t"]) < after:
                continue
            n += 1
            for c in COLUMNS:
                x = float(row[c])
                if not math.isfinite(x):
                    raise ValueError(f"{path}: {c} is {row[c]} at t = {row['t']}")
                sums[c] += x * x
                worst[c] = max(worst[c], x)
    if n == 0:
        raise ValueError(f"{path}: no sample at t >= {after} s")
    return {"samples": n, **{c: {"rms": math.sqrt(sums[c] / n), "max": worst[c]} for c in COLUMNS}}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir", type=pathlib.Path, help="a run folder with vehicle_N.csv files")
    ap.add_argument("--after", type=float, default=10.0, help="start of the window [s] (default 10)")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    a = ap.parse_args()
    files = sorted(a.run_dir.glob("vehicle_*.csv"), key=lambda p: int(p.stem.split("_")[1]))
    if not files:
        print(f"tail_errors: {a.run_dir}: no vehicle_N.csv here", file=sys.stderr)
        return 2
    try:
        out = {p.stem.split("_")[1]: tail(p, a.after) for p in files}
    except (ValueError, OSError) as e:
        print(f"tail_errors: {e}", file=sys.stderr)
        return 1
    if a.json:
        print(json.dumps(out, indent=2, sort_keys=True))
        return 0
    print(f"t >= {a.after} s   RMS / max of   err_p [m]          err_p_obs [m]      err_v_obs [m/s]")
    for vid, r in out.items():
        cells = "  ".join(f"{r[c]['rms']:.2e} / {r[c]['max']:.2e}" for c in COLUMNS)
        print(f"vehicle {vid:>3} ({r['samples']} samples)   {cells}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
