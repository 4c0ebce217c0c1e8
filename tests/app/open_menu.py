#!/usr/bin/python3
"""File > Open as a user does it: XTEST clicks File, Open..., then the one session in the folder the lab was started
from, in the browser the dialog shows; the lab opens it as it opens a dropped file. The session the lab keeps while it
runs (~/.config/vislab/last-session.json, written within seconds) must then name what the picked session loads.

tests/app/open_menu.py build/bin/vislab   (needs a display: tests/app/with_display.sh gives one)
The clicks are at the places the 1280 x 720 window puts ImGui 1.86's default font and style (menu items 17 pixels
apart; the modal dialog centred, its list's rows 17 pixels apart below the folder field)."""
import json, os, subprocess, sys, tempfile, time

from xtest import Display, quit_lab, wait_for_lab, wait_until

FILE, OPEN_ITEM, FIRST_FILE = (22, 9), (40, 34), (430, 293)


def main():
    vislab = os.path.abspath(sys.argv[1])
    work = tempfile.mkdtemp(prefix="vislab_open_menu_")
    with open(os.path.join(work, "pick.json"), "w") as f:
        json.dump({"view": "volume", "raycaster": {"volume": "builtin:shepp-logan:16"}}, f)
    asan = os.environ.get("ASAN_OPTIONS", "")
    env = dict(os.environ, HOME=work, ASAN_OPTIONS=(asan + ":" if asan else "") + "detect_leaks=0")
    env.pop("VISLAB_NO_AUTOSAVE", None)
    lab = subprocess.Popen([vislab, "--size", "1280x720"], cwd=work, env=env, stderr=subprocess.PIPE, text=True)
    display = Display()
    saved = os.path.join(work, ".config", "vislab", "last-session.json")

    def names_pick():
        try:
            with open(saved) as f:
                return json.load(f).get("raycaster", {}).get("volume") == "builtin:shepp-logan:16"
        except (OSError, ValueError):
            return False

    try:
        wait_for_lab(lab)
        display.click(FILE)
        display.click(OPEN_ITEM)
        display.click(FIRST_FILE)  # the list: "..", then pick.json
        wait_until(names_pick, "the picked session opened (and saved as the lab's session)", lab, timeout=120)
        quit_lab(display, lab)
    finally:
        if lab.poll() is None:
            lab.kill()
    if lab.returncode != 0:
        sys.exit(f"FAILED: the lab exited with {lab.returncode}")
    print("File > Open: pick.json opened from the browser")


if __name__ == "__main__":
    main()
