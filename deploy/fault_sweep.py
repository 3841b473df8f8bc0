#!/usr/bin/env python3
"""The measured delay and loss margin of each link of the loop: flies the paper scenario (or
--scenario, one vehicle) in real time over a grid of injected latency and loss on one link at
a time, and tabulates the tracking error after the transient (RMS of |p_d - p| over t >= 5 s),
the worst error, the failsafe entries and whether the flight diverged.
  links:   the loop's six: measurement:observer, measurement:attitude, estimate:position,
           attitude_setpoint:attitude, actuator:plant, actuator:observer (the fault at that
           reader only: quad/link_fault.h)
  latency: fixed delays; loss: independent, and bursty (Gilbert-Elliott, mean burst 5
           samples) at the same mean
Defaults: out/sweep, 12 s flights, delays 0 5 10 20 50 100 ms, losses 10 30 50 %, the six
links: 6 x (6 + 2 x 3) = 72 flights, about 22 minutes. Writes OUT/sweep.csv and OUT/sweep.png
(gnuplot) and prints the table; a flight that went into the failsafe or diverged keeps its
logs in OUT/flight_<i>_logs. Every number comes from the flight's files (vehicle_0.csv,
logs/*.status.json). Build first (deploy/setup.sh)."""
import argparse
import csv
import math
import pathlib
import re
import shutil
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import benchlib as B  # noqa: E402

LINKS = ["measurement:observer", "measurement:attitude", "estimate:position",
         "attitude_setpoint:attitude", "actuator:plant", "actuator:observer"]
COLUMNS = ["link", "kind", "delay_s", "loss", "rms_err_p_after_5s_m", "max_err_p_after_5s_m",
           "failsafe_entries", "diverged", "exit", "machine_stalls"]
SETTLED_S = 5.0   # the error is taken from here on
DIVERGED_M = 1.0  # a worst error beyond this is a flight that diverged


