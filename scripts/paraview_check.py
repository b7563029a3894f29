#!/usr/bin/env pvpython
"""Opens flapsim run directories in ParaView (its own PVD/VTU readers, not ours) and checks what
a user would look at: every block's .pvd loads, every time step updates, the cell arrays are
there with one value per cell and no NaN.

    pvpython scripts/paraview_check.py RUN_DIR [RUN_DIR ...]

ParaView is not a build or test dependency (Debian's python3-paraview is about 300 MB); this
script is run by hand after `apt-get install python3-paraview` (docs/performance.md, "ParaView").
Exit status 1 and a line per problem if anything fails to load.
"""
import glob
import math
import os
import sys

from paraview import servermanager
from paraview.simple import PVDReader, UpdatePipeline, MergeBlocks


def check_pvd(path):
    problems = []
    # Distinct times: ParaView shows datasets of one time together (stacked), not as a series.
    import xml.etree.ElementTree as ET
    stamps = [d.get("timestep") for d in ET.parse(path).getroot().iter("DataSet")]
    if len(set(stamps)) != len(stamps):
        problems.append(f"{path}: repeated timestep values {stamps}")
    reader = PVDReader(FileName=path)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    names = list(reader.CellData.keys())
    merged = MergeBlocks(Input=reader)
    for t in times:
        UpdatePipeline(time=t, proxy=merged)
        data = servermanager.Fetch(merged)
        n = data.GetNumberOfCells()
        if n == 0:
            problems.append(f"{path} t={t}: no cells")
            continue
        cd = data.GetCellData()
        for i in range(cd.GetNumberOfArrays()):
            a = cd.GetArray(i)
            if a.GetNumberOfTuples() != n:
                problems.append(f"{path} t={t}: array {a.GetName()} has {a.GetNumberOfTuples()} tuples for {n} cells")
            for c in range(a.GetNumberOfComponents()):
                lo, hi = a.GetRange(c)
                if not (math.isfinite(lo) and math.isfinite(hi)):
                    problems.append(f"{path} t={t}: array {a.GetName()} component {c} not finite")
    print(f"{path}: {len(times)} time step(s), {n} cells, cell arrays {', '.join(names)}")
    return problems


def main(dirs):
    problems = []
    count = 0
    for d in dirs:
        files = sorted(glob.glob(os.path.join(d, "*.pvd")))
        if not files:
            problems.append(f"{d}: no .pvd files")
        for f in files:
            problems += check_pvd(f)
            count += 1
    for p in problems:
        print("problem:", p)
    print(f"{count} .pvd file(s) opened in ParaView {servermanager.vtkSMProxyManager.GetParaViewSourceVersion()}, "
          f"{len(problems)} problem(s)")
    return 1 if problems or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
