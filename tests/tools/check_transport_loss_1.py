#!/usr/bin/env python3
"""Check for tests/integration/test_transport_loss.sh: the processes of a run (their status files
in the LOGS folder) dropped about 20 % of the datagrams their transport received."""
import glob
import json
import sys

dropped = received = 0
for f in glob.glob(sys.argv[1] + "/*.status.json"):
    t = json.load(open(f)).get("transport")
    if t:
        dropped += t["dropped"]
        received += t["received"]
assert received > 10000 and 0.18 < dropped / received < 0.22, (dropped, received)
print("dropped %d of %d datagrams (%.1f %%)" % (dropped, received, 100.0 * dropped / received))
