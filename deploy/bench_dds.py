#!/usr/bin/env python3
"""Distributed-system benchmark, all measured in one run on this machine (about 3 minutes):
  1. the Fast DDS hop floor: ping-pong between two processes (same QoS, transports and
     handler model as the services); a lock-step step needs 4 sequential hops = 2 round trips;
     beside it, the loop time of a ring of four processes placed as the launcher places the
     roles (benchlib.Domain.floor_ring), what four hops cost here with no work;
  2. lock-step throughput of the paper scenario (1 vehicle, 10 s, one process per role), with
     the recorder and without (the loop alone), each pair of runs right after a floor
     measurement: N pairs, medians of the figures and of the per-pair ratios;
  3. lock-step throughput of the fleet (8 vehicles, 5 s);
  4. real-time end-to-end loop latency (measurement sent -> its actuator command in at the
     plant) at 500 Hz, 1 and 8 vehicles, 20 s each.
Every number comes from the runs' status files. Prints a table; writes OUT/bench_dds.csv and
OUT/bench_dds_pairs.csv (every pair) and OUT/bench_dds.json (with the machine). Build first
(deploy/setup.sh)."""
import argparse
import csv
import json
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchlib as B  # noqa: E402


def positive(text):
    if not re.fullmatch(r"[1-9][0-9]*", text):
        raise argparse.ArgumentTypeError(f"'{text}': not a positive whole number")
    return int(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=B.HERE / "out/bench")
    ap.add_argument("--pairs", type=positive, default=5, help="floor and lock-step pairs (5)")
    ap.add_argument("--domain", type=int, default=101, help="DDS domain of its flights (101)")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    bin_path = B.bin_dir(("dds_pingpong", "quad_launch"))
    m = B.machine()
    B.say(f"machine: {m['cores']} cores, {m['cpu']}, {m['memory_gib']} GiB, {m['kernel']}")
    scen = B.HERE / "deploy/scenarios"
    with B.Domain(a.domain, bin_path) as d:
        def scenario(name, duration):
            p = d.work / f"{name}{duration:g}.yaml"
            p.write_text(re.sub(r"(?m)^duration: .*$", f"duration: {duration:.1f}",
                                (scen / f"{name}.yaml").read_text()))
            return p

        def launch(folder, *args, whole=True):
            return d.launch(d.work / folder, ["-d", 100, *args], must_succeed=whole)

        paper10, fleet5 = scenario("paper", 10), scenario("fleet", 5)
        paper20, fleet20 = scenario("paper", 20), scenario("fleet", 20)
        # 1-2. The floor and one-vehicle lock-step, interleaved: this machine's speed drifts by
        # tens of per cent within minutes (shared cores), so each lock-step run is compared with
        # a floor measured just before it, and the ratios' median is reported.
        B.say(f"[1/4] {a.pairs} x (ping-pong and ring floors, lock-step paper 10 s with the "
              "recorder, and without)")
        pairs = []
        for i in range(1, a.pairs + 1):
            rtt, ring = d.floor_pingpong(), d.floor_ring()
            s = round(launch("ls1", "-s", paper10).status("plant-0")["steps_per_s"])
            sn = round(launch("ls1n", "-s", paper10, "--no-recorder").status("plant-0")["steps_per_s"])
            floor = 1e6 / (2 * rtt)
            pairs.append({"pair": i, "rtt_mean_us": rtt, "floor_steps_s": round(floor),
                          "lockstep_steps_s": s, "lockstep_pct": round(100 * s / floor, 1),
                          "loop_alone_steps_s": sn, "loop_alone_pct": round(100 * sn / floor, 1),
                          "ring_loop_us": ring, "lockstep_pct_ring": round(s * ring * 1e-4, 1),
                          "loop_alone_pct_ring": round(sn * ring * 1e-4, 1)})
            B.say(f"  pair {i}: " + ",".join(str(v) for v in pairs[-1].values()))
        with open(a.out / "bench_dds_pairs.csv", "w", newline="") as f:
            w = csv.DictWriter(f, list(pairs[0]))
            w.writeheader()
            w.writerows(pairs)
        med = {k: B.median(p[k] for p in pairs) for k in pairs[0] if k != "pair"}
        B.say("[2/4] lock-step, 8 vehicles (fleet, 5 s)")
        s8 = round(launch("ls8", "-s", fleet5).status("plant-0")["steps_per_s"])
        lat = {}
        for n, sc in ((1, paper20), (8, fleet20)):
            B.say(f"[{2 + (n > 1) + 1}/4] real time 500 Hz, {n} vehicle(s) "
                  f"({'paper' if n == 1 else 'fleet'}, 20 s)")
            # The latency is the plant's, whatever the recording: a run whose recording has
            # gaps (exit 5) still measures it, and the table says so.
            run = launch(f"rt{n}", "-s", sc, "-m", "realtime", whole=False)
            if run.rc not in (0, 5):
                raise B.BenchError(f"the real-time run of {n} vehicle(s) failed (exit {run.rc}; "
                                   f"logs: {run.folder / 'logs'})")
            lat[n] = dict(run.status("plant-0")["loop_latency"], exit=run.rc,
                          recording_gaps=len(run.status("launch")["verdict"].get("gaps", [])))
    n = a.pairs
    rows = [
        (f"ping-pong mean round trip [us] (median of {n})", med["rtt_mean_us"]),
        ("four-hop floor [steps/s] (median)", med["floor_steps_s"]),
        ("lock-step 1 vehicle with the recorder [steps/s] (median)", med["lockstep_steps_s"]),
        ("lock-step 1 vehicle with the recorder / floor [%] (median of pair ratios)",
         med["lockstep_pct"]),
        ("lock-step 1 vehicle loop alone [steps/s] (median)", med["loop_alone_steps_s"]),
        ("lock-step 1 vehicle loop alone / floor [%] (median of pair ratios)",
         med["loop_alone_pct"]),
        ("four-process ring loop [us] (median; placed as the launcher places the roles)",
         med["ring_loop_us"]),
        ("lock-step 1 vehicle with the recorder / ring [%] (median of pair ratios)",
         med["lockstep_pct_ring"]),
        ("lock-step 1 vehicle loop alone / ring [%] (median of pair ratios)",
         med["loop_alone_pct_ring"]),
        ("lock-step 8 vehicles [steps/s]", s8),
        ("lock-step 8 vehicles [vehicle-steps/s]", s8 * 8),
    ] + [(f"real time {k} vehicle{'s' if k > 1 else ''} loop latency",
          f"p50 {v['p50_us']:.0f} us, p99 {v['p99_us']:.0f} us, max {v['max_us']:.0f} us" +
          (f" (the recording of {v['recording_gaps']} vehicle(s) has gaps)"
           if v["recording_gaps"] else ""))
         for k, v in lat.items()]
    with open(a.out / "bench_dds.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["what", "value"])
        w.writerows(rows)
    with open(a.out / "bench_dds.json", "w") as f:
        json.dump({"machine": m, "pairs": pairs, "medians": med, "lockstep_8_steps_per_s": s8,
                   "realtime_loop_latency": {str(k): v for k, v in lat.items()}}, f, indent=1)
    print("\n| what | value |\n|---|---|")
    for what, value in rows:
        print(f"| {what} | {value} |")
    print(f"\nbench_dds.py: table in {a.out / 'bench_dds.csv'}")


if __name__ == "__main__":
    B.run_tool(main)
