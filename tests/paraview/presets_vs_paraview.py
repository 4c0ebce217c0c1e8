"""Every colour preset ParaView ships, imported by vislab and looked up as ParaView does (run by pvbatch).

pvbatch presets_vs_paraview.py VISLAB [WORKDIR]: writes all presets (vtkSMTransferFunctionPresets) to one JSON
file, samples each at 64 evenly spaced values from its first RGBPoint to its last with ParaView's own colour
transfer function (a lookup-table proxy with the preset applied, Discretize off), and compares with `vislab
colormap --preset-file ... --name ... --colors 64`. Categorical presets: their indexed colours. Exits non-zero
when a preset does not import or a colour differs by more than 1/255.
"""
import json
import os
import subprocess
import sys
import tempfile

from paraview import servermanager
from paraview.simple import GetColorTransferFunction

vislab = sys.argv[1]
work = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp()
os.makedirs(work, exist_ok=True)
presets = servermanager.vtkSMTransferFunctionPresets.GetInstance()
allp = [json.loads(presets.GetPresetAsString(i)) for i in range(presets.GetNumberOfPresets())]
path = os.path.join(work, "paraview_presets.json")
with open(path, "w") as f:
    json.dump(allp, f)

lut = GetColorTransferFunction("vislab_reference")
lut.Discretize = 0
worst, failures, spaces, seen = 0.0, [], {}, set()
for p in allp:
    name = p["Name"]
    if name in seen:  # ParaView ships a few names twice (Blues, ...): --name and ApplyPreset both take the first
        continue
    seen.add(name)
    out = os.path.join(work, "c.csv")
    r = subprocess.run([vislab, "colormap", "--preset-file", path, "--name", name, "--colors", "64", "--out", out],
                       capture_output=True, text=True)
    if r.returncode != 0:
        failures.append(f"{name}: {r.stdout}{r.stderr}".strip())
        continue
    ours = [[float(x) for x in line.split(",")] for line in open(out).read().split()]
    if "RGBPoints" in p:
        lut.ApplyPreset(name, False)  # the preset's own values, not rescaled
        ctf = lut.GetClientSideObject()
        xs = list(lut.RGBPoints)[0::4]
        lo, hi = xs[0], xs[-1]
        ref = []
        for k in range(64):
            c = [0.0, 0.0, 0.0]
            ctf.GetColor(lo + (hi - lo) * k / 63.0, c)
            ref.append(c)
    else:
        c = p["IndexedColors"]
        ref = [c[i:i + 3] for i in range(0, len(c), 3)]
    if len(ref) != len(ours):
        failures.append(f"{name}: {len(ours)} colours, ParaView {len(ref)}")
        continue
    diff = max(abs(a - b) for ra, rb in zip(ours, ref) for a, b in zip(ra, rb)) * 255.0
    space = p.get("ColorSpace", "categorical")
    spaces[space] = max(spaces.get(space, 0.0), diff)
    worst = max(worst, diff)
    if diff > 1.0:
        failures.append(f"{name} ({space}): differs from ParaView by {diff:.2f}/255")

print(f"presets: {len(allp)} in ParaView's list, {len(seen)} distinct names imported and compared; largest difference {worst:.3f}/255; by colour space: " +
      ", ".join(f"{k} {v:.3f}" for k, v in sorted(spaces.items())))
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
