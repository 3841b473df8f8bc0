#!/usr/bin/env python3
"""What the paper's gains tolerate: flies one vehicle (the paper's gains, 500 Hz, from 0.58 m
off the reference: rotors.yaml's start) in the reference runner over a grid of velocity source
x position noise x motor time constant x turbulence, and tabulates for each flight the RMS and
worst |p_d - p| after the transient, the observer's position and velocity errors, the steps
the rotors saturated and whether it diverged or ended unconverged. Then, unless --no-delays,
the delay margin of each link with the rotor lag on (deploy/fault_sweep.py on the study's
vehicle with tau_m = 30 ms, real time).

Each cell is flown with --seeds seeds (the scenario's `seed`: every draw of the sensors' noise
and the turbulence), so that a cell's number is a mean with its spread, not one draw.

  deploy/robustness_study.py [--out DIR] [--duration S] [--after S] [--sources LIST]
      [--noise LIST] [--tau LIST] [--wind LIST] [--seeds N] [--jobs N] [--no-delays]

Fixed for every flight: position at 100 Hz (its noise the grid's), attitude sigma 1 mrad and a
gyro sigma 5 mrad/s at the loop rate, a velocity sensor at 100 Hz with sigma 0.02 m/s (read by
`measured` only); the turbulence's sigma_u = sigma_v = the grid's value, sigma_w half of it,
length scales 15.4/15.4/2 m at 2 m/s (no mean wind), felt through a drag of 0.25/0.25/0.4
N s/m (turbulence 0: no drag either, the paper's vehicle); tau_m = 0 is the paper's ideal
actuator (no rotors). The reference runner has no failsafe (it is the
real-time plant's): the failsafe entries are the delay sweep's.

Writes DIR/robustness.csv (every flight, with its seed), DIR/robustness.md (the RMS |dp| table of
docs/math.md: a row per noise x tau_m, a column per turbulence x source, each cell the mean over
the seeds that flew and the range of them in brackets; "div. k/N": k of the N seeds diverged, a
dagger: one ended farther than converge_within), DIR/robustness.png (the seeds' mean RMS |dp|
against position noise, a panel per source and turbulence, a line per tau_m) and prints each flight as it ends; exit 1 if a flight could not
be run at all (a diverged or unconverged flight is a result, not a failure).
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent.parent
BIN = pathlib.Path(os.environ.get("BUILD_DIR", HERE / "build")) / "bin"

VEHICLE = """name: robustness
dt: 0.002
duration: {duration}
gravity: 9.8
seed: {seed}
converge_within: 0.5
realtime: {{physics_dt: 0.001, control_dt: 0.002, deadline_periods: 8}}
vehicles:
  - id: 0
    mass: 1.0
    inertia: [0.01, 0.05, 0.05]
    initial: {{position: [3.3, 0.0, 2.0], attitude: [1, 0, 0, 0]}}
    observer_initial: {{position: [3.3, 0.0, 2.0]}}
    gains: {{K1: [4, 3, 15], K2: [5, 3.5, 8], L1: [10, 15, 16], L2: [16, 36, 60],
            K_xi: [3, 3, 3], k_eps: 2, Gamma: [0.02, 0.02, 0.01], lambda: 5}}
    trajectory: {{type: paper}}
    velocity_source: {source}
    sensors:
      position: {{rate: 100, noise: {noise}}}
      attitude: {{noise: 0.001}}
      gyro: {{noise: 0.005}}
      velocity: {{rate: 100, noise: 0.02}}
"""
ROTORS = """    rotors: {{arm_length: 0.2, thrust_coefficient: 1.0e-5, torque_coefficient: 2.0e-7,
             time_constant: {tau}, speed_min: 100.0, speed_max: 700.0}}
"""
WIND = """    drag: [0.25, 0.25, 0.4]
    wind:
      turbulence: {{intensity: [{s}, {s}, {w}], length_scale: [15.4, 15.4, 2.0], airspeed: 2.0}}
