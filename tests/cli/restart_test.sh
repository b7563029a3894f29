#!/usr/bin/env bash
# Restart files end to end (tests/cli/CMakeLists.txt, cli.cfd_restart_*, cli.fsi_*restart*). The
# cfd modes run the moving overset cylinder, coarse (40 steps of 0.25 s, about a second):
#   restart_test.sh equal   FLAPSIM CASE TMP: a run stopped at step 20 and restarted equals the
#                                              uninterrupted run (forces.csv and the last fields, bit for bit)
#   restart_test.sh sigkill FLAPSIM CASE TMP: killed with SIGKILL at a random moment, restarted, it equals
#                                              the uninterrupted run, and lost at most one checkpoint interval
#   restart_test.sh sigint  FLAPSIM CASE TMP: SIGINT stops it with status 130, an "interrupted" summary
#                                              and a restart file at the step it reached; the restart equals
#                                              the uninterrupted run to the linear solvers' tolerance
#   restart_test.sh fsi FLAPSIM CASE TMP KEY CUT END [--set ...]: a coupled run (flapsim fsi) ended at
#                                              KEY=CUT and restarted to KEY=END equals the run to END
#                                              (timeseries.csv and forces.csv, bit for bit)
#   restart_test.sh fsi-sigint FLAPSIM CASE TMP [--set ...]: a coupled run stopped by SIGINT (status 130,
#                                              "interrupted") and restarted equals the uninterrupted run
set -euo pipefail
mode=$1 flapsim=$2 case=$3 tmp=$4
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "restart_test: $*" >&2; exit 1; }

# interrupt_when_stepping SUBCOMMAND ARGS...: runs `flapsim SUBCOMMAND CASE ARGS... --out TMP/cut`
# in the background, sends SIGINT once it is stepping (the handler is installed with the first
# step, so not before: poll), and checks the exit status 130 and the "interrupted" summary.
interrupt_when_stepping() {
  local status
  set +e
  # A simple command, so that $! is flapsim's own pid (a function would run in a subshell).
  "$flapsim" "$1" "$case" "${@:2}" --out "$tmp/cut" 2>"$tmp/stderr" &
  local pid=$!
  # Poll often: the run must still be stepping when the signal arrives (a coarse poll once
  # let a 30-step run finish first on a fast machine, so the shipped tests run 40-120 steps).
  for _ in $(seq 3000); do
    [ -f "$tmp/cut/residuals.csv" ] && [ "$(wc -l <"$tmp/cut/residuals.csv")" -ge 3 ] && break
    sleep 0.02
  done
  kill -INT $pid
  wait $pid
  status=$?
  set -e
  [ $status -eq 130 ] || fail "exit status $status after SIGINT (expected 130): $(cat "$tmp/stderr")"
  grep -q "stopped by SIGINT after step .*continue with --restart" "$tmp/stderr" || fail "message: $(cat "$tmp/stderr")"
  grep -q '"status": "interrupted"' "$tmp/cut/summary.json" || fail "summary.json is not 'interrupted'"
}

case $mode in
  fsi-sigint)
    shift 4
    "$flapsim" fsi "$case" "$@" -q --out "$tmp/whole"
    interrupt_when_stepping fsi "$@" -q
    "$flapsim" fsi "$case" "$@" -q --restart "$tmp/cut"
    # A SIGINT checkpoint falls between the cadence's, where the linear solvers' reused AMG
    # hierarchy of the run that went on cannot be restored: equal to their tolerance (4e-9 seen).
    for f in timeseries.csv forces.csv; do
      "$here/compare_csv.py" "$tmp/whole/$f" "$tmp/cut/$f" 1e-6
    done
    exit 0
    ;;
  fsi)
    key=$5 cut=$6 end=$7
    shift 7
    "$flapsim" fsi "$case" "$@" -q --set "$key=$end" --out "$tmp/whole"
    "$flapsim" fsi "$case" "$@" -q --set "$key=$cut" --out "$tmp/cut"
    "$flapsim" fsi "$case" "$@" -q --set "$key=$end" --restart "$tmp/cut"
    for f in timeseries.csv forces.csv; do
      cmp -s "$tmp/whole/$f" "$tmp/cut/$f" || fail "$f differs from the uninterrupted run's"
    done
    grep -q '"restarted_at_step"' "$tmp/cut/summary.json" || fail "no restarted_at_step"
    exit 0
    ;;
