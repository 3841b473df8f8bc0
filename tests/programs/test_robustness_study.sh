#!/usr/bin/env bash
# The robustness study (deploy/robustness_study.py) on a small grid, without its real-time
# delay sweep: the observer and the finite difference, 1 mm and 2 cm of position noise, the
# ideal actuator and 50 ms motors, still air: a CSV row per flight with its numbers, the
# figure written. The flights' results as the study finds them: at 1 mm both sources
# converge, the observer within 1 cm after 10 s; the observer converges at 2 cm too; 2 cm costs
# a source that still flies more than 1 mm does (the finite difference may diverge there: an
# outcome the study reports, with no error numbers). (The full grid and its delays: docs/math.md, "Robustness".)
set -euo pipefail
bin=$1 src=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/quad_robustness.XXXXXX")
trap 'rm -rf "$out"' EXIT
BUILD_DIR=$(cd "$bin/.." && pwd) "$src/deploy/robustness_study.py" --out "$out" --duration 14 \
  --sources "observer finite_difference" --noise "0.001 0.02" --tau "0 0.05" --wind 0 \
  --no-delays > "$out/study.log" 2>&1 ||
  { cat "$out/study.log" >&2; echo "FAIL: the study failed" >&2; exit 1; }
[ -s "$out/robustness.png" ] || { echo "FAIL: no figure" >&2; exit 1; }
python3 - "$out/robustness.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def fail(msg):
    sys.exit(f"FAIL: {msg}")
if len(rows) != 8:
    fail(f"{len(rows)} rows, expected 2 sources x 2 noise levels x 2 actuators = 8")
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
