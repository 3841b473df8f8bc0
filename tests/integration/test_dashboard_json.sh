#!/usr/bin/env bash
# The web dashboard over HTTP, from a real run: 4 vehicles fly in real time with --http; the
# fleet summary shows 4 vehicles and errors that shrink between two reads 4 s apart, a
# vehicle's chart series grows, and the page, its script and Chart.js (from Debian's
# libjs-chart.js, not a CDN) are served. (The page itself in a browser: issue "monitor".)
source "$(dirname "$0")/lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 20 "$port"
python3 - "$port" <<'PY' || fail "dashboard check failed"
import json, sys, time, urllib.request
base = "http://127.0.0.1:%s" % sys.argv[1]
get = lambda path: urllib.request.urlopen(base + path, timeout=5).read()
time.sleep(2.0)
a = json.loads(get("/api/fleet"))
sa = json.loads(get("/api/vehicles/1/series"))
time.sleep(4.0)
b = json.loads(get("/api/fleet"))
sb = json.loads(get("/api/vehicles/1/series"))
assert b["fleet"]["vehicles"] == 4 and len(b["vehicles"]) == 4, b["fleet"]
ea, eb = a["fleet"]["err_p"]["rms"], b["fleet"]["err_p"]["rms"]
assert eb < ea, ("fleet RMS |dp| did not shrink", ea, eb)
assert len(sb["t"]) > len(sa["t"]) > 0, (len(sa["t"]), len(sb["t"]))
assert b"/chart.js" in get("/") and b"EventSource" in get("/app.js")
chart = get("/chart.js")
assert len(chart) > 100000 and b"Chart" in chart[:5000], len(chart)
print("ok: 4 vehicles; fleet RMS |dp| %.3g -> %.3g m; vehicle 1 series %d -> %d points"
      % (ea, eb, len(sa["t"]), len(sb["t"])))
PY
kill -INT $launcher; wait $launcher || true
pass "dashboard JSON and page served from a live run"
