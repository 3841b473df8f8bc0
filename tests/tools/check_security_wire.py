#!/usr/bin/env python3
"""Check for tests/integration/test_security_wire.sh: what the wire showed of the open and the
secure run (the RTPS datagrams summarised by rtps_sniff.py: OPEN, SECURE JSON)."""
import json, sys
o, s = (json.load(open(f)) for f in sys.argv[1:3])
print("open:", o)
print("secure:", s)
assert o["messages"] > 1000, "too few messages captured in the open run"
assert {"actuator", "quad_msgs"} <= set(o["strings_found"]), "the open run's names were not seen: the capture is blind"
assert o["whole"] == 0 and o["submessage"] == 0, "an open run with protected messages"
assert s["messages"] > 1000, "too few messages captured in the secure run"
assert s["strings_found"] == [], "readable in the secure run: %s" % s["strings_found"]
assert s["clear"] == 0, "messages in clear in the secure run: %s" % s["clear_kinds"]
others = s["messages"] - s["discovery"]
assert s["whole"] >= 0.5 * others, "only %d of %d messages protected whole" % (s["whole"], others)
print("ok: secure: %d of %d messages protected whole, %d by submessage, %d announcements" %
      (s["whole"], others, s["submessage"], s["discovery"]))
