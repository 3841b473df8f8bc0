#!/usr/bin/env python3
"""Checks that a recording's CSV was left whole: it ends with a newline, every line has the
header's number of cells, and the steps are consecutive from the first. Prints the number of
rows; exit 1 naming the first problem.

  check_whole_lines.py CSV"""
import sys


def main():
    data = open(sys.argv[1], "rb").read()
    if not data.endswith(b"\n"):
        print(f"{sys.argv[1]}: ends in a part line: {data[-60:]!r}")
        return 1
    lines = data.decode().split("\n")[:-1]
    cells = len(lines[0].split(","))
    prev = None
    for i, line in enumerate(lines[1:], start=2):
        row = line.split(",")
        if len(row) != cells:
            print(f"{sys.argv[1]}:{i}: {len(row)} cells, the header has {cells}")
            return 1
        step = int(row[0])
        if prev is not None and step != prev + 1:
            print(f"{sys.argv[1]}:{i}: step {step} after {prev}")
            return 1
        prev = step
    print(f"ok: {len(lines) - 1} whole rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
