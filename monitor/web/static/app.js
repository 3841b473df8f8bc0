// The fleet monitor page: the fleet summary and tables from server-sent events (/events,
// 10 Hz), chart points from /api/vehicles/<id>/series (1 Hz, only what is new).
'use strict';
const colours = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
                 '#7f7f7f', '#bcbd22', '#17becf'];
const colour = (id) => colours[id % colours.length];
const fmt = (v) => (v === null || v === undefined) ? '-' : Number(v).toExponential(1);
const state = (v) => v.diverged ? 'diverged' : (v.failsafe && v.failsafe !== 'off' ? 'failsafe ' + v.failsafe :
  (v.settled ? 'settled' : (v.step < 0 ? 'waiting' : 'moving')));

// Log-axis labels at the powers of ten only ("1e-4"), none between.
function decade(v) {
  const l = Math.log10(v);
  return Math.abs(l - Math.round(l)) < 1e-9 ? '1e' + Math.round(l) : '';
}

function lineChart(id, title, logY) {
  return new Chart(document.getElementById(id), {
    type: 'line',
    data: { datasets: [] },
    options: {
      animation: false, parsing: false, normalized: true,
      plugins: { title: { display: true, text: title }, legend: { position: 'bottom' } },
      elements: { point: { radius: 0 }, line: { borderWidth: 1.5 } },
      scales: { x: { type: 'linear', title: { display: true, text: 't [s]' } },
                y: { type: logY ? 'logarithmic' : 'linear',
                     ticks: { callback: decade } } },
    },
  });
}
const charts = {
  err_p: lineChart('chart_err_p', '‖Δp‖ [m] per vehicle', true),
  err_p_obs: lineChart('chart_err_p_obs', '‖p̃‖ observer error [m] per vehicle', true),
  xy: new Chart(document.getElementById('chart_xy'), {
    type: 'scatter', data: { datasets: [] },
    options: { animation: false, parsing: false, showLine: true,
               plugins: { title: { display: true, text: 'top-down: flown (solid) and reference (dashed) [m]' },
                          legend: { display: false } },
               elements: { point: { radius: 0 }, line: { borderWidth: 1.2 } },
               scales: { x: { type: 'linear' }, y: { type: 'linear' } } },
  }),
};
const series = {};  // id -> {since, datasets}
function datasetsFor(id) {
  if (series[id]) return series[id];
  const c = colour(id);
  const mk = (chart, label, dash) => {
    const d = { label: label, data: [], borderColor: c, backgroundColor: c, borderDash: dash || [] };
    chart.data.datasets.push(d);
    return d;
  };
  series[id] = { since: -1, err_p: mk(charts.err_p, 'vehicle ' + id), err_p_obs: mk(charts.err_p_obs, 'vehicle ' + id),
                 xy: mk(charts.xy, 'vehicle ' + id), xy_d: mk(charts.xy, 'reference ' + id, [4, 3]) };
  return series[id];
}

let updates = 0;
let lastFleet = null;
function renderFleet(j) {
  lastFleet = j;
  updates += 1;
  document.body.dataset.updates = updates;
  document.body.dataset.vehicles = j.vehicles.length;
  const f = j.fleet;
  document.getElementById('fleet').innerHTML =
    `<b>${f.settled}/${f.vehicles}</b> settled, <span class="${f.diverged ? 'diverged' : ''}">${f.diverged} diverged</span>` +
    (f.failsafe ? `, <span class="failsafe">${f.failsafe} in failsafe</span>` : '') +
    ` | worst ‖Δp‖ ${fmt(f.err_p.current)} m, RMS ${fmt(f.err_p.rms)} m | worst ‖p̃‖ ${fmt(f.err_p_obs.current)} m` +
    ` | links ${j.links.length}, <span class="${f.stale_links ? 'stale' : ''}">${f.stale_links} stale</span>, lost ${f.lost},` +
    ` deadline misses ${f.deadline_missed}` + (j.finished ? ' | <b>run finished</b>' : '');
  let rows = '<tr><th>veh</th><th>t [s]</th><th>‖Δp‖</th><th>RMS</th><th>‖p̃‖</th><th>‖ṽ‖</th><th>‖Δε‖</th><th>T [N]</th><th>‖τ‖</th><th>state</th></tr>';
  for (const v of j.vehicles) {
    const s = state(v);
    rows += `<tr class="vehicle" data-id="${v.id}"><td style="color:${colour(v.id)}">${v.id}</td><td>${Number(v.t).toFixed(2)}</td>` +
      `<td>${fmt(v.err_p.current)}</td><td>${fmt(v.err_p.rms)}</td><td>${fmt(v.err_p_obs.current)}</td>` +
      `<td>${fmt(v.err_v_obs.current)}</td><td>${fmt(v.dq_eps.current)}</td><td>${Number(v.thrust.current).toFixed(2)}</td>` +
      `<td>${fmt(v.tau_norm.current)}</td><td class="${s.split(' ')[0]}">${s}</td></tr>`;
  }
  document.getElementById('vehicles').innerHTML = rows;
  let links = '<tr><th>topic</th><th>read by</th><th>veh</th><th>rate [Hz]</th><th>age [s]</th><th>latency p50 / p99 [µs]</th><th>lost</th><th>deadline</th><th>liveliness</th></tr>';
  for (const l of j.links) {
    links += `<tr class="${l.stale ? 'stale' : ''}"><td>${l.topic}</td><td>${l.reader}</td><td>${l.vehicle}</td><td>${Number(l.rate_hz).toFixed(0)}</td>` +
      `<td>${Number(l.age_s).toFixed(2)}</td><td>${Number(l.latency_p50_us).toFixed(0)} / ${Number(l.latency_p99_us).toFixed(0)}</td>` +
      `<td>${l.lost}</td><td>${l.deadline_missed}</td><td>${l.liveliness_lost}</td></tr>`;
  }
  document.getElementById('links').innerHTML = links;
}

let points = 0;
window.addEventListener('error', (e) => { document.body.dataset.error = String(e.message); });
async function pollSeries() {
  try {
    await fetchSeries();
  } catch (e) {
    document.body.dataset.error = String(e);
  } finally {
    setTimeout(pollSeries, 1000);
  }
}
async function fetchSeries() {
  if (lastFleet) {
    for (const v of lastFleet.vehicles) {
      const s = datasetsFor(v.id);
      document.body.dataset.fetches = Number(document.body.dataset.fetches || 0) + 1;
      const r = await fetch(`/api/vehicles/${v.id}/series?since=${s.since}`);
      if (!r.ok) continue;
      const j = await r.json();
      document.body.dataset.fetched = Number(document.body.dataset.fetched || 0) + 1;
      for (let i = 0; i < j.t.length; ++i) {
        const t = j.t[i];
        if (j.err_p[i] > 0) s.err_p.data.push({ x: t, y: j.err_p[i] });
        if (j.err_p_obs[i] > 0) s.err_p_obs.data.push({ x: t, y: j.err_p_obs[i] });
        s.xy.data.push({ x: j.x[i], y: j.y[i] });
        s.xy_d.data.push({ x: j.x_d[i], y: j.y_d[i] });
        s.since = t;
        points += 1;
      }
    }
    document.body.dataset.points = points;
    for (const c of Object.values(charts)) c.update('none');
  }
}

const events = new EventSource('/events');
events.onmessage = (e) => renderFleet(JSON.parse(e.data));
events.onerror = () => { document.getElementById('fleet').textContent = 'disconnected (retrying)'; };
pollSeries();
