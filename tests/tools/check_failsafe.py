#!/usr/bin/env python3
"""Check for tests/integration/test_failsafe.sh: the dashboard JSON taken while the attitude
controller was frozen (DURING) shows every vehicle in the failsafe, and the run converged
(SUMMARY)."""
import json, sys
during = json.load(open(sys.argv[1]))
assert during["fleet"]["failsafe"] == 4, during["fleet"]
assert all(v["failsafe"] in ("level", "descend") for v in during["vehicles"]), [v["failsafe"] for v in during["vehicles"]]
s = json.load(open(sys.argv[2]))
finals = [v["err_p"]["final"] for v in s["vehicles"]]
assert all(f < 0.05 for f in finals), finals
print("ok: 4 vehicles in failsafe (%s) while frozen; final |dp| %s m"
      % ([v["failsafe"] for v in during["vehicles"]], ["%.1e" % f for f in finals]))
