#!/usr/bin/python3
"""CPU ray casting against VTK 9.1's vtkFixedPointVolumeRayCastMapper (Debian's python3-vtk9), side by
side in one run: the MRI head ch2.nii.gz of Debian's mricron-data and the stent CT of python3-imageio with
anisotropic voxels (0.5 x 0.5 x 1.5 mm), a 512 x 512 image, sample distance one smallest spacing, trilinear, 2 threads, the same world camera
given to both by position, focal point, view up and view angle (60 degrees, at the course distance), and the same
transfer function (the course's default over [0, max]). Modes: MIP,
unshaded compositing, Phong-shaded compositing. Prints medians and the median ratio of alternating rounds.

Usage: tests/bench/raycast_vs_vtk.py [build/bin/vislab [cpu|gpu [mip|composite|phong]]]   (needs a display:
run under xvfb-run); the optional words pick one backend and one mode.
Installs python3-vtk9, mricron-data and python3-imageio with apt-get when they are missing.
"""
import json, math, os, re, statistics, subprocess, sys, time

def ensure(test, package):
    if not test():
        subprocess.run(["apt-get", "install", "-y", "-qq", package], check=True)

def have_vtk():
    try:
        import vtk  # noqa: F401
        return True
    except ImportError:
        return False

HEAD = "/usr/share/mricron/templates/ch2.nii.gz"
ensure(have_vtk, "python3-vtk9")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import vtk_volume_property  # noqa: E402
ensure(lambda: os.path.exists(HEAD), "mricron-data")
import vtk

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
backends = [sys.argv[2]] if len(sys.argv) > 2 else ["cpu", "gpu"]
modes = [sys.argv[3]] if len(sys.argv) > 3 else ["mip", "composite", "phong"]
W = H = 512
AZ, EL, REPEAT, ROUNDS = 30.0, 20.0, 5, 3

class Data:
    """A volume both sides read, in the same world: VTK's image gets the origin and spacing vislab reports."""
    def __init__(self, name, path):
        self.name, self.path = name, path
        info = json.loads(subprocess.run([vislab, "info", "--json", path], check=True, capture_output=True,
                                         text=True).stdout)
        if path.endswith(".vti"):
            reader = vtk.vtkXMLImageDataReader()
        else:
            reader = vtk.vtkNIFTIImageReader()  # the voxels of ch2 (RAS, identity direction)
        reader.SetFileName(path)
        change = vtk.vtkImageChangeInformation()  # the world vislab uses: its origin and spacing
        change.SetInputConnection(reader.GetOutputPort())
        change.SetOutputOrigin(*info["origin"])
        change.SetOutputSpacing(*info["spacing"])
        change.Update()
        self.port = change.GetOutputPort()
        img = change.GetOutput()
        self.dims = img.GetDimensions()
        self.lo, self.hi = img.GetScalarRange()
        self.cast = vtk.vtkImageCast()  # the fixed-point mapper wants a <= 16-bit type
        self.cast.SetInputConnection(self.port)
        self.cast.SetOutputScalarTypeToUnsignedShort()
        self.cast.Update()
        self.spacing = info["spacing"]
        self.hmin = min(self.spacing)
        # The camera, stated the same way to both (ParaView's terms): the orbit at AZ, EL about the world box's
        # centre from the longest edge's distance, 60 degrees.
        a, e = math.radians(AZ), math.radians(EL)
        fwd = (-math.sin(a) * math.cos(e), math.cos(a) * math.cos(e), -math.sin(e))
        self.focal = [info["origin"][i] + (self.dims[i] - 1) / 2.0 * self.spacing[i] for i in range(3)]
        dist = max(self.dims[i] * self.spacing[i] for i in range(3))
        self.position = [self.focal[i] - fwd[i] * dist for i in range(3)]

    def camera_options(self):
        f = lambda v: ",".join(f"{x:.6f}" for x in v)
        return ["--camera-position", f(self.position), "--focal-point", f(self.focal), "--view-up", "0,0,1",
                "--view-angle", "60"]

