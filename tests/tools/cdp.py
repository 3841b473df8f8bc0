"""Headless Chromium driven over the DevTools protocol, for the dashboard's browser tests.

    with Browser() as b:          # raises BrowserMissing when Chromium cannot be started
        b.navigate(url)
        b.js("document.title")    # an expression's value
        b.screenshot(path)
"""
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
import urllib.request

import websocket  # Debian: python3-websocket


class BrowserMissing(Exception):
    pass


class Browser:
    def __enter__(self):
        exe = shutil.which("chromium")
        if not exe:
            raise BrowserMissing("no chromium on PATH (Debian package chromium; deploy/setup.sh installs it)")
        self.profile = tempfile.mkdtemp(prefix="quad_chromium_")
        port = 19222 + os.getpid() % 500
        self.proc = subprocess.Popen(
            [exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--disable-extensions", "--user-data-dir=" + self.profile, "--window-size=1400,1000",
             "--remote-debugging-port=%d" % port, "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        ws_url = None
        for _ in range(100):
            try:
                pages = json.load(urllib.request.urlopen("http://127.0.0.1:%d/json" % port, timeout=1))
                ws_url = next(p["webSocketDebuggerUrl"] for p in pages if p.get("type") == "page")
                break
            except Exception:
                time.sleep(0.1)
        if not ws_url:
            self.__exit__(None, None, None)
            raise BrowserMissing("chromium did not open its DevTools port")
        self.ws = websocket.create_connection(ws_url, timeout=10)
        self.seq = 0
        self.call("Page.enable")
        return self

    def __exit__(self, *exc):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        shutil.rmtree(self.profile, ignore_errors=True)
        return False

    def call(self, method, **params):
        self.seq += 1
        self.ws.send(json.dumps({"id": self.seq, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == self.seq:
                if "error" in msg:
                    raise RuntimeError("%s: %s" % (method, msg["error"]))
                return msg.get("result", {})

    def navigate(self, url):
        self.call("Page.navigate", url=url)

    def js(self, expr, wait_promise=False):
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True,
                      awaitPromise=wait_promise)
        return r.get("result", {}).get("value")

    def wait(self, expr, timeout_s, every_s=0.2):
        """Polls until the expression is truthy; its last value."""
        t0 = time.time()
        v = self.js(expr)
        while not v and time.time() - t0 < timeout_s:
            time.sleep(every_s)
            v = self.js(expr)
        return v

    def screenshot(self, path):
        png = self.call("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(png))
