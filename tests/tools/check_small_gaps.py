#!/usr/bin/env python3
"""Checks that a real-time recording's gaps are only a machine's stalls: every vehicle recorded
to the scenario's last step, and at most FRACTION of its steps given up (steps_dropped).
Prints each vehicle's dropped steps; exit 1 naming the vehicles beyond it.

  check_small_gaps.py SUMMARY FRACTION"""
import json
import sys


def main():
    s = json.load(open(sys.argv[1]))
    limit = float(sys.argv[2]) * s["steps"]
    bad = [v for v in s["vehicles"] if v["last_step"] != s["steps"] or v["steps_dropped"] > limit]
    print("dropped steps: " + ", ".join(f"{v['id']}: {v['steps_dropped']}" for v in s["vehicles"]))
    for v in bad:
        print(f"vehicle {v['id']}: recorded to step {v['last_step']} of {s['steps']}, "
              f"{v['steps_dropped']} dropped (at most {limit:.0f})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
