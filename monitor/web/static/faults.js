// The faults panel: the faults in force (GET /api/faults, every second) and a form that sets or
// clears one (POST /api/faults, /api/faults/clear: the fields of `quadctl fault set`), through
// the run's launcher as quadctl's commands go. Writes carry the token the page got once in its
// address (#token=..., kept for this tab only, then taken out of the address bar).
'use strict';
const writeToken = (() => {
  const m = location.hash.match(/token=([0-9a-f]+)/);
  if (m) {
    sessionStorage.setItem('quad_token', m[1]);
    history.replaceState(null, '', location.pathname + location.search);
  }
  return sessionStorage.getItem('quad_token') || '';
})();

function faultStatus(text, bad) {
  const el = document.getElementById('fault_status');
  el.textContent = text;
  el.className = bad ? 'stale' : '';
  document.body.dataset.faultStatus = text;
}

function renderFaults(table) {
  document.body.dataset.faultVersion = table.version;
  document.body.dataset.faultRules = table.rules.length;
  const rows = table.rules.map((r) => `<li data-topic="${r.topic}" data-reader="${r.reader}">${r.text}</li>`);
  document.getElementById('faults_in_force').innerHTML =
    `<b>in force</b> (version ${table.version}): ` + (rows.length ? `<ul>${rows.join('')}</ul>` : 'none');
}

async function pollFaults() {
  try {
    const r = await fetch('/api/faults');
    if (r.ok) renderFaults(await r.json());
  } catch (e) {
    document.body.dataset.error = String(e);
  } finally {
    setTimeout(pollFaults, 1000);
  }
}

// The form's fields as the request's JSON; empty text fields left out (their defaults).
function faultRequest(clearing) {
  const f = document.getElementById('fault_form');
  const body = {};
  for (const name of clearing ? ['topic', 'reader', 'vehicle'] :
                   ['topic', 'reader', 'vehicle', 'delay', 'jitter', 'jitter_dist']) {
    const v = f.elements[name].value.trim();
    if (v !== '') body[name] = v;
  }
  if (!clearing)
    for (const name of ['loss', 'burst_enter', 'burst_exit', 'loss_good', 'loss_bad']) {
      const v = f.elements[name].value.trim();
      if (v !== '') body[name] = Number(v);
    }
  return body;
}

async function sendFault(path, body) {
  if (!writeToken) {
    faultStatus('read-only: open the address quad_launch printed (with #token=...) to change faults', true);
    return;
  }
  faultStatus('sending...', false);
  const r = await fetch(path, {
    method: 'POST',
    headers: { 'Authorization': 'Bearer ' + writeToken, 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
  });
  const j = await r.json().catch(() => ({ error: r.statusText }));
  if (!r.ok) {
    faultStatus(`refused (${r.status}): ${j.error}`, true);
    return;
  }
  renderFaults(j);
  faultStatus(`done: version ${j.version}`, false);
}

document.getElementById('fault_set').addEventListener('click', (e) => {
  e.preventDefault();
  sendFault('/api/faults', faultRequest(false));
});
document.getElementById('fault_clear').addEventListener('click', (e) => {
  e.preventDefault();
  sendFault('/api/faults/clear', faultRequest(true));
});
document.getElementById('fault_clear_all').addEventListener('click', (e) => {
  e.preventDefault();
  sendFault('/api/faults/clear', {});
});
if (!writeToken) faultStatus('read-only (no token in the address)', false);
pollFaults();
