#!/usr/bin/env python3
"""Foxglove benchmark: what Foxglove clients cost a flying fleet (about 3 minutes).
A fleet of N vehicles (default 64) flies S seconds (default 10) in real time at 250 Hz
control with the recorder and its Foxglove server on, R times (default 3) each way,
interleaved:
  quiet    no client connected;
  clients  C clients (default 20; tests/node/foxglove_clients.mjs read, Foxglove's own
           client library) connected from 1 s after the loop closed to the end, each
           subscribed to every channel (every vehicle's five topics, the 3D scene, the
           control topics and events).
Reported per way, the median of the runs: the loop's deadline misses (% of the slots of its
6 reader links, as bench_scale.py counts them), the plant's loop latency p50 and p99 (also
outside machine stalls), the recorder's CPU (cores), what the server sent, dropped for full
client queues and left out for being behind (its outbox full), what the clients got; then the clients' p99 over the quiet p99, run by run. Every number comes
from the runs' status files and the clients' own counts. Prints a table; writes
OUT/bench_foxglove.json (with the machine). Build first, and run npm ci in tests/node
(deploy/setup.sh test does both)."""
import argparse
import json
import pathlib
import subprocess
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchlib as B  # noqa: E402

LINKS = 6
HERE = pathlib.Path(__file__).resolve().parent.parent


def wait_for(pattern, path, seconds):
    end = time.time() + seconds
    while time.time() < end:
        if path.exists() and pattern in path.read_text(errors="replace"):
            return
        time.sleep(0.1)
    raise B.BenchError(f"no '{pattern}' in {path} after {seconds} s")


def flight(d, folder, scenario, port, clients, seconds):
    """One flight; with clients > 0, that many readers from 1 s after the loop closed."""
    folder = pathlib.Path(folder)
    log = open(d.work / "launch.log", "w")
    launcher = subprocess.Popen(
        [str(d.bin / "quad_launch"), "-o", str(folder), "-D", str(d.domain), "--no-figures",
         "-s", str(scenario), "-m", "realtime", "--view", "log", "--foxglove", str(port)],
        stdout=log, stderr=subprocess.STDOUT)
    got = None
    try:
        if clients:
            wait_for("matched;", folder / "logs" / "plant-0.log", 60)
            time.sleep(1.0)
            out = subprocess.run(
                ["node", str(HERE / "tests/node/foxglove_clients.mjs"), "read",
                 f"ws://127.0.0.1:{port}", "--count", str(clients), "--seconds",
                 str(max(1, seconds - 2))], capture_output=True, text=True)
            if out.returncode != 0:
                raise B.BenchError(f"the Foxglove clients failed: {out.stderr.strip()}")
            got = json.loads(out.stdout)
        rc = launcher.wait(timeout=seconds + 120)
    finally:
        if launcher.poll() is None:
            launcher.kill()
            launcher.wait()
    if rc not in (0, 5):
        raise B.BenchError(f"the flight into {folder} exited {rc}: see {folder}/logs")
    return B.Run(folder, rc), got


def row(way, n, run, got):
    p = run.status("plant-0")
    rec = run.status("recorder")
    wall = p["wall_s"]
    misses = sum(s.get("deadline_missed", 0) for s in run.processes().values())
    misses *= p["set_part_vehicles"]
    slots = LINKS * n * round(wall * 250)
    fox = rec.get("foxglove", {})
    return {"way": way, "vehicles": n, "exit": run.rc,
            "deadline_miss_pct": round(100.0 * misses / slots, 4),
            "loop_latency_p50_us": round(p["loop_latency"]["p50_us"]),
            "loop_latency_p99_us": round(p["loop_latency"]["p99_us"]),
            "loop_latency_p99_outside_stalls_us": round(p["loop_latency_outside_stalls"]["p99_us"]),
            "recorder_cpu_cores": round(run.cpu_s({"recorder"}) / wall, 3),
            "sent": fox.get("sent", 0), "dropped": fox.get("dropped", 0),
            "behind": fox.get("behind", 0),
            "client_messages_median": B.median(got["messages"]) if got else 0,
            "client_mib_median": round(B.median(got["bytes"]) / 2**20, 1) if got else 0}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-n", "--vehicles", type=int, default=64, help="fleet size (default 64)")
    ap.add_argument("-c", "--clients", type=int, default=20, help="clients (default 20)")
    ap.add_argument("-s", "--seconds", type=float, default=10.0, help="flight (default 10 s)")
    ap.add_argument("-r", "--runs", type=int, default=3, help="runs each way (default 3)")
    ap.add_argument("-D", "--domain", type=int, default=91, help="DDS domain (default 91)")
    ap.add_argument("-o", "--out", default="out/bench", help="output folder (default out/bench)")
    a = ap.parse_args()
    if a.vehicles < 1 or a.clients < 1 or a.runs < 1 or a.seconds < 4:
        raise B.BenchError("need --vehicles, --clients, --runs >= 1 and --seconds >= 4", 2)
    bin_path = B.bin_dir()
    if not (HERE / "tests/node/node_modules/@foxglove/ws-protocol").is_dir():
        raise B.BenchError("tests/node has no node_modules: run npm ci there (deploy/setup.sh test)")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    with B.Domain(a.domain, bin_path) as d:
        scenario = B.fleet_scenario(a.vehicles, d.work / "fleet.yaml", duration=a.seconds,
                                    control_hz=250)
        port = 19000 + a.domain
        for r in range(a.runs):
            for way, clients in (("quiet", 0), ("clients", a.clients)):
                B.say(f"run {r + 1}/{a.runs}, {way}: {a.vehicles} vehicles for {a.seconds} s"
                      + (f", {clients} clients" if clients else ""))
                run, got = flight(d, d.work / f"{way}{r}", scenario, port, clients, a.seconds)
                rows.append(row(way, a.vehicles, run, got))
                B.say("    " + json.dumps(rows[-1]))
                d.stop()
    med = {}
    for way in ("quiet", "clients"):
        rs = [x for x in rows if x["way"] == way]
        med[way] = {k: B.median([x[k] for x in rs]) for k in rs[0] if k not in ("way", "vehicles")}
    ratios = [c["loop_latency_p99_us"] / q["loop_latency_p99_us"]
              for q, c in zip([x for x in rows if x["way"] == "quiet"],
                              [x for x in rows if x["way"] == "clients"])]
    B.say(f"\n{a.vehicles} vehicles, 250 Hz, {a.seconds} s; medians of {a.runs} runs each way")
    keys = [k for k in med["quiet"]]
    B.say(f"{'':34} {'quiet':>12} {'clients':>12}")
    for k in keys:
        B.say(f"{k:34} {med['quiet'][k]:>12} {med['clients'][k]:>12}")
    B.say(f"p99 with clients / quiet, run by run: {[round(x, 2) for x in ratios]}")
    result = {"machine": B.machine(), "vehicles": a.vehicles, "clients": a.clients,
              "seconds": a.seconds, "runs": rows, "median": med,
              "p99_ratio_run_by_run": [round(x, 3) for x in ratios]}
    (out / "bench_foxglove.json").write_text(json.dumps(result, indent=1) + "\n")
    B.say(f"wrote {out / 'bench_foxglove.json'}")


if __name__ == "__main__":
    B.run_tool(main)
