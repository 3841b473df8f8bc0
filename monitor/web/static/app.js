// The fleet monitor page: the fleet summary and tables from server-sent events (/events,
// 10 Hz, drawn at most twice a second), the errors and the link health against the run's time
// (charts.js) from the series endpoints every second, downsampled by the server to the charts'
// width. Up to kLinesPerVehicle vehicles the error charts have a line per vehicle; a larger
// fleet is drawn as its highest and median error (and the vehicle in focus), so 64 vehicles
// cost the browser what 8 do. Clicking a vehicle (table, overview bar) focuses it (focus.js).
'use strict';
const kLinesPerVehicle = 8;
const colours = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
                 '#7f7f7f', '#bcbd22', '#17becf'];
const colour = (id) => colours[id % colours.length];
const fmt = (v) => (v === null || v === undefined) ? '-' : Number(v).toExponential(1);
const state = (v) => v.diverged ? 'diverged' : (v.failsafe && v.failsafe !== 'off' ? 'failsafe ' + v.failsafe :
  (v.settled ? 'settled' : (v.step < 0 ? 'waiting' : 'moving')));
// The widest a series needs to be: one point per pixel of the widest chart.
const chartPoints = () => Math.max(200, Math.min(2000, Math.round(window.innerWidth)));

const charts = {
  err_p: timeChart('chart_err_p', '‖Δp‖ position error [m]', 'log'),
  err_p_obs: timeChart('chart_err_p_obs', '‖p̃‖ observer error [m]', 'log'),
  latency: timeChart('chart_latency', 'link latency p99 (solid), p50 (dashed) [µs]', 'log', '', null, ' p99'),
  loss: timeChart('chart_loss', 'link loss [%] (lines), deadline misses (points)', 'percent', 'lost [%]', 'misses', ' lost'),
  overview: new Chart(document.getElementById('chart_overview'), {
    type: 'bar', data: { labels: [], datasets: [{ label: '‖Δp‖ now [m]', data: [], backgroundColor: [] }] },
    options: { animation: false, plugins: { title: { display: true, text: 'fleet: ‖Δp‖ now by vehicle [m] (click to focus)' },
                                          legend: { display: false } },
               scales: { y: { type: 'logarithmic', ticks: { callback: decade } } },
               onClick: (e, items) => { if (items.length) setFocus(Number(charts.overview.data.labels[items[0].index])); } },
  }),
};
window.quad = { charts: charts, timeAxis: timeAxis };  // for the browser tests and the console

let focus = null;  // the vehicle in focus, or null
const perVehicle = {};  // id -> {since, err_p, err_p_obs}: the per-vehicle lines
let lastFleet = null, updates = 0, renders = 0;
const renderMs = [];

function median(a) {
  const s = [...a].sort((x, y) => x - y);
  return s.length ? s[Math.floor(s.length / 2)] : 0;
}

function fleetLine(j) {
  const f = j.fleet;
  return `<b>${f.settled}/${f.vehicles}</b> settled, <span class="${f.diverged ? 'diverged' : ''}">${f.diverged} diverged</span>` +
    (f.failsafe ? `, <span class="failsafe">${f.failsafe} in failsafe</span>` : '') +
    ` | worst ‖Δp‖ ${fmt(f.err_p.current)} m, RMS ${fmt(f.err_p.rms)} m | worst ‖p̃‖ ${fmt(f.err_p_obs.current)} m` +
    ` | links ${j.links.length}, <span class="${f.stale_links ? 'stale' : ''}">${f.stale_links} stale</span>, lost ${f.lost},` +
    ` deadline misses ${f.deadline_missed}` + (j.finished ? ' | <b>run finished</b>' : '');
}

function vehicleRows(j) {
  let rows = '<tr><th>veh</th><th>t [s]</th><th>‖Δp‖</th><th>RMS</th><th>‖p̃‖</th><th>‖ṽ‖</th><th>‖Δε‖</th><th>T [N]</th><th>‖τ‖</th><th>state</th></tr>';
  for (const v of j.vehicles) {
    const s = state(v);
    rows += `<tr class="vehicle${v.id === focus ? ' focus' : ''}" data-id="${v.id}"><td style="color:${colour(v.id)}">${v.id}</td><td>${Number(v.t).toFixed(2)}</td>` +
      `<td>${fmt(v.err_p.current)}</td><td>${fmt(v.err_p.rms)}</td><td>${fmt(v.err_p_obs.current)}</td>` +
      `<td>${fmt(v.err_v_obs.current)}</td><td>${fmt(v.dq_eps.current)}</td><td>${Number(v.thrust.current).toFixed(2)}</td>` +
      `<td>${fmt(v.tau_norm.current)}</td><td class="${s.split(' ')[0]}">${s}</td></tr>`;
  }
  return rows;
}

