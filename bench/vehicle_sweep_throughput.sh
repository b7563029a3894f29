#!/usr/bin/env bash
# Throughput of a 1000-case vehicle sweep (issue 13): MAV I open loop (cases/mav/mav1_open_loop.yaml,
# RK4 at 10 us, QS wings and Morison body), 0.1 s of flight per case, a 40 x 25 grid of hinge
# stiffness and stroke amplitude, on 1 thread and on all cores. Prints cases per second.
#   bench/vehicle_sweep_throughput.sh [build/bin/flapsim]
set -euo pipefail
B=${1:-build/bin/flapsim}
cd "$(dirname "$0")/.."
k=$(python3 -c "print(','.join(f'{1.0 + 0.05 * i:.2f}uN*m/rad' for i in range(40)))")
a=$(python3 -c "print(','.join(f'{50 + 0.5 * i:.1f}deg' for i in range(25)))")
out=$(mktemp -d)
for jobs in 1 $(nproc); do
  t0=$(date +%s.%N)
  "$B" sweep cases/mav/mav1_open_loop.yaml --vary "vehicle.wing.hinge_stiffness=$k" \
    --vary "kinematics.flap.amplitude=$a" --set time.end=0.1s --jobs "$jobs" --quiet --out "$out/j$jobs"
  t1=$(date +%s.%N)
  python3 - "$t0" "$t1" "$jobs" "$out/j$jobs/sweep.csv" <<'PY'
import sys, csv
t0, t1, jobs, path = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
rows = list(csv.reader(open(path)))[1:]
ok = sum(1 for r in rows if r[-1] == "ok")
print(f"{jobs} thread(s): {len(rows)} cases ({ok} ok) in {t1 - t0:.2f} s: "
      f"{len(rows) / (t1 - t0):.1f} cases/s, {0.1 * len(rows) / (t1 - t0):.2f} s of flight per s")
PY
done
rm -rf "$out"
