#!/usr/bin/python3
"""Cost of each volume-rendering extension relative to Phong-shaded compositing, in one run.

Renders the MRI head (mricron-data's ch2.nii.gz, installed when missing) at 400 x 400 on the CPU with
`vislab render --repeat N` for each method and prints the medians and their ratios to shaded
compositing. Usage: extension_costs.py BUILD/bin/vislab [repeats]
"""
import json
import os
import re
import subprocess
import sys
import tempfile

HEAD = "/usr/share/mricron/templates/ch2.nii.gz"
TF = [[0, 0, 0, 0, 0], [35, 0.9, 0.6, 0.4, 0], [60, 0.95, 0.7, 0.5, 0.02], [95, 0.9, 0.9, 0.9, 0.0],
      [130, 0.8, 0.8, 1.0, 0.1], [200, 1, 1, 1, 0.6], [254, 1, 1, 1, 0.9]]


def widget(band):
    return {"widgets": [{"intensity": 110, "radius": 90, "color": [1.0, 0.9, 0.75, 0.5], "second": band}]}


def render(vislab, args, repeats):
    out = subprocess.run([vislab, "render", HEAD, "--size", "400x400", "--azimuth", "60", "--elevation", "15",
                          "--zoom", "0.8", "--out", os.devnull + ".png", "--repeat", str(repeats)] + args,
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"error: vislab render {' '.join(args)}: {out.stderr.strip()}")
    text = out.stdout + out.stderr
    grid = re.search(r"occlusion grid .*: ([0-9.]+) ms", text)
    return float(re.search(r"median ([0-9.]+) ms", text).group(1)), float(grid.group(1)) if grid else None


def main():
    vislab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/vislab"
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    if not os.path.exists(HEAD):
        subprocess.run(["apt-get", "install", "-y", "-qq", "mricron-data"], check=True)
    tmp = tempfile.mkdtemp()
    tf = os.path.join(tmp, "tf.json")
    plain2d, band2d = os.path.join(tmp, "plain.json"), os.path.join(tmp, "band.json")
    json.dump({"points": TF}, open(tf, "w"))
    json.dump(widget([-1, 1]), open(plain2d, "w"))
    json.dump(widget([-0.1, 0.1]), open(band2d, "w"))
    comp = ["--mode", "composite", "--tf", tf]
    cases = [
        ("composite, Phong (baseline)", comp + ["--shading", "phong"]),
        ("composite, unshaded", comp),
        ("Gooch", comp + ["--shading", "gooch"]),
        ("Gooch + silhouette darkening", comp + ["--shading", "gooch", "--gooch-edge", "0.3"]),
        ("illustration (boundary, silhouette, depth cue)",
         comp + ["--shading", "phong", "--boundary", "8", "--silhouette", "4", "--depth-cue", "0.6"]),
        ("MIDA (gamma 0, Phong)", ["--mode", "mida", "--tf", tf, "--gamma", "0", "--shading", "phong"]),
        ("ambient occlusion (composite, Phong; grid cached)", comp + ["--shading", "phong", "--ao", "1"]),
        ("2D TF (Phong)", ["--mode", "tf2d", "--tf2d", plain2d, "--shading", "phong"]),
        ("2D TF + f'' band (Phong; incl. f'')", ["--mode", "tf2d", "--tf2d", band2d, "--shading", "phong"]),
    ]
    base = None
    grids = []
    print(f"{'method':52s} {'median ms':>10s} {'x baseline':>10s}")
    for name, args in cases:
        ms, grid = render(vislab, args, repeats)
        base = base or ms
        print(f"{name:52s} {ms:10.1f} {ms / base:10.2f}")
        if grid is not None:
            grids.append(grid)
    iso = ["--mode", "iso", "--iso", "50", "--shading", "phong"]
    plain, _ = render(vislab, iso, repeats)
    occluded, grid = render(vislab, iso + ["--ao", "1"], repeats)
    grids.append(grid)
    print(f"{'iso-surface, Phong':52s} {plain:10.1f} {plain / base:10.2f}")
    print(f"{'iso-surface, Phong + ambient occlusion (grid cached)':52s} {occluded:10.1f} {occluded / base:10.2f}")
    print(f"the occlusion grid itself (once per TF, radius, samples): {sorted(grids)[len(grids) // 2]:.0f} ms")


if __name__ == "__main__":
    main()
