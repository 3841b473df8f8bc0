#!/usr/bin/env python3
"""The link figure of a run: from RUN_DIR/links.csv (the recorder's, links_csv.h), per link
class (topic -> reading process) the worst median latency over the vehicles and the samples
lost so far, against the time since the first report (wall clock); every change of the faults
in force (RUN_DIR/events.jsonl, topic "faults") a dashed line, labelled with the faults.

  link_figure.py RUN_DIR OUT_PNG

Exit 0 with the figure written, 2 when RUN_DIR has no links.csv (or it has no rows).
"""
import csv
import json
import pathlib
import subprocess
import sys
import tempfile


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    run, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    links = run / "links.csv"
    if not links.is_file():
        print(f"link_figure: {links}: no such file", file=sys.stderr)
        return 2
    # (class, report time) -> worst p50 [ms], lost summed over the vehicles.
    series = {}
    t0 = None
    with open(links, newline="") as f:
        for r in csv.DictReader(f):
            wall = int(r["wall_ns"])
            t0 = wall if t0 is None else min(t0, wall)
            key = f"{r['topic']} -> {r['reader']}"
            at = series.setdefault(key, {}).setdefault(wall, [0.0, 0])
            at[0] = max(at[0], float(r["latency_p50_us"]) / 1e3)
            at[1] += int(r["lost"])
    if not series:
        print(f"link_figure: {links}: no rows", file=sys.stderr)
        return 2
    faults = []
    events = run / "events.jsonl"
    if events.is_file():
        for line in events.read_text().splitlines():
            try:
                e = json.loads(line)
            except json.JSONDecodeError:
                continue
            if e.get("topic") == "faults":
                text = e["event"].split(": ", 1)[-1][:60].replace('"', "'")
                faults.append(((e["wall_ns"] - t0) * 1e-9, text))
    with tempfile.TemporaryDirectory() as tmp:
        plots_lat, plots_lost = [], []
        for i, (key, points) in enumerate(sorted(series.items())):
            dat = pathlib.Path(tmp) / f"link_{i}.dat"
            with open(dat, "w") as f:
                for wall in sorted(points):
                    p50, lost = points[wall]
                    f.write(f"{(wall - t0) * 1e-9} {max(p50, 1e-3)} {lost}\n")
            plots_lat.append(f"'{dat}' using 1:2 with lines title '{key}'")
            plots_lost.append(f"'{dat}' using 1:3 with lines title '{key}'")
        marks = [f"set arrow from {t},graph 0 to {t},graph 1 nohead dashtype 2 lc rgb 'red'"
                 for t, _ in faults]
        labels = [f"set label \"{text}\" at {t},graph 0.95 rotate by 90 right font ',7' tc rgb 'red'"
                  for t, text in faults]
        script = ["set terminal pngcairo noenhanced size 1000,700 font 'sans,9'",
                  f"set output '{out}'", "set multiplot layout 2,1", "set grid",
                  "set key outside right", *marks, *labels,
                  "set title 'median latency, worst vehicle (faults in force changed: dashed)'",
                  "set ylabel 'latency p50 [ms]'", "set logscale y",
                  "plot " + ", ".join(plots_lat), "unset logscale y",
                  "set title 'samples lost so far, all vehicles'", "set ylabel 'lost'",
                  "set xlabel 'time since the first link report [s, wall clock]'",
                  "plot " + ", ".join(plots_lost), "unset multiplot"]
        subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    print(f"link_figure: {out} ({len(series)} link classes, {len(faults)} fault change(s))")
    return 0


if __name__ == "__main__":
    sys.exit(main())
