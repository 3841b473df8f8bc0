#!/usr/bin/env python3
"""Every program's main file (*_main.cc) in the tracked tree, or under a given folder, is at
most MAX lines: a main parses the command line and wires a class that decides.

Usage: check_mains.py ROOT [MAX]   (MAX: 120). Exit 1 naming every longer one."""
import pathlib
import subprocess
import sys


def mains(root: pathlib.Path):
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files", "*_main.cc"], check=True,
                             capture_output=True, text=True).stdout.split()
        if out:
            return [root / p for p in out]
    except (subprocess.CalledProcessError, FileNotFoundError):
        pass
    return sorted(root.rglob("*_main.cc"))  # not a git tree (the test's fixture)


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    limit = int(sys.argv[2]) if len(sys.argv) > 2 else 120
    files = mains(root)
    if not files:
        print(f"{root}: no *_main.cc found", file=sys.stderr)
        return 1
    long_ones = []
    for f in files:
        n = len(f.read_text().splitlines())
        if n > limit:
            long_ones.append(f"{f.relative_to(root)}: {n} lines (at most {limit})")
    for line in long_ones:
        print(line)
    print(f"{len(files)} main file(s), {len(long_ones)} longer than {limit} lines")
    return 1 if long_ones else 0


if __name__ == "__main__":
    sys.exit(main())
