#!/usr/bin/env python3
"""Grid and time-step study of the small-amplitude oscillating cylinder (Stokes 1851, Wang 1968):
runs cases/cfd/oscillating_cylinder_stokes.yaml on three grids (each halving the cell sizes:
twice the cells around and radially, the square root of the radial growth) and two time steps,
fits C_a and k' of F = -rho pi a^2 (C_a du/dt + k' omega u) over the last period, and prints
them against Wang's expansion with the observed orders. Not part of CI (about 10 minutes).

    scripts/oscillating_cylinder_study.py [--flapsim build/bin/flapsim] [--out runs/oscillating-cylinder-study]
"""
import argparse
import csv
import math
import subprocess
from pathlib import Path

CASE = Path(__file__).resolve().parent.parent / "cases/cfd/oscillating_cylinder_stokes.yaml"
RHO, A_CYL, AMP, FREQ = 1000.0, 0.01, 0.5e-3, 1.0  # the case's values


def wang(beta):
    q = 1.0 / math.sqrt(math.pi * beta)
    return 1 + 4 * q + q ** 3, 4 * q + 4 * q * q - q ** 3


def coefficients(run_dir):
    rows = list(csv.DictReader(open(run_dir / "forces.csv")))
    t = [float(r["time[s]"]) for r in rows]
    f = [float(r["cylinder/wall_total_fx[N/m]"]) for r in rows]
    w = 2 * math.pi * FREQ
    t_end = t[-1]
    fu = fa = uu = aa = 0.0
    for ti, fi in zip(t, f):
        if ti <= t_end - 1.0 / FREQ + 1e-9:
            continue
        u, du = AMP * w * math.sin(w * ti), AMP * w * w * math.cos(w * ti)
        fu, fa, uu, aa = fu + fi * u, fa + fi * du, uu + u * u, aa + du * du
    m = RHO * math.pi * A_CYL ** 2
    return -fa / aa / m, -fu / uu / (m * w)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--flapsim", default="build/bin/flapsim")
    p.add_argument("--out", type=Path, default=Path("runs/oscillating-cylinder-study"))
    args = p.parse_args()
    grids = [("coarse", 32, 37, 1.08 ** 2), ("base", 64, 73, 1.08), ("fine", 128, 145, 1.08 ** 0.5)]
    runs = [(name, n_a, n_r, g, "10 ms") for name, n_a, n_r, g in grids] + [("base, T/200", 64, 73, 1.08, "5 ms")]
    ca_ref, k_ref = wang(0.02 ** 2 * FREQ / 4e-7)
    print(f"Wang (beta = 1000): C_a = {ca_ref:.5f}, k' = {k_ref:.5f}")
    print("| run | cells | dt | C_a | error | k' | error |")
    print("|---|---|---|---|---|---|---|")
    errors = {}
    for name, n_a, n_r, g, dt in runs:
        out = args.out / name.replace(", ", "-").replace("/", "")
        subprocess.run([args.flapsim, "cfd", str(CASE), "--out", str(out), "-q",
                        f"--set=blocks.cylinder.generate.n_around={n_a}",
                        f"--set=blocks.cylinder.generate.n_radial={n_r}",
                        f"--set=blocks.cylinder.generate.growth={g:.10f}", f"--set=time.step={dt}"], check=True)
        ca, k = coefficients(out)
        errors[name] = (ca - ca_ref, k - k_ref)
        print(f"| {name} | {n_a * n_r} | {dt} | {ca:.5f} | {100 * (ca / ca_ref - 1):+.2f} % | {k:.5f} | "
              f"{100 * (k / k_ref - 1):+.1f} % |")
    for i, label in ((0, "C_a"), (1, "k'")):
        e = [abs(errors[n][i]) for n in ("coarse", "base", "fine")]
        if min(e) > 0:
            print(f"observed order of {label}: {math.log2(e[0] / e[1]):.2f} (coarse/base), "
                  f"{math.log2(e[1] / e[2]):.2f} (base/fine)")


if __name__ == "__main__":
    main()
