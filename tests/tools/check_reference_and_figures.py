#!/usr/bin/env python3
"""Check for tests/programs/test_reference_and_figures.sh: the paper scenario's reference run
(SUMMARY): 40 000 steps, converged (final |dp| < 1 cm, |p~| < 1 mm, settled before 20 s), a
transient with large inputs."""
import json, sys
s = json.load(open(sys.argv[1]))
assert s["mode"] == "reference" and s["steps"] == 40000, s
v = s["vehicles"][0]
assert v["id"] == 0
assert v["err_p"]["final"] < 0.01, v["err_p"]
assert v["err_p_obs"]["final"] < 1e-3, v["err_p_obs"]
assert v["err_p"]["settling_time"] is not None and v["err_p"]["settling_time"] < 20, v["err_p"]
assert v["thrust_peak"] > 20 and v["tau_norm_peak"] > 0
assert s["wall_time_s"] > 0
print("ok: summary.json: final |dp| %.2e m, settled at %.2f s" % (v["err_p"]["final"], v["err_p"]["settling_time"]))
