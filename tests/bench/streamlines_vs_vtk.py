#!/usr/bin/python3
"""vislab streamlines against VTK's vtkStreamTracer in one run, on the same field, seeds, integrator and step:
1000 seeds x 500 RK4 steps of 0.2 cells (arc length) over the smoke's velocity (256 x 256, vislab smoke
--field velocity). Prints the median time of each (computation only: vislab's --repeat, VTK's Update), their
ratio, and how far the lines of the two are apart (the largest distance between corresponding points over the
first 50 lines). Installs python3-vtk9 when it is missing.

Usage: tests/bench/streamlines_vs_vtk.py [build/bin/vislab] [ROUNDS]"""
import os, re, statistics, subprocess, sys, tempfile, time, json

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ensure

ensure("vtk", "python3-vtk9")
ensure("numpy", "python3-numpy")
import numpy as np
import vtk
from vtk.util import numpy_support

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
tmp = tempfile.mkdtemp(prefix="vislab_streamlines_")
field = os.path.join(tmp, "vel.npy")
subprocess.run([vislab, "smoke", "--dim", "256", "--steps", "200", "--field", "velocity", "--out", field], check=True)
v = np.load(field)  # (H, W, 2)
h, w = v.shape[:2]
# The seeds of grid:40x25: cell centres of an even partition of [0, w - 1] x [0, h - 1].
seeds = [((i + 0.5) * (w - 1) / 40, (j + 0.5) * (h - 1) / 25) for j in range(25) for i in range(40)]
common = ["--integrator", "rk4", "--step", "0.2", "--max-steps", "500", "--max-length", "1e9",
          "--terminal-speed", "1e-12"]

out = os.path.join(tmp, "lines.json")
r = subprocess.run([vislab, "streamlines", field, "--seeds", "grid:40x25", *common, "--out", out, "--repeat",
                    str(rounds)], check=True, capture_output=True, text=True)
ours_ms = float(re.search(r"median ([0-9.]+) ms", r.stdout).group(1))
ours = json.load(open(out))["streamlines"]

img = vtk.vtkImageData()
img.SetDimensions(w, h, 1)
img.SetSpacing(1, 1, 1)
img.SetOrigin(0, 0, 0)
vec = np.zeros((h * w, 3), dtype=np.float64)
vec[:, :2] = v.reshape(-1, 2)
arr = numpy_support.numpy_to_vtk(vec, deep=1)
arr.SetName("velocity")
img.GetPointData().SetVectors(arr)
pts = vtk.vtkPoints()
for x, y in seeds:
    pts.InsertNextPoint(x, y, 0.0)
src = vtk.vtkPolyData()
src.SetPoints(pts)
tracer = vtk.vtkStreamTracer()
tracer.SetInputData(img)
tracer.SetSourceData(src)
tracer.SetIntegratorTypeToRungeKutta4()
tracer.SetIntegrationStepUnit(vtk.vtkStreamTracer.LENGTH_UNIT)
tracer.SetInitialIntegrationStep(0.2)
tracer.SetMaximumNumberOfSteps(500)
tracer.SetMaximumPropagation(1e9)
tracer.SetTerminalSpeed(1e-12)
tracer.SetIntegrationDirectionToForward()
tracer.SetComputeVorticity(False)
times = []
for _ in range(rounds):
    tracer.Modified()
    t0 = time.perf_counter()
    tracer.Update()
    times.append(1000 * (time.perf_counter() - t0))
vtk_ms = statistics.median(times)

# The lines side by side: VTK's output keeps each line's seed in the "SeedIds" cell array.
poly = tracer.GetOutput()
seed_ids = numpy_support.vtk_to_numpy(poly.GetCellData().GetArray("SeedIds"))
coords = numpy_support.vtk_to_numpy(poly.GetPoints().GetData())
worst = 0.0
for cell in range(poly.GetNumberOfCells()):
    sid = int(seed_ids[cell])
    if sid >= 50:
        continue
    ids = poly.GetCell(cell).GetPointIds()
    theirs = np.array([coords[ids.GetId(k)][:2] for k in range(ids.GetNumberOfIds())])
    mine = np.array(ours[sid]["points"])
    n = min(len(theirs), len(mine)) - 1  # VTK clips its last step to the border; compare the steps before it
    if n > 0:
        worst = max(worst, float(np.max(np.linalg.norm(theirs[:n] - mine[:n], axis=1))))
print(f"streamlines, 1000 seeds x 500 RK4 steps of 0.2 on {w} x {h}: vislab {ours_ms:.1f} ms, "
      f"vtkStreamTracer {vtk_ms:.1f} ms, ratio vtk / vislab {vtk_ms / ours_ms:.2f}; "
      f"largest distance between the two's points (first 50 lines) {worst:.2e} cells")
