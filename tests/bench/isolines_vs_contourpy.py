#!/usr/bin/python3
"""Isoline extraction on a 1024 x 1024 float field with 10 levels: vislab (segments, linear
interpolation, `vislab isolines --repeat`) against contourpy's serial generator (Debian's
python3-contourpy), side by side in one run. Prints both medians and the ratio.

Usage: tests/bench/isolines_vs_contourpy.py [build/bin/vislab]
Installs python3-contourpy and python3-numpy with apt-get when they are missing.
"""
import os, re, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ensure  # noqa: E402

ensure("numpy", "python3-numpy")
ensure("contourpy", "python3-contourpy")
import numpy as np
import contourpy

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
n, count, repeats = 1024, 10, 7
y, x = np.mgrid[0:n, 0:n] / n
rng = np.random.default_rng(1)
z = (np.sin(12 * x) * np.cos(9 * y) + 0.5 * np.sin(31 * (x + y)) + 0.05 * rng.standard_normal((n, n))).astype(np.float32)
levels = np.linspace(float(z.min()), float(z.max()), count)

with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "field.npy")
    np.save(path, z)
    out = subprocess.run([vislab, "isolines", path, "--count", str(count), "--range", "%r,%r" % (levels[0], levels[-1]),
                          "--interp", "linear", "--out", os.path.join(d, "iso.json"), "--repeat", str(repeats)],
                         check=True, capture_output=True, text=True).stdout
    ours = float(re.search(r"median ([0-9.]+) ms", out).group(1))

gen = contourpy.contour_generator(z=z.astype(np.float64), name="serial", line_type="SeparateCode", corner_mask=False)
times = []
for _ in range(repeats):
    t0 = time.perf_counter()
    for lv in levels:
        gen.lines(lv)
    times.append((time.perf_counter() - t0) * 1000)
theirs = float(np.median(times))
print(f"isolines 1024x1024, {count} levels: vislab {ours:.1f} ms, contourpy serial {theirs:.1f} ms, "
      f"ratio {theirs / ours:.2f}x (contourpy {contourpy.__version__})")
