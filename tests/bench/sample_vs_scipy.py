#!/usr/bin/python3
"""`vislab sample` of 10^7 random trilinear points in a CT volume against scipy.ndimage.map_coordinates
(order 1, Debian's python3-scipy) on the same data, side by side in one run; also checks that both give
the same values. The volume: the built-in CT phantom at 256 x 256 x 192.

Usage: tests/bench/sample_vs_scipy.py [build/bin/vislab] [points]
"""
import os, re, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ensure  # noqa: E402

ensure("numpy", "python3-numpy")
ensure("scipy", "python3-scipy")
import numpy as np
from scipy import ndimage

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
m = int(sys.argv[2]) if len(sys.argv) > 2 else 10_000_000
with tempfile.TemporaryDirectory() as d:
    vol = os.path.join(d, "ct.npy")
    subprocess.run([vislab, "convert", "builtin:ct-phantom:256", vol], check=True)
    data = np.load(vol)  # (Z, Y, X)
    rng = np.random.default_rng(7)
    pts = np.stack([rng.uniform(0, data.shape[2] - 1, m), rng.uniform(0, data.shape[1] - 1, m),
                    rng.uniform(0, data.shape[0] - 1, m)], axis=1).astype(np.float32)
    pp = os.path.join(d, "p.npy")
    np.save(pp, pts)
    out = os.path.join(d, "v.npy")
    t = subprocess.run([vislab, "sample", vol, "--points", pp, "--interp", "linear", "--out", out, "--repeat", "3"],
                       check=True, capture_output=True, text=True).stdout
    ours = float(re.search(r"median ([0-9.]+) ms", t).group(1))
    mine = np.load(out)
    coords = np.stack([pts[:, 2], pts[:, 1], pts[:, 0]])  # map_coordinates wants (z, y, x)
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        ref = ndimage.map_coordinates(data, coords, order=1, mode="constant", cval=0.0)
        times.append((time.perf_counter() - t0) * 1000)
    theirs = float(np.median(times))
    err = float(np.max(np.abs(mine - ref)))
print(f"sample {m} trilinear points in {data.shape[::-1]}: vislab {ours:.0f} ms, scipy map_coordinates {theirs:.0f} ms, "
      f"ratio {theirs / ours:.1f}x, max |difference| {err:.2e}")
# Both interpolate in float; allow float32 rounding relative to the data's magnitude.
sys.exit(0 if err <= 1e-5 * max(1.0, float(np.abs(data).max())) else 1)
