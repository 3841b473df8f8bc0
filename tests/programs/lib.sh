# Helpers for the program tests: fail loudly, clean up always.
set -euo pipefail
fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "ok: $*"; }
work=$(mktemp -d "${TMPDIR:-/tmp}/quad_test.XXXXXX")
trap 'rm -rf "$work"' EXIT
