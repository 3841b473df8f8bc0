#!/usr/bin/env bash
# The web dashboard over HTTP, from a real run: 4 vehicles fly in real time with --http; the
# fleet summary shows 4 vehicles and errors that shrink between two reads 4 s apart, a
# vehicle's chart series grows, and the page, its script and Chart.js (from Debian's
# libjs-chart.js, not a CDN) are served; the link table has every (topic, reader, vehicle) of
# the loop as the readers measure it, at the control rate. (The page itself in a browser:
# test_dashboard_browser.)
source "$(dirname "$0")/../lib.sh" "$@"
port=$((18000 + domain))
start_fleet4_dashboard 20 "$port"
echo "$(date +%T.%N): the loop is closed; checking the dashboard"
python3 - "$port" <<'PY' || fail "dashboard check failed"
import json, sys, time, urllib.request
base = "http://127.0.0.1:%s" % sys.argv[1]
def get(path):  # a failure says when (against the processes' log times) and what
    try:
        return urllib.request.urlopen(base + path, timeout=5).read()
    except OSError as e:
        sys.exit("%s GET %s: %s" % (time.strftime("%H:%M:%S"), path, e))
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
# Each vehicle's loop has 6 links, reported by their readers: measurement -> observer and
# attitude, estimate -> position, attitude_setpoint -> attitude, actuator -> plant and observer.
want = {("measurement", "observer"), ("measurement", "attitude"), ("estimate", "position"),
        ("attitude_setpoint", "attitude"), ("actuator", "plant"), ("actuator", "observer")}
have = {}
for l in b["links"]:
    have.setdefault((l["topic"], l["reader"].split("-")[0]), set()).add(l["vehicle"])
assert set(have) == want, sorted(have)
assert all(v == {0, 1, 2, 3} for v in have.values()), have
# 500 Hz control (fleet.yaml realtime.control_dt 0.002): every link near it, latency measured.
for l in b["links"]:
    assert 350 < l["rate_hz"] < 650 and l["latency_p50_us"] > 0 and not l["stale"], l
assert b"/chart.js" in get("/") and b"EventSource" in get("/app.js")
chart = get("/chart.js")
assert len(chart) > 100000 and b"Chart" in chart[:5000], len(chart)
print("ok: 4 vehicles; fleet RMS |dp| %.3g -> %.3g m; vehicle 1 series %d -> %d points; "
      "%d links" % (ea, eb, len(sa["t"]), len(sb["t"]), len(b["links"])))
PY
kill -INT $launcher; wait $launcher || true
pass "dashboard JSON and page served from a live run"
