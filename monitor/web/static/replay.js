// A replay (quad_replay): a time slider over the finished run. Moving it moves the server's
// cursor (GET /api/replay?at=T): the summary, tables and series are then the run up to T, and
// the charts are drawn again from it. The faults panel is off (a finished run has no faults
// to change).
'use strict';
(async () => {
  const r = await fetch('/api/replay');
  if (!r.ok) return;  // a live run
  document.body.dataset.replay = 'true';
  document.getElementById('replay_bar').hidden = false;
  document.getElementById('faults_section').hidden = true;
  const slider = document.getElementById('replay_at');
  const show = (i) => {
    document.getElementById('replay_label').textContent =
      `t = ${i.at.toFixed(2)} s of ${i.t_end.toFixed(2)} s: ${i.scenario}, ${i.mode}, ${i.vehicles} vehicle(s)` +
      (i.complete ? '' : ' (the file stops early: its recorder was killed?)') +
      (i.dropped_steps ? `, ${i.dropped_steps} incomplete step(s) left out` : '');
    document.body.dataset.replayAt = i.at;
  };
  const info = await r.json();
  slider.max = info.t_end;
  slider.step = info.t_end / 1000;
  slider.value = info.at;
  show(info);
  let timer = null;
  const seek = async () => {
    const j = await (await fetch(`/api/replay?at=${slider.value}`)).json();
    show(j);
    resetSeries();
    await fetchSeries();
  };
  slider.addEventListener('input', () => { clearTimeout(timer); timer = setTimeout(seek, 150); });
})();
