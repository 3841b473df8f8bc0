#!/usr/bin/env bash
# The robustness study (deploy/robustness_study.py) on a small grid, without its real-time
# delay sweep: the observer and the finite difference, 1 mm and 2 cm of position noise, the
# ideal actuator and 50 ms motors, still air, two seeds: a CSV row per flight with its numbers,
# the seeds' draws different, the table's cells their mean and range, the figure written.
# The flights' results as the study finds them: at 1 mm both sources converge, the observer
# within 1 cm after 10 s; the observer converges at 2 cm too; 2 cm costs a source that still
# flies more than 1 mm does (the finite difference may diverge there: an outcome the study
# reports, with no error numbers). (The full grid and its delays: docs/math.md, "Robustness".)
set -euo pipefail
bin=$1 src=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/quad_robustness.XXXXXX")
trap 'rm -rf "$out"' EXIT
BUILD_DIR=$(cd "$bin/.." && pwd) "$src/deploy/robustness_study.py" --out "$out" --duration 14 \
  --sources "observer finite_difference" --noise "0.001 0.02" --tau "0 0.05" --wind 0 \
  --seeds 2 --no-delays > "$out/study.log" 2>&1 ||
  { cat "$out/study.log" >&2; echo "FAIL: the study failed" >&2; exit 1; }
[ -s "$out/robustness.png" ] || { echo "FAIL: no figure" >&2; exit 1; }
python3 - "$out/robustness.csv" "$out/robustness.md" <<'PY'
import csv, re, sys
all_rows = list(csv.DictReader(open(sys.argv[1])))
def fail(msg):
    sys.exit(f"FAIL: {msg}")
if len(all_rows) != 16:
    fail(f"{len(all_rows)} rows, expected 2 sources x 2 noise levels x 2 actuators x 2 seeds = 16")
if sorted({r["seed"] for r in all_rows}) != ["1", "2"]:
    fail(f"seeds {sorted({r['seed'] for r in all_rows})}, expected 1 and 2")
# Another seed draws other noise: the same cell's two flights differ.
for r in all_rows:
    if r["seed"] == "1" and r["outcome"] == "converged":
        (twin,) = [t for t in all_rows if t["seed"] == "2" and
                   (t["source"], t["noise_m"], t["tau_m_s"]) == (r["source"], r["noise_m"], r["tau_m_s"])]
        if twin["outcome"] == "converged" and twin["rms_err_p_m"] == r["rms_err_p_m"]:
            fail(f"{r['source']} noise {r['noise_m']} tau {r['tau_m_s']}: seeds 1 and 2 gave the same flight")
# The table: the observer at 1 mm with the ideal actuator is the mean of its two seeds, with
# their range in brackets.
obs = sorted(float(r["rms_err_p_m"]) for r in all_rows
             if (r["source"], float(r["noise_m"]), float(r["tau_m_s"])) == ("observer", 0.001, 0.0))
line = [l for l in open(sys.argv[2]) if l.startswith("| 1 mm | ideal |")]
if len(line) != 1 or not re.search(r"\[[0-9.]+ mm–[0-9.]+ mm\]", line[0]):
    fail(f"the table's row for 1 mm, ideal actuator has no range of the seeds: {line}")
mean_mm = f"{1e3 * sum(obs) / 2:.2g} mm"
if mean_mm not in line[0].split("|")[3]:
    fail(f"the observer's cell {line[0].split('|')[3].strip()!r} is not the seeds' mean {mean_mm}")
rows = [r for r in all_rows if r["seed"] == "1"]
def row(source, noise, tau):
    (r,) = [r for r in rows if (r["source"], float(r["noise_m"]), float(r["tau_m_s"])) == (source, noise, tau)]
    return r
def rms(source, noise, tau):
    return float(row(source, noise, tau)["rms_err_p_m"])
for r in rows:
    if r["outcome"] not in ("converged", "not converged", "diverged"):
        fail(f"{r['source']} noise {r['noise_m']} tau {r['tau_m_s']}: outcome '{r['outcome']}'")
    if r["outcome"] == "diverged" and r["rms_err_p_m"] != "":
        fail("a diverged flight with an error")
for s in ("observer", "finite_difference"):
    for tau in (0.0, 0.05):
        if row(s, 0.001, tau)["outcome"] != "converged":
            fail(f"{s} at 1 mm, tau {tau}: {row(s, 0.001, tau)['outcome']}")
        big = row(s, 0.02, tau)
        if big["outcome"] != "diverged" and not rms(s, 0.02, tau) > rms(s, 0.001, tau):
            fail(f"{s}, tau {tau}: 2 cm of noise ({rms(s, 0.02, tau)} m) not worse than 1 mm ({rms(s, 0.001, tau)} m)")
for tau in (0.0, 0.05):
    if row("observer", 0.02, tau)["outcome"] != "converged":
        fail(f"the observer at 2 cm, tau {tau}: {row('observer', 0.02, tau)['outcome']}")
if not rms("observer", 0.001, 0.0) < 0.01:
    fail(f"the observer at 1 mm: RMS |dp| {rms('observer', 0.001, 0.0)} m, expected < 0.01")
print("ok: " + ", ".join(f"{r['source']}/{r['noise_m']}/{r['tau_m_s']}: {r['outcome']} {r['rms_err_p_m']}" for r in rows))
PY
echo "ok: robustness study on a small grid"
