#!/usr/bin/env python3
"""Check for tests/programs/test_fault_sweep.sh: the small fault sweep's table (SWEEP CSV): its
three flights (no fault, 30 % independent and bursty loss) converged, none diverged or went into
the failsafe."""
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [(r["kind"], r["loss"]) for r in rows] == [("delay", "0"), ("independent", "0.3"), ("bursty", "0.3")], rows
# The paper flight settles to 5 cm at ~4.8 s: over 5-8 s its RMS error is ~2 cm.
for r in rows:
    assert float(r["rms_err_p_after_5s_m"]) < 0.05 and r["diverged"] == "0" and r["failsafe_entries"] == "0", r
print("ok: %s" % [(r["kind"], r["loss"], r["rms_err_p_after_5s_m"], r["failsafe_entries"]) for r in rows])
