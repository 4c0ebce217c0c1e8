#!/usr/bin/python3
"""Two builds of vislab side by side in one run, alternating, so both see the same load of a shared machine:
the CPU ray caster (MIP, unshaded and Phong-shaded compositing on the MRI head ch2.nii.gz, 512 x 512, the
settings of raycast_vs_vtk.py), the smoke solver, a filter and marching squares. Prints the median of each
side over the rounds and the median of the per-round ratios after / before (below 1: the second is faster).

Usage: tests/bench/before_after.py BEFORE_BIN AFTER_BIN [ROUNDS [PREFIX]]   (PREFIX: only the cases named so)
(a before build: git worktree add /tmp/before <commit> && cmake -S /tmp/before -B /tmp/before/build
 -DCMAKE_BUILD_TYPE=Release && cmake --build /tmp/before/build --target vislab). Installs mricron-data when
the head is missing; the stent cases run where raycast_vs_vtk.py has written its stent."""
import os, re, statistics, subprocess, sys, tempfile

HEAD = "/usr/share/mricron/templates/ch2.nii.gz"
if not os.path.exists(HEAD):
    subprocess.run(["apt-get", "install", "-y", "-qq", "mricron-data"], check=True)
before, after = sys.argv[1], sys.argv[2]
ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 7
ONLY = sys.argv[4] if len(sys.argv) > 4 else ""
tmp = tempfile.mkdtemp(prefix="vislab_before_after_")
field = os.path.join(tmp, "rho.npy")
subprocess.run([after, "smoke", "--dim", "512", "--steps", "100", "--out", field], check=True, capture_output=True)
STENT = "/tmp/vislab_bench_stent.vti"
render = ["render", HEAD, "--size", "512x512", "--azimuth", "30", "--elevation", "20", "--step", "1", "--interp",
          "linear", "--out", os.path.join(tmp, "x.png"), "--repeat", "5"]
CASES = {
    "render mip": render + ["--mode", "mip"],
    "render composite": render + ["--mode", "composite"],
    "render phong": render + ["--mode", "composite", "--shading", "phong"],
    "render iso": render + ["--mode", "iso", "--iso", "80", "--shading", "phong"],  # castRay's scalar path
    "render mida": render + ["--mode", "mida"],
    # The anisotropic stent CT raycast_vs_vtk.py writes (where it has run): 0.5 x 0.5 x 1.5 mm voxels.
    "stent mip": ["render", STENT] + render[2:] + ["--mode", "mip"],
    "stent composite": ["render", STENT] + render[2:] + ["--mode", "composite"],
    "stent phong": ["render", STENT] + render[2:] + ["--mode", "composite", "--shading", "phong"],
    "smoke 256": ["smoke", "--dim", "256", "--steps", "20", "--out", os.path.join(tmp, "s.npy"), "--repeat", "5"],
    "filter gaussian": ["filter", field, "--op", "gaussian", "--out", os.path.join(tmp, "g.npy"), "--repeat", "20"],
    "isolines 16": ["isolines", field, "--count", "16", "--out", os.path.join(tmp, "l.json"), "--repeat", "20"],
}


def median_ms(binary, args):
    out = subprocess.run([binary] + args, check=True, capture_output=True, text=True,
                         env=dict(os.environ, TBB_NUM_THREADS="2")).stdout
    return float(re.search(r"median ([0-9.]+) ms", out).group(1))


print(f"{ROUNDS} alternating rounds; before = {before}, after = {after}")
for name, args in CASES.items():
    if not name.startswith(ONLY) or (name.startswith("stent") and not os.path.exists(STENT)):
        continue
    a, b = [], []
    for _ in range(ROUNDS):
        a.append(median_ms(before, args))
        b.append(median_ms(after, args))
    ratio = statistics.median([y / x for x, y in zip(a, b)])
    print(f"  {name:17s} before {statistics.median(a):8.2f} ms   after {statistics.median(b):8.2f} ms   "
          f"after / before {ratio:5.3f}")
