#!/usr/bin/python3
"""A keyframed movie, made by vislab and by ParaView 5.11's pvbatch, side by side in one run.

animate_vs_pvbatch.py VISLAB [ROUNDS]: the MRI head (mricron's ch2.nii.gz), compositing with Phong (the course TF
and material), the camera orbiting 360 degrees over 30 frames at 512 x 512. `vislab paraview-export` writes the same
movie as ParaView data and view.py; then, in alternating rounds, the wall time of `vislab animate --out frames/`
(CPU) and of `pvbatch view.py --animate frames/frame.png` (SaveAnimation), each a whole run as a user starts it
(reading the volume and ParaView's start-up included). Prints the medians and their ratio. Checked on the way:
vislab's frames 0, 15 and 29 equal `vislab render --session` of `animate --print-session K` within 1/255, and
ParaView's frames show the same view (silhouette IoU against ours). Needs pvbatch (apt-get install paraview) and
ParaView's Python modules on PYTHONPATH (make test-paraview unpacks them into build/paraview-python); run it under
xvfb-run.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from PIL import Image

vislab = os.path.abspath(sys.argv[1])
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
head = "/usr/share/mricron/templates/ch2.nii.gz"
work = tempfile.mkdtemp(prefix="animate_vs_pvbatch_")
FPS, SECONDS, SIZE, N = 25, 1.2, "512x512", 30


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"FAILED: {' '.join(cmd)}\n{r.stdout}{r.stderr}")
    return r.stdout


def timed(cmd):
    t0 = time.perf_counter()
    run(cmd)
    return time.perf_counter() - t0


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float64) / 255.0


session = os.path.join(work, "orbit.json")
with open(session, "w") as f:
    json.dump({"view": "volume", "raycaster": {"volume": head, "mode": "composite", "shading": "phong", "elevation": 15},
               "animation": {"tracks": [{"key": "raycaster.azimuth",
                                         "keys": [{"t": 0, "value": 0}, {"t": SECONDS, "value": 360}]}]}}, f)
export = os.path.join(work, "paraview")
run([vislab, "paraview-export", "--session", session, "--out", export, "--size", SIZE, "--fps", str(FPS)])
ours, theirs = [], []
for r in range(rounds):
    lab, pv = os.path.join(work, f"lab{r}"), os.path.join(work, f"pv{r}")
    ours.append(timed([vislab, "animate", "--session", session, "--fps", str(FPS), "--size", SIZE, "--backend", "cpu",
                       "--out", lab + "/"]))
    theirs.append(timed(["pvbatch", os.path.join(export, "view.py"), "--animate", os.path.join(pv, "frame.png")]))
    print(f"round {r + 1}: vislab animate {ours[-1]:.2f} s, pvbatch SaveAnimation {theirs[-1]:.2f} s")

worst = 0.0
for k in (0, N // 2, N - 1):
    still = os.path.join(work, f"still_{k}")
    with open(still + ".json", "w") as f:
        f.write(run([vislab, "animate", "--session", session, "--fps", str(FPS), "--print-session", str(k)]))
    run([vislab, "render", "--session", still + ".json", "--size", SIZE, "--backend", "cpu", "--out", still + ".png"])
    worst = max(worst, np.abs(rgb(still + ".png") - rgb(os.path.join(work, "lab0", f"frame_{k:04d}.png"))).max() * 255)
ious = []
for k in range(N):
    a, b = rgb(os.path.join(work, "lab0", f"frame_{k:04d}.png")), rgb(os.path.join(work, "pv0", f"frame.{k:04d}.png"))
    sa, sb = a.max(axis=2) > 8 / 255, b.max(axis=2) > 8 / 255
    ious.append((sa & sb).sum() / max((sa | sb).sum(), 1))
mo, mt = statistics.median(ours), statistics.median(theirs)
print(f"{N} frames {SIZE}, compositing + Phong, orbit: vislab animate {mo:.2f} s ({mo / N * 1000:.0f} ms a frame), "
      f"pvbatch {mt:.2f} s ({mt / N * 1000:.0f} ms a frame): {mt / mo:.2f}x (medians of {rounds} rounds)")
print(f"vislab frames against their stills: largest difference {worst:.2f}/255 (<= 1)")
print(f"ParaView's frames against ours: silhouette IoU {min(ious):.4f} .. {max(ious):.4f}")
sys.exit(0 if worst <= 1.0 else 1)
