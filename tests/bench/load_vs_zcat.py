#!/usr/bin/python3
"""Loading a 512^3 16-bit volume (256 MiB): `vislab info` (reads, decodes to float32, finds the range)
against the bare cost of the data, side by side in one run: reading the raw file (cat) and inflating
the gzip payload (gzip -dc). Files are made here (a ramp pattern) in a temporary folder.

Usage: tests/bench/load_vs_zcat.py [build/bin/vislab]
"""
import gzip, os, statistics, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ensure  # noqa: E402

ensure("numpy", "python3-numpy")
import numpy as np

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"

def median_time(cmd, n=3, shell=False):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, shell=shell, stdout=subprocess.DEVNULL)
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)

with tempfile.TemporaryDirectory() as d:
    n = 512
    z, y, x = np.ogrid[0:n, 0:n, 0:n]
    raw = ((x * 7 + y * 3 + z * 5) % 4096).astype(np.int16).tobytes()
    hdr = b"NRRD0004\ntype: short\ndimension: 3\nsizes: 512 512 512\nendian: little\nencoding: %s\n\n"
    rawp, gzp, payload = os.path.join(d, "raw.nrrd"), os.path.join(d, "gz.nrrd"), os.path.join(d, "payload.gz")
    open(rawp, "wb").write(hdr % b"raw" + raw)
    comp = gzip.compress(raw, 1)
    open(gzp, "wb").write(hdr % b"gzip" + comp)
    open(payload, "wb").write(comp)
    t_cat = median_time(f"cat {rawp} > /dev/null", shell=True)
    t_raw = median_time([vislab, "info", rawp])
    t_zcat = median_time(f"gzip -dc {payload} > /dev/null", shell=True)
    t_gz = median_time([vislab, "info", gzp])
print(f"512^3 int16 NRRD: raw: vislab {t_raw:.2f} s (cat {t_cat:.2f} s, page cache); "
      f"gzip: vislab {t_gz:.2f} s vs gzip -dc {t_zcat:.2f} s = {t_gz / t_zcat:.2f}x")
