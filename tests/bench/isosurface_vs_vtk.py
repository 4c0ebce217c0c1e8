#!/usr/bin/python3
"""Iso-surface extraction, vislab against VTK 9.1's vtkFlyingEdges3D (Debian's python3-vtk9, its TBB backend on
both cores), side by side in one run (issue: >= 2x, the same triangle count within 1%).

Volumes: the MRI head ch2.nii.gz (mricron-data) at 60, and the generated 512^3 int16 CT of the scale work (air
-1000, soft tissue near 40, a bone shell near 1200, noise; tests/bench/large_volume_vs_vtk.py's) at 400, its bone.
Both sides time the extraction alone, on the volume in memory, with gradient normals: vislab `isosurface
--repeat N` prints its median (the extraction after the read), the VTK side runs vtkFlyingEdges3D (ComputeNormals
on, scalars off) N + 1 times and takes the median of the last N. Rounds alternate the two sides.

Usage: tests/bench/isosurface_vs_vtk.py [build/bin/vislab [ROUNDS [--no-ct]]]
"""
import os, re, statistics, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ct_slab, ensure, write_nrrd_slabs  # noqa: E402

ensure("vtk", "python3-vtk9")
ensure("numpy", "python3-numpy")

args = [a for a in sys.argv[1:] if not a.startswith("--")]
vislab = args[0] if args else "build/bin/vislab"
rounds = int(args[1]) if len(args) > 1 else 3
REPEAT = 5
HEAD = "/usr/share/mricron/templates/ch2.nii.gz"
if not os.path.exists(HEAD):
    subprocess.run(["apt-get", "install", "-y", "-qq", "mricron-data"], check=True)


VTK_SCRIPT = r'''
import statistics, sys, time
import vtk
path, value, repeat = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
sys.path.insert(0, sys.argv[4])
from benchlib import vtk_ct_reader
if path.endswith(".nrrd"):  # the generated raw NRRD
    reader = vtk_ct_reader(vtk, path, int(sys.argv[5]), int(sys.argv[6]))
else:
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(path)
reader.Update()
image = reader.GetOutput()
times = []
for _ in range(repeat + 1):
    fe = vtk.vtkFlyingEdges3D()
    fe.SetInputData(image)
    fe.SetValue(0, value)
    fe.ComputeNormalsOn(); fe.ComputeScalarsOff(); fe.ComputeGradientsOff()
    t = time.perf_counter(); fe.Update(); times.append(time.perf_counter() - t)
out = fe.GetOutput()
print(f"flyingedges {1000 * statistics.median(times[1:]):.3f} ms {out.GetNumberOfPolys()} triangles {out.GetNumberOfPoints()} points")
'''


def run_vislab(path, value):
    out = subprocess.run([vislab, "isosurface", path, "--value", str(value), "--out",
                          os.path.join(tempfile.gettempdir(), "vislab_bench_iso.ply"), "--repeat", str(REPEAT)],
                         check=True, capture_output=True, text=True).stdout
    ms = float(re.search(r"isosurface: median ([\d.]+) ms", out).group(1))
    tris = int(re.search(r"(\d+) triangles", out).group(1))
    return ms, tris


def run_vtk(path, value, extra):
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
        f.write(VTK_SCRIPT)
    here = os.path.dirname(os.path.abspath(__file__))
    out = subprocess.run(["/usr/bin/python3", f.name, path, str(value), str(REPEAT), here, *extra], check=True,
                         capture_output=True, text=True).stdout
    os.unlink(f.name)
    m = re.search(r"flyingedges ([\d.]+) ms (\d+) triangles", out)
    return float(m.group(1)), int(m.group(2))


cases = [("ch2.nii.gz (181 x 217 x 181 uint8) at 60", HEAD, 60, [])]
if "--no-ct" not in sys.argv:
    ct = write_nrrd_slabs(os.path.join(tempfile.gettempdir(), "vislab_bench_ct512.nrrd"), 512, "short", "<i2",
                          "0.5 0.5 1.25", ct_slab)
    with open(ct, "rb") as f:
        header = f.read(4096).index(b"\n\n") + 2
    cases.append(("CT 512^3 int16 at 400", ct, 400, ["512", str(header)]))
for name, path, value, extra in cases:
    ours, theirs = [], []
    for _ in range(rounds):
        ours.append(run_vislab(path, value))
        theirs.append(run_vtk(path, value, extra))
    a, b = statistics.median(m for m, _ in ours), statistics.median(m for m, _ in theirs)
    ta, tb = ours[0][1], theirs[0][1]
    print(f"{name}: vislab {' / '.join(f'{m:.1f}' for m, _ in ours)} ms, vtkFlyingEdges3D "
          f"{' / '.join(f'{m:.1f}' for m, _ in theirs)} ms: {b / a:.2f}x; triangles {ta} vs {tb} "
          f"({100 * (ta - tb) / tb:+.3f}%)")
