#!/usr/bin/env python3
"""deploy/bench_scale.py's arithmetic on made-up status files (no flight): a real-time row's
deadline-miss share and limits, a lock-step row's throughput, CPU and memory."""
import json
import pathlib
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(HERE / "deploy"))
import bench_scale as S  # noqa: E402
import benchlib as B  # noqa: E402

failures = []


def check(what, got, want):
    if got != want:
        failures.append(f"{what}: got {got!r}, want {want!r}")


# A recorder's status: 1.6 s of CPU in all (the launcher's wait4), 1.0 of them while recording.
RECORDER = {"cpu_s": {"startup": 0.2, "recording": 1.0, "csv_export": 0.4}}


def run_folder(root, name, plant, others, children):
    d = pathlib.Path(root) / name
    (d / "logs").mkdir(parents=True)
    json.dump(plant, open(d / "logs/plant-0.status.json", "w"))
    if any(c["role"] == "recorder" for c in children):
        others = {"recorder": RECORDER, **others}
    for n, st in others.items():
        json.dump(st, open(d / f"logs/{n}.status.json", "w"))
    json.dump({"children": children}, open(d / "logs/launch.status.json", "w"))
    return B.Run(d, 0)


with tempfile.TemporaryDirectory() as tmp:
    kids = [{"role": "plant", "cpu_s": 2.0, "max_rss_kb": 30720},
            {"role": "observer", "cpu_s": 1.0, "max_rss_kb": 20480},
            {"role": "recorder", "cpu_s": 1.6, "max_rss_kb": 51200}]
    # 8 vehicles, 10 s at 250 Hz: 6 links x 8 x 2500 = 120 000 slots. Misses: the plant's 1 and
    # the observer's 2, each naming a set part of 4 vehicles: 12 slots = 0.01 %.
    plant = {"wall_s": 10.0, "steps_per_s": 250.0, "set_part_vehicles": 4, "deadline_missed": 1,
             "loop_latency": {"p99_us": 3999.4}, "loop_latency_outside_stalls": {"p99_us": 800}}
    row = S.rt_row("realtime_250hz", 8, run_folder(tmp, "rt", plant, {"observer-0": {
        "deadline_missed": 2}}, kids))
    check("miss share [%]", row["deadline_miss_pct"], 0.01)
    check("p99 [us]", row["loop_latency_p99_us"], 3999)
    check("within the limits", row["within_limits"], "yes")
    check("CPU per vehicle [cores]", row["cpu_cores_per_vehicle"], round(4.6 / 10.0 / 8, 4))
    # While recording only (1.0 s over the plant's 10 s), not the CSVs written after the flight.
    check("the recorder's cores", row["recorder_cpu_cores"], 0.1)
    check("the recorder's CSVs [s]", row["recorder_csv_export_cpu_s"], 0.4)
    check("peak memory [MiB]", row["peak_mem_mib"], 100.0)
    # One control period (4 ms) of p99 is over the limit; so is a 0.1 % miss share.
    plant2 = dict(plant, loop_latency={"p99_us": 4000.0})
    check("p99 at one period", S.rt_row("realtime_250hz", 8, run_folder(
        tmp, "rt2", plant2, {}, kids))["within_limits"], "no")
    plant3 = dict(plant, deadline_missed=30)  # 30 x 4 = 120 slots = 0.1 %
    check("misses at 0.1 %", S.rt_row("realtime_250hz", 8, run_folder(
        tmp, "rt3", plant3, {}, kids))["within_limits"], "no")
    # With the recorder: the launcher's exit 5 (steps missing from the recording) is over the
    # limits whatever the latency; the capacity stops at the first fleet over.
    gaps = run_folder(tmp, "rt8r", plant, {}, kids)
    gaps.rc = 5
    json.dump({"children": kids, "verdict": {"gaps": ["vehicle 3: 12 steps missing"]}},
              open(gaps.folder / "logs/launch.status.json", "w"))
    check("recorded, exit 5", S.recorded_row(8, gaps)["within_limits"], "no_exit_5")
    rows = [{"kind": "realtime_250hz_recorded", "vehicles": n, "within_limits": w}
            for n, w in ((8, "yes"), (16, "yes"), (32, "no_exit_5"), (64, "yes"))]
    rows.append({"kind": "realtime_250hz", "vehicles": 128, "within_limits": "yes"})
    check("capacity with the recorder", S.recorded_capacity(rows), 16)
    check("capacity with the recorder, none", S.recorded_capacity(rows[2:3]), 0)
    # Lock-step: 8 vehicles at 7 249.4 steps/s over 1.38 s.
    ls = S.ls_row("lockstep", 8, 10, run_folder(tmp, "ls", {"wall_s": 1.38,
                                                            "steps_per_s": 7249.4}, {}, kids))
    check("steps/s", ls["steps_per_s"], 7249)
    check("vehicle-steps/s", ls["vehicle_steps_per_s"], 7249 * 8)
    check("x real time", ls["x_real_time"], 7.25)
    check("CPU [s]", ls["cpu_s"], 4.6)
    # perf stat -x, as it writes its counts (deploy/step_counts.py): count, unit, event, ...
    stat = pathlib.Path(tmp) / "perf.csv"
    stat.write_text("# started on Fri Dec 25 02:08:54 2026\n\n"
                    "404929,,raw_syscalls:sys_enter,2663099668,100.00,,\n"
                    "64689,,context-switches,2663099668,100.00,,\n"
                    "291818,,syscalls:sys_enter_gettid,2663099668,100.00,,\n"
                    "100697,,syscalls:sys_enter_futex,2663099668,100.00,,\n"
                    "65,,cpu-migrations,2663099668,100.00,,\n")
    counts = B.perf_counts(stat)
    check("perf: system calls", counts["syscalls"], 404929)
    check("perf: gettid", counts["gettid"], 291818)
    check("perf: context switches", counts["context_switches"], 64689)
    check("perf: migrations", counts["cpu_migrations"], 65)
    # An event perf could not count (no root: "<not supported>") is an error, not a zero.
    stat.write_text(stat.read_text().replace("65,,cpu-migrations", "<not supported>,,cpu-migrations"))
    try:
        B.perf_counts(stat)
        failures.append("perf: an uncounted event was taken")
    except B.BenchError as e:
        check("perf: the uncounted event named", "cpu-migrations" in str(e), True)
    check("median of 3", B.median([3, 1, 2]), 2.0)
    check("median of 4", B.median([4, 1, 3, 2]), 2.5)

for f in failures:
    print("FAIL", f)
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
