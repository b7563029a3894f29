#!/usr/bin/env bash
# One flow case on 1 rank and on 2 (tests/cli/CMakeLists.txt, cli.cfd_two_ranks_*):
#   parallel_test.sh FLAPSIM CASE TMP RTOL [--set ...]
# The two runs' forces.csv and last fields agree to RTOL of each column's / array's largest value
# (a force column: of the largest force of its unit, and at least 1e-12: round-off)
# (the linear solvers' tolerance: the partition changes the preconditioner, not the equations),
# the run directories hold the same files (rank 0 writes them, once), and the 2-rank summary
# names its ranks and partition.
set -euo pipefail
flapsim=$1 case=$2 tmp=$3 rtol=$4
shift 4
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "parallel_test: $*" >&2; exit 1; }
mpirun=(mpirun --oversubscribe -np 2)
[ "$(id -u)" -ne 0 ] || mpirun+=(--allow-run-as-root)

"$flapsim" cfd "$case" "$@" -q --out "$tmp/one"
"${mpirun[@]}" "$flapsim" cfd "$case" "$@" -q --out "$tmp/two"
diff <(cd "$tmp/one" && find . -type f | sort) <(cd "$tmp/two" && find . -type f | sort) ||
  fail "the run directories hold different files"
# Round-off columns (a symmetric body's side force) against the forces of their unit.
"$here/compare_csv.py" "$tmp/one/forces.csv" "$tmp/two/forces.csv" "$rtol" 1 1e-12
last=$(cd "$tmp/one/fields" && ls | sort | tail -1 | sed 's/^[^_]*_//')
for f in "$tmp"/one/fields/*_"$last"; do
  "$here/compare_vtu.py" "$f" "$tmp/two/fields/$(basename "$f")" "$rtol"
done
python3 - "$tmp/two/summary.json" <<'PY' || fail "the 2-rank summary does not describe its partition"
import json, sys
s = json.load(open(sys.argv[1]))
p = s["parallel"]
assert s["status"] == "ok" and p["ranks"] == 2 and len(p["cells_per_rank"]) == 2, p
assert sum(p["cells_per_rank"]) == s["cells"] and min(p["cells_per_rank"]) > 0, p
assert p["work_imbalance"] < 1.1 and 0 < p["halo_share"] < 0.5, p
PY
grep -q '"parallel"' "$tmp/one/summary.json" && fail "the 1-rank summary reports a partition"
echo "1 and 2 ranks agree"
