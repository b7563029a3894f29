#!/usr/bin/env python3
"""The MAV I wing flapping in 3D with the active kinematics of Sec. 2.3.3 (dtheta = 0.5 pi): runs
(or reads) the CFD case cases/cfd/mav1_wing_flapping_3d.yaml and its QS side
cases/wing/active_half_pi.yaml over the same time, and writes the vertical force (lift) and the
stroke-direction force of both, side by side, with the means over the window, to
<run>/qs_vs_cfd.png and <run>/qs_vs_cfd.json. In the CFD case's axes x is vertical (lift) and z
the stroke direction at mid-stroke. Not part of CI: one cycle (200 steps on 85 k cells) takes
about half an hour on one core.

    scripts/mav1_wing_flapping_3d.py [--flapsim build/bin/flapsim] [--run runs/mav1_flap3d]
                                     [--end 10ms] [--window 5e-3 10e-3] [--read-only]
"""
import argparse
import csv
import json
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CFD_CASE = ROOT / "cases/cfd/mav1_wing_flapping_3d.yaml"
QS_CASE = ROOT / "cases/wing/active_half_pi.yaml"


def column(rows, name):
    return [float(r[name]) for r in rows]


def mean_over(t, y, t0, t1):
    """Trapezoidal mean of y over [t0, t1] (the samples inside)."""
    pts = [(a, b) for a, b in zip(t, y) if t0 - 1e-12 <= a <= t1 + 1e-12]
    if len(pts) < 2:
        return float("nan")
    area = sum(0.5 * (pts[i + 1][0] - pts[i][0]) * (pts[i + 1][1] + pts[i][1]) for i in range(len(pts) - 1))
    return area / (pts[-1][0] - pts[0][0])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flapsim", default=str(ROOT / "build/bin/flapsim"))
    ap.add_argument("--run", default="runs/mav1_flap3d")
    ap.add_argument("--end", default="10ms", help="CFD end time (a case quantity)")
    ap.add_argument("--window", nargs=2, type=float, default=[5e-3, 10e-3], help="averaging window [s]")
    ap.add_argument("--read-only", action="store_true", help="read existing run directories")
    args = ap.parse_args()
    run = Path(args.run)
    qs_dir = run / "qs"
    if not args.read_only:
        subprocess.run([args.flapsim, "cfd", str(CFD_CASE), "--out", str(run), "--set", f"time.end={args.end}"], check=True)
        subprocess.run([args.flapsim, "wing", str(QS_CASE), "--out", str(qs_dir), "--set", "time.cycles=2", "-q"], check=True)
    cfd = list(csv.DictReader(open(run / "forces.csv")))
    qs = list(csv.DictReader(open(qs_dir / "timeseries.csv")))
    t_c = column(cfd, "time[s]")
    lift_c, stroke_c = column(cfd, "wing/wall_total_fx[N]"), column(cfd, "wing/wall_total_fz[N]")
    t_q = column(qs, "t[s]")
    lift_q = column(qs, "lift[N]")
    t0, t1 = args.window
    t1 = min(t1, t_c[-1])
    result = {
        "window_s": [t0, t1],
        "cfd_mean_lift_mN": 1e3 * mean_over(t_c, lift_c, t0, t1),
        "qs_mean_lift_mN": 1e3 * mean_over(t_q, lift_q, t0, t1),
        "cfd_lift_range_mN": [1e3 * min(lift_c), 1e3 * max(lift_c)],
        "qs_lift_range_mN": [1e3 * min(lift_q), 1e3 * max(lift_q)],
        "cfd_stroke_force_range_mN": [1e3 * min(stroke_c), 1e3 * max(stroke_c)],
    }
    (run / "qs_vs_cfd.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot([1e3 * t for t in t_c], [1e3 * f for f in lift_c], label="CFD lift (vertical force)")
    ax.plot([1e3 * t for t in t_q if t <= t_c[-1]], [1e3 * f for t, f in zip(t_q, lift_q) if t <= t_c[-1]],
            "--", label="QS lift (P2)")
    ax.axvspan(1e3 * t0, 1e3 * t1, color="0.9", zorder=0)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("force [mN]")
    ax.set_title("MAV I wing, active kinematics (Sec. 2.3.3, dtheta = 0.5 pi)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(run / "qs_vs_cfd.png", dpi=150)


if __name__ == "__main__":
    main()
