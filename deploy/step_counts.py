#!/usr/bin/env python3
"""What a lock-step step costs the kernel, and what waking a thread costs this machine:

  (1) per step of N vehicles (the loop alone, no recorder): system calls (gettid and futex
      among them), context switches and CPU migrations of every process (perf stat), the
      difference of a 4 s and a 1 s run over their difference in steps, so that start-up and
      shut-down cancel; and the 4 s run's steps/s;
  (2) the futex wake-up round trip of two threads (wake_pingpong, median of 3 x 20000): across
      the two cores and within one, the scheduler's share of every hop, which the DDS floor
      (dds_pingpong) includes but does not isolate.

  deploy/step_counts.py [N] [--domain D] [--json FILE]   (default N 64; root and perf)
Prints one line per figure; --json writes them for a machine."""
import argparse
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchlib as B  # noqa: E402


def wake_figures(bin_path):
    """The medians of 3 wake_pingpong runs across the cores (0,1) and within one (0,0)."""
    out = {}
    for name, cpus in (("across_cores", (0, 1)), ("one_core", (0, 0))):
        runs = [B.wake_pingpong(bin_path, cpus) for _ in range(3)]
        out[name] = {k: round(B.median(r[k] for r in runs), 2) for k in runs[0]}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("n", nargs="?", type=int, default=64, help="vehicles (64)")
    ap.add_argument("--domain", type=int, default=104, help="DDS domain of its flights (104)")
    ap.add_argument("--json", help="also write the figures to this file")
    a = ap.parse_args()
    if not 1 <= a.n <= 512:
        raise B.BenchError(f"N {a.n}: 1 to 512 vehicles", 2)
    if not 0 <= a.domain <= 232:
        raise B.BenchError(f"--domain {a.domain}: 0 to 232", 2)
    bin_path = B.bin_dir(("quad_launch", "wake_pingpong"))
    res = {"machine": B.machine(), "vehicles": a.n}
    with B.Domain(a.domain, bin_path) as d:
        res["per_step"] = B.step_counts(d, a.n)
    res["wake_round_trip_us"] = wake_figures(bin_path)
    s, w = res["per_step"], res["wake_round_trip_us"]
    print(f"lock-step, {a.n} vehicles, per step: {s['syscalls']} system calls ({s['gettid']} "
          f"gettid, {s['futex']} futex), {s['context_switches']} context switches, "
          f"{s['cpu_migrations']} CPU migrations; {s['steps_per_s']} steps/s")
    for name, what in (("across_cores", "across the cores"), ("one_core", "within one core")):
        x = w[name]
        print(f"futex wake-up round trip {what}: p50 {x['p50_us']} us, p90 {x['p90_us']} us, "
              f"mean {x['mean_us']} us")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)


if __name__ == "__main__":
    B.run_tool(main)
