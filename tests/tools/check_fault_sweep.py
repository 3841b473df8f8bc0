#!/usr/bin/env python3
"""Check for tests/programs/test_fault_sweep.sh: the small fault sweep's table (SWEEP CSV): its
three flights (no fault, 30 % independent and bursty loss) converged, none diverged or went into
the failsafe. Exit 0: all did; 1: a flight failed on a machine that did not stall (a real
fault); 3: every failed flight saw the machine stall (its processes' stall watch: a real-time
loop that loses the CPU for longer than its deadline does go into the failsafe), so the test
flies the sweep once more."""
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [(r["kind"], r["loss"]) for r in rows] == [("delay", "0"), ("independent", "0.3"), ("bursty", "0.3")], rows
# The paper flight settles to 5 cm at ~4.8 s: over 5-8 s its RMS error is ~2 cm.
failed = [r for r in rows
          if not (float(r["rms_err_p_after_5s_m"]) < 0.05 and r["diverged"] == "0" and r["failsafe_entries"] == "0")]
for r in failed:
    print(f"failed: {r}", file=sys.stderr)
if failed and all(int(r["machine_stalls"]) > 0 for r in failed):
    print("every failed flight saw the machine stall", file=sys.stderr)
    sys.exit(3)
if failed:
    sys.exit(1)
print("ok: %s" % [(r["kind"], r["loss"], r["rms_err_p_after_5s_m"], r["failsafe_entries"]) for r in rows])
