#!/usr/bin/python3
"""Regenerates every README picture (docs/*.png) with the command README gives for it and compares it with the
committed one: tools/check_pictures.py [build/bin/vislab [OUT_DIR]] [--update] [--base OTHER_BIN] [--only A,B]
With --base the pictures of another build (an earlier commit's) are the reference instead of the committed
ones: the check that a change left every picture as it was. --only checks the pictures whose names start with
one of the given prefixes.

Pictures are whole-window screenshots; the view area (right of the 380-pixel panel column, below the menu bar)
is what the renderers draw, so that is compared: the largest channel difference and the share of pixels that
differ by more than 1/255. The panel column is reported apart (it changes whenever a panel does). --update
copies the new pictures over docs/. Runs the lab under xvfb-run when no DISPLAY is set; exits 1 when a view
area differs by more than 1/255 anywhere. The screen is 1280 x 1024: the pointer rests at its centre, where
the committed pictures show the probe."""
import os, shutil, subprocess, sys, tempfile
from pathlib import Path

try:
    from PIL import Image
except ImportError:  # Debian's python3-pil
    subprocess.run(["apt-get", "install", "-y", "-qq", "python3-pil"], check=True)
    from PIL import Image

PANEL_WIDTH, MENU_HEIGHT = 380, 20
# Frames per picture as README states them: by the name's prefix, then the exceptions.
FRAMES = {"lab": 150, "heightplot": 240, "isolines": 240, "volume": 3, "ext": 3, "shadertoy": 2, "compare": 4}
EXTRA = {"shadertoy_trails": ["--frames", "90", "--time-step", "0.02"], "compare_decider": ["--frames", "300"],
         "ray_inspector": ["--frames", "4", "--trace-pixel", "450,300", "--size", "1280x900"],
         "shadertoy_inspector": ["--frames", "90", "--time-step", "0.02"], "vectors": ["--frames", "150"],
         "lic": ["--frames", "150"], "even_streamlines": ["--frames", "150"], "pathlines": ["--frames", "150"],
         "speed_lines": ["--frames", "150"], "streaklines": ["--frames", "150"],
         "lic_animated": ["--frames", "150", "--time-step", "0.02"]}


def read_png(path):
    """A PNG as (width, height, channels, rows of bytes), RGB."""
    img = Image.open(path).convert("RGB")
    w, h = img.size
    data = img.tobytes()
    return w, h, 3, [data[y * w * 3:(y + 1) * w * 3] for y in range(h)]


def compare(a, b, x0, x1, y0, y1):
    """Largest channel difference (0..255) and the share of pixels differing by more than 1 in [x0, x1) x [y0, y1)."""
    (wa, ha, _, ra), (wb, hb, _, rb) = a, b
    if (wa, ha) != (wb, hb):
        return 255, 1.0
    worst, bad, total = 0, 0, 0
    for y in range(y0, min(y1, ha)):
        la, lb = ra[y][x0 * 3:x1 * 3], rb[y][x0 * 3:x1 * 3]
        if la == lb:
            total += len(la) // 3
            continue
        for x in range(0, len(la), 3):
            d = max(abs(la[x] - lb[x]), abs(la[x + 1] - lb[x + 1]), abs(la[x + 2] - lb[x + 2]))
            worst, bad, total = max(worst, d), bad + (d > 1), total + 1
    return worst, bad / max(total, 1)


def command(vislab, name, out):
    frames = next((f for p, f in FRAMES.items() if name == p or name.startswith(p + "_")), 3)
    args = [vislab] + (["--session", f"examples/{name}.json"] if name != "lab" else [])
    args += EXTRA.get(name, ["--frames", str(frames)]) + ["--screenshot", out]
    return (["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"] if not os.environ.get("DISPLAY") else []) + args


def main():
    argv = sys.argv[1:]
    base, only = None, None
    if "--base" in argv:
        i = argv.index("--base")
        base, argv = argv[i + 1], argv[:i] + argv[i + 2:]
    if "--only" in argv:
        i = argv.index("--only")
        only, argv = argv[i + 1].split(","), argv[:i] + argv[i + 2:]
    args = [a for a in argv if a != "--update"]
    vislab = args[0] if args else "build/bin/vislab"
    out_dir = Path(args[1] if len(args) > 1 else tempfile.mkdtemp(prefix="vislab_pictures_"))
    out_dir.mkdir(parents=True, exist_ok=True)
    failed = 0
    for png in sorted(Path("docs").glob("*.png")):
        name, out = png.stem, str(out_dir / png.name)
        if name != "lab" and not Path(f"examples/{name}.json").exists():
            continue
        if only and not any(name.startswith(p) for p in only):
            continue
        env = dict(os.environ, VISLAB_NO_AUTOSAVE="1")
        run = subprocess.run(command(vislab, name, out), capture_output=True, text=True, env=env)
        reference = str(png)
        if base and run.returncode == 0:
            reference = str(out_dir / ("base_" + png.name))
            run = subprocess.run(command(base, name, reference), capture_output=True, text=True, env=env)
        if run.returncode != 0:
            print(f"  {name:32s} error: {run.stderr.strip()[:200]}")
            failed += 1
            continue
        old, new = read_png(reference), read_png(out)
        view, share = compare(old, new, PANEL_WIDTH, old[0], MENU_HEIGHT, old[1])
        panels, _ = compare(old, new, 0, PANEL_WIDTH, MENU_HEIGHT, old[1])
        ok = view <= 1
        failed += not ok
        print(f"  {name:32s} view: max {view:3d}/255, {100 * share:6.3f}% > 1/255 {'ok' if ok else 'DIFFERS'};"
              f" panels: max {panels}/255")
        if "--update" in sys.argv:
            shutil.copyfile(out, png)
    print(f"{failed} picture(s) differ; new pictures in {out_dir}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
