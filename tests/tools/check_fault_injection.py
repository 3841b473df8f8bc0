#!/usr/bin/env python3
"""Check for tests/integration/test_fault_injection.sh: the dashboard JSON BEFORE, DURING and AFTER
a fault set and cleared with quadctl: during, that link's latency p50 20-25.5 ms and 5-15 %
lost; before and after, and on the other vehicles, under 5 ms."""
import json, sys
before, during, after = (json.load(open(f)) for f in sys.argv[1:4])
def link(j, v):
    return next(l for l in j["links"] if l["topic"] == "measurement" and l["reader"] == "observer-0" and l["vehicle"] == v)
b2, d2, d0, a2 = link(before, 2), link(during, 2), link(during, 0), link(after, 2)
# 20 ms + uniform [0, 5] ms on top of the ~0.2 ms the hop takes: p50 ~22.7 ms, p99 ~25.2 ms.
assert 20000 < d2["latency_p50_us"] < 25500 and d2["latency_p99_us"] < 27000, d2
# 10 % of the samples sent between the two reads lost (steps that never came; those the
# jitter reorders count as out of order instead): n = delivered + lost, ~1 500; sd of the
# rate ~0.8 %, so [5 %, 15 %] is 6 sd wide.
lost = d2["lost"] - b2["lost"]
n = d2["samples"] - b2["samples"] + lost
assert n > 500 and 0.05 < lost / n < 0.15 and d2["out_of_order"] > 10, (lost, n, d2)
assert d0["latency_p50_us"] < 5000, d0
assert a2["latency_p50_us"] < 5000, a2
print("(c) ok: vehicle 2 latency p50 %.1f ms p99 %.1f ms, %d of %d lost, %d out of order; vehicle 0 p50 %.2f ms; after clear %.2f ms"
      % (d2["latency_p50_us"] / 1e3, d2["latency_p99_us"] / 1e3, lost, n, d2["out_of_order"],
         d0["latency_p50_us"] / 1e3, a2["latency_p50_us"] / 1e3))
