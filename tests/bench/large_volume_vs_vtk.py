#!/usr/bin/python3
"""Time to the first picture and peak memory on a CT-sized volume, vislab against VTK 9.1's
vtkFixedPointVolumeRayCastMapper (Debian's python3-vtk9), side by side in one run.

The volume is generated: 512^3 int16 (256 MiB of voxels), 0.5 x 0.5 x 1.25 mm, CT-like values (air -1000, a body
ellipsoid of soft tissue near 40, a skull-like bone shell near 1200, some noise), as an uncompressed NRRD that both
sides read from disk. Each side is one process, started fresh and measured by /usr/bin/time -v (wall time and the
peak resident set, VmHWM): vislab `render` writes the picture; the VTK script reads the same file with vtkNrrdReader,
renders one 512 x 512 frame offscreen and prints when it finished (its "first frame"), then renders REPEAT more for
the per-frame median. Same world camera (position, focal point, view up, 60 degree view angle), sample distance one
smallest spacing, trilinear, 2 threads, VTK's image given vislab's origin and spacing, the course transfer function over [0, max]; MIP, unshaded and Phong-shaded
compositing. The MRI head (ch2.nii.gz of mricron-data) is measured the same way unless --no-head.

Usage: xvfb-run -a tests/bench/large_volume_vs_vtk.py [build/bin/vislab] [--size N] [--no-head] [--modes mip,...]
"""
import json, math, os, re, statistics, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import ct_slab, ensure, write_nrrd_slabs  # noqa: E402

ensure("vtk", "python3-vtk9")
ensure("numpy", "python3-numpy")

args = [a for a in sys.argv[1:] if not a.startswith("--")]
vislab = args[0] if args else "build/bin/vislab"
N = int(sys.argv[sys.argv.index("--size") + 1]) if "--size" in sys.argv else 512
modes = sys.argv[sys.argv.index("--modes") + 1].split(",") if "--modes" in sys.argv else ["mip", "composite", "phong"]
W = H = 512
AZ, EL, REPEAT = 30.0, 20.0, 3
HEAD = "/usr/share/mricron/templates/ch2.nii.gz"


VTK_SCRIPT = r'''
import math, statistics, sys, time
t_start = time.perf_counter()
import vtk
sys.path.insert(0, sys.argv[12])
from benchlib import vtk_ct_reader, vtk_volume_property
path, mode, W, H, repeat = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
pos, focal = [float(x) for x in sys.argv[6].split(",")], [float(x) for x in sys.argv[7].split(",")]
if path.endswith(".nrrd"):  # the generated raw NRRD
    reader = vtk_ct_reader(vtk, path, int(sys.argv[8]), int(sys.argv[9]))
else:
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(path)
change = vtk.vtkImageChangeInformation()  # the world vislab uses: its origin and spacing (vislab info --json)
change.SetInputConnection(reader.GetOutputPort())
change.SetOutputOrigin(*[float(x) for x in sys.argv[10].split(",")])
change.SetOutputSpacing(*[float(x) for x in sys.argv[11].split(",")])
change.Update()
img = change.GetOutput()
hi = img.GetScalarRange()[1]
hmin = min(img.GetSpacing())
mapper = vtk.vtkFixedPointVolumeRayCastMapper()
mapper.SetInputConnection(change.GetOutputPort())
mapper.SetNumberOfThreads(2)
mapper.AutoAdjustSampleDistancesOff()
mapper.SetSampleDistance(hmin)
mapper.SetImageSampleDistance(1.0)
mapper.SetBlendModeToMaximumIntensity() if mode == "mip" else mapper.SetBlendModeToComposite()
prop = vtk_volume_property(vtk, mode, hi, hmin)
vol = vtk.vtkVolume(); vol.SetMapper(mapper); vol.SetProperty(prop)
ren = vtk.vtkRenderer(); ren.AddVolume(vol)
win = vtk.vtkRenderWindow(); win.SetOffScreenRendering(1); win.AddRenderer(ren); win.SetSize(W, H)
cam = ren.GetActiveCamera()
cam.SetFocalPoint(*focal); cam.SetPosition(*pos); cam.SetViewUp(0, 0, 1); cam.SetViewAngle(60)
ren.ResetCameraClippingRange()
win.Render(); win.WaitForCompletion()
print("first %.1f ms" % ((time.perf_counter() - t_start) * 1000), flush=True)
times = []
for k in range(repeat):
    cam.Azimuth(0.01)
    t0 = time.perf_counter(); win.Render(); win.WaitForCompletion(); times.append((time.perf_counter() - t0) * 1000)
print("median %.1f ms" % statistics.median(times))
'''


