#!/usr/bin/python3
"""Time in the ParaView hand-off: a series and a keyframed movie, against ParaView itself.

series_vs_paraview.py VISLAB [WORKDIR]:
1. `vislab convert` of a VTK .series (three .npy frames at the uneven times 0, 0.5 and 2, spacing 1 x 1.25 x 1.5,
   an origin away from 0) into a .pvd: ParaView's own PVD reader (pvd_info.py under pvbatch) must find the three
   times, and at each the extent, the world bounds and the value range numpy gives for that frame.
2. `vislab paraview-export` of a session that orbits the camera over that series (the frames at equal shares of the
   1.2 s), `pvbatch view.py --animate`: each of ParaView's frames against `vislab animate`'s frame of the same time,
   silhouettes (pixels brighter than 8/255) with IoU >= 0.97 and the mean colour over them within 2/255 (the TF
   reaches past frame 0's largest value: ParaView's Show and ColorBy rescale TF points given before them). The ball
   moves from frame to frame and the camera turns, so a frame off by one time step or one camera key fails: checked
   by holding each lab frame against ParaView's next one (IoU must fall below 0.9).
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
work = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp())
here = os.path.dirname(os.path.abspath(__file__))
os.makedirs(work, exist_ok=True)
failures = []


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"FAILED: {' '.join(cmd)}\n{r.stdout}{r.stderr}")
    return r.stdout


def expect(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


# 1. The .pvd writer against ParaView's reader.
times, spacing, origin = [0.0, 0.5, 2.0], (1.0, 1.25, 1.5), (-7.0, 3.0, 11.0)
z, y, x = np.mgrid[0:20, 0:24, 0:28]  # (z, y, x): 28 x 24 x 20 voxels
frames = []
for k in range(3):
    r = np.sqrt((x - 6.0 - 7.0 * k) ** 2 + (y - 12.0) ** 2 + (z - 10.0) ** 2)
    f = (np.clip(8.0 - r, 0.0, 8.0) * (25.0 + 10.0 * k)).astype(np.float32)
    np.save(os.path.join(work, f"ball_{k}.npy"), f)
    frames.append(f)
with open(os.path.join(work, "balls.series"), "w") as f:
    json.dump({"file-series-version": "1.0", "files": [{"name": f"ball_{k}.npy", "time": t} for k, t in enumerate(times)]}, f)
pvd = os.path.join(work, "balls.pvd")
run([vislab, "convert", os.path.join(work, "balls.series"), pvd, "--spacing", ",".join(map(str, spacing)), "--origin",
     ",".join(map(str, origin))])
out = run(["pvbatch", os.path.join(here, "pvd_info.py"), pvd])
info = json.loads(next(line for line in out.splitlines() if line.startswith("PVD-INFO "))[len("PVD-INFO "):])
expect(info["times"] == times, f"ParaView reads the .pvd's times {info['times']} (written {times})")
for k, (f, got) in enumerate(zip(frames, info["frames"])):
    nz, ny, nx = f.shape
    bounds = [origin[0], origin[0] + (nx - 1) * spacing[0], origin[1], origin[1] + (ny - 1) * spacing[1], origin[2],
              origin[2] + (nz - 1) * spacing[2]]
    expect(got["extent"] == [0, nx - 1, 0, ny - 1, 0, nz - 1], f"frame {k}: extent {got['extent']}")
    expect(np.allclose(got["bounds"], bounds, atol=1e-5), f"frame {k}: bounds {got['bounds']} (numpy {bounds})")
    expect(got["range"] is not None and np.allclose(got["range"], [f.min(), f.max()], rtol=1e-6),
           f"frame {k}: range {got['range']} (numpy [{f.min()}, {f.max()}])")

# 2. The movie: an orbit over the series, ParaView's SaveAnimation against vislab animate.
session = os.path.join(work, "orbit.json")
with open(session, "w") as f:
    json.dump({"view": "volume",
               "raycaster": {"volume": pvd, "mode": "composite", "elevation": 20,
                             "tf": [[0, 0, 0, 0, 0], [100, 1, 0.6, 0.2, 0.3], [270, 1, 1, 1, 0.8]]},
               "animation": {"tracks": [{"key": "raycaster.azimuth",
                                         "keys": [{"t": 0, "value": 0}, {"t": 1.2, "value": 360}]}]}}, f)
FPS, SIZE, N = "5", "200x200", 6
export, lab, pv = (os.path.join(work, d) for d in ("movie", "movie_lab", "movie_pv"))
run([vislab, "paraview-export", "--session", session, "--out", export, "--size", SIZE, "--fps", FPS])
run([vislab, "animate", "--session", session, "--fps", FPS, "--size", SIZE, "--out", lab + "/"])
run(["pvbatch", os.path.join(export, "view.py"), "--animate", os.path.join(pv, "frame.png")])


def rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float64) / 255.0


def compare(a, b):
    sa, sb = a.max(axis=2) > 8 / 255, b.max(axis=2) > 8 / 255
    union = sa | sb
    return (sa & sb).sum() / max(union.sum(), 1), np.abs(a[union].mean(axis=0) - b[union].mean(axis=0)).max() * 255


ours = [rgb(os.path.join(lab, f"frame_{k:04d}.png")) for k in range(N)]
theirs = [rgb(os.path.join(pv, f"frame.{k:04d}.png")) for k in range(N)]
expect(len(os.listdir(pv)) == N, f"SaveAnimation wrote {len(os.listdir(pv))} frames ({N})")
for k in range(N):
    iou, mean = compare(ours[k], theirs[k])
    expect(iou >= 0.97 and mean <= 2, f"movie frame {k}: silhouette IoU {iou:.4f} (>= 0.97), mean colour {mean:.2f}/255 (<= 2)")
    if k + 1 < N:
        off, _ = compare(ours[k], theirs[k + 1])
        expect(off < 0.9, f"movie frame {k} against ParaView's frame {k + 1}: IoU {off:.4f} (< 0.9: the test can fail)")
sys.exit(1 if failures else 0)
