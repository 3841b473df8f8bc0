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

python3 "$src/tests/tools/check_reference_and_figures.py" "$work/run/summary.json" || fail "summary.json check"

"$bin/quad_figures" "$work/run" --out "$work/fig" || fail "quad_figures exited $?"
for f in fig2_trajectory fig3_errors fig4_attitude fig5_theta fig6_inputs; do
  png=$work/fig/vehicle_0_$f.png
  [ -s "$png" ] || fail "no $png"
  head -c 8 "$png" | od -An -tx1 | grep -q "89 50 4e 47" || fail "$png is not a PNG"
done
pass "5 figures rendered"
