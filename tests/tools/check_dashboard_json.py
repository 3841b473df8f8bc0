#!/usr/bin/env python3
"""Check for tests/integration/test_dashboard_json.sh: the live dashboard on 127.0.0.1:PORT: 4
vehicles in /api/fleet, the fleet RMS |dp| shrinking between two reads, the series growing,
every vehicle's links reported."""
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
# DNS rebinding: a request whose Host is another site's name reads nothing (403); the
# dashboard's own names and IP literals are served.
import socket
def status_with_host(host, path="/api/fleet"):
    with socket.create_connection(("127.0.0.1", int(sys.argv[1])), timeout=5) as s:
        s.sendall(f"GET {path} HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n".encode())
        data = b""
        while chunk := s.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return int(head.split()[1]), body
for host in ("attacker.example", "attacker.example:%s" % sys.argv[1], "localhost.attacker.example"):
    st, body = status_with_host(host)
    assert st == 403 and b"vehicles" not in body and b"is not this dashboard" in body, (host, st, body[:200])
for host in ("127.0.0.1:%s" % sys.argv[1], "localhost:%s" % sys.argv[1], "[::1]:%s" % sys.argv[1],
             "LOCALHOST", socket.gethostname()):
    st, body = status_with_host(host)
    assert st == 200 and b"vehicles" in body, (host, st, body[:200])
print("ok: 4 vehicles; fleet RMS |dp| %.3g -> %.3g m; vehicle 1 series %d -> %d points; "
      "%d links" % (ea, eb, len(sa["t"]), len(sb["t"]), len(b["links"])))
