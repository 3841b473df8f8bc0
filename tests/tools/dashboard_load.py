#!/usr/bin/env python3
"""Loads a live dashboard as careless and hostile clients would, and measures /api/fleet
meanwhile. For test_dashboard_load.

  dashboard_load.py PORT --events N --half-open M --polls K --seconds S

Opens N event-stream clients (GET /events, each reading its stream in a thread), and M
sockets that connect and never send a byte; then GETs /api/fleet K times over S seconds,
timing each answer. Prints one JSON object: accepted and refused (503) event clients, events
read, the half-open sockets the server closed, and the /api/fleet answer times [ms]
(median, max, failures)."""
import argparse
import json
import socket
import statistics
import threading
import time


def http_get(port, path, timeout):
    s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
    s.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n".encode())
    data = b""
    while True:
        chunk = s.recv(65536)
        if not chunk:
            break
        data += chunk
    s.close()
    head, _, body = data.partition(b"\r\n\r\n")
    return int(head.split(b" ")[1]), body


class EventClient(threading.Thread):
    def __init__(self, port, stop):
        super().__init__(daemon=True)
        self.port, self.stop, self.status, self.events = port, stop, None, 0

    def run(self):
        try:
            s = socket.create_connection(("127.0.0.1", self.port), timeout=10)
            s.sendall(b"GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
            buf = b""
            while not self.stop.is_set():
                chunk = s.recv(65536)
                if not chunk:
                    break
                buf += chunk
                if self.status is None and b"\r\n" in buf:
                    self.status = int(buf.split(b" ")[1])
                self.events += chunk.count(b"data: ")
                buf = buf[-16:]
            s.close()
        except OSError:
            pass


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("port", type=int)
    ap.add_argument("--events", type=int, default=100)
    ap.add_argument("--half-open", type=int, default=300)
    ap.add_argument("--polls", type=int, default=40)
    ap.add_argument("--seconds", type=float, default=8.0)
    a = ap.parse_args()
    stop = threading.Event()
    clients = [EventClient(a.port, stop) for _ in range(a.events)]
    for c in clients:
        c.start()
    half_open, lock = [], threading.Lock()

    def connect():
        try:
            s = socket.create_connection(("127.0.0.1", a.port), timeout=5)
            with lock:
                half_open.append(s)
        except OSError:
            pass

    openers = [threading.Thread(target=connect) for _ in range(a.half_open)]
    for t in openers:
        t.start()
    for t in openers:
        t.join()
    times, failures, why = [], 0, []
    for _ in range(a.polls):
        t0 = time.monotonic()
        try:
            status, body = http_get(a.port, "/api/fleet", 5)
            json.loads(body)
            ok = status == 200
            if not ok:
                why.append(f"status {status}")
        except (OSError, ValueError) as e:
            ok = False
            why.append(f"{type(e).__name__}: {e}")
        times.append(1e3 * (time.monotonic() - t0))
        failures += 0 if ok else 1
        time.sleep(a.seconds / a.polls)
    closed = 0
    for s in half_open:
        s.setblocking(False)
        try:
            closed += 1 if s.recv(1) == b"" else 0
        except BlockingIOError:
            pass
        except OSError:
            closed += 1
        s.close()
    stop.set()
    print(json.dumps({
        "event_clients_accepted": sum(1 for c in clients if c.status == 200),
        "event_clients_refused": sum(1 for c in clients if c.status == 503),
        "events_read": sum(c.events for c in clients),
        "half_open": len(half_open),
        "half_open_closed_by_server": closed,
        "fleet_ms_median": statistics.median(times),
        "fleet_ms_max": max(times),
        "fleet_failures": failures,
        "fleet_failure_reasons": sorted(set(why))[:5],
        "fleet_ms": [round(t, 1) for t in times],
    }))


if __name__ == "__main__":
    main()
