#!/usr/bin/env python3
"""Scale benchmark: how big a fleet this machine flies, against what Fast DDS itself allows,
all measured in one run (6 minutes before the recorded fleets of (c) were added; they add
up to nine 10 s flights):
  (a) the Fast DDS hop floor: ping-pong between two processes (the services' participant, QoS
      and handler model), median of 3; a lock-step step needs 4 sequential hops; the floor is
      1 / (2 round trips). Beside it, the loop time of a ring of four processes placed on the
      cores as the launcher places the roles, median of 3: a lock-step step with no work;
  (b) lock-step throughput for 1, 8, 32 and 64 vehicles, one process per role serving all of
      them, the loop alone (no recorder): steps/s, vehicle-steps/s, multiple of real time
      (dt 1 ms), CPU (all processes, user + system) and peak memory; three runs each, the
      median reported; each run right after a floor measurement of its own, and the median of
      the three runs' ratios to their own floor beside the ratio to (a)'s;
  (c) real-time capacity at 250 Hz control and 1 kHz physics, with the recorder (the main
      job's setting; the recording whole: launcher exit 0) and beside it the loop alone:
      fleets of 8 ... 512 for 10 s each, each flown both ways (the recorded series stops at
      its first fleet over); a capacity is the largest fleet up to which every one is within
      the limits:
      deadline misses under 0.1 % of the (reader, vehicle, period) slots of the loop's 6
      reader links, and the plant's end-to-end loop latency p99 under one control period
      (4 ms); CPU per vehicle; the p99 of the samples on whose way the machine did not stall;
      the p99's growth per vehicle (least squares over the loop-alone fleets within the
      limits); with the recorder also its CPU while recording (its status's cpu_s.recording
      over the flight's wall time) and the CPU of the vehicle CSVs it writes after the flight;
  (d) the reference runner (the same loop in one process, no DDS) on the same work;
  (e) the cost of DDS Security: the 8-vehicle lock-step and real-time runs, secured; the
      lock-step run also with make_security.sh --data-protection NONE;
  (f) what the guest adds to every hop: the futex wake-up round trip of two threads across the
      cores and within one (wake_pingpong, median of 3), and per 64-vehicle lock-step step the
      system calls and context switches of every process (deploy/step_counts.py's; perf and
      root, else said not measured).
Every number comes from the runs' status files (logs/*.status.json, summary.json). Prints a
table; writes OUT/bench_scale.csv and OUT/bench_scale.json (with the machine). Build first
(deploy/setup.sh)."""
import argparse
import csv
import json
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchlib as B  # noqa: E402

COLUMNS = ["kind", "vehicles", "sim_s", "wall_s", "steps_per_s", "vehicle_steps_per_s",
           "x_real_time", "cpu_s", "cpu_cores_per_vehicle", "peak_mem_mib", "deadline_miss_pct",
           "loop_latency_p99_us", "within_limits", "loop_latency_p99_outside_stalls_us",
           "recorder_cpu_cores", "recorder_csv_export_cpu_s"]
LINKS = 6            # reader links of the loop (measurement x2, actuator x2, estimate, setpoint)
MISS_LIMIT_PCT = 0.1
P99_LIMIT_US = 4000  # one control period at 250 Hz


def ls_duration(n):
    """Simulated seconds per lock-step run: about the same wall time for each size."""
    return 10 if n <= 8 else 5 if n <= 32 else 3


def ls_row(kind, n, sim, run):
    p = run.status("plant-0")
    wall, sps = p["wall_s"], round(p["steps_per_s"])
    cpu = run.cpu_s()
    return {"kind": kind, "vehicles": n, "sim_s": sim, "wall_s": round(wall, 3),
            "steps_per_s": sps, "vehicle_steps_per_s": sps * n,
            "x_real_time": round(sps * 0.001, 2), "cpu_s": round(cpu, 2),
            "cpu_cores_per_vehicle": round(cpu / wall / n, 4),
            "peak_mem_mib": round(run.peak_mem_mib(), 1)}


