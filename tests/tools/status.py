#!/usr/bin/env python3
"""Prints one field of a process's status file (<out>/logs/<name>.status.json, written at exit:
services/runtime/include/quad/runtime/status.h), for the integration tests.

  status.py FILE PATH     PATH: keys joined by dots; in a list, an index or KEY=VALUE picks the
                          element, e.g. digest, loop_latency.p99_us, vehicles.id=2.failsafe_entries

Scalars print as JSON (true, 12, "0f3a..." without quotes for strings), objects and lists as JSON.
Exit 2, naming what is missing, when the file or the field is not there."""
import json
import sys


def pick(value, step, path):
    if isinstance(value, list):
        if "=" in step:
            key, want = step.split("=", 1)
            for item in value:
                if isinstance(item, dict) and str(item.get(key)) == want:
                    return item
            sys.exit(f"status.py: {path}: no element with {key} = {want}")
        try:
            return value[int(step)]
        except (ValueError, IndexError):
            sys.exit(f"status.py: {path}: no element {step}")
    if isinstance(value, dict) and step in value:
        return value[step]
    sys.exit(f"status.py: {path}: no field '{step}'")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    file, path = sys.argv[1], sys.argv[2]
    try:
        with open(file) as f:
            value = json.load(f)
    except OSError as e:
        sys.exit(f"status.py: {file}: {e.strerror} (did the process end normally?)")
    except json.JSONDecodeError as e:
        sys.exit(f"status.py: {file}: not JSON: {e}")
    for step in path.split("."):
        value = pick(value, step, f"{file}: {path}")
    print(value if isinstance(value, str) else json.dumps(value))


if __name__ == "__main__":
    main()
