#!/usr/bin/env bash
# One rank against two (mpirun -np 2) on flow cases of this repository: the flow solver's time
# (summary.json time_flow_s: the steps, without start-up, meshing and the first assembly), its
# linear-solve part, and the forces of both runs. docs/performance.md, "Parallel runs".
#   bench/parallel_scaling.sh [FLAPSIM]   (default build/bin/flapsim)
set -euo pipefail
cd "$(dirname "$0")/.."
flapsim=${1:-build/bin/flapsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpirun=(mpirun --oversubscribe -np 2)
[ "$(id -u)" -ne 0 ] || mpirun+=(--allow-run-as-root)

# name | case | overrides
cases=(
  "overset cylinder, 241 664 cells, 3 steps of 15 outer iterations|cases/cfd/moving_cylinder.yaml|--set=blocks.background.generate.cells=[640, 320]|--set=blocks.cylinder.generate.n_around=384|--set=blocks.cylinder.generate.n_radial=96|--set=blocks.cylinder.generate.growth=1.0125|--set=solver.first_step_outer_iterations=15|--set=time.end=3s|--set=output.every=0"
  "flapping plate wing 3D, 40 976 cells, 10 steps|cases/cfd/flapping_plate_wing_3d.yaml|--set=time.end=0.2s|--set=output.every=0"
  "steady cavity Re 100, 256 x 256, 200 SIMPLE iterations|cases/cfd/cavity_re100.yaml|--set=blocks.cavity.generate.cells=[256, 256]|--set=solver.outer_iterations=200|--set=output.every=0"
)
report() {
  python3 - "$@" <<'PY'
import json, sys
name, one, two = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
t1, t2 = one.get("time_flow_s", one["wall_time_s"]), two.get("time_flow_s", two["wall_time_s"])
l1, l2 = one["time_linear_solve_s"], two["time_linear_solve_s"]
f1 = next(iter(one["forces"].values()), {}).get("force", [0])[0]
f2 = next(iter(two["forces"].values()), {}).get("force", [0])[0]
p = two["parallel"]
print(f"{name}: flow {t1:.2f} s -> {t2:.2f} s ({t1 / t2:.2f}x); linear solves {l1:.2f} -> {l2:.2f} s "
      f"({l1 / l2:.2f}x), the rest {t1 - l1:.2f} -> {t2 - l2:.2f} s; halo {100 * p['halo_share']:.1f} % "
      f"of the cells; force x {f1:.9g} / {f2:.9g}")
PY
}
for entry in "${cases[@]}"; do
  IFS='|' read -r -a f <<<"$entry"
  name=${f[0]} case=${f[1]}
  args=("${f[@]:2}")
  "$flapsim" cfd "$case" "${args[@]}" -q --out "$tmp/one"
  "${mpirun[@]}" "$flapsim" cfd "$case" "${args[@]}" -q --out "$tmp/two"
  # A steady run has no time_flow_s: its wall time stands in (start-up included).
  report "$name" "$tmp/one/summary.json" "$tmp/two/summary.json"
  rm -rf "$tmp/one" "$tmp/two"
done
