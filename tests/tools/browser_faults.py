#!/usr/bin/python3
"""The dashboard's faults panel in headless Chromium (tests/tools/cdp.py).

browser_faults.py URL TOKEN SCREENSHOT.png
Opens URL#token=TOKEN (the address quad_launch prints), waits for the links table, reads the
latency p50 of estimate -> position-0, vehicle 0; sets 20 ms on that link through the form
(topic estimate, read by position, delay 20ms, "set"), sees the faults in force list it, the
link's p50 in the table reach 20 ms, and on the link chart (the errors' time axis) the fleet's
estimate -> position p50 series pass 20 ms and a fault mark appear; clears every fault with
"clear all" and sees the p50 fall back under 5 ms, in the table and on the chart, with a mark
for the clear. From the page without the token (a write with fetch, no Authorization) the
answer is 401 and the table's version does not change. Saves a screenshot with the fault in
force. Exit 1 with a message on a failure, 2 when Chromium cannot be started.
"""
import sys
import time

from cdp import Browser, BrowserMissing

# The newest point of the link chart's series of estimate -> position (the fleet's worst of the
# role; null: none yet) [us], and how many fault marks the charts draw.
SERIES_P50 = """(() => {
  const d = window.quad.charts.latency.data.datasets.find(d => d.label === 'estimate → position p50');
  return d && d.data.length ? d.data[d.data.length - 1].y : null;
})()"""
FAULT_MARKS = "Number(document.body.dataset.faultMarks || 0)"

# The p50 [us] of estimate -> position-0, vehicle 0, in the page's links table (null: no row).
P50 = """(() => {
  for (const tr of document.querySelectorAll('#links tr')) {
    const td = [...tr.children].map(c => c.textContent);
    if (td[0] === 'estimate' && td[1] === 'position-0' && td[2] === '0')
      return Number(td[5].split('/')[0]);
  }
  return null;
})()"""


def main():
    url, token, shot = sys.argv[1], sys.argv[2], sys.argv[3]
    try:
        with Browser() as b:
            return check(b, url, token, shot)
    except BrowserMissing as e:
        print("FAIL: %s" % e)
        return 2


def p50_until(b, cond, timeout_s):
    t0 = time.time()
    seen = []
    while time.time() - t0 < timeout_s:
        v = b.js(P50)
        if v is not None:
            seen.append(round(v))
            if cond(v):
                return v, seen
        time.sleep(0.5)
    return None, seen


def check(b, url, token, shot):
    b.navigate(url + "#token=" + token)
    base, seen = p50_until(b, lambda v: 0 < v < 5000, 45)
    if base is None:
        print("FAIL: no estimate -> position-0 row under 5 ms in the links table: %s" % seen[-10:])
        return 1
    if b.js("location.hash") != "":
        print("FAIL: the token stayed in the address bar: %s" % b.js("location.href"))
        return 1
    version0 = b.wait("Number(document.body.dataset.faultVersion || 0)", 10)
    b.wait("(%s) !== null" % SERIES_P50, 15)
    marks0 = b.js(FAULT_MARKS)
    # The form, as a user fills it.
    b.js("""(() => { const f = document.getElementById('fault_form');
      f.elements.topic.value = 'estimate'; f.elements.reader.value = 'position';
      f.elements.vehicle.value = 'all'; f.elements.delay.value = '20ms';
      document.getElementById('fault_set').click(); })()""")
    status = b.wait("(document.body.dataset.faultStatus || '').startsWith('done') && document.body.dataset.faultStatus", 15)
    if not status:
        print("FAIL: setting the fault: %s" % b.js("document.body.dataset.faultStatus"))
        return 1
    listed = b.js("document.getElementById('faults_in_force').textContent")
    if "estimate -> position" not in listed or "20 ms" not in listed:
        print("FAIL: the faults in force do not list it: %s" % listed)
        return 1
    high, seen = p50_until(b, lambda v: v >= 20000, 20)
    if high is None:
        print("FAIL: the link's p50 did not reach 20 ms after the fault was set: %s" % seen[-20:])
        return 1
    print("ok: set from the form (%s); p50 %.0f -> %.0f us" % (status, base, high))
    # The link chart, on the errors' time axis: the series rises above 20 ms, the fault is marked.
    marks_after_set = b.wait(FAULT_MARKS + " > %d && " % marks0 + FAULT_MARKS, 10)
    series_high = b.wait("(%s) >= 20000 && (%s)" % (SERIES_P50, SERIES_P50), 20)
    if not marks_after_set or not series_high:
        print("FAIL: the link chart after the set: fault marks %s (before %d), estimate -> position "
              "p50 series %s" % (b.js(FAULT_MARKS), marks0, b.js(SERIES_P50)))
        return 1
    print("ok: the chart's estimate -> position p50 series at %.0f us; %d fault marks (%d before)"
          % (series_high, marks_after_set, marks0))
    b.screenshot(shot)
    # Without the token: refused, nothing changes.
    before = b.js("Number(document.body.dataset.faultVersion)")
    code = b.js("""fetch('/api/faults', {method: 'POST', headers: {'Content-Type': 'application/json'},
      body: JSON.stringify({topic: 'actuator', delay: '50ms'})}).then(r => r.status)""", wait_promise=True)
    time.sleep(1.5)  # a poll of /api/faults
    after = b.js("Number(document.body.dataset.faultVersion)")
    if code != 401 or after != before:
        print("FAIL: a write without the token: status %s, table version %s -> %s" % (code, before, after))
        return 1
    print("ok: a write without the token: 401, table version %s unchanged" % after)
    b.js("document.getElementById('fault_clear_all').click()")
    cleared = b.wait("document.body.dataset.faultRules === '0' && (document.body.dataset.faultStatus || '').startsWith('done')", 15)
    if not cleared:
        print("FAIL: clear all: %s" % b.js("document.body.dataset.faultStatus"))
        return 1
    low, seen = p50_until(b, lambda v: v < 5000, 20)
    if low is None:
        print("FAIL: the link's p50 did not fall under 5 ms after the clear: %s" % seen[-20:])
        return 1
    series_low = b.wait("(%s) < 5000 && (%s)" % (SERIES_P50, SERIES_P50), 20)
    if not series_low or b.js(FAULT_MARKS) <= marks_after_set:
        print("FAIL: the link chart after the clear: p50 series %s, fault marks %s (%s after the set)"
              % (b.js(SERIES_P50), b.js(FAULT_MARKS), marks_after_set))
        return 1
    print("ok: the chart's series fell to %.0f us; the clear marked too (%d fault marks)"
          % (series_low, b.js(FAULT_MARKS)))
    print("ok: cleared from the page; p50 back to %.0f us (table version %s -> %s); screenshot %s"
          % (low, version0, b.js("document.body.dataset.faultVersion"), shot))
    return 0


if __name__ == "__main__":
    sys.exit(main())