// The links table: the focused vehicle's links, else every link.
function linkRows(j) {
  let rows = '<tr><th>topic</th><th>read by</th><th>veh</th><th>rate [Hz]</th><th>age [s]</th><th>latency p50 / p99 [µs]</th><th>lost</th><th>deadline</th><th>liveliness</th></tr>';
  for (const l of j.links) {
    if (focus !== null && l.vehicle !== focus) continue;
    rows += `<tr class="${l.stale ? 'stale' : ''}"><td>${l.topic}</td><td>${l.reader}</td><td>${l.vehicle}</td><td>${Number(l.rate_hz).toFixed(0)}</td>` +
      `<td>${Number(l.age_s).toFixed(2)}</td><td>${Number(l.latency_p50_us).toFixed(0)} / ${Number(l.latency_p99_us).toFixed(0)}</td>` +
      `<td>${l.lost}</td><td>${l.deadline_missed}</td><td>${l.liveliness_lost}</td></tr>`;
  }
  return rows;
}

function renderOverview(j) {
  const o = charts.overview;
  o.data.labels = j.vehicles.map((v) => String(v.id));
  o.data.datasets[0].data = j.vehicles.map((v) => Math.max(v.err_p.current || 0, 1e-9));
  o.data.datasets[0].backgroundColor = j.vehicles.map((v) => v.id === focus ? '#d62728' :
    (v.diverged ? '#000' : (v.settled ? '#2ca02c' : '#1f77b4')));
  o.update('none');
}

// Draws the latest summary; called at most every 500 ms (the events come at 10 Hz).
function render() {
  const j = lastFleet;
  if (!j) return;
  const t0 = performance.now();
  document.getElementById('fleet').innerHTML = fleetLine(j);
  document.getElementById('vehicles').innerHTML = vehicleRows(j);
  document.getElementById('links').innerHTML = linkRows(j);
  renderOverview(j);
  updateFocusChoices(j);
  renders += 1;
  renderMs.push(performance.now() - t0);
  if (renderMs.length > 200) renderMs.shift();
  document.body.dataset.renders = renders;
  document.body.dataset.renderMsMedian = median(renderMs).toFixed(2);
}

function onFleet(j) {
  lastFleet = j;
  updates += 1;
  document.body.dataset.updates = updates;
  document.body.dataset.vehicles = j.vehicles.length;
}

// Per-vehicle lines (small fleets): only what is new since the last fetch.
let seriesGen = 0;  // counts resetSeries(): a fetch from before one is dropped
async function fetchPerVehicle(n) {
  const gen = seriesGen;
  for (const v of lastFleet.vehicles) {
    let s = perVehicle[v.id];
    if (!s) {
      const c = colour(v.id);
      s = perVehicle[v.id] = { since: -1, err_p: dataset(charts.err_p, 'vehicle ' + v.id, c),
                               err_p_obs: dataset(charts.err_p_obs, 'vehicle ' + v.id, c) };
    }
    const r = await fetch(`/api/vehicles/${v.id}/series?since=${s.since}&points=${n}`);
    if (!r.ok) continue;
    const j = await r.json();
    if (gen !== seriesGen) return;
    for (let i = 0; i < j.t.length; ++i) {
      if (j.err_p[i] > 0) s.err_p.data.push({ x: j.t[i], y: j.err_p[i] });
      if (j.err_p_obs[i] > 0) s.err_p_obs.data.push({ x: j.t[i], y: j.err_p_obs[i] });
      s.since = j.t[i];
    }
  }
}

// The fleet as its highest and median error (large fleets): the whole run, every second.
async function fetchEnvelope(n) {
  const r = await fetch(`/api/fleet/series?points=${n}`);
  if (!r.ok) return;
  const j = await r.json();
  const line = (key) => j.t.map((t, i) => ({ x: t, y: j[key][i] })).filter((p) => p.y > 0);
  dataset(charts.err_p, 'fleet highest', '#d62728').data = line('err_p_max');
  dataset(charts.err_p, 'fleet median', '#1f77b4').data = line('err_p_median');
  dataset(charts.err_p_obs, 'fleet highest', '#d62728').data = line('err_p_obs_max');
  dataset(charts.err_p_obs, 'fleet median', '#1f77b4').data = line('err_p_obs_median');
}

const linkColours = {};
function linkColour(key) {
  if (!(key in linkColours)) linkColours[key] = colours[Object.keys(linkColours).length % colours.length];
  return linkColours[key];
}

