#!/usr/bin/env bash
# The reference runner records the paper scenario (CSV per vehicle + summary.json) and the
# figures command renders Figs. 2-6 from it.
bin=$1 src=$2
source "$(dirname "$0")/../lib.sh"

"$bin/quad_reference" --scenario "$src/deploy/scenarios/paper.yaml" --out "$work/run" \
  --decimate 10 --log-level warn || fail "quad_reference exited $?"
csv=$work/run/vehicle_0.csv
[ -f "$csv" ] || fail "no $csv"
rows=$(($(wc -l < "$csv") - 1))
# 40 s at 1 kHz: steps 0..40000, every 10th kept -> 4001 rows.
[ "$rows" -eq 4001 ] || fail "expected 4001 rows, got $rows"
header=$(head -n 1 "$csv")
for c in t p_x p_y p_z pd_x pd_y pd_z err_p err_p_obs err_v_obs dq_eta dq_eps \
         theta_hat_1 theta_hat_2 theta_hat_3 thrust tau_norm; do
  echo ",$header," | grep -q ",$c," || fail "column $c missing"
done
pass "CSV has $rows rows and the required columns"

python3 - "$work/run/summary.json" <<'PY' || fail "summary.json check"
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
PY

"$bin/quad_figures" "$work/run" --out "$work/fig" || fail "quad_figures exited $?"
for f in fig2_trajectory fig3_errors fig4_attitude fig5_theta fig6_inputs; do
  png=$work/fig/vehicle_0_$f.png
  [ -s "$png" ] || fail "no $png"
  head -c 8 "$png" | od -An -tx1 | grep -q "89 50 4e 47" || fail "$png is not a PNG"
done
pass "5 figures rendered"
