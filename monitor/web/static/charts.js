// The dashboard's time charts: every chart against the run's simulation time shares one time
// axis (zoom with the wheel, pan by dragging, double-click for the whole run, "follow" to keep
// the newest data in view) and draws the run's events as marks (a vertical line per event,
// coloured by kind, its text on hover). Chart.js 3 (Debian's libjs-chart.js), no plugin package.
'use strict';

const markColours = {
  fault: '#d62728', failsafe: '#ff7f0e', liveliness: '#9467bd', deadline: '#8c564b',
  writer: '#e377c2', refused: '#bcbd22', loss: '#17becf', process: '#c7c7c7', other: '#7f7f7f',
};
const timeAxis = { min: null, max: null, follow: true, charts: [], marks: [] };

// Log-axis labels at the powers of ten only ("1e-4"), none between.
function decade(v) {
  const l = Math.log10(v);
  return Math.abs(l - Math.round(l)) < 1e-9 ? '1e' + Math.round(l) : '';
}

// The marks, drawn over the plot area; the one under the pointer gets its text.
const marksPlugin = {
  id: 'quadMarks',
  afterDatasetsDraw(chart) {
    const x = chart.scales.x, area = chart.chartArea;
    const ctx = chart.ctx;
    ctx.save();
    for (const m of timeAxis.marks) {
      if (m.t < x.min || m.t > x.max) continue;
      const px = x.getPixelForValue(m.t);
      ctx.strokeStyle = markColours[m.kind] || markColours.other;
      ctx.lineWidth = m.kind === 'process' ? 0.5 : 1.2;
      ctx.setLineDash(m.kind === 'fault' ? [] : [3, 3]);
      ctx.beginPath();
      ctx.moveTo(px, area.top);
      ctx.lineTo(px, area.bottom);
      ctx.stroke();
    }
    const hover = chart.$quadHover;
    if (hover) {
      ctx.setLineDash([]);
      ctx.font = '11px system-ui, sans-serif';
      const text = `t=${hover.t.toFixed(2)} s: ${hover.text}`;
      const w = Math.min(ctx.measureText(text).width + 8, area.right - area.left);
      const left = Math.min(Math.max(area.left, hover.px - w / 2), area.right - w);
      ctx.fillStyle = 'rgba(255,255,255,0.92)';
      ctx.fillRect(left, area.top, w, 16);
      ctx.fillStyle = '#222';
      ctx.fillText(text, left + 4, area.top + 12, w - 8);
    }
    ctx.restore();
  },
};

function applyRange() {
  for (const c of timeAxis.charts) {
    c.options.scales.x.min = timeAxis.min === null ? undefined : timeAxis.min;
    c.options.scales.x.max = timeAxis.max === null ? undefined : timeAxis.max;
    c.update('none');
  }
  document.body.dataset.timeRange = timeAxis.min === null ? 'all' : `${timeAxis.min},${timeAxis.max}`;
}

// The newest time any time chart holds [s].
function newestTime() {
  let t = 0;
  for (const c of timeAxis.charts)
    for (const d of c.data.datasets)
      if (d.data.length) t = Math.max(t, d.data[d.data.length - 1].x);
  return t;
}

// Following: a zoomed window keeps its width and ends at the newest time.
function followNewest() {
  if (!timeAxis.follow || timeAxis.min === null) return;
  const width = timeAxis.max - timeAxis.min, t = newestTime();
  if (t > timeAxis.max) { timeAxis.max = t; timeAxis.min = t - width; }
}

