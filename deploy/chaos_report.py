#!/usr/bin/env python3
"""The report of a chaos soak (deploy/chaos.sh): reads OUT/events.csv, OUT/memory.csv, the
recording in OUT/run (vehicle_<id>.csv, summary.json) and writes OUT/report.json and
OUT/chaos.png (the largest |p_d - p| of the fleet over time, the events marked). Checks:
  settle:   after each event, every vehicle within SETTLE_M of its reference within SETTLE_S
  leftover: no process of the run left once it ended
  memory:   each process's resident memory grew by at most MEMORY_MIB (the last incarnation of
            each name, sampled every 5 s: from the median of its samples in the first minute
            after its first 20 s to the median of its last minute; a third of that span
            each for an incarnation shorter than 200 s. Medians, because a recorder's
            compression buffers come and go and one sample can catch them: +3.8 MiB seen)
  gaps:     every step missing from the recording lies within 1 s before to GAP_S after an
            event, but for the machine's own stalls: gaps of at most STALL_STEPS steps away from
            the events, together at most 0.1 % of each vehicle's steps (a 2-core machine with
            a fleet of 16 and CPU hogs loses a step now and then: the 10-minute soak lost 2
            steps once, as the real-time tests' wait_realtime allows)
  torn:     every CSV line whole (the header's number of cells, ending in a newline)
  recorded: every vehicle recorded to the scenario's last step (summary.json last_step)
  monitors: each incarnation of the second monitor recorded every vehicle (a whole row at least)
  launcher: it exited 0, or 5 (gaps in the recording, expected: killed services)
Exit 0 when every check passes, 1 otherwise.

  chaos_report.py OUT --launcher-exit RC --left "PROCESSES" [--settle-m 0.1] [--settle-s 15]
                  [--memory-mib 16] [--gap-s 5] [--stall-steps 3]"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def torn_lines(path):
    with open(path, "rb") as f:
        data = f.read()
    lines = data.split(b"\n")
    cells = lines[0].count(b",") + 1
    bad = 0 if data.endswith(b"\n") else 1
    return bad + sum(1 for line in lines[1:-1] if line.count(b",") + 1 != cells)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--launcher-exit", type=int, required=True)
    ap.add_argument("--left", default="")
    ap.add_argument("--settle-m", type=float, default=0.1)
    ap.add_argument("--settle-s", type=float, default=15.0)
    ap.add_argument("--memory-mib", type=float, default=16.0)
    ap.add_argument("--gap-s", type=float, default=5.0)
    ap.add_argument("--stall-steps", type=int, default=3)
    a = ap.parse_args()
    run = os.path.join(a.out, "run")
    events = read_csv(os.path.join(a.out, "events.csv"))
    ev_t = [float(e["t"]) for e in events]
    checks, details = {}, {}

    # Recording: per vehicle its rows; the fleet's worst error per step.
    vehicles = sorted(int(f[8:-4]) for f in os.listdir(run) if f.startswith("vehicle_") and f.endswith(".csv"))
    worst, steps_seen, dt = {}, {}, None
    torn = {}
    for v in vehicles:
        path = os.path.join(run, f"vehicle_{v}.csv")
        torn[v] = torn_lines(path)
        rows = read_csv(path)
        steps_seen[v] = [int(r["step"]) for r in rows]
        for r in rows:
            t = float(r["t"])
            worst[t] = max(worst.get(t, 0.0), float(r["err_p"]))
        if dt is None and len(rows) > 1:
            dt = float(rows[1]["t"]) - float(rows[0]["t"])
    checks["torn"] = all(n == 0 for n in torn.values())
    summary = json.load(open(os.path.join(run, "summary.json")))
    short = [v["id"] for v in summary["vehicles"] if v["last_step"] != summary["steps"]]
    checks["recorded"] = not short
    details["recorded_short"] = short
    details["torn_lines"] = sum(torn.values())

    # The second monitor: each incarnation (OUT/monitor-b-N, SIGKILLed but the last) recorded
    # every vehicle, so that killing it took a reader the loop's writers were writing to.
    monitors = {}
    for d in sorted(f for f in os.listdir(a.out)
                    if f.startswith("monitor-b-") and os.path.isdir(os.path.join(a.out, f))):
        rows = {}
        for v in vehicles:
            path = os.path.join(a.out, d, f"vehicle_{v}.csv")
            rows[v] = max(0, len(open(path, "rb").read().split(b"\n")) - 2) if os.path.exists(path) else 0
        monitors[d] = min(rows.values(), default=0)
    checks["monitors"] = bool(monitors) and all(n > 0 for n in monitors.values())
    details["monitor_b_fewest_rows"] = monitors

    # Settle: after each event the fleet's worst error is back below settle_m for good (until
    # the next event, or the end) within settle_s: back_after_s is the last time after the
    # event it was above, null when it still was settle_s later.
    times = sorted(worst)
    settle = []
    for i, t_e in enumerate(ev_t):
        t_next = ev_t[i + 1] if i + 1 < len(ev_t) else float("inf")
        above = [t for t in times if t_e <= t < t_next and worst[t] > a.settle_m]
        back = (above[-1] - t_e) if above else 0.0
        settle.append({"t": t_e, "kind": events[i]["kind"],
                       "back_after_s": back if back <= a.settle_s else None,
                       "max_err_p": max((worst[t] for t in times if t_e <= t < t_next), default=0.0)})
    checks["settle"] = all(s["back_after_s"] is not None for s in settle)
    details["settle"] = settle
    details["worst_settle_s"] = max((s["back_after_s"] or 0.0) for s in settle) if settle else 0.0

    # Gaps: missing steps, each near an event, or a short stall of the machine.
    gaps_outside, stalls = [], []
    n_missing = 0
    stalled = {v: 0 for v in vehicles}
    for v in vehicles:
        seen = steps_seen[v]
        for prev, cur in zip(seen, seen[1:]):
            if cur - prev > 1:
                n_missing += cur - prev - 1
                t = (prev + 1) * (dt or 0.0)
                if any(e - 1.0 <= t <= e + a.gap_s for e in ev_t):
                    continue
                gap = {"vehicle": v, "from_step": prev + 1, "to_step": cur - 1, "t": t}
                if cur - prev - 1 <= a.stall_steps:
                    stalls.append(gap)
                    stalled[v] += cur - prev - 1
                else:
                    gaps_outside.append(gap)
    too_many_stalls = [v for v in vehicles if stalled[v] > 0.001 * max(1, len(steps_seen[v]))]
    checks["gaps"] = not gaps_outside and not too_many_stalls
    details["missing_steps"] = n_missing
    details["gaps_outside_events"] = gaps_outside[:20]
    details["stalls_outside_events"] = {"gaps": len(stalls), "steps": sum(stalled.values()),
                                        "first": stalls[:5]}

    # Memory: per name, the last incarnation's growth after its first 20 s.
    samples = {}
    for r in read_csv(os.path.join(a.out, "memory.csv")):
        samples.setdefault(r["name"], []).append((float(r["t"]), int(r["pid"]), int(r["rss_kb"])))
    growth = {}
    for name, s in samples.items():
        pid = s[-1][1]
        mine = [x for x in s if x[1] == pid]
        start = mine[0][0]
        steady = [x for x in mine if x[0] >= start + 20.0]
        if len(steady) >= 2:
            t0, t1 = steady[0][0], steady[-1][0]
            w = min(60.0, (t1 - t0) / 3.0)
            first = statistics.median(x[2] for x in steady if x[0] <= t0 + w)
            last = statistics.median(x[2] for x in steady if x[0] >= t1 - w)
            growth[name] = round((last - first) / 1024.0, 2)
    checks["memory"] = all(g <= a.memory_mib for g in growth.values())
    details["memory_growth_mib"] = growth

    checks["leftover"] = a.left.strip() == ""
    details["left"] = a.left.strip()
    checks["launcher"] = a.launcher_exit in (0, 5)
    details["launcher_exit"] = a.launcher_exit

    report = {"clean": all(checks.values()), "checks": checks, "events": len(events),
              "vehicles": len(vehicles), **details}
    with open(os.path.join(a.out, "report.json"), "w") as f:
        json.dump(report, f, indent=2)

    # The figure: the fleet's worst |p_d - p| against time, an arrow per event.
    data = os.path.join(a.out, "worst_err_p.dat")
    with open(data, "w") as f:
        for t in times:
            f.write(f"{t} {worst[t]}\n")
    arrows = "\n".join(f"set arrow from {t},graph 0 to {t},graph 1 nohead lc rgb '#cc3333' dt 2" for t in ev_t)
    gp = f"""set terminal pngcairo size 1400,500
set output '{os.path.join(a.out, "chaos.png")}'
set title "chaos soak: the fleet's largest |p_d - p| (dashed: events)"
set xlabel 't [s]'; set ylabel '|p_d - p| max [m]'; set logscale y; set grid
{arrows}
plot '{data}' using 1:2 with lines lw 1 lc rgb '#1f77b4' title 'max over {len(vehicles)} vehicles'
"""
    subprocess.run(["gnuplot"], input=gp.encode(), check=False)

    for name, ok in checks.items():
        print(f"chaos report: {name}: {'ok' if ok else 'FAILED'}")
    print(f"chaos report: {len(events)} events, worst time back within {a.settle_m} m: "
          f"{details['worst_settle_s']:.2f} s; {n_missing} missing steps "
          f"({details['stalls_outside_events']['steps']} in the machine's stalls away from the "
          f"events); memory growth (MiB): {growth}")
    print(f"chaos report: {os.path.join(a.out, 'report.json')}, {os.path.join(a.out, 'chaos.png')}")
    return 0 if report["clean"] else 1


if __name__ == "__main__":
    sys.exit(main())
