#!/usr/bin/env python3
"""Check for tests/integration/test_link_events.sh: the dashboard on 127.0.0.1:PORT shows the
frozen observer's estimate links with deadline misses and lost liveliness on each of the 4
vehicles, and the other links clean."""
import json, sys, urllib.request
j = json.loads(urllib.request.urlopen("http://127.0.0.1:%s/api/fleet" % sys.argv[1], timeout=5).read())
est = {l["vehicle"]: l for l in j["links"] if l["topic"] == "estimate"}
assert sorted(est) == [0, 1, 2, 3], sorted(est)
# 0.8 s of silence at a 16 ms deadline: about 50 misses per vehicle (at least 20 counted here,
# whatever the timer's granularity); one liveliness loss per vehicle (its writer's).
for v, l in est.items():
    assert l["deadline_missed"] >= 20 and l["liveliness_lost"] >= 1, l
# The plant's measurement links, untouched: at most a stray miss from a machine stall.
others = [l for l in j["links"] if l["topic"] == "measurement" and l["reader"].startswith("attitude")]
assert len(others) == 4 and all(l["deadline_missed"] <= 2 and l["liveliness_lost"] == 0 for l in others), others
print("ok: estimate at position: deadline misses %s, liveliness lost %s (vehicles 0-3)"
      % ([est[v]["deadline_missed"] for v in range(4)], [est[v]["liveliness_lost"] for v in range(4)]))
