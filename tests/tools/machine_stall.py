#!/usr/bin/env python3
"""Stalls the machine as a guest sees its hypervisor's pauses: for SECONDS, a busy loop at the
highest SCHED_FIFO priority pinned to each CPU this process may use, so that no other thread
runs there (the processes' stall watches included, quad/dds/stall_watch.h).

  machine_stall.py SECONDS      (0 < SECONDS <= 0.5; needs root: CAP_SYS_NICE)

Exit 0 once every CPU was held SECONDS; 2 on a bad argument or without the right to."""
import os
import sys
import time


def hold(cpu: int, seconds: float) -> None:
    os.sched_setaffinity(0, {cpu})
    os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(os.sched_get_priority_max(os.SCHED_FIFO)))
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def main() -> int:
    try:
        seconds = float(sys.argv[1])
    except (IndexError, ValueError):
        print(__doc__, file=sys.stderr)
        return 2
    if not 0 < seconds <= 0.5:  # the kernel's RT throttling leaves 50 ms a second to the rest
        print(f"machine_stall.py: {seconds} s: not in (0, 0.5]", file=sys.stderr)
        return 2
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(1))
        os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
    except PermissionError:
        print("machine_stall.py: needs root (SCHED_FIFO): run the suite as root, as CI does", file=sys.stderr)
        return 2
    children = []
    for cpu in sorted(os.sched_getaffinity(0)):
        pid = os.fork()
        if pid == 0:
            hold(cpu, seconds)
            os._exit(0)
        children.append(pid)
    failed = [pid for pid in children if os.waitpid(pid, 0)[1] != 0]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
