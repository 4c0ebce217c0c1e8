#!/usr/bin/python3
"""Frame times of the 2D view with the vector overlays on (glyphs, LIC, streamlines), 1280 x 720, as the lab's
VISLAB_FRAME_STATS reports them (median time between frames after a warm-up). The sessions run interleaved, one
fresh lab a run, so the machine's noise falls on all of them alike; the medians over the rounds are printed.
With a second build (BEFORE), both run alternately and the median of the per-round ratios after / before is
printed too (below 1: VISLAB is faster).

usage: vector_fps.py VISLAB [ROUNDS [BEFORE]]   (needs a display: run under xvfb-run)"""
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

SESSIONS = {
    "base (no overlays)": {"view": "field2d"},
    "LIC": {"view": "field2d", "vectors": {"lic": True}},
    "glyphs + LIC": {"view": "field2d", "vectors": {"glyphs": True, "lic": True}},
    "1000 streamlines x 100 steps": {
        "view": "field2d", "vectors": {"streamlines": True, "seedsX": 32, "seedsY": 32, "maxSteps": 100}},
    "glyphs + LIC + 1000 streamlines": {
        "view": "field2d",
        "vectors": {"glyphs": True, "lic": True, "streamlines": True, "seedsX": 32, "seedsY": 32, "maxSteps": 100}},
}


def frame_ms(vislab, session_path):
    env = dict(os.environ, VISLAB_FRAME_STATS="1", VISLAB_NO_AUTOSAVE="1")
    out = subprocess.run([vislab, "--session", session_path, "--frames", "240", "--size", "1280x720"], env=env,
                         capture_output=True, text=True, check=True).stdout
    match = re.search(r"median ([0-9.]+) ms", out)
    if not match:
        sys.exit(f"error: {vislab}: printed no frame stats:\n{out}")
    return float(match.group(1))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    builds = [sys.argv[1]] + sys.argv[3:4]
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    times = {(b, name): [] for b in builds for name in SESSIONS}
    with tempfile.TemporaryDirectory() as tmp:
        paths = {}
        for i, (name, session) in enumerate(SESSIONS.items()):
            paths[name] = os.path.join(tmp, f"s{i}.json")
            with open(paths[name], "w") as f:
                json.dump(session, f)
        for _ in range(rounds):
            for name in SESSIONS:
                for b in builds:
                    times[(b, name)].append(frame_ms(b, paths[name]))
    for name in SESSIONS:
        for b in builds:
            ms = times[(b, name)]
            med = statistics.median(ms)
            label = name if len(builds) == 1 else f"{name} [{b}]"
            print(f"{label:34s} median {med:6.2f} ms ({1000 / med:5.1f} fps), runs {min(ms):.2f}-{max(ms):.2f} ms")
        if len(builds) == 2:
            ratios = [a / b for a, b in zip(times[(builds[0], name)], times[(builds[1], name)])]
            print(f"{name:34s} after / before: median {statistics.median(ratios):.3f}")


if __name__ == "__main__":
    main()
