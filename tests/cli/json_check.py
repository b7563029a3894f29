"""Exit 0 if a Python expression over a JSON file holds: json_check.py FILE EXPR (the file as `s`).
For CLI tests whose checks need numbers from summary.json (CMake lists cannot hold ';')."""
import json
import sys

s = json.load(open(sys.argv[1]))
ok = eval(sys.argv[2], {"s": s, "abs": abs, "len": len, "all": all})  # noqa: S307 (test-only)
if not ok:
    print(f"json_check: {sys.argv[2]} is false for {sys.argv[1]}", file=sys.stderr)
sys.exit(0 if ok else 1)
