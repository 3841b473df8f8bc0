// One vehicle in focus: the paper's Figs. 2-6 for it, live (trajectory against the reference
// from above and from the side, position and observer errors, attitude error, theta_hat,
// thrust and torque), from /api/vehicles/<id>/series (only what is new each second). Its links
// are in the link charts and the links table (app.js).
'use strict';
const focusCharts = {
  top: planeChart('focus_top', 'Fig. 2 from above: flown (solid), reference (dashed)', 'x [m]', 'y [m]'),
  side: planeChart('focus_side', 'Fig. 2 from the side: flown (solid), reference (dashed)', 'x [m]', 'z [m]'),
  errors: timeChart('focus_errors', 'Fig. 3: ‖Δp‖, ‖p̃‖ [m], ‖ṽ‖ [m/s]', 'log'),
  attitude: timeChart('focus_attitude', 'Fig. 4: attitude error ‖Δε‖ (left), Δη (right)', 'log', '', 'Δη'),
  theta: timeChart('focus_theta', 'Fig. 5: θ̂ [kg m²]', 'linear'),
  inputs: timeChart('focus_inputs', 'Fig. 6: thrust T [N] (left), ‖τ‖ [N m] (right)', 'linear', 'T [N]', '‖τ‖'),
};
window.quad.focusCharts = focusCharts;
const focusState = { id: null, since: -1, points: 0, gen: 0 };  // gen: counts the resets

function focusDatasets() {
  const f = focusCharts;
  const d = (chart, label, c, extra) => dataset(chart, label, c, extra);
  return {
    top: d(f.top, 'flown', '#1f77b4'), top_d: d(f.top, 'reference', '#d62728', { borderDash: [4, 3] }),
    side: d(f.side, 'flown', '#1f77b4'), side_d: d(f.side, 'reference', '#d62728', { borderDash: [4, 3] }),
    err_p: d(f.errors, '‖Δp‖', '#1f77b4'), err_p_obs: d(f.errors, '‖p̃‖', '#d62728'),
    err_v_obs: d(f.errors, '‖ṽ‖', '#2ca02c'),
    dq_eps: d(f.attitude, '‖Δε‖', '#1f77b4'), dq_eta: d(f.attitude, 'Δη', '#ff7f0e', { yAxisID: 'y2' }),
    theta_1: d(f.theta, 'θ̂₁', '#1f77b4'), theta_2: d(f.theta, 'θ̂₂', '#ff7f0e'), theta_3: d(f.theta, 'θ̂₃', '#2ca02c'),
    thrust: d(f.inputs, 'T', '#1f77b4'), tau_norm: d(f.inputs, '‖τ‖', '#d62728', { yAxisID: 'y2' }),
  };
}

// A new vehicle in focus (or none): empty charts, the panel shown or hidden.
function resetFocus(id) {
  focusState.id = id;
  focusState.gen += 1;
  focusState.since = -1;
  focusState.points = 0;
  for (const c of Object.values(focusCharts)) {
    c.data.datasets = [];
    c.update('none');
  }
  document.getElementById('focus_panel').hidden = id === null;
  document.getElementById('focus_title').textContent = id === null ? '' : `Vehicle ${id} in focus`;
}

async function fetchFocus(n) {
  const id = focusState.id;
  if (id === null) return;
  const since = focusState.since, gen = focusState.gen;
  const r = await fetch(`/api/vehicles/${id}/series?since=${since}&points=${n}`);
  if (!r.ok) return;
  const j = await r.json();
  if (focusState.gen !== gen || focusState.since !== since) return;  // refocused meanwhile
  const d = focusDatasets();
  for (let i = 0; i < j.t.length; ++i) {
    const t = j.t[i];
    d.top.data.push({ x: j.x[i], y: j.y[i] });
    d.top_d.data.push({ x: j.x_d[i], y: j.y_d[i] });
    d.side.data.push({ x: j.x[i], y: j.z[i] });
    d.side_d.data.push({ x: j.x_d[i], y: j.z_d[i] });
    for (const k of ['err_p', 'err_p_obs', 'err_v_obs', 'dq_eps'])
      if (j[k][i] > 0) d[k].data.push({ x: t, y: j[k][i] });
    for (const k of ['dq_eta', 'theta_1', 'theta_2', 'theta_3', 'thrust', 'tau_norm'])
      if (j[k][i] !== null) d[k].data.push({ x: t, y: j[k][i] });
    focusState.since = t;
    focusState.points += 1;
  }
  document.body.dataset.focusPoints = focusState.points;
  focusCharts.top.update('none');
  focusCharts.side.update('none');
}
