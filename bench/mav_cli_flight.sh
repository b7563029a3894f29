#!/usr/bin/env bash
# 1 s of MAV I open-loop flight through the CLI (issue 13's speed target: <= 0.1 s wall, output
# included, at the accuracy of RK4 at 10 us). Each integrator: best of 3 wall times of
#   flapsim mav cases/mav/mav1_open_loop.yaml --set time.end=1s ...
# (10 001 output rows), and its largest error over the output samples against RK4 at 2.5 us:
# the body attitude (first Euler set, wrapped) and position.
#   bench/mav_cli_flight.sh [build/bin/flapsim]
set -euo pipefail
B=${1:-build/bin/flapsim}
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # NAME ARGS...: best of 3 wall times, seconds
  local name=$1 best=1e9
  shift
  for _ in 1 2 3; do
    local t0 t1
    t0=$(date +%s.%N)
    "$B" mav cases/mav/mav1_open_loop.yaml --set time.end=1s "$@" --quiet --out "$out/$name"
    t1=$(date +%s.%N)
    best=$(python3 -c "print(min($best, $t1 - $t0))")
  done
  echo "$name $best" >>"$out/times"
}
"$B" mav cases/mav/mav1_open_loop.yaml --set time.end=1s --set time.dt=2.5us --quiet --out "$out/reference"
run startup-1ms --set time.end=1ms
run rk4-10us
run rk4-20us --set time.dt=20us
run dopri5-1e-10 --set time.integrator=dopri5 --set time.rtol=1e-10 --set time.atol=1e-12
run dopri5-1e-9 --set time.integrator=dopri5 --set time.rtol=1e-9 --set time.atol=1e-11
run dopri5-1e-8 --set time.integrator=dopri5 --set time.rtol=1e-8 --set time.atol=1e-10
run dopri5-1e-7 --set time.integrator=dopri5 --set time.rtol=1e-7 --set time.atol=1e-9
run dopri5-1e-6 --set time.integrator=dopri5 --set time.rtol=1e-6 --set time.atol=1e-8
/usr/bin/python3 - "$out" <<'PY'
import sys, numpy as np
out = sys.argv[1]
def load(name):
    return np.genfromtxt(f"{out}/{name}/timeseries.csv", delimiter=",", names=True)
ref = load("reference")
print(f"{'integrator':14s} {'wall [s]':>9s} {'attitude err [rad]':>19s} {'position err [m]':>17s}")
for line in open(f"{out}/times"):
    name, wall = line.split()
    if name.startswith("startup"):
        print(f"{name:14s} {float(wall):9.3f}   (start-up, case, 11 rows)")
        continue
    r = load(name)
    att = max(np.max(np.abs(np.angle(np.exp(1j * (r[c] - ref[c]))))) for c in ("roll_brad", "pitch_brad", "yaw_brad"))
    pos = max(np.max(np.abs(r[c] - ref[c])) for c in ("x_bm", "y_bm", "z_bm"))
    print(f"{name:14s} {float(wall):9.3f} {att:19.2e} {pos:17.2e}")
PY
