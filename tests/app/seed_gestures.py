#!/usr/bin/python3
"""Seeds placed as a user places them: with the Streamlines panel's seeding on "rake", Shift+drag over the 2D view
draws the rake; on "points", Shift+click adds a seed; neither stirs the smoke. XTEST does the gestures in a real-time
lab, File > Save session writes what they made over the session it started with, and the rake's ends and the points must be the cells under the
pointer (the 64 x 64 field fills the 700 x 700 square at (480, 20) of the 1280 x 720 window; y up).

tests/app/seed_gestures.py build/bin/vislab   (needs a display: tests/app/with_display.sh gives one)"""
import json, os, subprocess, sys, tempfile, time

from xtest import SHIFT, Display, quit_lab, wait_for_lab

FILE, SAVE_ITEM, SAVE_BUTTON = (22, 9), (60, 51), (537, 380)
ORIGIN, SIDE, CELLS = (480, 20), 700.0, 64


def cell(px):
    """The line coordinates (cell centres at integers) of a window pixel."""
    return ((px[0] - ORIGIN[0]) / SIDE * CELLS - 0.5, (ORIGIN[1] + SIDE - px[1]) / SIDE * CELLS - 0.5)


def run(vislab, seeding, gesture):
    work = tempfile.mkdtemp(prefix="vislab_seeds_")
    session = os.path.join(work, "start.json")
    with open(session, "w") as f:
        json.dump({"view": "field2d", "vectors": {"streamlines": True, "seeding": seeding}}, f)
    asan = os.environ.get("ASAN_OPTIONS", "")
    env = dict(os.environ, VISLAB_NO_AUTOSAVE="1", HOME=work, ASAN_OPTIONS=(asan + ":" if asan else "") + "detect_leaks=0")
    lab = subprocess.Popen([vislab, "--session", session, "--size", "1280x720"], cwd=work, env=env,
                           stderr=subprocess.PIPE, text=True)
    display = Display()
    try:
        wait_for_lab(lab)
        display.key(SHIFT, True)
        gesture(display)
        display.key(SHIFT, False)
        display.click(FILE)
        display.click(SAVE_ITEM)
        display.click(SAVE_BUTTON)
        quit_lab(display, lab)
    finally:
        if lab.poll() is None:
            lab.kill()
    with open(session) as f:  # File > Save session offers the session the lab was started with
        saved = json.load(f)
    if "seedPoints" not in saved.get("vectors", {}):
        sys.exit("FAILED: File > Save session did not write " + session)
    return saved


def near(a, b, tol=1.0):
    return abs(a[0] - b[0]) <= tol and abs(a[1] - b[1]) <= tol


def main():
    vislab = os.path.abspath(sys.argv[1])
    problems = []
    start, end = (600, 200), (1000, 600)
    rake = run(vislab, "rake", lambda d: d.drag(start, end))
    v = rake["vectors"]
    got = [(v["rakeX0"], v["rakeY0"]), (v["rakeX1"], v["rakeY1"])]
    if not (near(got[0], cell(start)) and near(got[1], cell(end))):
        problems.append(f"rake {got}, expected {[cell(start), cell(end)]}")
    if not rake["simulation"]["autoStir"]:
        problems.append("Shift+drag stirred the smoke")
    clicks = [(700, 300), (900, 500)]
    points = run(vislab, "points", lambda d: [d.click(p) for p in clicks])
    seeds = [tuple(p) for p in points["vectors"]["seedPoints"]]
    if len(seeds) != 2 or not all(near(s, cell(p)) for s, p in zip(seeds, clicks)):
        problems.append(f"seed points {seeds}, expected {[cell(p) for p in clicks]}")
    if problems:
        sys.exit("FAILED: " + "; ".join(problems))
    print(f"seeds by gesture: rake {got[0]} .. {got[1]}, points {seeds}")


if __name__ == "__main__":
    main()