def recorded_row(n, run):
    """A 10 s real-time run of n vehicles with the recorder: rt_row's limits, and the recording
    whole (launcher exit 0: every vehicle's every step recorded); the recorder's CPU."""
    row = rt_row("realtime_250hz_recorded", n, run)
    if run.rc != 0:
        verdict = run.status("launch").get("verdict", {})
        why = (verdict.get("failures") or [])[:1] + (verdict.get("gaps") or [])[:1]
        B.say(f"    the launcher exited {run.rc}: {len(verdict.get('gaps', []))} vehicle(s) with "
              f"steps missing from the recording; {'; '.join(why)}")
        row["within_limits"] = f"no_exit_{run.rc}"
    B.say(f"    the recorder: {row['recorder_cpu_cores']} cores while recording, then "
          f"{row['recorder_csv_export_cpu_s']} s of CPU for the vehicle CSVs")
    return row


def recorded_capacity(rows):
    """The largest fleet up to which every recorded real-time fleet is within the limits, its
    recording whole (0: none)."""
    rec = {r["vehicles"]: r["within_limits"] for r in rows
           if r["kind"] == "realtime_250hz_recorded"}
    cap = 0
    for n in sorted(rec):
        if rec[n] != "yes":
            break
        cap = n
    return cap


def rt_row(kind, n, run):
    """A 10 s real-time run of n vehicles: the limits' numbers, and whether within them."""
    p = run.status("plant-0")
    p99 = round(p["loop_latency"]["p99_us"])
    calm = round(p["loop_latency_outside_stalls"]["p99_us"])
    wall = p["wall_s"]
    # A DDS deadline miss names a part of a writer's sample sets: every vehicle in it missed
    # that slot. Every process here serves all n vehicles, so each writer's parts hold as many
    # as the plant's (set_part_vehicles).
    misses = sum(s.get("deadline_missed", 0) for s in run.processes().values())
    misses *= p["set_part_vehicles"]
    slots = LINKS * n * 2500
    miss_pct = round(100.0 * misses / slots, 4)
    ok = miss_pct < MISS_LIMIT_PCT and p99 < P99_LIMIT_US
    cpu = run.cpu_s()
    # The recorder's CPU while it recorded (to run.mcap's close), over the flight's wall time;
    # the vehicle CSVs it writes from run.mcap after the flight (--csv end) beside it.
    rec_cpu = run.status("recorder").get("cpu_s", {}) if run.cpu_s({"recorder"}) else {}
    B.say(f"    deadline misses {misses} of {slots} slots ({miss_pct} %), loop latency p99 {p99} us"
          f" ({calm} us outside machine stalls): within the limits: {'yes' if ok else 'no'}")
    return {"kind": kind, "vehicles": n, "sim_s": 10, "wall_s": round(wall, 3),
            "steps_per_s": 250, "vehicle_steps_per_s": 250 * n, "x_real_time": 1,
            "cpu_s": round(cpu, 2), "cpu_cores_per_vehicle": round(cpu / wall / n, 4),
            "peak_mem_mib": round(run.peak_mem_mib(), 1), "deadline_miss_pct": miss_pct,
            "loop_latency_p99_us": p99, "within_limits": "yes" if ok else "no",
            "loop_latency_p99_outside_stalls_us": calm,
            "recorder_cpu_cores": round(rec_cpu["recording"] / wall, 3) if rec_cpu else "",
            "recorder_csv_export_cpu_s": round(rec_cpu["csv_export"], 2) if rec_cpu else ""}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(B.HERE / "out/bench"), help="output folder (out/bench)")
    ap.add_argument("--quick", action="store_true", help="only 1 and 8 vehicles (for a test)")
    ap.add_argument("--domain", type=int, default=102, help="DDS domain of its flights (102)")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    bin_path = B.bin_dir(("dds_pingpong", "quad_launch", "quad_reference", "wake_pingpong"))
    lockstep_fleets = [1, 8] if a.quick else [1, 8, 32, 64]
    realtime_fleets = [8] if a.quick else [8, 16, 32, 64, 128, 192, 256, 384, 512]
    m = B.machine()
    B.say(f"machine: {m['cores']} cores, {m['cpu']}, {m['memory_gib']} GiB, {m['kernel']}")
    rows, res = [], {"machine": m}
    with B.Domain(a.domain, bin_path) as d:
        w = d.work
        B.say("[a] Fast DDS floors: 3 x (10000 ping-pong round trips, 10000 loops of a "
              "four-process ring)")
        rtts, rings = [], []
        for _ in range(3):
            rtts.append(d.floor_pingpong())
            rings.append(d.floor_ring())
        rtt, ring_us = B.median(rtts), B.median(rings)
        B.say("[f] futex wake-up round trips: 3 x 20000, across the cores and within one")
        res["wake_round_trip_us"] = wake = {}
        for name, cpus in (("across_cores", (0, 1)), ("one_core", (0, 0))):
            runs = [B.wake_pingpong(bin_path, cpus) for _ in range(3)]
            wake[name] = {k: round(B.median(r[k] for r in runs), 2) for k in runs[0]}
        floor = round(1e6 / (2 * rtt))
        own = {}  # vehicles -> median of the runs' vehicle-steps per own floor step
        for n in lockstep_fleets:
            sim = ls_duration(n)
            scen = B.fleet_scenario(n, w / f"ls{n}.yaml", duration=sim)
            B.say(f"[b] lock-step, {n} vehicle(s), {sim} s simulated")
            # Each run right after a floor of its own (this machine's speed drifts by tens of
            # per cent within minutes); the run with the median steps/s is reported.
            runs, ratios = [], []
            for r in range(3):
                pair_floor = 1e6 / (2 * d.floor_pingpong())
                run = d.launch(w / f"ls{n}.{r}", ["-s", scen, "--no-recorder"])
                sps = run.status("plant-0")["steps_per_s"]
                runs.append((sps, run))
                ratios.append(100 * sps / pair_floor if n == 1 else sps * n / pair_floor)
            own[n] = round(B.median(ratios), 2)
            what = "per cent of each run's own floor" if n == 1 else \
                "vehicle-steps per each run's own floor step"
            B.say(f"    {what}: {' '.join('%.2f' % x for x in ratios)}; median {own[n]}")
            runs.sort(key=lambda x: x[0])
            rows.append(ls_row("lockstep", n, sim, runs[1][1]))
            B.say(f"    steps/s of the 3 runs: {' '.join(str(round(x[0])) for x in runs)}")
            B.say(f"[d] reference runner, {n} vehicle(s), {sim} s simulated")
            # Timed for its speed: a fleet flown for a few seconds may not have converged (4).
            rc = subprocess.run([str(bin_path / "quad_reference"), "-s", str(scen), "-o",
                                 str(w / f"ref{n}"), "-d", "1000", "-l", "warn"],
                                stdout=subprocess.DEVNULL).returncode
            if rc not in (0, 4):
                raise B.BenchError(f"quad_reference on {scen} failed (exit {rc})")
            rw = B.read_json(w / f"ref{n}/summary.json")["wall_time_s"]
            rows.append({"kind": "reference", "vehicles": n, "sim_s": sim, "wall_s": rw,
                         "steps_per_s": round(sim * 1000 / rw),
                         "vehicle_steps_per_s": round(sim * 1000 * n / rw),
                         "x_real_time": round(sim / rw, 1)})

        n_counted = max(lockstep_fleets)
        B.say(f"[f] per-step counts, lock-step {n_counted} vehicles (perf stat, 4 s - 1 s runs)")
        try:
            res["lockstep_per_step"] = B.step_counts(d, n_counted)
            res["lockstep_per_step"]["vehicles"] = n_counted
        except B.BenchError as e:
            res["lockstep_per_step"] = {"not_measured": str(e)}
            B.say(f"    not measured: {e}")

        # (c) each fleet flies twice: with the recorder, as the main job flies (its capacity
        # is the headline: the recording whole, launcher exit 0, within the limits), and the
        # loop alone beside it. Once a recorded fleet is over, the larger ones fly without it.
        capacity, over, over_rec = 0, False, False
        for n in realtime_fleets:
            scen = B.fleet_scenario(n, w / f"rt{n}.yaml", duration=10, control_hz=250,
                                    physics_hz=1000)
            B.say(f"[c] real time 250 Hz, {n} vehicles, 10 s, the loop alone")
            row = rt_row("realtime_250hz", n,
                         d.launch(w / f"rt{n}", ["-s", scen, "-m", "realtime", "--no-recorder"]))
            rows.append(row)
            if row["within_limits"] == "yes" and not over:
                capacity = n
            else:
                over = True
            if over_rec:
                continue
            B.say(f"[c] real time 250 Hz, {n} vehicles, 10 s, with the recorder")
            row = recorded_row(n, d.launch(w / f"rt{n}r", ["-s", scen, "-m", "realtime",
                                                           "--http", "0"], must_succeed=False))
            rows.append(row)
            over_rec = row["within_limits"] != "yes"

        # (e) DDS Security (deploy/security): every participant authenticated, RTPS messages
        # encrypted whole and each payload as well (make_security.sh's default); then the
        # payloads left to the whole-message protection (--data-protection NONE).
        for name, extra in (("sec", []), ("sec_np", ["--data-protection", "NONE"])):
            subprocess.run([str(B.HERE / "deploy/security/make_security.sh"), str(w / name),
                            *extra], check=True, stdout=subprocess.DEVNULL)
        # Fast DDS 2.9's secure handshake sometimes never completes: 3 tries.
        for kind, sec in (("lockstep_secure", "sec"), ("lockstep_secure_payload_none", "sec_np")):
            B.say(f"[e] {kind}: lock-step, 8 vehicles, {ls_duration(8)} s simulated")
            run = d.launch(w / kind, ["-s", w / "ls8.yaml", "--no-recorder", "--security",
                                      w / sec], tries=3)
            rows.append(ls_row(kind, 8, ls_duration(8), run))
        B.say("[e] security: real time 250 Hz, 8 vehicles, 10 s")
        run = d.launch(w / "rt8s", ["-s", w / "rt8.yaml", "-m", "realtime", "--no-recorder",
                                    "--security", w / "sec"], tries=3)
        rows.append(rt_row("realtime_250hz_secure", 8, run))

    with open(out / "bench_scale.csv", "w", newline="") as f:
        wr = csv.DictWriter(f, COLUMNS, restval="")
        wr.writeheader()
        wr.writerows(rows)
    res.update(report(rows, rtt, floor, ring_us, capacity, own))
    report_guest(res)
    with open(out / "bench_scale.json", "w") as f:
        json.dump(res, f, indent=1)
    B.say(f"\nbench_scale.py: {out / 'bench_scale.csv'}, {out / 'bench_scale.json'}")