"""

FIELDS = ["source", "noise_m", "tau_m_s", "turbulence_m_s", "seed", "exit", "rms_err_p_m", "max_err_p_m",
          "rms_err_p_obs_m", "rms_err_v_obs_m_s", "saturated_steps", "outcome"]


def scenario(duration, source, noise, tau, wind, seed=1):
    text = VEHICLE.format(duration=duration, source=source, noise=noise, seed=seed)
    if tau > 0:
        text += ROTORS.format(tau=tau)
    if wind > 0:
        text += WIND.format(s=wind, w=wind / 2)
    return text


def fly(case, work, after):
    source, noise, tau, wind, seed, duration = case
    name = f"{source}_{noise}_{tau}_{wind}_{seed}"
    yaml = work / f"{name}.yaml"
    yaml.write_text(scenario(duration, source, noise, tau, wind, seed))
    out = work / name
    rc = subprocess.run([str(BIN / "quad_reference"), "-s", str(yaml), "-o", str(out), "-l", "error"],
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    row = dict(zip(FIELDS[:6], [source, noise, tau, wind, seed, rc.returncode]))
    if rc.returncode == 1 and "diverged" in rc.stdout:
        return {**row, "outcome": "diverged", **{f: "" for f in FIELDS[6:11]}}
    if rc.returncode not in (0, 4):
        raise RuntimeError(f"{name}: quad_reference exited {rc.returncode}: {rc.stdout.strip()}")
    tail = subprocess.run([sys.executable, str(HERE / "deploy/tail_errors.py"), str(out), "--after",
                           str(after), "--json"], capture_output=True, text=True, check=True)
    t = json.loads(tail.stdout)["0"]
    summary = json.loads((out / "summary.json").read_text())["vehicles"][0]
    return {**row, "rms_err_p_m": t["err_p"]["rms"], "max_err_p_m": t["err_p"]["max"],
            "rms_err_p_obs_m": t["err_p_obs"]["rms"], "rms_err_v_obs_m_s": t["err_v_obs"]["rms"],
            "saturated_steps": summary.get("saturated_steps", 0),
            "outcome": "converged" if rc.returncode == 0 else "not converged"}


def numbers(text, what):
    try:
        values = [float(x) for x in text.split()]
    except ValueError:
        sys.exit(f"robustness_study: --{what} '{text}': a list of numbers, e.g. '0 0.001'")
    if not values or min(values) < 0:
        sys.exit(f"robustness_study: --{what} '{text}': numbers >= 0")
    return values


def length(m):
    """A length for the table: millimetres to two digits under a metre, else metres."""
    mm = 1e3 * m
    if mm >= 1000:
        return f"{m:.3g} m"
    return f"{mm:.2g} mm" if mm < 10 else f"{mm:.0f} mm"


def cells(rows):
    """The flights of each (noise, tau, turbulence, source), in the order flown."""
    by = {}
    for r in rows:
        by.setdefault((r["noise_m"], r["tau_m_s"], r["turbulence_m_s"], r["source"]), []).append(r)
    return by


def flown(group):
    return [float(r["rms_err_p_m"]) for r in group if r["outcome"] != "diverged"]


def markdown(rows):
    sources = list(dict.fromkeys(r["source"] for r in rows))
    winds = list(dict.fromkeys(r["turbulence_m_s"] for r in rows))
    keys = list(dict.fromkeys((r["noise_m"], r["tau_m_s"]) for r in rows))
    by = cells(rows)
    air = lambda w: "still air" if w == 0 else f"turbulence {w:g} m/s"
    head = ["sigma", "tau_m"] + [f"{air(w)}: {s.replace('_', ' ')}" for w in winds for s in sources]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for noise, tau in keys:
        line = [length(noise) if noise > 0 else "0", f"{1e3 * tau:g} ms" if tau > 0 else "ideal"]
        for w in winds:
            for s in sources:
                group = by.get((noise, tau, w, s), [])
                values = flown(group)
                diverged = len(group) - len(values)
                text = ""
                if values:
                    text = length(sum(values) / len(values))
                    if len(values) > 1:
                        text += f" [{length(min(values))}–{length(max(values))}]"
                    if any(r["outcome"] == "not converged" for r in group):
                        text += " †"
                if diverged:
                    text = (text + ", " if text else "") + f"div. {diverged}/{len(group)}"
                line.append(text)
        lines.append("| " + " | ".join(line) + " |")
    return "\n".join(lines) + "\n"


def plot(rows, out, work):
    sources = list(dict.fromkeys(r["source"] for r in rows))
    winds = list(dict.fromkeys(r["turbulence_m_s"] for r in rows))
    taus = list(dict.fromkeys(r["tau_m_s"] for r in rows))
    script = [f"set terminal pngcairo noenhanced size {420 * len(winds)},{320 * len(sources)} font 'sans,9'",
              f"set output '{out}'", f"set multiplot layout {len(sources)},{len(winds)}",
              "set logscale y; set grid; set key top left; set xlabel 'position noise sigma [mm]'",
              "set ylabel 'RMS |p_d - p| after the transient [m]'"]
    for s in sources:
        for w in winds:
            plots = []
            for i, tau in enumerate(taus):
                dat = work / f"plot_{s}_{w}_{i}.dat"
                with open(dat, "w") as f:
                    for (noise, t, wind, source), group in cells(rows).items():
                        values = flown(group)
                        if (source, wind, t) == (s, w, tau) and values:
                            f.write(f"{1e3 * float(noise)} {sum(values) / len(values)}\n")
                label = "ideal actuator" if tau == 0 else f"tau_m {1e3 * tau:g} ms"
                plots.append(f"'{dat}' w lp title '{label}'")
            script.append(f"set title '{s}, turbulence sigma {w:g} m/s (diverged: no point)'")
            script.append("plot " + ", ".join(plots))
    script.append("unset multiplot")
    subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=HERE / "out/robustness",
                    help="output folder (default out/robustness)")
    ap.add_argument("--duration", type=float, default=20.0, help="each flight [s] (default 20)")
    ap.add_argument("--after", type=float, default=10.0,
                    help="errors from this time on [s] (default 10)")
    ap.add_argument("--sources", default="observer finite_difference measured",
                    help="velocity sources (default: all three)")
    ap.add_argument("--noise", default="0 0.001 0.005 0.02",
                    help="position noise sigmas [m] (default '0 0.001 0.005 0.02')")
    ap.add_argument("--tau", default="0 0.02 0.05 0.1",
                    help="motor time constants [s]; 0: the ideal actuator (default '0 0.02 0.05 0.1')")
    ap.add_argument("--wind", default="0 0.5 1.5",
                    help="turbulence sigma_u = sigma_v [m/s] (default '0 0.5 1.5')")
    ap.add_argument("--seeds", type=int, default=3,
                    help="seeds flown per cell: 1 .. N (default 3)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="flights at once")
    ap.add_argument("--no-delays", action="store_true",
                    help="skip the delay margins (the real-time fault sweep over the six links, about 11 minutes)")
    a = ap.parse_args()
    if not 1 <= a.seeds <= 1000:
        sys.exit(f"robustness_study: --seeds {a.seeds}: a whole number in [1, 1000]")
    if not 0 <= a.after < a.duration:
        sys.exit(f"robustness_study: --after {a.after} must be in [0, --duration {a.duration})")
    sources = a.sources.split()
    for s in sources:
        if s not in ("observer", "finite_difference", "measured"):
            sys.exit(f"robustness_study: --sources: '{s}' is not observer, finite_difference or measured")
    if not (BIN / "quad_reference").exists():
        sys.exit(f"robustness_study: {BIN}/quad_reference missing: build first (deploy/setup.sh)")
    cases = [(s, n, t, w, seed, a.duration) for s in sources for n in numbers(a.noise, "noise")
             for t in numbers(a.tau, "tau") for w in numbers(a.wind, "wind")
             for seed in range(1, a.seeds + 1)]
    a.out.mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
        work = pathlib.Path(tmp)
        print(f"robustness study: {len(cases)} flights of {a.duration:g} s, errors from "
              f"t = {a.after:g} s, into {a.out}", flush=True)
        try:
            for i, row in enumerate(pool.map(lambda c: fly(c, work, a.after), cases), 1):
                rows.append(row)
                err = f"{row['rms_err_p_m']:.3g} m" if row["rms_err_p_m"] != "" else "-"
                print(f"[{i}/{len(cases)}] {row['source']:17} noise {row['noise_m']:g} m, tau_m "
                      f"{row['tau_m_s']:g} s, turbulence {row['turbulence_m_s']:g} m/s, seed "
                      f"{row['seed']}: "
                      f"{row['outcome']}, RMS |dp| {err}", flush=True)
        except (RuntimeError, subprocess.CalledProcessError) as e:
            print(f"robustness_study: {e}", file=sys.stderr)
            return 1
        with open(a.out / "robustness.csv", "w", newline="") as f:
            w = csv.DictWriter(f, FIELDS)
            w.writeheader()
            w.writerows(rows)
        (a.out / "robustness.md").write_text(markdown(rows))
        plot(rows, a.out / "robustness.png", work)
        print(f"robustness study: {a.out / 'robustness.csv'}, {a.out / 'robustness.md'}, "
              f"{a.out / 'robustness.png'}")
        if not a.no_delays:
            base = work / "delays.yaml"
            base.write_text(scenario(12, "observer", 0.001, 0.03, 0.0))
            rc = subprocess.run([str(HERE / "deploy/fault_sweep.py"), "--scenario", str(base),
                                 "--out", str(a.out / "delays"), "--losses", "",
                                 "--delays", "0 0.002 0.005 0.01 0.02 0.05"]).returncode
            if rc != 0:
                print(f"robustness_study: the delay sweep exited {rc}", file=sys.stderr)
                return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