// Link health: the focused vehicle's links, else the fleet's worst per (topic, role).
async function fetchLinks(n) {
  const q = focus === null ? '' : `vehicle=${focus}&`;
  const r = await fetch(`/api/links/series?${q}points=${n}`);
  if (!r.ok) return;
  const j = await r.json();
  for (const c of [charts.latency, charts.loss]) c.data.datasets = [];
  for (const l of j.links) {
    const name = `${l.topic} → ${l.reader}`;
    const c = linkColour(`${l.topic}|${l.reader.replace(/-\d+$/, '')}`);
    const pts = (key, scale) => l.t.map((t, i) => ({ x: t, y: l[key][i] * scale }));
    dataset(charts.latency, name + ' p99', c).data = pts('p99_us', 1).filter((p) => p.y > 0);
    dataset(charts.latency, name + ' p50', c, { borderDash: [4, 3] }).data = pts('p50_us', 1).filter((p) => p.y > 0);
    dataset(charts.loss, name + ' lost', c).data = pts('loss', 100);
    const misses = pts('deadline_missed', 1).filter((p) => p.y > 0);
    if (misses.length)
      dataset(charts.loss, name + ' misses', c, { type: 'scatter', yAxisID: 'y2', pointRadius: 3, showLine: false }).data = misses;
  }
}

async function fetchMarks() {
  const r = await fetch('/api/marks');
  if (r.ok) setMarks((await r.json()).marks);
  const list = timeAxis.marks.filter((m) => m.kind !== 'process').slice(-40).reverse();
  document.getElementById('marks').innerHTML = list.map((m) =>
    `<li><span class="mark" style="background:${markColours[m.kind] || markColours.other}"></span>` +
    `t=${m.t.toFixed(2)} s <b>${m.kind}</b> ${m.topic}: ${m.text}</li>`).join('');
}

const fetchMs = [];
// One round at a time: a round asked for while one runs (a new focus, a replay's seek) runs
// right after it, so two rounds never add the same points twice.
let fetching = false, fetchAgain = false;
async function fetchSeries() {
  if (fetching) { fetchAgain = true; return; }
  fetching = true;
  try {
    await fetchRound();
  } finally {
    fetching = false;
    if (fetchAgain) { fetchAgain = false; fetchSeries(); }
  }
}

async function fetchRound() {
  if (!lastFleet) return;
  const t0 = performance.now();
  const n = chartPoints();
  const large = lastFleet.vehicles.length > kLinesPerVehicle;
  document.body.dataset.errorLines = large ? 'fleet' : 'vehicles';
  if (large) await fetchEnvelope(n); else await fetchPerVehicle(n);
  await fetchLinks(n);
  await fetchMarks();
  await fetchFocus(n);
  document.body.dataset.fetched = Number(document.body.dataset.fetched || 0) + 1;
  let points = 0;
  for (const c of [charts.err_p, charts.err_p_obs]) for (const d of c.data.datasets) points += d.data.length;
  document.body.dataset.points = points;
  redrawTimeCharts();
  fetchMs.push(performance.now() - t0);
  if (fetchMs.length > 100) fetchMs.shift();
  document.body.dataset.seriesMsMedian = median(fetchMs).toFixed(1);
}

// The charts emptied, to be fetched whole again (a replay's cursor moved).
function resetSeries() {
  seriesGen += 1;
  for (const s of Object.values(perVehicle)) {
    s.since = -1;
    s.err_p.data = [];
    s.err_p_obs.data = [];
  }
  resetFocus(focus);
}

function setFocus(id) {
  focus = (id === null || Number.isNaN(id) || id === focus) ? null : id;
  document.getElementById('focus').value = focus === null ? '' : String(focus);
  document.body.dataset.focus = focus === null ? '' : String(focus);
  resetFocus(focus);
  render();
  fetchSeries();
}

function updateFocusChoices(j) {
  const sel = document.getElementById('focus');
  if (sel.options.length === j.vehicles.length + 1) return;
  sel.innerHTML = '<option value="">none (the fleet)</option>' +
    j.vehicles.map((v) => `<option value="${v.id}">vehicle ${v.id}</option>`).join('');
  sel.value = focus === null ? '' : String(focus);
}

document.getElementById('focus').addEventListener('change', (e) =>
  setFocus(e.target.value === '' ? null : Number(e.target.value)));
document.getElementById('vehicles').addEventListener('click', (e) => {
  const tr = e.target.closest('tr.vehicle');
  if (tr) setFocus(Number(tr.dataset.id));
});

window.addEventListener('error', (e) => { document.body.dataset.error = String(e.message); });
async function poll() {
  try {
    await fetchSeries();
  } catch (e) {
    document.body.dataset.error = String(e);
  } finally {
    setTimeout(poll, 1000);
  }
}

const events = new EventSource('/events');
events.onmessage = (e) => onFleet(JSON.parse(e.data));
events.onerror = () => { document.getElementById('fleet').textContent = 'disconnected (retrying)'; };
setInterval(render, 500);
poll();
