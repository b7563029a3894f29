#!/usr/bin/python3
"""compare_csv.py A.csv B.csv RTOL [FLOOR [ATOL]]: the same header and rows, every value within RTOL of
the column's largest magnitude (restart_test.sh, restarts after SIGINT). FLOOR: the scale of a
column is at least FLOOR times the largest magnitude among the columns of its unit (the "[N/m]"
of its name), so that a column of round-off (the side force on a symmetric body) is measured
against the forces, not against itself (parallel_test.sh); ATOL: differences up to ATOL pass
anyway (a column alone in its unit, the moment of a symmetric body, is round-off below it)."""
import csv
import re
import sys

a, b, rtol = sys.argv[1], sys.argv[2], float(sys.argv[3])
floor = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
atol = float(sys.argv[5]) if len(sys.argv) > 5 else 0.0
ra, rb = list(csv.reader(open(a))), list(csv.reader(open(b)))
if ra[0] != rb[0] or len(ra) != len(rb):
    sys.exit(f"compare_csv: {a} and {b}: different header or {len(ra)} against {len(rb)} rows")
def unit(name):
    m = re.search(r"\[[^]]*\]$", name)
    return m.group(0) if m else ""


largest = {}
for k, name in enumerate(ra[0]):
    v = max((abs(float(r[k])) for r in ra[1:]), default=0.0)
    largest[unit(name)] = max(largest.get(unit(name), 0.0), v)
worst = 0.0
for k, name in enumerate(ra[0]):
    x = [float(r[k]) for r in ra[1:]]
    y = [float(r[k]) for r in rb[1:]]
    scale = max(max(abs(v) for v in x), floor * largest[unit(name)], 1e-300)
    d = max((abs(p - q) if abs(p - q) > atol else 0.0) for p, q in zip(x, y)) / scale
    worst = max(worst, d)
    if d > rtol:
        sys.exit(f"compare_csv: column {name} differs by {d:.3g} of its largest value (allowed {rtol:g})")
print(f"largest difference {worst:.3g} of a column's largest value")
