#!/usr/bin/env python3
"""Schaefer & Turek (1996) benchmark 2D-2: runs cases/cfd/schaefer_turek_2d2.yaml (or reads a run
directory of it), takes the last `--periods` lift periods of forces.csv and prints the Strouhal
number, c_D,max and c_L,max against the published intervals (tests/data/schaefer_turek_1996_2d2.csv).
Not part of CI (about 20 minutes at the case's 2.5 ms step on one core of the development machine).

    scripts/schaefer_turek_2d2.py [--flapsim build/bin/flapsim] [--run runs/st2d2] [--dt 2.5ms] [--read-only]
"""
import argparse
import csv
import json
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CASE = ROOT / "cases/cfd/schaefer_turek_2d2.yaml"
DATA = ROOT / "tests/data/schaefer_turek_1996_2d2.csv"
D, U_MEAN = 0.1, 1.0


def intervals():
    out = {}
    for row in csv.reader(line for line in open(DATA) if not line.startswith("#")):
        if row[2]:
            out[row[0]] = (float(row[2]), float(row[3]))
    return out


def shedding(run_dir, periods):
    rows = list(csv.DictReader(open(run_dir / "forces.csv")))
    t = [float(r["time[s]"]) for r in rows]
    cd = [float(r["channel/cylinder_cd[1]"]) for r in rows]
    cl = [float(r["channel/cylinder_cl[1]"]) for r in rows]
    up = [t[i - 1] + (t[i] - t[i - 1]) * (-cl[i - 1]) / (cl[i] - cl[i - 1])
          for i in range(1, len(t)) if cl[i - 1] < 0.0 <= cl[i]]
    if len(up) < periods + 1:
        raise SystemExit(f"{run_dir}: only {len(up)} lift up-crossings; the flow is not periodic yet")
    t0, t1 = up[-periods - 1], up[-1]
    f = periods / (t1 - t0)
    window = [i for i, ti in enumerate(t) if t0 <= ti <= t1]
    return {"strouhal_number": D * f / U_MEAN, "max_drag_coefficient": max(cd[i] for i in window),
            "max_lift_coefficient": max(cl[i] for i in window), "window": (t0, t1),
            "period_spread": max(b - a for a, b in zip(up[-periods - 1:], up[-periods:])) -
            min(b - a for a, b in zip(up[-periods - 1:], up[-periods:]))}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--flapsim", default=str(ROOT / "build/bin/flapsim"))
    ap.add_argument("--run", type=Path, default=ROOT / "runs/st2d2")
    ap.add_argument("--dt", default="2.5ms")
    ap.add_argument("--periods", type=int, default=4)
    ap.add_argument("--read-only", action="store_true", help="analyse an existing run")
    a = ap.parse_args()
    if not a.read_only:
        subprocess.run([a.flapsim, "cfd", str(CASE), "--out", str(a.run), "-q", "--set", f"time.step={a.dt}"],
                       check=True)
    r = shedding(a.run, a.periods)
    summary = json.loads((a.run / "summary.json").read_text())
    print(f"{a.run}: {summary['steps']} steps, {summary.get('steps_not_converged', '?')} stopped at the "
          f"outer-iteration cap, {summary['wall_time_s']:.0f} s; window {r['window'][0]:.3f}-{r['window'][1]:.3f} s, "
          f"period spread {r['period_spread']:.2e} s")
    ok = True
    for k, (lo, hi) in intervals().items():
        inside = lo <= r[k] <= hi
        ok = ok and inside
        print(f"  {k:22s} {r[k]:.4f}   published [{lo}, {hi}]  {'inside' if inside else 'OUTSIDE'}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
