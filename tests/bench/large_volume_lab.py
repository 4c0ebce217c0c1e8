#!/usr/bin/python3
"""A 1024^3 uint16 volume (2 GiB of voxels, generated) in the lab: loading it, the first shaded picture, and
dragging it, with the peak memory of each run (/usr/bin/time -v).

1. `vislab --session S --frames 3 --screenshot` with Phong-shaded compositing: the wall time from the start to the
   finished first picture (the offline frames wait for the load, the gradients and the full-resolution render) and
   the peak resident set.
2. tests/bench/drag_fps.py on the same volume (Phong): the renders made while XTEST drags the view.
Needs about 3 GiB of memory (the uint16 voxels 2 GiB, the skip bound's 256^3 cells, the 256^3 drag preview; past
2^24 voxels Phong differentiates the voxels instead of storing 12 GiB of gradients) and a display: xvfb-run -a -s "-screen 0 1280x720x24" tests/bench/large_volume_lab.py [build/bin/vislab]
"""
import json, os, re, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ensure, write_nrrd_slabs  # noqa: E402

ensure("numpy", "python3-numpy")
import numpy as np  # noqa: E402

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
N = 1024
path = os.path.join(tempfile.gettempdir(), f"vislab_bench_mr{N}.nrrd")


def mr_slab(zz, xx, yy, rng):
    """An MRI-like slab of a head: 'skin', a 'bone' shell and folded 'brain' values, with noise."""
    r = np.sqrt((xx / 0.8) ** 2 + (yy / 0.9) ** 2 + (zz / 0.85) ** 2)
    s = np.where(r < 1.0, 300.0, 20.0).astype(np.float32)
    s[(r > 0.88) & (r < 0.94)] = 2400.0
    brain = r < 0.86
    s[brain] = 900.0 + 300.0 * np.sin(18 * xx[brain] + 11 * zz) * np.cos(14 * yy[brain])
    return s + rng.normal(0, 25, xx.shape).astype(np.float32)


def timed(cmd, env):
    r = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True, env=env)
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([0-9.]+)", r.stderr)
    seconds = float(wall.group(1) or 0) * 3600 + float(wall.group(2)) * 60 + float(wall.group(3))
    peak = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr).group(1)) / 2**20
    return r, seconds, peak


write_nrrd_slabs(path, N, "ushort", "<u2", "0.25 0.25 0.25", mr_slab)
env = dict(os.environ, VISLAB_NO_AUTOSAVE="1", VISLAB_FRAME_STATS="1")
session = {"view": "volume", "raycaster": {"volume": path, "mode": "composite", "shading": "phong"}}
with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
    json.dump(session, f)
shot = os.path.join(tempfile.gettempdir(), "vislab_bench_mr1024.png")
r, seconds, peak = timed([vislab, "--session", f.name, "--frames", "3", "--size", "1280x720", "--screenshot", shot], env)
os.unlink(f.name)
if r.returncode != 0:
    sys.exit(f"error: the lab exited {r.returncode}: {r.stdout[-400:]}{r.stderr[-400:]}")
print(f"{N}^3 uint16 ({N**3 * 2 / 2**30:.0f} GiB of voxels), Phong-shaded compositing, 1280 x 720 lab: first picture "
      f"after {seconds:.1f} s, peak {peak:.1f} GiB ({shot})")
r, seconds, peak = timed([os.path.join(os.path.dirname(os.path.abspath(__file__)), "drag_fps.py"), vislab, "30", path,
                          "phong"], env)
print(r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr[-400:])
print(f"  (the whole dragging run: {seconds:.1f} s, peak {peak:.1f} GiB)")