esac

every=4
# Coarse, with an overlap of three background cells (a thinner one chains donors and diverges).
common=(--set "blocks.background.generate.cells=[48, 24]" --set blocks.cylinder.generate.n_around=32
        --set blocks.cylinder.generate.n_radial=8 --set blocks.cylinder.generate.growth=1.2
        --set blocks.cylinder.transition_width=0.1m --set time.step=0.25s --set checkpoint.every=$every --quiet)
# LAUNCH (environment): a launcher for every run, e.g. "mpirun -np 2" (the 2-rank restart test).
read -r -a launch <<<"${LAUNCH:-}"
run() { "${launch[@]}" "$flapsim" cfd "$case" "${common[@]}" "$@"; }
same() {  # the restarted run's files against the uninterrupted one's
  cmp -s "$tmp/whole/forces.csv" "$tmp/cut/forces.csv" || fail "forces.csv differs from the uninterrupted run's"
  cmp -s "$tmp/whole/fields/cylinder_000040.vtu" "$tmp/cut/fields/cylinder_000040.vtu" ||
    fail "the last cylinder fields differ"
  cmp -s "$tmp/whole/fields/background_000040.vtu" "$tmp/cut/fields/background_000040.vtu" ||
    fail "the last background fields differ"
  # Everything but the timings (the last two columns) of residuals.csv.
  diff -q <(cut -d, -f1-10 "$tmp/whole/residuals.csv") <(cut -d, -f1-10 "$tmp/cut/residuals.csv") >/dev/null ||
    fail "residuals.csv differs"
}
run --set time.end=10s --out "$tmp/whole"
case $mode in
  equal)
    run --set time.end=5s --out "$tmp/cut"
    run --set time.end=10s --restart "$tmp/cut"
    same
    grep -q '"restarted_at_step": 20' "$tmp/cut/summary.json" || fail "summary.json does not say where it restarted"
    ;;
  sigkill)
    common=("${common[@]/checkpoint.every=$every/checkpoint.every=1}")
    "$flapsim" cfd "$case" "${common[@]}" --set time.end=10s --out "$tmp/cut" &
    pid=$!
    sleep "$(( RANDOM % 2 )).$(( RANDOM % 10 ))"  # 0-1.9 s into a run of about 1.2 s (or past it)
    kill -KILL $pid 2>/dev/null || true
    wait $pid 2>/dev/null || true
    done_steps=0
    # Rows after the header (a file killed before its header was flushed has none).
    [ -s "$tmp/cut/residuals.csv" ] && done_steps=$(( $(wc -l <"$tmp/cut/residuals.csv") - 1 ))
    [ "$done_steps" -ge 0 ] || done_steps=0
    if [ ! -f "$tmp/cut/checkpoint.h5" ]; then
      # Killed before the first checkpoint: at most that one step is lost; nothing to restart.
      [ "$done_steps" -le 1 ] || fail "no checkpoint after $done_steps steps"
      echo "killed after $done_steps steps, before the first checkpoint"
      exit 0
    fi
    [ ! -e "$tmp/cut/checkpoint.h5.tmp" ] || echo "(killed while writing a checkpoint: the last one is intact)"
    run --set time.end=10s --out "$tmp/whole1"
    run --set time.end=10s --restart "$tmp/cut"
    at=$(sed -n 's/.*"restarted_at_step": \([0-9]*\).*/\1/p' "$tmp/cut/summary.json")
    at=${at:-0}
    [ $(( done_steps - at )) -le 1 ] || fail "killed after $done_steps steps, restarted at step $at: lost more than a checkpoint interval"
    cmp -s "$tmp/whole1/forces.csv" "$tmp/cut/forces.csv" || fail "forces.csv differs from the uninterrupted run's (killed after $done_steps steps, restarted at $at)"
    echo "killed after $done_steps steps, restarted at step $at"
    ;;
  sigint)
    interrupt_when_stepping cfd "${common[@]}" --set time.end=10s
    run --set time.end=10s --restart "$tmp/cut"
    # Between the cadence's checkpoints: equal to the linear solvers' tolerance (see fsi-sigint).
    "$here/compare_csv.py" "$tmp/whole/forces.csv" "$tmp/cut/forces.csv" 1e-6
    ;;
  *) fail "unknown mode $mode" ;;
esac
