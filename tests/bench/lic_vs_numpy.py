#!/usr/bin/python3
"""vislab lic against a plain LIC written with numpy, in one run, on the same field and noise: the smoke's velocity
at 512 x 512 (vislab smoke --field velocity), a box kernel of 20 cells each way in RK2 steps of one cell (vislab's
default) over the normalised field; vislab also with half-cell steps. The numpy side is the textbook algorithm (Cabral and Leedom 1993: every pixel walks its own
line, all pixels in lockstep as arrays); vislab reuses lines (Stalling and Hege 1995) and traces eight at once.
Prints the median time of each (computation only: vislab's --repeat, numpy's call), their ratio, the 30 ms goal,
and how alike the two pictures are (Pearson correlation; the fast LIC averages several lines per pixel, so they
agree closely but not exactly). The noise both use is vislab's: the LIC of a field that stands still is the noise.

Usage: tests/bench/lic_vs_numpy.py [build/bin/vislab] [ROUNDS]"""
import os, re, statistics, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ensure

ensure("numpy", "python3-numpy")
import numpy as np

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 15
N, LENGTH, STEP = 512, 20.0, 1.0
tmp = tempfile.mkdtemp(prefix="vislab_lic_")
field, zero, noise_out, out = (os.path.join(tmp, f) for f in ("vel.npy", "zero.npy", "noise.npy", "lic.npy"))
subprocess.run([vislab, "smoke", "--dim", str(N), "--steps", "50", "--field", "velocity", "--out", field], check=True)
np.save(zero, np.zeros((N, N, 2), np.float32))
subprocess.run([vislab, "lic", zero, "--out", noise_out], check=True, capture_output=True)
noise = np.load(noise_out).astype(np.float64)

def ours_ms(step):
    r = subprocess.run([vislab, "lic", field, "--length", str(LENGTH), "--step", str(step), "--repeat", str(rounds),
                        "--out", out], check=True, capture_output=True, text=True)
    return float(re.search(r"median ([0-9.]+) ms", r.stdout).group(1))


half_ms = ours_ms(0.5)
full_ms = ours_ms(STEP)
ours = np.load(out).astype(np.float64)

v = np.load(field).astype(np.float64)
length = np.hypot(v[..., 0], v[..., 1])
unit = np.where(length[..., None] > 1e-12, v / np.maximum(length, 1e-300)[..., None], 0.0)


def directions(px, py):
    """Bilinear samples of the normalised field at the periodic positions (px, py) (x along columns)."""
    fx, fy = np.floor(px), np.floor(py)
    ax, ay = (px - fx)[..., None], (py - fy)[..., None]
    x0, y0 = fx.astype(np.int64) % N, fy.astype(np.int64) % N
    x1, y1 = (x0 + 1) % N, (y0 + 1) % N
    lower = unit[y0, x0] * (1 - ax) + unit[y0, x1] * ax
    upper = unit[y1, x0] * (1 - ax) + unit[y1, x1] * ax
    return lower * (1 - ay) + upper * ay


def plain_lic():
    ys, xs = np.mgrid[0:N, 0:N].astype(np.float64)
    total, count = noise.copy(), np.ones((N, N))
    k = int(np.ceil(LENGTH / STEP))
    for sign in (-1.0, 1.0):
        px, py = xs.copy(), ys.copy()
        alive = np.ones((N, N), bool)
        for _ in range(k):
            d1 = directions(px, py)
            d2 = directions(px + 0.5 * STEP * sign * d1[..., 0], py + 0.5 * STEP * sign * d1[..., 1])
            alive &= (d2[..., 0] != 0) | (d2[..., 1] != 0)
            px = np.where(alive, px + STEP * sign * d2[..., 0], px)
            py = np.where(alive, py + STEP * sign * d2[..., 1], py)
            cx, cy = np.floor(px + 0.5).astype(np.int64) % N, np.floor(py + 0.5).astype(np.int64) % N
            total += np.where(alive, noise[cy, cx], 0.0)
            count += alive
    return total / count


times = []
for _ in range(3):
    t0 = time.perf_counter()
    ref = plain_lic()
    times.append((time.perf_counter() - t0) * 1000)
ref_ms = statistics.median(times)
corr = np.corrcoef(ours.ravel(), ref.ravel())[0, 1]
print(f"LIC {N} x {N}, kernel {LENGTH:g} cells each way, steps of {STEP} cells, smoke velocity, 2 threads")
print(f"  vislab lic  {full_ms:8.1f} ms (median of {rounds}; goal: under 30 ms); with --step 0.5: {half_ms:.1f} ms")
print(f"  numpy plain {ref_ms:8.1f} ms (median of 3)   ratio {ref_ms / full_ms:6.1f}x")
print(f"  pictures: correlation {corr:.3f}, mean |difference| {np.abs(ours - ref).mean():.4f}")