def vtk_time(d, mode, gpu=False):
    hi = d.hi
    if gpu:  # vtkOpenGLGPUVolumeRayCastMapper through the factory, on the same (software) OpenGL
        mapper = vtk.vtkGPUVolumeRayCastMapper()
        mapper.SetInputConnection(d.port)
    else:
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetInputConnection(d.cast.GetOutputPort())
        mapper.SetNumberOfThreads(2)
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(d.hmin)  # one smallest spacing, as vislab's step 1
    mapper.SetImageSampleDistance(1.0)
    mapper.SetBlendModeToMaximumIntensity() if mode == "mip" else mapper.SetBlendModeToComposite()
    prop = vtk_volume_property(vtk, mode, hi, d.hmin)
    vol = vtk.vtkVolume(); vol.SetMapper(mapper); vol.SetProperty(prop)
    ren = vtk.vtkRenderer(); ren.AddVolume(vol)
    win = vtk.vtkRenderWindow(); win.SetOffScreenRendering(1); win.AddRenderer(ren); win.SetSize(W, H)
    cam = ren.GetActiveCamera()
    cam.SetFocalPoint(*d.focal); cam.SetPosition(*d.position); cam.SetViewUp(0, 0, 1)
    cam.SetViewAngle(60); ren.ResetCameraClippingRange()
    win.Render()  # warm-up
    times = []
    for k in range(REPEAT):
        cam.Azimuth(0.01)  # a real change, so every frame is cast anew
        t0 = time.perf_counter(); win.Render(); win.WaitForCompletion(); times.append((time.perf_counter() - t0) * 1000)
    return statistics.median(times)

def ours(d, mode, gpu=False):
    args = [vislab, "render", d.path, "--backend", "gpu" if gpu else "cpu", "--size", f"{W}x{H}"] + d.camera_options() + [
            "--step", "1", "--interp", "linear", "--out", "/tmp/vislab_bench.png", "--repeat", str(REPEAT)]
    args += ["--mode", "mip"] if mode == "mip" else ["--mode", "composite"] + (["--shading", "phong"] if mode == "phong" else [])
    out = subprocess.run(args, check=True, capture_output=True, text=True, env=dict(os.environ, TBB_NUM_THREADS="2")).stdout
    return float(re.search(r"median ([0-9.]+) ms", out).group(1))

def rounds(d, mode, gpu):
    """ROUNDS alternating rounds (vislab, then VTK, each the median of REPEAT frames), so both see the same
    load of a shared machine: the medians of each side and the median of the per-round ratios."""
    a, b = [], []
    for _ in range(ROUNDS):
        a.append(ours(d, mode, gpu))
        b.append(vtk_time(d, mode, gpu))
    return statistics.median(a), statistics.median(b), statistics.median([y / x for x, y in zip(a, b)])

STENT = "/usr/lib/python3/dist-packages/imageio/resources/images/stent.npz"

def anisotropic():
    """python3-imageio's stent CT (128 x 128 x 256 int16) with voxels of 0.5 x 0.5 x 1.5 mm, as .vti (both sides
    read it); the CT phantom with the same voxels where imageio is missing."""
    path = "/tmp/vislab_bench_stent.vti"
    if os.path.exists(path):
        return "stent, 0.5 x 0.5 x 1.5 mm", path
    ensure(lambda: os.path.exists(STENT), "python3-imageio")
    try:
        import numpy as np
        npy = "/tmp/vislab_bench_stent.npy"
        np.save(npy, np.load(STENT)["arr_0"].astype(np.float32))
        subprocess.run([vislab, "convert", npy, path, "--spacing", "0.5,0.5,1.5"], check=True)
        return "stent, 0.5 x 0.5 x 1.5 mm", path
    except (OSError, KeyError, ImportError, subprocess.CalledProcessError):
        path = "/tmp/vislab_bench_ct_aniso.vti"
        subprocess.run([vislab, "convert", "builtin:ct-phantom:256", path, "--spacing", "0.5,0.5,1.5"], check=True)
        return "CT phantom, 0.5 x 0.5 x 1.5 mm", path

datasets = [Data("ch2.nii.gz (1 mm)", HEAD), Data(*anisotropic())]
print(f"{W}x{H}, step 1 smallest spacing, trilinear, 2 threads, the same world camera on both sides "
      f"(--camera-position/--focal-point/--view-up/--view-angle); VTK {vtk.vtkVersion.GetVTKVersion()}; "
      f"{ROUNDS} alternating rounds of {REPEAT} frames")
for d in datasets:
    print(f"{d.name} {d.dims}")
    for mode in modes if "cpu" in backends else []:
        a, b, r = rounds(d, mode, False)
        print(f"  CPU {mode:9s}: vislab {a:7.1f} ms   VTK fixed-point {b:7.1f} ms   ratio {r:5.2f}x")
    for mode in modes if "gpu" in backends else []:
        a, b, r = rounds(d, mode, True)
        print(f"  GPU {mode:9s}: vislab {a:7.1f} ms   VTK OpenGL GPU mapper {b:7.1f} ms   ratio {r:5.2f}x (same OpenGL)")
