#!/usr/bin/python3
"""The dashboard with a large fleet in headless Chromium (tests/tools/cdp.py): stays responsive.

browser_fleet.py URL VEHICLES RESULT.json SCREENSHOT.png
Opens URL, waits for VEHICLES vehicle rows, checks that the error charts show the fleet as its
highest and median error (not a line per vehicle) with data, then measures for 15 s: the page's
event-loop lag (a 100 ms timer's lateness: what a click waits for), the time to draw the
summary and tables (body.dataset.renderMsMedian) and to fetch and chart the series once a second
(seriesMsMedian), and the summaries received. Then focuses one vehicle from the selector and
checks that its Figs. 2-6 fill and the links table shows its links only. Writes the numbers to
RESULT.json. Fails when the page froze: lag p95 over 500 ms, a draw over 200 ms (median), a
series round over 1 s (median), or fewer than 5 summaries a second.
Exit 1 with a message on a failure, 2 when Chromium cannot be started.
"""
import json
import sys
import time

from cdp import Browser, BrowserMissing

LAG_PROBE = """(() => {
  window.lagMs = [];
  let due = performance.now() + 100;
  const tick = () => { const now = performance.now(); window.lagMs.push(now - due); due = now + 100;
                       setTimeout(tick, 100); };
  setTimeout(tick, 100);
})()"""


def main():
    url, vehicles, result, shot = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
    try:
        with Browser() as b:
            return check(b, url, vehicles, result, shot)
    except BrowserMissing as e:
        print("FAIL: %s" % e)
        return 2


def quantile(v, q):
    s = sorted(v)
    return s[min(len(s) - 1, int(q * len(s)))] if s else None


def check(b, url, vehicles, result, shot):
    b.navigate(url)
    rows = b.wait("document.querySelectorAll('tr.vehicle').length === %d && "
                  "Number(document.body.dataset.fetched || 0) >= 2" % vehicles, 60)
    if not rows:
        print("FAIL: the page shows %s vehicle rows, expected %d (page error: %s)"
              % (b.js("document.querySelectorAll('tr.vehicle').length"), vehicles,
                 b.js("document.body.dataset.error || 'none'")))
        return 1
    lines = b.js("document.body.dataset.errorLines")
    names = b.js("window.quad.charts.err_p.data.datasets.filter(d => d.data.length).map(d => d.label)")
    if lines != "fleet" or sorted(names) != ["fleet highest", "fleet median"]:
        print("FAIL: %d vehicles: the error chart has %s (%s), expected the fleet's highest and median"
              % (vehicles, names, lines))
        return 1
    b.js(LAG_PROBE)
    u0, t0 = b.js("Number(document.body.dataset.updates)"), time.time()
    time.sleep(15)
    u1, t1 = b.js("Number(document.body.dataset.updates)"), time.time()
    lag = b.js("window.lagMs")
    m = {
        "vehicles": vehicles,
        "links": b.js("window.quad.charts.latency.data.datasets.length / 2"),
        "lag_ms_median": quantile(lag, 0.5), "lag_ms_p95": quantile(lag, 0.95), "lag_ms_max": max(lag),
        "render_ms_median": float(b.js("document.body.dataset.renderMsMedian")),
        "series_ms_median": float(b.js("document.body.dataset.seriesMsMedian")),
        "summaries_per_s": (u1 - u0) / (t1 - t0),
        "error_chart_points": b.js("window.quad.charts.err_p.data.datasets.reduce((n, d) => n + d.data.length, 0)"),
    }
    # One vehicle in focus, from the selector.
    focus = vehicles // 2 + 5
    b.js("(() => { const s = document.getElementById('focus'); s.value = '%d'; "
         "s.dispatchEvent(new Event('change')); })()" % focus)
    filled = b.wait("Object.values(window.quad.focusCharts).every(c => c.data.datasets.some(d => d.data.length > 0))", 20)
    shown = b.js("[...new Set([...document.querySelectorAll('#links tr')].slice(1).map(tr => tr.children[2].textContent))]")
    if not filled or shown != [str(focus)]:
        print("FAIL: focusing vehicle %d: its charts filled: %s; the links table shows vehicles %s"
              % (focus, filled, shown))
        return 1
    m["focus_points"] = int(b.js("document.body.dataset.focusPoints"))
    b.screenshot(shot)
    with open(result, "w") as f:
        json.dump(m, f, indent=1)
    print("measured: %s" % json.dumps(m))
    bad = []
    if m["lag_ms_p95"] > 500:
        bad.append("event-loop lag p95 %.0f ms" % m["lag_ms_p95"])
    if m["render_ms_median"] > 200:
        bad.append("drawing the summary takes %.0f ms" % m["render_ms_median"])
    if m["series_ms_median"] > 1000:
        bad.append("a series round takes %.0f ms" % m["series_ms_median"])
    if m["summaries_per_s"] < 5:
        bad.append("%.1f summaries a second (10 sent)" % m["summaries_per_s"])
    if bad:
        print("FAIL: the page is not responsive at %d vehicles: %s" % (vehicles, "; ".join(bad)))
        return 1
    print("ok: %d vehicles: lag p95 %.0f ms, draw %.1f ms, series round %.0f ms, %.1f summaries/s; "
          "vehicle %d in focus (%d points)" % (vehicles, m["lag_ms_p95"], m["render_ms_median"],
                                               m["series_ms_median"], m["summaries_per_s"], focus,
                                               m["focus_points"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
