#!/usr/bin/python3
"""A series larger than the lab's cache, played from disk (issue: >= 30 images a second, CPU MIP, 1280 x 720 lab).

Writes 100 frames of 256 x 256 x 128 int16 (16 MiB each, 1.6 GiB in all) as numbered raw NRRD files once (a blob
that moves through the volume over noise), then runs the live lab (`--seconds`: real time, frames read ahead on the
loading thread, renders in the background) on a session that plays them looping at up to 60 frames a second, with
VISLAB_MEMORY_LIMIT well below the series (the cache holds a few frames). Before each round the page cache is
dropped where the script may (root), so the frames come from the disk. VISLAB_FRAME_STATS=1 makes the lab print
the first image of each frame: the median time between them, the steps that were not to the next frame, and the
cache's peak against its room.

Usage: xvfb-run -a -s "-screen 0 1280x720x24" tests/bench/series_playback.py [build/bin/vislab [ROUNDS [LIMIT
[MODE]]]] (LIMIT: VISLAB_MEMORY_LIMIT, default 1G; MODE: mip, composite or phong, default mip)
"""
import json, os, re, subprocess, sys, tempfile

import numpy as np

vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
limit = sys.argv[3] if len(sys.argv) > 3 else "1G"
mode = sys.argv[4] if len(sys.argv) > 4 else "mip"
FOLDER, FRAMES, DIMS = "/tmp/vislab_bench_series", 100, (256, 256, 128)


def write_series():
    """The frames as FOLDER/frame_NNN.nrrd; kept from an earlier run when all are there."""
    os.makedirs(FOLDER, exist_ok=True)
    nx, ny, nz = DIMS
    z, y, x = np.mgrid[0:nz, 0:ny, 0:nx].astype(np.float32)
    rng = np.random.default_rng(1)
    header = (f"NRRD0004\ntype: short\ndimension: 3\nsizes: {nx} {ny} {nz}\nspacings: 1 1 1.5\n"
              "encoding: raw\nendian: little\n\n").encode()
    for k in range(FRAMES):
        path = os.path.join(FOLDER, f"frame_{k:03d}.nrrd")
        if os.path.exists(path):
            continue
        cx = 40 + 176 * k / (FRAMES - 1)
        blob = 3000 * np.exp(-((x - cx) ** 2 + (y - 128) ** 2 + (z - 64) ** 2) / (2 * 20.0 ** 2))
        noise = rng.normal(200, 60, size=blob.shape)
        with open(path + ".part", "wb") as f:
            f.write(header + np.clip(blob + noise, -32768, 32767).astype("<i2").tobytes())
        os.replace(path + ".part", path)
    return os.path.join(FOLDER, "frame_%03d.nrrd")


def drop_page_cache():
    """Whether the kernel's page cache could be dropped (root only): then every frame is read from the disk."""
    try:
        subprocess.run(["sync"], check=True)
        with open("/proc/sys/vm/drop_caches", "w") as f:
            f.write("1\n")
        return True
    except OSError:
        return False


pattern = write_series()
raycaster = {"mip": {"mode": "mip"}, "composite": {"mode": "composite"},
             "phong": {"mode": "composite", "shading": "phong"}}[mode]
session = {"view": "volume", "raycaster": dict(raycaster, volume=pattern),
           "timeline": {"playing": True, "fps": 60, "mode": "loop"}}
with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
    json.dump(session, f)
print(f"{FRAMES} frames of {DIMS[0]} x {DIMS[1]} x {DIMS[2]} int16 ({FRAMES * np.prod(DIMS) * 2 / 2**30:.2f} GiB), "
      f"{mode}, 1280 x 720 lab, CPU backend, VISLAB_MEMORY_LIMIT={limit}, timeline at up to 60 fps, 20 s a round")
env = dict(os.environ, VISLAB_FRAME_STATS="1", VISLAB_NO_AUTOSAVE="1", VISLAB_MEMORY_LIMIT=limit)
rates = []
for r in range(rounds):
    cold = drop_page_cache()
    out = subprocess.run([vislab, "--session", f.name, "--seconds", "20", "--size", "1280x720"], env=env,
                         capture_output=True, text=True).stdout
    line = re.search(r"series playback: .*", out)
    frames = re.search(r"frames: .*", out)
    print(f"  round {r + 1} ({'page cache dropped' if cold else 'page cache warm'}): "
          f"{line.group(0) if line else 'no series frames: ' + out.strip()[-300:]}; lab {frames.group(0) if frames else '-'}")
    if line:
        rates.append(float(re.search(r"\(([\d.]+) fps\)", line.group(0)).group(1)))
os.unlink(f.name)
if rates:
    print(f"median over {len(rates)} rounds: {sorted(rates)[len(rates) // 2]:.1f} frames a second (goal >= 30)")
