#!/usr/bin/python3
"""compare_csv.py A.csv B.csv RTOL: the same header and rows, every value within RTOL of the
column's largest magnitude (restart_test.sh, restarts after SIGINT)."""
import csv
import sys

a, b, rtol = sys.argv[1], sys.argv[2], float(sys.argv[3])
ra, rb = list(csv.reader(open(a))), list(csv.reader(open(b)))
if ra[0] != rb[0] or len(ra) != len(rb):
    sys.exit(f"compare_csv: {a} and {b}: different header or {len(ra)} against {len(rb)} rows")
worst = 0.0
for k, name in enumerate(ra[0]):
    x = [float(r[k]) for r in ra[1:]]
    y = [float(r[k]) for r in rb[1:]]
    scale = max(max(abs(v) for v in x), 1e-300)
    d = max(abs(p - q) for p, q in zip(x, y)) / scale
    worst = max(worst, d)
    if d > rtol:
        sys.exit(f"compare_csv: column {name} differs by {d:.3g} of its largest value (allowed {rtol:g})")
print(f"largest difference {worst:.3g} of a column's largest value")