def numbers(text, what):
    try:
        return [float(x) for x in text.split()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{what} '{text}': not a list of numbers") from None


def fault_line(link, kind, delay, loss):
    """The scenario's faults: entry of one flight ("" for none)."""
    topic, reader = link.split(":")
    if kind == "delay":
        return "" if delay == 0 else f"  - {{topic: {topic}, reader: {reader}, delay: {delay:g}}}\n"
    if kind == "independent":
        return f"  - {{topic: {topic}, reader: {reader}, loss: {loss:g}}}\n"
    # Bursty: exit 0.2 (bursts of 5 on average); enter so that the mean loss is `loss`.
    enter = 0.2 * loss / (1 - loss)
    return f"  - {{topic: {topic}, reader: {reader}, burst: {{enter: {enter:.12g}, exit: 0.2}}}}\n"


def measure(run, link, kind, delay, loss, rc):
    """One CSV row of a flight, from its files."""
    errs = []
    try:
        with open(run.folder / "vehicle_0.csv") as f:
            errs = [float(r["err_p"]) for r in csv.DictReader(f) if float(r["t"]) >= SETTLED_S]
    except (OSError, KeyError, ValueError):
        pass
    fin = [e for e in errs if math.isfinite(e)]
    rms = math.sqrt(sum(e * e for e in fin) / len(fin)) if fin else float("nan")
    worst = max(fin) if fin else float("nan")
    try:
        failsafe = int(run.status("plant-0").get("failsafe_entries", -1))
    except B.BenchError:
        failsafe = -1
    # The machine's stalls as its processes saw them (stall_watch.h): a flight that failed
    # through one says more about the machine than about the loop.
    stalls = 0
    try:
        stalls = max([int(s.get("machine_stalls") or 0) for s in run.processes().values()] or [0])
    except B.BenchError:
        pass
    diverged = int(not fin or len(fin) < len(errs) or worst > DIVERGED_M)
    return {"link": link.replace(":", "->"), "kind": kind, "delay_s": f"{delay:g}",
            "loss": f"{loss:g}", "rms_err_p_after_5s_m": f"{rms:.6g}",
            "max_err_p_after_5s_m": f"{worst:.6g}", "failsafe_entries": failsafe,
            "diverged": diverged, "exit": rc, "machine_stalls": stalls}


def plot(rows, png, work):
    """RMS error against delay (left) and against mean loss (right), one line per link; a
    diverged flight has no point; a panel whose flights all diverged gets a note (gnuplot
    refuses a plot with no point at all)."""
    links = list(dict.fromkeys(r["link"] for r in rows))
    kept = [r for r in rows if str(r["diverged"]) != "1"]
    losses_swept = any(r["kind"] != "delay" for r in rows)
    for i, l in enumerate(links):
        for kind in ("delay", "independent", "bursty"):
            with open(work / f"{kind}_{i}.dat", "w") as f:
                for r in kept:
                    if r["link"] == l and r["kind"] == kind:
                        x = 1e3 * float(r["delay_s"]) if kind == "delay" else 100 * float(r["loss"])
                        f.write(f"{x:g} {r['rms_err_p_after_5s_m']}\n")
    empty = ("set label 1 'every flight of this panel diverged' at graph 0.5,0.5 center\n"
             "unset logscale y; set xrange [0:1]; set yrange [0:1]; plot NaN notitle\n"
             "unset label 1; set autoscale; set logscale y\n")
    gp = [f"set terminal pngcairo noenhanced size {1400 if losses_swept else 700},560 "
          "font 'sans,10'", f"set output '{png}'",
          f"set multiplot layout 1,{2 if losses_swept else 1}",
          "set logscale y; set grid; set key top left; set ylabel 'RMS |p_d - p| after 5 s [m]'",
          "set title 'injected latency (one link at a time; a diverged flight has no point, in "
          "either panel)'; set xlabel 'delay [ms]'"]
    if not any(r["kind"] == "delay" for r in kept):
        gp.append(empty)
    else:
        gp.append("plot " + ", ".join(f"'{work}/delay_{i}.dat' w lp title '{l}'"
                                      for i, l in enumerate(links)))
    if losses_swept:
        gp.append("set title 'injected loss: independent (solid), bursty with mean burst 5 "
                  "(dashed)'; set xlabel 'mean loss [%]'")
        if not any(r["kind"] != "delay" for r in kept):
            gp.append(empty)
        else:
            gp.append("plot " + ", ".join(
                f"'{work}/independent_{i}.dat' w lp lc {i + 1} dt 1 title '{l}', "
                f"'{work}/bursty_{i}.dat' w lp lc {i + 1} dt 2 notitle"
                for i, l in enumerate(links)))
    gp.append("unset multiplot")
    (work / "plot.gp").write_text("\n".join(gp) + "\n")
    if subprocess.run(["gnuplot", str(work / "plot.gp")]).returncode != 0:
        raise B.BenchError("gnuplot failed")


def table(rows):
    w = {c: max(len(c), *(len(str(r[c])) for r in rows)) for c in COLUMNS}
    for r in [dict(zip(COLUMNS, COLUMNS))] + rows:
        print("  ".join(str(r[c]).ljust(w[c]) for c in COLUMNS).rstrip())


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=B.HERE / "out/sweep")
    ap.add_argument("--duration", type=float, default=12.0,
                    help="seconds per flight, 6 to 600 (the error is taken from t = 5 s)")
    ap.add_argument("--delays", default="0 0.005 0.01 0.02 0.05 0.1",
                    type=lambda t: numbers(t, "--delays"), help="delays [s], space-separated")
    ap.add_argument("--losses", default="0.1 0.3 0.5", type=lambda t: numbers(t, "--losses"),
                    help="mean losses in [0, 1), space-separated ('' for none)")
    ap.add_argument("--links", default=" ".join(LINKS), help="TOPIC:READER links, space-separated")
    ap.add_argument("--domain", type=int, default=103, help="DDS domain, 0 to 232 (103)")
    ap.add_argument("--scenario", type=pathlib.Path, default=B.HERE / "deploy/scenarios/paper.yaml",
                    help="scenario YAML (its vehicle 0 is judged)")
    ap.add_argument("--plot-only", action="store_true",
                    help="redraw OUT/sweep.png from OUT/sweep.csv, no flights")
    a = ap.parse_args()
    if not 6 <= a.duration <= 600:
        ap.error(f"--duration {a.duration:g}: seconds in [6, 600]")
    if not 0 <= a.domain <= 232:
        ap.error(f"--domain {a.domain}: 0 to 232")
    if any(not 0 <= p < 1 for p in a.losses):
        ap.error("--losses: each in [0, 1)")
    if any(d < 0 for d in a.delays):
        ap.error("--delays: each at least 0")
    links = a.links.split()
    for l in links:
        if l not in LINKS:
            ap.error(f"--links: '{l}' is not one of {' '.join(LINKS)}")
    if not a.scenario.is_file():
        ap.error(f"--scenario '{a.scenario}': no such readable file")
    if shutil.which("gnuplot") is None:
        raise B.BenchError("gnuplot missing (deploy/setup.sh installs it)", 2)
    a.out.mkdir(parents=True, exist_ok=True)
    csv_path = a.out / "sweep.csv"
    bin_path = B.bin_dir() if not a.plot_only else None
    with B.Domain(a.domain, bin_path) as d:
        if a.plot_only:
            if not csv_path.is_file() or csv_path.stat().st_size == 0:
                raise B.BenchError(f"--plot-only: no {csv_path}", 2)
            rows = list(csv.DictReader(open(csv_path)))
        else:
            rows = fly(a, links, d, csv_path)
        plot(rows, a.out / "sweep.png", d.work)
    table(rows)
    print(f"wrote {csv_path} and {a.out / 'sweep.png'}")


def fly(a, links, d, csv_path):
    base = re.sub(r"(?m)^duration: .*$", f"duration: {a.duration:g}", a.scenario.read_text())
    runs = [r for l in links for r in [(l, "delay", x, 0.0) for x in a.delays] +
            [(l, k, 0.0, p) for p in a.losses for k in ("independent", "bursty")]]
    print(f"fault sweep: {len(runs)} real-time flights of {a.duration:g} s "
          f"({a.scenario.name}), into {a.out}", flush=True)
    rows = []
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS)
        w.writeheader()
        for i, (link, kind, delay, loss) in enumerate(runs, 1):
            fault = fault_line(link, kind, delay, loss)
            scen = d.work / "run.yaml"
            scen.write_text(base + ("faults:\n" + fault if fault else ""))
            run = d.launch(d.work / "run", ["-s", scen, "-m", "realtime", "--view", "none",
                                            "--timeout", int(a.duration) + 60],
                           must_succeed=False)
            row = measure(run, link, kind, delay, loss, run.rc)
            w.writerow(row)
            f.flush()
            rows.append(row)
            print(f"[{i}/{len(runs)}] " + ",".join(str(row[c]) for c in COLUMNS), flush=True)
            if row["failsafe_entries"] != 0 or row["diverged"]:
                shutil.copytree(run.folder / "logs", a.out / f"flight_{i}_logs",
                                dirs_exist_ok=True)
            d.stop()
    return rows


if __name__ == "__main__":
    B.run_tool(main)