def timed(cmd):
    """Runs cmd under /usr/bin/time -v: (stdout, wall seconds, peak resident MiB)."""
    env = dict(os.environ, TBB_NUM_THREADS="2", VISLAB_NO_AUTOSAVE="1")
    r = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise SystemExit(f"error: {' '.join(cmd[:3])}: exit {r.returncode}: {r.stderr[-600:]}")
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([0-9.]+)", r.stderr)
    seconds = float(wall.group(1) or 0) * 3600 + float(wall.group(2)) * 60 + float(wall.group(3))
    peak = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr).group(1)) / 1024.0
    return r.stdout, seconds, peak


def camera(path):
    info = json.loads(subprocess.run([vislab, "info", "--json", path], check=True, capture_output=True,
                                     text=True).stdout)
    a, e = math.radians(AZ), math.radians(EL)
    fwd = (-math.sin(a) * math.cos(e), math.cos(a) * math.cos(e), -math.sin(e))
    sp, org, dims = info["spacing"], info["origin"], info["dims"]
    focal = [org[i] + (dims[i] - 1) / 2.0 * sp[i] for i in range(3)]
    dist = max(dims[i] * sp[i] for i in range(3))
    return [focal[i] - fwd[i] * dist for i in range(3)], focal, info


def mode_args(mode):
    return ["--mode", "mip"] if mode == "mip" else ["--mode", "composite"] + (
        ["--shading", "phong"] if mode == "phong" else [])


TYPE_BYTES = {"uint8": 1, "int8": 1, "uint16": 2, "int16": 2, "uint32": 4, "int32": 4, "float32": 4, "float64": 8}


def measure(path, label):
    pos, focal, info = camera(path)
    payload = math.prod(info["dims"]) * TYPE_BYTES[info["type"]]
    f = lambda v: ",".join(f"{x:.6f}" for x in v)
    cam = ["--camera-position", f(pos), "--focal-point", f(focal), "--view-up", "0,0,1", "--view-angle", "60"]
    print(f"{label}: {info['dims']} {info['type']}, payload {payload / 2**20:.0f} MiB")
    script = os.path.join(tempfile.gettempdir(), "vislab_bench_vtk_first.py")
    with open(script, "w") as fh:
        fh.write(VTK_SCRIPT)
    for mode in modes:
        base = [vislab, "render", path, "--size", f"{W}x{H}", "--step", "1", "--interp", "linear",
                "--out", "/tmp/vislab_bench_large.png"] + cam + mode_args(mode)
        _, ours_first, ours_peak = timed(base)
        ours_frame = float(re.search(r"median ([0-9.]+) ms", timed(base + ["--repeat", str(REPEAT)])[0]).group(1))
        header = open(path, "rb").read(4096).find(b"\n\n") + 2 if path.endswith(".nrrd") else 0
        out, vtk_total, vtk_peak = timed(["/usr/bin/python3", script, path, mode, str(W), str(H), str(REPEAT),
                                          f(pos), f(focal), str(info["dims"][0]), str(header),
                                          f(info["origin"]), f(info["spacing"]),
                                          os.path.dirname(os.path.abspath(__file__))])
        vtk_first = float(re.search(r"first ([0-9.]+) ms", out).group(1)) / 1000
        vtk_frame = float(re.search(r"median ([0-9.]+) ms", out).group(1))
        print(f"  {mode:9s} first picture: vislab {ours_first:6.2f} s  VTK {vtk_first:6.2f} s (process "
              f"{vtk_total:5.2f} s)  ratio {vtk_first / ours_first:4.2f}x | peak: vislab {ours_peak:6.0f} MiB "
              f"({ours_peak * 2**20 / payload:4.2f}x payload)  VTK {vtk_peak:6.0f} MiB | per frame: vislab "
              f"{ours_frame:7.1f} ms  VTK {vtk_frame:7.1f} ms  ratio {vtk_frame / ours_frame:4.2f}x", flush=True)


if __name__ == "__main__":
    print(f"{W}x{H}, step 1 smallest spacing, trilinear, 2 threads; one fresh process per side and mode "
          f"(/usr/bin/time -v); per frame: median of {REPEAT}")
    ct = write_nrrd_slabs(os.path.join(tempfile.gettempdir(), f"vislab_bench_ct{N}.nrrd"), N, "short", "<i2",
                          "0.5 0.5 1.25", ct_slab)
    measure(ct, f"generated CT {N}^3, 0.5 x 0.5 x 1.25 mm")
    if "--no-head" not in sys.argv and os.path.exists(HEAD):
        measure(HEAD, "MRI head ch2.nii.gz")
