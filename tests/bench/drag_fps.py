#!/usr/bin/python3
"""The volume view's update rate while the user drags (issue: >= 30 images per second at reduced resolution).

Runs the lab on the MRI head ch2.nii.gz (Debian's mricron-data) in a 1280 x 720 window, once per mode (MIP,
compositing, Phong-shaded compositing, the CPU backend), and drags over the view with the X server's XTEST
extension (libXtst through ctypes): the left button held, the pointer circling. The lab runs offline
(--frames), so every frame waits for its render: the interval between images is a render plus one frame of the
panels, no better than the live lab. VISLAB_FRAME_STATS=1 makes the lab print the renders made while dragging.

Usage: xvfb-run -a -s "-screen 0 1280x720x24" tests/bench/drag_fps.py [build/bin/vislab [drag target fps [VOLUME
[MODES]]]] (the optional fps is the Raycaster panel's "drag target"; 0 renders at the interactive scale alone; VOLUME
another volume than the head; MODES a comma-separated choice of mip, composite, phong).
"""
import ctypes, json, math, os, re, subprocess, sys, tempfile, threading, time

HEAD = "/usr/share/mricron/templates/ch2.nii.gz"
if not os.path.exists(HEAD):
    subprocess.run(["apt-get", "install", "-y", "-qq", "mricron-data"], check=True)
vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
target = float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
volume = sys.argv[3] if len(sys.argv) > 3 else HEAD
chosen = sys.argv[4].split(",") if len(sys.argv) > 4 else ["mip", "composite", "phong"]

x11, xtst = ctypes.CDLL("libX11.so.6"), ctypes.CDLL("libXtst.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XFlush.argtypes = [ctypes.c_void_p]
xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
display = x11.XOpenDisplay(None)
if not display:
    sys.exit("error: no X display: run under xvfb-run")

def drag(proc):
    """Holds the left button over the view and circles until the lab exits; presses again every second, in
    case a press came before the window was there."""
    cx, cy, k = 830, 380, 0
    while proc.poll() is None:
        xtst.XTestFakeMotionEvent(display, -1, cx, cy, 0)
        xtst.XTestFakeButtonEvent(display, 1, 1, 0)
        x11.XFlush(display)
        for _ in range(100):
            if proc.poll() is not None:
                break
            k += 1
            xtst.XTestFakeMotionEvent(display, -1, int(cx + 60 * math.cos(k / 15)), int(cy + 40 * math.sin(k / 15)), 0)
            x11.XFlush(display)
            time.sleep(0.01)
        xtst.XTestFakeButtonEvent(display, 1, 0, 0)
        x11.XFlush(display)

modes = [("mip", {"mode": "mip"}), ("composite", {"mode": "composite"}),
         ("phong", {"mode": "composite", "shading": "phong"})]
print(f"{os.path.basename(volume)}, 1280 x 720 window, CPU backend, drag target {target:g} fps")
for name, raycaster in [m for m in modes if m[0] in chosen]:
    session = {"view": "volume", "raycaster": dict(raycaster, volume=volume, dragFps=target)}
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(session, f)
    env = dict(os.environ, VISLAB_FRAME_STATS="1", VISLAB_NO_AUTOSAVE="1")
    proc = subprocess.Popen([vislab, "--session", f.name, "--frames", "400", "--size", "1280x720"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    mover = threading.Thread(target=drag, args=(proc,))
    mover.start()
    out, _ = proc.communicate()
    mover.join()
    os.unlink(f.name)
    line = re.search(r"volume while dragging: .*", out)
    print(f"  {name:9s}: {line.group(0) if line else 'no drag renders: ' + out.strip()[-300:]}")
