#!/usr/bin/python3
"""The Keyframes panel as a user drives it: the lab restores a volume session, XTEST opens the Keyframes panel, clicks
Orbit 360 and Play; the session the lab keeps while it runs (~/.config/vislab/last-session.json) must then hold the
turn (the azimuth from 30 to 390 degrees over 4 s), the time moving and the camera following it.

tests/app/keyframes_panel.py build/bin/vislab   (needs a display: tests/app/with_display.sh gives one)
The clicks are at the places the 1280 x 720 window puts ImGui 1.86's default font and style: the panel headers 23
pixels apart (Keyframes the twelfth row with the view combo, under Timeline), the transport 23 pixels below it, the
buttons five rows further."""
import json, os, subprocess, sys, tempfile

from xtest import Display, quit_lab, wait_for_lab, wait_until

KEYFRAMES_HEADER, PLAY, ORBIT = (63, 308), (56, 331), (108, 423)


def main():
    vislab = os.path.abspath(sys.argv[1])
    work = tempfile.mkdtemp(prefix="vislab_keyframes_")
    config = os.path.join(work, ".config", "vislab")
    os.makedirs(config)
    saved = os.path.join(config, "last-session.json")
    with open(saved, "w") as f:  # restored at the start, as the lab restores the last sitting
        json.dump({"view": "volume", "raycaster": {"volume": "builtin:ct-phantom:16", "azimuth": 30}}, f)
    asan = os.environ.get("ASAN_OPTIONS", "")
    env = dict(os.environ, HOME=work, ASAN_OPTIONS=(asan + ":" if asan else "") + "detect_leaks=0")
    env.pop("VISLAB_NO_AUTOSAVE", None)
    env.pop("XDG_CONFIG_HOME", None)
    lab = subprocess.Popen([vislab, "--size", "1280x720"], cwd=work, env=env, stderr=subprocess.PIPE, text=True)
    display = Display()
    state = {}

    def turning():
        try:
            with open(saved) as f:
                s = json.load(f)
        except (OSError, ValueError):
            return False
        state.update(s)
        tracks = s.get("animation", {}).get("tracks", [])
        turn = [t for t in tracks if t.get("key") == "raycaster.azimuth"]
        values = [k["value"] for k in turn[0]["keys"]] if turn else []
        return (values == [30.0, 390.0] and s["animation"].get("playing") and s["animation"].get("time", 0) > 0.2 and
                abs(s["raycaster"]["azimuth"] - 30.0) > 1.0)

    try:
        wait_for_lab(lab)
        display.click(KEYFRAMES_HEADER)
        display.click(ORBIT)
        display.click(PLAY)
        wait_until(turning, "the orbit keyed and playing, the camera following it", lab, timeout=120)
        quit_lab(display, lab)
    finally:
        if lab.poll() is None:
            lab.kill()
    if lab.returncode != 0:
        sys.exit(f"FAILED: the lab exited with {lab.returncode}")
    a = state["animation"]
    print(f"Keyframes: Orbit 360 keyed 30 -> 390 over {a['duration']} s, playing at t = {a['time']:.2f} s, "
          f"azimuth {state['raycaster']['azimuth']:.1f}")


if __name__ == "__main__":
    main()
