#!/usr/bin/env python3
"""The repository speaks of the product only: no tracked file refers to how it was made (its
working sessions, work items, their notes). A figure says the date, the commit and the command
that measured it; an upstream report is written owner/repo#N (eProsima/Fast-DDS#6535).

  check_product_words.py [ROOT]          every file git tracks under ROOT (default: this checkout)
  check_product_words.py --text FILE...  these files, tracked or not (the test's own probe)

Prints each offending line as FILE:LINE: TEXT; exit 1 if there is one, 0 if none, 2 when ROOT is
not a git checkout or a file cannot be read.
"""
import argparse
import pathlib
import re
import subprocess
import sys

# Phrases that speak of the making, case-insensitive.
FORBIDDEN = [
    r"\bsessions? \d+",
    r"\b(this|last|next|previous|first|second|third|earlier|later) session\b",
    r"\b(issue|task|ticket|work item)s? \d+\b",
    r"\b(issue|task)'s (targets|columns|floor|request)\b",
    r"\bthe issue('s)?\b",
    r"\b(issue|closing|session) notes?\b",
    r"\bsee the notes\b",
    r"\b(this|last|next|previous) round\b",
    r"\brounds? of work\b",
]
PATTERN = re.compile("|".join(f"(?:{p})" for p in FORBIDDEN), re.IGNORECASE)
# An upstream report names its repository: owner/repo#N is allowed wherever it stands.
UPSTREAM = re.compile(r"[A-Za-z0-9_.-]+/[A-Za-z0-9_.-]+#\d+")
# Files that hold these words as data, not as prose about the product.
ALLOWED_FILES = {"tests/tools/check_product_words.py"}
SKIPPED_SUFFIXES = (".png", ".jpg", ".mcap", ".csv", ".gz", ".ico")


def offending(path, shown):
    try:
        text = path.read_text(errors="replace")
    except OSError as e:
        print(f"check_product_words.py: {shown}: {e.strerror}", file=sys.stderr)
        return None
    hits = []
    for n, line in enumerate(text.splitlines(), 1):
        if PATTERN.search(UPSTREAM.sub("", line)):
            hits.append(f"{shown}:{n}: {line.strip()[:160]}")
    return hits


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", nargs="?", default=str(pathlib.Path(__file__).resolve().parents[2]))
    ap.add_argument("--text", nargs="+", metavar="FILE", help="check these files instead")
    a = ap.parse_args()
    if a.text:
        files = [(pathlib.Path(f), f) for f in a.text]
    else:
        root = pathlib.Path(a.root)
        ls = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], capture_output=True)
        if ls.returncode != 0:
            print(f"check_product_words.py: {root}: not a git checkout "
                  f"({ls.stderr.decode().strip()})", file=sys.stderr)
            return 2
        names = [n for n in ls.stdout.decode().split("\0") if n]
        files = [(root / n, n) for n in names
                 if n not in ALLOWED_FILES and not n.endswith(SKIPPED_SUFFIXES)
                 and not n.startswith("tests/fuzz/corpus/") and (root / n).is_file()]
    hits, unreadable = [], False
    for path, shown in files:
        h = offending(path, shown)
        if h is None:
            unreadable = True
        else:
            hits += h
    for h in hits:
        print(h)
    if unreadable:
        return 2
    if hits:
        print(f"check_product_words.py: {len(hits)} line(s) speak of how the product was made; "
              "give the date, the commit and the command instead", file=sys.stderr)
        return 1
    print(f"check_product_words.py: {len(files)} files, none speaks of how the product was made")
    return 0


if __name__ == "__main__":
    sys.exit(main())
