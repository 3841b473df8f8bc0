#!/usr/bin/python3
"""A finished run replayed in the dashboard page (quad_replay) in headless Chromium.

browser_replay.py URL SUMMARY.json SCREENSHOT.png
Opens URL, waits for the replay's slider and the vehicle rows; the page's summary (the one its
table shows) has, for every vehicle, the final ||dp|| of SUMMARY.json (to the last digit: the
same doubles) and its table shows them as the page formats numbers; the error charts end at the
run's end. Moves the slider to the middle of the run: the table's times, the charts' last points
and the server's cursor are then there. Saves a screenshot. Exit 1 with a message on a failure,
2 when Chromium cannot be started.
"""
import json
import sys

from cdp import Browser, BrowserMissing

LAST_T = "Math.max(...window.quad.charts.err_p.data.datasets.map(d => d.data.length ? d.data[d.data.length - 1].x : 0))"


def main():
    url, summary, shot = sys.argv[1], sys.argv[2], sys.argv[3]
    try:
        with Browser() as b:
            return check(b, url, json.load(open(summary)), shot)
    except BrowserMissing as e:
        print("FAIL: %s" % e)
        return 2


def check(b, url, summary, shot):
    final = {v["id"]: v["err_p"]["final"] for v in summary["vehicles"]}
    t_end = max(v["t_end"] for v in summary["vehicles"])
    b.navigate(url)
    ready = b.wait("document.body.dataset.replay === 'true' && !document.getElementById('replay_bar').hidden && "
                   "document.querySelectorAll('tr.vehicle').length === %d && Number(document.body.dataset.fetched || 0) >= 1"
                   % len(final), 30)
    if not ready:
        print("FAIL: no replay page with %d vehicle rows (replay %s, rows %s, error %s)"
              % (len(final), b.js("document.body.dataset.replay"),
                 b.js("document.querySelectorAll('tr.vehicle').length"), b.js("document.body.dataset.error")))
        return 1
    shown = b.js("Object.fromEntries(lastFleet.vehicles.map(v => [v.id, v.err_p.current]))")
    cells = b.js("Object.fromEntries([...document.querySelectorAll('tr.vehicle')].map(tr => [tr.dataset.id, tr.children[2].textContent]))")
    for vid, f in final.items():
        if shown.get(str(vid)) != f:
            print("FAIL: vehicle %d: the replay's final ||dp|| %r, summary.json %r" % (vid, shown.get(str(vid)), f))
            return 1
        if cells.get(str(vid)) != "%.1e" % f and cells.get(str(vid)) != ("%.1e" % f).replace("e-0", "e-"):
            print("FAIL: vehicle %d: the table shows %s, summary.json's %r is %.1e" % (vid, cells.get(str(vid)), f, f))
            return 1
    end = b.js(LAST_T)
    if abs(end - t_end) > 0.5:
        print("FAIL: the error chart ends at t = %s, the run at %s" % (end, t_end))
        return 1
    print("ok: the replay's final errors are summary.json's: %s; table %s; charts to t = %.2f s"
          % (final, cells, end))
    b.screenshot(shot)
    mid = round(t_end / 2, 2)
    b.js("(() => { const s = document.getElementById('replay_at'); s.value = '%s'; "
         "s.dispatchEvent(new Event('input')); })()" % mid)
    at = b.wait("Math.abs(Number(document.body.dataset.replayAt) - %s) < 0.02 && (%s) <= %s + 0.05 && (%s) > 0 && "
                "[...document.querySelectorAll('tr.vehicle')].every(tr => Math.abs(Number(tr.children[1].textContent) - %s) < 0.05)"
                % (mid, LAST_T, mid, LAST_T, mid), 15)
    if not at:
        print("FAIL: after moving the slider to %s s: cursor %s, charts end at %s, table times %s"
              % (mid, b.js("document.body.dataset.replayAt"), b.js(LAST_T),
                 b.js("[...document.querySelectorAll('tr.vehicle')].map(tr => tr.children[1].textContent)")))
        return 1
    print("ok: slider at %s s: the table and the charts end there (charts to %.2f s)" % (mid, b.js(LAST_T)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
