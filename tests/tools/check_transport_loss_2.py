#!/usr/bin/env python3
"""Check for tests/integration/test_transport_loss.sh: every process of a run (their status files
in the LOGS folder) had its received datagrams handed on late, and the run (the plant's loop
time SECONDS) took at least the delays: 2000 steps of four 1 ms hops, 8 s."""
import glob
import json
import os
import sys

late = {}
for f in glob.glob(sys.argv[1] + "/*.status.json"):
    st = json.load(open(f))
    if "role" not in st:
        continue  # the launcher's own
    assert "transport" in st, "no transport counts in " + f
    late[os.path.basename(f)] = st["transport"]["delayed"]
assert len(late) >= 5 and all(n > 1000 for n in late.values()), late
assert float(sys.argv[2]) >= 8.0, ("2000 steps in %s s: faster than four 1 ms hops a step" % sys.argv[2])
print("delayed: %d datagrams handed on 1 ms late over %d processes" % (sum(late.values()), len(late)))
