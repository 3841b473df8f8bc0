#!/usr/bin/env python3
"""Every DDS deadline miss of a real-time run, matched with a machine stall just before it.

  check_deadline_misses.py RUN --deadline-s D [--window-before K] [--window-after K]

A reader misses its deadline D when no sample came for D. The loop's samples come every
control period, so a miss needs D less a period of extra delay on the way. The processes'
status files (RUN/logs/*.status.json, services/dds/include/quad/dds/node.h) give the times of
each reader's first 64 misses in the run (readers[].deadline_missed_ns) and, from every
process's stall watch (stall_watch.h), each time a CPU came back after being taken away for 2 ms
or more, with how late (short_stalls): that stall spans [at - late - 1 ms, at]. Several such
stalls on the hops of one loop add up to a miss that none of them would explain alone, which is
why a count of long stalls is not enough.

A miss at t is the machine's when a stall that some process noted overlaps
[t - K_before * D, t + K_after * D] (defaults 2 and 0.5): the stall that held a sample up fell in
the D before the miss; the chain of hops that delivers it may have started late up to another D
before; and the timer that reports the miss may itself be held up by the stall and fire just
after it. Any other miss is the run's own fault. So is a reader with more misses than the 64
whose times are kept.

Prints one JSON object: the misses, how many are explained, how many are not and the first 10
of those with the nearest stall, the stalls noted per process. Exit 0 when every miss is
explained, 1 when one is not, 2 on bad input (a missing or unreadable status, a process without
a stall watch)."""
import argparse
import glob
import json
import os
import sys


def die(message):
    print(f"check_deadline_misses.py: {message}", file=sys.stderr)
    sys.exit(2)


def load_statuses(run):
    paths = sorted(glob.glob(os.path.join(run, "logs", "*.status.json")))
    out = {}
    for p in paths:
        name = os.path.basename(p)[: -len(".status.json")]
        if name == "launch":
            continue  # the launcher: no readers, no stall watch
        try:
            with open(p) as f:
                out[name] = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            die(f"{p}: {e}")
    if not out:
        die(f"{run}/logs: no process status files")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", help="the run's output folder")
    ap.add_argument("--deadline-s", type=float, required=True, help="the readers' deadline D [s]")
    ap.add_argument("--window-before", type=float, default=2.0, help="K_before, in deadlines")
    ap.add_argument("--window-after", type=float, default=0.5, help="K_after, in deadlines")
    a = ap.parse_args()
    if not a.deadline_s > 0:
        die("--deadline-s must be > 0")
    statuses = load_statuses(a.run)

    stalls = []  # (start, end [ns], lateness [ms], process)
    noted = {}
    for name, st in statuses.items():
        s = st.get("short_stalls")
        if not isinstance(s, dict):
            die(f"{name}: no short_stalls in its status "
                     "(not a real-time run, or a process without a stall watch)")
        noted[name] = s["count"]
        stalls += [(at - (late + 1.0) * 1e6, at, late, name)
                   for at, late in zip(s["at_ns"], s["late_ms"])]
    stalls.sort()

    d_ns = a.deadline_s * 1e9
    misses = explained = 0
    unexplained = []  # the first few, for the report
    for name, st in statuses.items():
        for r in st.get("readers", []):
            n, times = r["deadline_missed"], r.get("deadline_missed_ns", [])
            misses += n
            if n > len(times):
                unexplained.append({"process": name, "topic": r["topic"],
                                    "why": f"{n} misses, more than the {len(times)} whose times are kept"})
                continue
            for t in times:
                lo, hi = t - a.window_before * d_ns, t + a.window_after * d_ns
                if any(start <= hi and end >= lo for start, end, _, _ in stalls):
                    explained += 1
                    continue
                near = min(stalls, key=lambda s: abs(s[1] - t), default=None)
                unexplained.append({
                    "process": name, "topic": r["topic"], "at_ns": t,
                    "nearest_stall": None if near is None else
                    {"process": near[3], "late_ms": near[2], "ends_ms_after_miss": (near[1] - t) / 1e6}})
    report = {"misses": misses, "explained": explained, "unexplained": misses - explained,
              "first_unexplained": unexplained[:10],
              "short_stalls": noted, "deadline_s": a.deadline_s}
    print(json.dumps(report))
    sys.exit(1 if misses > explained else 0)


if __name__ == "__main__":
    main()
