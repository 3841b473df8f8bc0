#!/usr/bin/env python3
"""Checks that every vehicle of a run converged, from its summary.json (the recorder's, or the
reference runner's), and prints their final tracking errors. For the integration tests.

  converged.py SUMMARY --vehicles N --err-p M [--err-p-obs M] [--settled-by S]

--err-p: every vehicle's final |p_d - p| below M [m]; --err-p-obs: its final |p - p_hat| below
M [m]; --settled-by: |p_d - p| settled (below 0.05 m to the end) before S [s]. Exit 1 naming the
vehicles that did not, 2 on a missing or unreadable file."""
import argparse
import json
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary")
    ap.add_argument("--vehicles", type=int, required=True)
    ap.add_argument("--err-p", type=float, required=True)
    ap.add_argument("--err-p-obs", type=float)
    ap.add_argument("--settled-by", type=float)
    a = ap.parse_args()
    try:
        with open(a.summary) as f:
            s = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        print(f"converged.py: {a.summary}: {e}", file=sys.stderr)
        return 2
    vs = s.get("vehicles", [])
    bad = []
    if len(vs) != a.vehicles:
        bad.append(f"{len(vs)} vehicles, expected {a.vehicles}")
    for v in vs:
        final = v["err_p"]["final"]
        if not final < a.err_p:
            bad.append(f"vehicle {v['id']}: final |dp| {final} m >= {a.err_p}")
        if a.err_p_obs is not None and not v["err_p_obs"]["final"] < a.err_p_obs:
            bad.append(f"vehicle {v['id']}: final |p~| {v['err_p_obs']['final']} m >= {a.err_p_obs}")
        settled = v["err_p"]["settling_time"]
        if a.settled_by is not None and (settled is None or not settled < a.settled_by):
            bad.append(f"vehicle {v['id']}: |dp| settled at {settled} s, not before {a.settled_by}")
    if bad:
        print("not converged: " + "; ".join(bad), file=sys.stderr)
        return 1
    print("converged: final |dp| %s m" % ", ".join("%.1e" % v["err_p"]["final"] for v in vs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