function attachTimeControls(chart) {
  const canvas = chart.canvas;
  let drag = null;
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const x = chart.scales.x;
    const at = x.getValueForPixel(e.offsetX);
    const f = e.deltaY > 0 ? 1.25 : 0.8;
    timeAxis.min = at - (at - x.min) * f;
    timeAxis.max = at + (x.max - at) * f;
    timeAxis.follow = false;
    document.getElementById('follow').checked = false;
    applyRange();
  }, { passive: false });
  canvas.addEventListener('mousedown', (e) => {
    const x = chart.scales.x;
    drag = { px: e.offsetX, min: x.min, max: x.max, perPx: (x.max - x.min) / (x.right - x.left) };
  });
  window.addEventListener('mouseup', () => { drag = null; });
  canvas.addEventListener('mousemove', (e) => {
    if (drag) {
      const dt = (drag.px - e.offsetX) * drag.perPx;
      timeAxis.min = drag.min + dt;
      timeAxis.max = drag.max + dt;
      timeAxis.follow = false;
      document.getElementById('follow').checked = false;
      applyRange();
      return;
    }
    // The mark nearest the pointer, within 4 px.
    const x = chart.scales.x;
    let best = null;
    for (const m of timeAxis.marks) {
      const px = x.getPixelForValue(m.t);
      if (Math.abs(px - e.offsetX) <= 4 && (!best || Math.abs(px - e.offsetX) < Math.abs(best.px - e.offsetX)))
        best = { px: px, t: m.t, text: m.text };
    }
    if ((best && best.text) !== (chart.$quadHover && chart.$quadHover.text)) {
      chart.$quadHover = best;
      chart.draw();
    }
  });
  canvas.addEventListener('dblclick', () => {
    timeAxis.min = timeAxis.max = null;
    applyRange();
  });
}

// A chart against simulation time. `y`: 'log' or 'linear'; `y2`: a second linear axis's title;
// `legendSuffix`: only the datasets whose label ends so are in the legend (without it).
function timeChart(id, title, y, yTitle, y2, legendSuffix) {
  const scales = {
    x: { type: 'linear', title: { display: true, text: 't [s]' } },
    y: { type: y === 'log' ? 'logarithmic' : 'linear', title: { display: !!yTitle, text: yTitle || '' },
         ticks: y === 'log' ? { callback: decade } : {} },
  };
  if (y === 'percent') Object.assign(scales.y, { type: 'linear', min: 0, suggestedMax: 1 });
  if (y2) scales.y2 = { type: 'linear', position: 'right', min: 0, suggestedMax: 1, title: { display: true, text: y2 },
                        grid: { drawOnChartArea: false } };
  const labels = { boxWidth: 10, font: { size: 10 } };
  if (legendSuffix)
    labels.generateLabels = (chart) => Chart.defaults.plugins.legend.labels.generateLabels(chart)
      .filter((l) => l.text.endsWith(legendSuffix))
      .map((l) => Object.assign(l, { text: l.text.slice(0, -legendSuffix.length) }));
  const chart = new Chart(document.getElementById(id), {
    type: 'line',
    data: { datasets: [] },
    options: {
      animation: false, parsing: false, normalized: true, spanGaps: true,
      plugins: { title: { display: true, text: title }, legend: { position: 'bottom', labels: labels },
                 tooltip: { enabled: false } },
      elements: { point: { radius: 0 }, line: { borderWidth: 1.5 } },
      scales: scales,
    },
    plugins: [marksPlugin],
  });
  timeAxis.charts.push(chart);
  attachTimeControls(chart);
  return chart;
}

// A chart of one quantity against another (the trajectory from above, from the side). Parsed:
// with parsing off Chart.js takes the data as sorted by x and bounds the x axis by the first
// and the last point, which cut off a circle's far side.
function planeChart(id, title, xTitle, yTitle) {
  return new Chart(document.getElementById(id), {
    type: 'scatter', data: { datasets: [] },
    options: { animation: false, showLine: true,
               plugins: { title: { display: true, text: title }, legend: { display: false },
                          tooltip: { enabled: false } },
               elements: { point: { radius: 0 }, line: { borderWidth: 1.2 } },
               scales: { x: { type: 'linear', title: { display: true, text: xTitle } },
                         y: { type: 'linear', title: { display: true, text: yTitle } } } },
  });
}

// A dataset of `chart` by label, made on first use.
function dataset(chart, label, colour, extra) {
  let d = chart.data.datasets.find((s) => s.label === label);
  if (!d) {
    d = Object.assign({ label: label, data: [], borderColor: colour, backgroundColor: colour }, extra || {});
    chart.data.datasets.push(d);
  }
  return d;
}

function setMarks(marks) {
  timeAxis.marks = marks;
  document.body.dataset.marks = marks.length;
  document.body.dataset.faultMarks = marks.filter((m) => m.kind === 'fault').length;
}

function redrawTimeCharts() {
  followNewest();
  applyRange();
}

document.getElementById('follow').addEventListener('change', (e) => {
  timeAxis.follow = e.target.checked;
  redrawTimeCharts();
});
document.getElementById('zoom_all').addEventListener('click', () => {
  timeAxis.min = timeAxis.max = null;
  redrawTimeCharts();
});
