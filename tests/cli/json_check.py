"""Exit 0 if a Python expression over a JSON file holds: json_check.py FILE EXPR [REF] (the file as
`s`, an optional second file, e.g. a reference run's summary, as `r`).
For CLI tests whose checks need numbers from summary.json (CMake lists cannot hold ';')."""
import json
import sys

s = json.load(open(sys.argv[1]))
r = json.load(open(sys.argv[3])) if len(sys.argv) > 3 else None
ok = eval(sys.argv[2], {"s": s, "r": r, "abs": abs, "len": len, "all": all})  # noqa: S307 (test-only)
if not ok:
    print(f"json_check: {sys.argv[2]} is false for {sys.argv[1]}", file=sys.stderr)
sys.exit(0 if ok else 1)
