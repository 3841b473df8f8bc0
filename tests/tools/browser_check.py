#!/usr/bin/python3
"""Drives the dashboard page in headless Chromium over the DevTools protocol.

browser_check.py URL SCREENSHOT.png VEHICLES
Opens URL, waits until the page shows VEHICLES vehicle rows, reads the number of chart points
twice, 3 to 20 s apart (they must grow: the charts' data change while the fleet flies), checks every
chart has data, saves a screenshot. Exits 1 with a message on any failure; 2 when Chromium
cannot be started (the test must fail then, never pass).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket  # Debian: python3-websocket


def main():
    url, shot, vehicles = sys.argv[1], sys.argv[2], int(sys.argv[3])
    exe = shutil.which("chromium")
    if not exe:
        print("FAIL: no chromium on PATH (Debian package chromium; deploy/setup.sh installs it)")
        return 2
    profile = tempfile.mkdtemp(prefix="quad_chromium_")
    port = 19222 + os.getpid() % 500
    proc = subprocess.Popen(
        [exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
         "--disable-extensions", "--user-data-dir=" + profile, "--window-size=1400,1000",
         "--remote-debugging-port=%d" % port, "about:blank"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        ws_url = None
        for _ in range(100):
            try:
                pages = json.load(urllib.request.urlopen("http://127.0.0.1:%d/json" % port, timeout=1))
                ws_url = next(p["webSocketDebuggerUrl"] for p in pages if p.get("type") == "page")
                break
            except Exception:
                time.sleep(0.1)
        if not ws_url:
            print("FAIL: chromium did not open its DevTools port")
            return 2
        ws = websocket.create_connection(ws_url, timeout=10)
        seq = [0]

        def call(method, **params):
            seq[0] += 1
            ws.send(json.dumps({"id": seq[0], "method": method, "params": params}))
            while True:
                msg = json.loads(ws.recv())
                if msg.get("id") == seq[0]:
                    if "error" in msg:
                        raise RuntimeError("%s: %s" % (method, msg["error"]))
                    return msg.get("result", {})

        def js(expr):
            r = call("Runtime.evaluate", expression=expr, returnByValue=True)
            return r.get("result", {}).get("value")

        call("Page.enable")
        call("Page.navigate", url=url)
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
        per_chart = js("Object.values(Chart.instances).map(c => c.data.datasets.reduce((n, d) => n + d.data.length, 0))")
        if not per_chart or len(per_chart) != 3 or min(per_chart) == 0:
            print("FAIL: charts and their points: %s" % per_chart)
            return 1
        updates = js("Number(document.body.dataset.updates || 0)")
        png = call("Page.captureScreenshot", format="png")["data"]
        import base64
        with open(shot, "wb") as f:
            f.write(base64.b64decode(png))
        print("ok: %d vehicle rows; chart points %d -> %d in %.1f s (per chart %s); %d server-sent "
              "updates; screenshot %s" % (rows, p1, p2, dt, per_chart, updates, shot))
        return 0
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
