#!/usr/bin/python3
"""The ParaView hand-off end to end: vislab paraview-export, then pvbatch on the script, against the lab's render.

export_vs_paraview.py VISLAB [WORKDIR]: on an anisotropic, offset phantom (spacing 1 x 1.25 x 1.5, origin away from
0) exports a MIP and a compositing session, runs each view.py with pvbatch under the current display, and compares
with `vislab render --session` of the same session: silhouettes (pixels brighter than 8/255) agree with IoU >= 0.97
and the mean colour over them differs by at most 8/255 per channel. Then the compositing view as a 2-piece .pvti
under `mpiexec -n 2 pvbatch` must give the 1-process picture within 2/255 (mean absolute difference per channel).
pvbatch needs ParaView's Python modules on PYTHONPATH (make test-paraview unpacks them).
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

vislab = os.path.abspath(sys.argv[1])
work = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp()
os.makedirs(work, exist_ok=True)
SIZE = "320x320"


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"FAILED: {' '.join(cmd)}\n{r.stdout}{r.stderr}")
    return r.stdout


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float64) / 255.0


def compare(lab, pv):
    a, b = rgb(lab), rgb(pv)
    sa, sb = a.max(axis=2) > 8 / 255, b.max(axis=2) > 8 / 255
    union = sa | sb
    iou = (sa & sb).sum() / max(union.sum(), 1)
    mean = np.abs(a[union].mean(axis=0) - b[union].mean(axis=0)) * 255
    return iou, mean


volume = os.path.join(work, "phantom.nrrd")
run([vislab, "convert", "builtin:shepp-logan:96", volume, "--spacing", "1,1.25,1.5", "--origin", "-40,25,60"])
sessions = {
    "mip": {"mode": "mip", "azimuth": 35, "elevation": 20},
    "composite": {"mode": "composite", "azimuth": -50, "elevation": 30,
                  "tf": [[0.0, 0, 0, 0, 0], [0.25, 0.9, 0.5, 0.2, 0.02], [1.0, 1, 1, 0.8, 0.3]]},
}
failures = []
for name, rc in sessions.items():
    path = os.path.join(work, f"{name}.json")
    with open(path, "w") as f:
        json.dump({"view": "volume", "raycaster": dict(volume=volume, **rc)}, f)
    out = os.path.join(work, name)
    run([vislab, "paraview-export", "--session", path, "--out", out, "--size", SIZE])
    run([vislab, "render", "--session", path, "--size", SIZE, "--out", os.path.join(out, "lab.png")])
    run(["pvbatch", os.path.join(out, "view.py"), "--screenshot", os.path.join(out, "paraview.png")])
    iou, mean = compare(os.path.join(out, "lab.png"), os.path.join(out, "paraview.png"))
    print(f"{name}: silhouette IoU {iou:.4f}, mean colour difference {mean.max():.2f}/255 "
          f"(r g b {mean[0]:.2f} {mean[1]:.2f} {mean[2]:.2f})")
    if iou < 0.97 or mean.max() > 8:
        failures.append(f"{name}: IoU {iou:.4f} (>= 0.97), mean colour {mean.max():.2f}/255 (<= 8)")

# The compositing view in 2 pieces on 2 MPI ranks against one process on one file.
pieces = os.path.join(work, "pieces")
run([vislab, "paraview-export", "--session", os.path.join(work, "composite.json"), "--out", pieces, "--pieces", "2",
     "--size", SIZE])
# Idle ranks yield the processor: two busy-polling ranks on a 2-core machine with Xvfb beside them slow each other.
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1",
           OMPI_MCA_mpi_yield_when_idle="1")
mpi = ["mpiexec", "-n", "2", "-x", "DISPLAY", "-x", "XAUTHORITY", "pvbatch", os.path.join(pieces, "view.py"), "--screenshot",
       os.path.join(pieces, "paraview_mpi2.png")]
# One run: the aborts (a rank's "bad X server connection", SIGABRT) and hangs (both ranks in a barrier) this check
# once retried came from Xvfb resetting itself between two programs; the Makefile starts it with -noreset. A run that
# still fails or hangs fails the check with what the ranks printed.
try:
    r = subprocess.run(mpi, capture_output=True, text=True, env=env, timeout=240)
except subprocess.TimeoutExpired as e:
    sys.exit(f"FAILED: mpiexec -n 2 pvbatch: no picture after 240 s\n{str(e.stderr or '')[-800:]}")
if r.returncode != 0:
    sys.exit(f"FAILED: mpiexec -n 2 pvbatch: exit {r.returncode}\n{r.stderr[-800:]}")
one, two = rgb(os.path.join(work, "composite", "paraview.png")), rgb(os.path.join(pieces, "paraview_mpi2.png"))
diff = np.abs(one - two)
mad, mx = diff.reshape(-1, 3).mean(axis=0).max() * 255, diff.max() * 255
print(f"mpiexec -n 2 on 2 pieces vs 1 process: mean absolute difference {mad:.3f}/255, largest {mx:.1f}/255")
if mad > 2:
    failures.append(f"2 ranks: mean absolute difference {mad:.3f}/255 (<= 2)")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
