#!/usr/bin/env bash
# Cost per time step and cell of OpenFOAM's icoFoam against flapsim's flow solver on the same
# lid-driven cavity mesh and time step, side by side (issue 5's speed target). The icoFoam case
# is its cavity tutorial scaled to N x N cells: L = 0.1 m, lid 1 m/s, nu = 0.01 m^2/s,
# dt = 0.5 (L / N) / 1 m/s (Courant 0.5), PISO with 2 correctors, p by PCG/DIC to 1e-6 and U by
# smoothSolver to 1e-5 (the tutorial's fvSolution). flapsim runs the same mesh, step and
# tolerances with 2 and 3 SIMPLE outer iterations per step (bench/bench_cfd.cpp, CavityStep).
#
# Installs Debian's `openfoam` package (v1912) if it is missing: run it by hand, never in CI.
#   bench/openfoam_cavity.sh [BUILD_DIR]      (default: build; needs flapsim_bench_cfd built)
set -euo pipefail
BUILD=${1:-build}
SIZES=(128 256)
STEPS=60    # icoFoam steps per run; the first 10 are not timed
WARM=10

if ! command -v icoFoam >/dev/null; then
  echo "openfoam_cavity: installing Debian's openfoam package"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends openfoam
fi

# OpenFOAM's applications look up etc/controlDict through its environment.
if [ -z "${WM_PROJECT_DIR:-}" ] && [ -f /usr/share/openfoam/etc/bashrc ]; then
  set +eu
  # shellcheck disable=SC1091
  source /usr/share/openfoam/etc/bashrc
  set -eu
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/openfoam_cavity.XXXXXX")
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT

header() {  # FoamFile header of a dictionary: class, object
  cat <<EOF
FoamFile { version 2.0; format ascii; class $1; object $2; }
EOF
}

make_case() {  # dir N dt
  local d=$1 n=$2 dt=$3
  mkdir -p "$d/system" "$d/constant" "$d/0"
  { header dictionary blockMeshDict; cat <<EOF
convertToMeters 0.1;
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 0.1) (1 0 0.1) (1 1 0.1) (0 1 0.1));
blocks (hex (0 1 2 3 4 5 6 7) ($n $n 1) simpleGrading (1 1 1));
boundary (
  movingWall { type wall; faces ((3 7 6 2)); }
  fixedWalls { type wall; faces ((0 4 7 3) (2 6 5 1) (1 5 4 0)); }
  frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
EOF
  } > "$d/system/blockMeshDict"
  { header dictionary controlDict; cat <<EOF
application icoFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime $(awk "BEGIN{print $dt*$STEPS}"); deltaT $dt; writeControl timeStep; writeInterval 100000;
purgeWrite 0; writeFormat ascii; writePrecision 6; writeCompression off; timeFormat general;
timePrecision 6; runTimeModifiable false;
EOF
  } > "$d/system/controlDict"
  { header dictionary fvSchemes; cat <<EOF
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; grad(p) Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear orthogonal; }
interpolationSchemes { default linear; }
snGradSchemes { default orthogonal; }
EOF
  } > "$d/system/fvSchemes"
  { header dictionary fvSolution; cat <<EOF
solvers {
  p { solver PCG; preconditioner DIC; tolerance 1e-06; relTol 0.05; }
  pFinal { \$p; relTol 0; }
  U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
EOF
  } > "$d/system/fvSolution"
  { header dictionary transportProperties; echo "nu 0.01;"; } > "$d/constant/transportProperties"
  { header volVectorField U; cat <<EOF
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField {
  movingWall { type fixedValue; value uniform (1 0 0); }
  fixedWalls { type noSlip; }
  frontAndBack { type empty; }
}
EOF
  } > "$d/0/U"
  { header volScalarField p; cat <<EOF
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField {
  movingWall { type zeroGradient; }
  fixedWalls { type zeroGradient; }
  frontAndBack { type empty; }
}
EOF
  } > "$d/0/p"
}

echo "icoFoam (OpenFOAM $(dpkg-query -W -f='${Version}' openfoam 2>/dev/null || echo '?')), one core:"
declare -A foam_us
for n in "${SIZES[@]}"; do
  dt=$(awk "BEGIN{print 0.5*0.1/$n}")
  d="$work/cavity$n"
  make_case "$d" "$n" "$dt"
  (cd "$d" && blockMesh > log.blockMesh 2>&1 && icoFoam > log.icoFoam 2>&1)
  # ExecutionTime after each step: time the steps after the warm-up.
  us=$(grep '^ExecutionTime' "$d/log.icoFoam" | awk -v w=$WARM -v n=$n '
    { t[NR] = $3 } END { steps = NR - w; printf "%.3f", 1e6 * (t[NR] - t[w]) / steps / (n * n) }')
  foam_us[$n]=$us
  echo "  ${n}x${n}: ${us} us per cell and step"
done

echo "flapsim (same meshes, steps and tolerances):"
"$BUILD/bench/flapsim_bench_cfd" --benchmark_filter='CavityStep' --benchmark_format=csv 2>/dev/null |
  awk -F, 'NR > 1 && $1 ~ /CavityStep/ { print }' > "$work/flapsim.csv"
while IFS=, read -r name _ _ _ _ _ _ _ _ _ bytes us; do
  name=${name//\"/}
  n=$(echo "$name" | cut -d/ -f2)
  outer=$(echo "$name" | cut -d/ -f3)
  reuse=$(echo "$name" | cut -d/ -f4)
  correctors=$(echo "$name" | cut -d/ -f5)
  us=$(awk -v s="$us" 'BEGIN{printf "%.3f", s * 1e6}')  # the counter is in seconds in CSV
  ratio=$(awk -v a="$us" -v b="${foam_us[$n]}" 'BEGIN{printf "%.2f", a / b}')
  echo "  ${n}x${n}, ${outer} outer iteration(s) x ${correctors} pressure corrector(s), ${reuse} pressure solve(s) per AMG setup: ${us} us per cell and step (${ratio}x icoFoam)"
done < "$work/flapsim.csv"
