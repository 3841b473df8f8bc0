#!/usr/bin/env python3
"""Check for tests/integration/test_monitor_independence.sh: the rows a late monitor recorded (LATE
CSV) equal those of a monitor there from the start (FULL CSV), from its first step on."""
import sys
full = {l.split(",", 1)[0]: l for l in open(sys.argv[1]).read().splitlines()[1:]}
late = open(sys.argv[2]).read().splitlines()[1:]
assert len(late) > 1000, len(late)
bad = [l for l in late if full.get(l.split(",", 1)[0]) != l]
assert not bad, bad[:2]
print("late monitor: %d rows from step %s, all equal to the full recording's" % (len(late), late[0].split(",")[0]))