def report_guest(res):
    """The table's rows of what the machine adds to every hop (f)."""
    p = print
    m = res["machine"]
    p(f"| machine | {m['cores']} cores, {m['cpu']}, {m['memory_gib']} GiB, Linux {m['kernel']} |")
    for name, what in (("across_cores", "across the cores"), ("one_core", "within one core")):
        w = res["wake_round_trip_us"][name]
        p(f"| futex wake-up round trip {what} (median of 3) | p50 {w['p50_us']} us, p90 "
          f"{w['p90_us']} us |")
    c = res["lockstep_per_step"]
    if "not_measured" in c:
        p(f"| per lock-step step | not measured: {c['not_measured']} |")
    else:
        p(f"| per lock-step step, {c['vehicles']} vehicles (all processes) | {c['syscalls']} "
          f"system calls ({c['gettid']} gettid, {c['futex']} futex), {c['context_switches']} "
          f"context switches, {c['cpu_migrations']} CPU migrations |")


def memory_per_vehicle(by_n):
    """[MiB] per vehicle beyond the fixed cost: the peak memory's growth from the smallest to
    the largest fleet of `by_n` (vehicles -> row), and the two fleets."""
    lo, hi = min(by_n), max(by_n)
    return round((by_n[hi]["peak_mem_mib"] - by_n[lo]["peak_mem_mib"]) / (hi - lo), 3), lo, hi


