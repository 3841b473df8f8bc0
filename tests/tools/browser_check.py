#!/usr/bin/python3
"""Drives the dashboard page in headless Chromium over the DevTools protocol.

browser_check.py URL SCREENSHOT.png VEHICLES
Opens URL, waits until the page shows VEHICLES vehicle rows, reads the number of chart points
twice, 3 to 20 s apart (they must grow: the charts' data change while the fleet flies), checks every
fleet chart has data (errors, link latency and loss over time, the overview), that the wheel
zooms every time chart alike and a double-click shows the whole run, focuses vehicle 1 by
clicking its row and checks its Figs. 2-6 fill and the links table shows its links only, saves a
screenshot of the page and one of the focus panel (SCREENSHOT_focus.png). Exits 1 with a
message on any failure; 2 when Chromium
cannot be started (the test must fail then, never pass).
"""
import sys
import time

from cdp import Browser, BrowserMissing


def main():
    url, shot, vehicles = sys.argv[1], sys.argv[2], int(sys.argv[3])
    try:
        with Browser() as b:
            return check(b, url, shot, vehicles)
    except BrowserMissing as e:
        print("FAIL: %s" % e)
        return 2


def check(b, url, shot, vehicles):
    js = b.js
    b.navigate(url)
    rows = 0
    t_nav = time.time()
    for _ in range(225):  # 45 s
        rows = js("document.querySelectorAll('tr.vehicle').length") or 0
        if rows == vehicles and (js("Number(document.body.dataset.points || 0)") or 0) > 0:
            break
        time.sleep(0.2)
    if rows != vehicles:
        print("FAIL: the page shows %s vehicle rows, expected %d" % (rows, vehicles))
        return 1
    print("page ready after %.1f s (%s server-sent updates)"
          % (time.time() - t_nav, js("document.body.dataset.updates")))
    # Two reads of the charts' data: the second once it differs, at least 3 s and at most
    # 20 s after the first (the page polls the series every second; on a loaded machine a
    # poll can take seconds).
    p1 = js("Number(document.body.dataset.points || 0)")
    t1 = time.time()
    time.sleep(3.0)
    p2 = js("Number(document.body.dataset.points || 0)")
    while p2 == p1 and time.time() - t1 < 20.0:
        time.sleep(0.5)
        p2 = js("Number(document.body.dataset.points || 0)")
    dt = time.time() - t1
    if not (p2 > p1 > 0):
        print("FAIL: chart points did not grow: %s then %s (page error: %s; series requests "
              "%s sent, %s answered; %s server-sent updates)"
              % (p1, p2, js("document.body.dataset.error || 'none'"),
                 js("document.body.dataset.fetches"), js("document.body.dataset.fetched"),
                 js("document.body.dataset.updates")))
        return 1
    # Every fleet chart has data: the errors, the link latency and loss over time, the overview.
    per_chart = js("Object.fromEntries(Object.entries(window.quad.charts).map(([k, c]) => "
                   "[k, c.data.datasets.reduce((n, d) => n + d.data.length, 0)]))")
    if not per_chart or min(per_chart.values()) == 0:
        print("FAIL: charts and their points: %s" % per_chart)
        return 1
    # Zoom and pan on one time chart move every time chart; a double-click shows the whole run.
    js("""(() => { const c = window.quad.charts.err_p.canvas, r = c.getBoundingClientRect();
      c.dispatchEvent(new WheelEvent('wheel', {deltaY: -100, clientX: r.left + r.width / 2,
                                               clientY: r.top + r.height / 2, bubbles: true})); })()""")
    zoomed = js("document.body.dataset.timeRange")
    ranges = js("window.quad.timeAxis.charts.map(c => [c.scales.x.min, c.scales.x.max])")
    if zoomed == "all" or not zoomed or len({tuple(r) for r in ranges}) != 1:
        print("FAIL: the wheel did not zoom every time chart alike: %s, %s" % (zoomed, ranges))
        return 1
    js("window.quad.charts.latency.canvas.dispatchEvent(new MouseEvent('dblclick', {bubbles: true}))")
    if js("document.body.dataset.timeRange") != "all":
        print("FAIL: a double-click did not show the whole run: %s" % js("document.body.dataset.timeRange"))
        return 1
    print("ok: the wheel zoomed every time chart to %s; a double-click showed the whole run" % zoomed)
    # One vehicle in focus (a click on its row): Figs. 2-6 fill with its series.
    js("document.querySelector('tr.vehicle[data-id=\"1\"]').click()")
    focus = b.wait("Number(document.body.dataset.focusPoints || 0) > 0 && "
                   "Object.values(window.quad.focusCharts).every(c => c.data.datasets.some(d => d.data.length > 0))", 15)
    if not focus or js("document.body.dataset.focus") != "1":
        print("FAIL: focusing vehicle 1: focus %s, its charts %s" % (
            js("document.body.dataset.focus"),
            js("Object.fromEntries(Object.entries(window.quad.focusCharts).map(([k, c]) => "
               "[k, c.data.datasets.reduce((n, d) => n + d.data.length, 0)]))")))
        return 1
    links = js("[...document.querySelectorAll('#links tr')].slice(1).map(tr => tr.children[2].textContent)")
    if not links or set(links) != {"1"}:
        print("FAIL: with vehicle 1 in focus the links table shows vehicles %s" % links)
        return 1
    print("ok: vehicle 1 in focus: %s points in its Figs. 2-6, its %d links in the table"
          % (js("document.body.dataset.focusPoints"), len(links)))
    time.sleep(2.5)  # two more rounds of series
    js("document.getElementById('focus_panel').scrollIntoView()")
    focus_shot = shot.replace(".png", "_focus.png")
    b.screenshot(focus_shot)
    js("window.scrollTo(0, 0)")
    print("ok: screenshot of the focus panel %s" % focus_shot)
    updates = js("Number(document.body.dataset.updates || 0)")
    b.screenshot(shot)
    print("ok: %d vehicle rows; chart points %d -> %d in %.1f s (per chart %s); %d server-sent "
          "updates; screenshot %s" % (rows, p1, p2, dt, per_chart, updates, shot))
    return 0


if __name__ == "__main__":
    sys.exit(main())
