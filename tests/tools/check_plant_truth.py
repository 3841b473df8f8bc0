#!/usr/bin/env python3
"""Checks what a vehicle's recording says of its plant beyond the state (PlantTruth: rotor
speeds, the wrench acting on the body, the wind), for the integration tests.

  check_plant_truth.py CSV [--rotors MIN MAX] [--wind]

--rotors: from step 1 on every omega_1..4 within [MIN, MAX] rad/s, and the applied thrust not
the commanded one at some step (the motors lag); without it every omega is 0. --wind: the wind
columns are finite and not all zero, and vary (turbulence); without it they are all 0.
Prints what it found; exit 1 naming what failed, 2 on a missing or unreadable file."""
import argparse
import csv
import math
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--rotors", type=float, nargs=2, metavar=("MIN", "MAX"))
    ap.add_argument("--wind", action="store_true")
    a = ap.parse_args()
    try:
        with open(a.csv, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        print(f"check_plant_truth.py: {a.csv}: {e}", file=sys.stderr)
        return 2
    if len(rows) < 2:
        print(f"check_plant_truth.py: {a.csv}: fewer than 2 rows", file=sys.stderr)
        return 2
    bad = []
    omega = [[float(r[f"omega_{i}"]) for i in range(1, 5)] for r in rows[1:]]
    lo, hi = min(map(min, omega)), max(map(max, omega))
    if a.rotors:
        if lo < a.rotors[0] - 1e-9 or hi > a.rotors[1] + 1e-9:
            bad.append(f"rotor speeds {lo:.1f}..{hi:.1f} rad/s outside {a.rotors[0]}..{a.rotors[1]}")
        lag = max(abs(float(r["applied_thrust"]) - float(p["thrust"])) for p, r in zip(rows, rows[1:]))
        if lag <= 0.0:
            bad.append("the applied thrust is the commanded one at every step")
        print(f"rotor speeds {lo:.1f}..{hi:.1f} rad/s; applied - commanded thrust up to {lag:.3g} N")
    elif lo != 0.0 or hi != 0.0:
        bad.append(f"rotor speeds {lo}..{hi} without rotors")
    wind = [[float(r[f"wind_{c}"]) for c in "xyz"] for r in rows]
    flat = [w for row in wind for w in row]
    if not all(math.isfinite(w) for w in flat):
        bad.append("a wind value is not finite")
    if a.wind:
        mean = [sum(row[i] for row in wind) / len(wind) for i in range(3)]
        spread = [max(row[i] for row in wind) - min(row[i] for row in wind) for i in range(3)]
        if max(map(abs, flat)) == 0.0:
            bad.append("the wind is zero throughout")
        if min(spread) <= 0.0:
            bad.append(f"a wind component never changes (spreads {spread})")
        print("wind mean " + ", ".join(f"{m:.2f}" for m in mean) + " m/s, spread " +
              ", ".join(f"{s:.2f}" for s in spread) + " m/s")
    elif any(w != 0.0 for w in flat):
        bad.append("wind in a scenario without any")
    for b in bad:
        print(f"check_plant_truth.py: {a.csv}: {b}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