def report(rows, rtt, floor, ring_us, capacity, own):
    """Prints the table; the figures of bench_scale.json."""
    ls = {r["vehicles"]: r for r in rows if r["kind"] == "lockstep"}
    one = ls[1]["steps_per_s"]
    res = {"pingpong_round_trip_us": rtt, "four_hop_floor_steps_per_s": floor,
           "four_process_ring_loop_us": ring_us,
           "lockstep_1_vehicle_pct_of_floor": round(100 * one / floor, 1),
           "lockstep_1_vehicle_pct_of_own_floor_median_of_3": own.get(1),
           "lockstep_1_vehicle_pct_of_ring": round(100 * one * ring_us * 1e-6, 1),
           "realtime_250hz_capacity_vehicles": capacity, "runs": rows}
    p = print
    p("\n| what | value |\n|---|---|")
    p(f"| Fast DDS ping-pong round trip (median of 3) | {rtt:.1f} us |")
    p(f"| four-hop floor 1 / (2 round trips) | {floor} steps/s |")
    p(f"| four-process ring, placed as the launcher places the roles (median of 3) | loop "
      f"{ring_us:.1f} us = {round(1e6 / ring_us)} steps/s |")
    for n in sorted(ls):
        r = ls[n]
        per_floor = round(r["vehicle_steps_per_s"] / floor, 2)
        per_ring = round(r["vehicle_steps_per_s"] * ring_us * 1e-6, 2)
        res[f"lockstep_{n}_vehicle_steps_per_floor_step"] = per_floor
        res[f"lockstep_{n}_vehicle_steps_per_ring_loop"] = per_ring
        extra = f", {per_floor:.2f} vehicle-steps per floor step ("
        if n > 1:
            res[f"lockstep_{n}_vehicle_steps_per_own_floor_step_median_of_3"] = own[n]
            res[f"lockstep_{n}_vehicles_aggregate_x_one"] = round(r["vehicle_steps_per_s"] / one, 2)
            extra += f"{own[n]:.2f}: median of the 3 runs' ratios to their own floor; "
        extra += f"{per_ring:.2f} per ring loop)"
        if n > 1:
            extra += f", {res[f'lockstep_{n}_vehicles_aggregate_x_one']:.2f} x the one-vehicle aggregate"
        pct = (f" ({res['lockstep_1_vehicle_pct_of_floor']:.1f} % of the floor; {own[1]:.1f} %: "
               f"median of the 3 runs' shares of their own floor; "
               f"{res['lockstep_1_vehicle_pct_of_ring']:.1f} % of the ring's)") if n == 1 else ""
        p(f"| lock-step, {n} vehicle(s) | {r['steps_per_s']} steps/s{pct} = "
          f"{r['vehicle_steps_per_s']} vehicle-steps/s ({r['x_real_time']} x real time){extra}; "
          f"CPU {r['cpu_s']} s, peak memory {r['peak_mem_mib']} MiB |")
    for r in rows:
        if r["kind"] == "reference":
            p(f"| reference runner, {r['vehicles']} vehicle(s), same work | "
              f"{r['vehicle_steps_per_s']} vehicle-steps/s ({r['x_real_time']} x real time) |")
    for r in rows:
        if r["kind"] in ("realtime_250hz", "realtime_250hz_recorded"):
            lim = r["within_limits"]
            verdict = ("within the limits" if lim == "yes" else "over the limits" +
                       ("" if lim == "no" else f" (launcher exit {lim[8:]})"))
            rec = (f", the recorder {r['recorder_cpu_cores']} cores (then the CSVs "
                   f"{r['recorder_csv_export_cpu_s']} s)" if r["kind"].endswith("recorded") else "")
            p(f"| real time 250 Hz, {r['vehicles']} vehicles"
              f"{', with the recorder' if r['kind'].endswith('recorded') else ''} | deadline "
              f"misses {r['deadline_miss_pct']} %, loop latency p99 {r['loop_latency_p99_us']} us "
              f"({r['loop_latency_p99_outside_stalls_us']} us outside machine stalls), CPU "
              f"{r['cpu_cores_per_vehicle']} cores per vehicle{rec}, peak memory "
              f"{r['peak_mem_mib']} MiB: {verdict} |")
    rt = {r["vehicles"]: r for r in rows
          if r["kind"] == "realtime_250hz" and r["within_limits"] == "yes"}
    if len(rt) >= 2:
        res["realtime_memory_per_vehicle_mib"], lo, hi = memory_per_vehicle(rt)
        p(f"| real-time memory per vehicle beyond the fixed cost ({hi} vs {lo}, within the "
          f"limits) | {res['realtime_memory_per_vehicle_mib']:.2f} MiB |")
        xs = sorted(rt)
        ys = [rt[n]["loop_latency_p99_us"] for n in xs]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        res["realtime_latency_p99_growth_us_per_vehicle"] = round(slope, 2)
        p(f"| real-time loop latency p99 growth (least squares, {xs[0]} to {xs[-1]} vehicles, "
          f"within the limits) | {slope:.2f} us per vehicle |")
    rec = {r["vehicles"]: r for r in rows if r["kind"] == "realtime_250hz_recorded"}
    cap_rec = res["realtime_250hz_capacity_recorded_vehicles"] = recorded_capacity(rows)
    at = (f" (the recorder {rec[cap_rec]['recorder_cpu_cores']} cores there)" if cap_rec else "")
    p(f"| **real-time capacity at 250 Hz, with the recorder** | **{cap_rec} vehicles**{at} |")
    p(f"| real-time capacity at 250 Hz, the loop alone | {capacity} vehicles |")
    sec = {r["kind"]: r for r in rows if "secure" in r["kind"]}
    if 8 in ls:
        a = ls[8]
        for kind, what in (("lockstep_secure", "security"),
                           ("lockstep_secure_payload_none",
                            "security with --data-protection NONE")):
            if kind in sec:
                b = sec[kind]
                ratio = b["steps_per_s"] / a["steps_per_s"]
                key = ("security_lockstep_8_throughput_ratio" if kind == "lockstep_secure"
                       else "security_payload_none_lockstep_8_throughput_ratio")
                res[key] = round(ratio, 3)
                p(f"| {what}, lock-step 8 vehicles | {b['steps_per_s']} steps/s "
                  f"({100 * ratio:.0f} % of the open run's), CPU {b['cpu_s']} s "
                  f"(open: {a['cpu_s']} s) |")
    plain = [r for r in rows if r["kind"] == "realtime_250hz" and r["vehicles"] == 8]
    if "realtime_250hz_secure" in sec and plain:
        a, b = plain[0], sec["realtime_250hz_secure"]
        p(f"| security, real time 250 Hz 8 vehicles | loop latency p99 {b['loop_latency_p99_us']}"
          f" us (open: {a['loop_latency_p99_us']} us), {b['cpu_cores_per_vehicle']} cores per "
          f"vehicle (open: {a['cpu_cores_per_vehicle']}), misses {b['deadline_miss_pct']} % |")
    if len(ls) >= 2:
        res["memory_per_vehicle_mib"], lo, hi = memory_per_vehicle(ls)
        p(f"| memory per vehicle beyond the fixed cost (lock-step, {hi} vs {lo}) | "
          f"{res['memory_per_vehicle_mib']:.2f} MiB |")
    return res


if __name__ == "__main__":
    B.run_tool(main)
