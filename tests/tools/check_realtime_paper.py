#!/usr/bin/env python3
"""Check for tests/integration/test_realtime_paper.sh: the real-time paper run (SUMMARY) recorded
its steps and converged as the reference does at 500 Hz."""
import json, sys
s = json.load(open(sys.argv[1]))
v = s["vehicles"][0]
assert s["mode"] == "realtime" and s["steps"] == 20000, s
assert v["samples"] >= 0.99 * 20001, v["samples"]
# At 500 Hz the sampled loop's residual is about 2e-4 m (the reference at dt = 2 ms: 1.7e-4).
assert v["err_p"]["final"] < 1e-3 and v["err_p_obs"]["final"] < 1e-4 and v["dq_eps"]["final"] < 1e-3, v
assert v["err_p"]["settling_time"] is not None and v["err_p"]["settling_time"] < 10, v
print("ok: %d samples, final |dp| %.2e m, settled at %.2f s" % (v["samples"], v["err_p"]["final"], v["err_p"]["settling_time"]))
