#!/usr/bin/python3
"""File > Record video as a user does it: the lab runs in real time, XTEST clicks File, Record video..., Start, waits,
clicks File, Stop recording, File, Quit; the video must be whole under its name (no .part left), with the frames the
lab says it recorded, and the menu bar must have shown REC while recording.

tests/app/record_menu.py build/bin/vislab   (needs a display: tests/app/with_display.sh gives one)
The clicks are at the places the 1280 x 720 window puts ImGui 1.86's default font and style (menu items 17 pixels
apart, the modal dialog centred)."""
import os, re, subprocess, sys, tempfile, time

from xtest import Display, screenshot, wait_for_lab, wait_until

FILE, RECORD_ITEM, START, QUIT_ITEM = (22, 9), (60, 102), (352, 400), (25, 136)


def red_text_in_menu_bar():
    """Pixels of the REC indicator's red in the menu bar (right of the menus)."""
    bar = screenshot().crop((140, 0, 1280, 19))
    return sum(1 for r, g, b in bar.getdata() if r > 200 and g < 110 and b < 110)


def main():
    vislab = os.path.abspath(sys.argv[1])
    work = tempfile.mkdtemp(prefix="vislab_record_menu_")
    # As every GUI run of the tests: no leak report at exit in the sanitizer build (the GL driver's own allocations).
    asan = os.environ.get("ASAN_OPTIONS", "")
    env = dict(os.environ, VISLAB_NO_AUTOSAVE="1", HOME=work,
               ASAN_OPTIONS=(asan + ":" if asan else "") + "detect_leaks=0")
    lab = subprocess.Popen([vislab, "--size", "1280x720"], cwd=work, env=env,
                           stderr=subprocess.PIPE, text=True)
    display = Display()
    try:
        wait_for_lab(lab)
        display.click(FILE)
        display.click(RECORD_ITEM)
        display.click(START)
        wait_until(lambda: red_text_in_menu_bar() >= 10, "REC shown in the menu bar", lab)
        recording_shown = red_text_in_menu_bar()
        time.sleep(2.0)
        display.click(FILE)
        display.click(RECORD_ITEM)  # now "Stop recording (N frames)"
        display.click(FILE)
        display.click(QUIT_ITEM)
        _, err = lab.communicate(timeout=30)
    finally:
        if lab.poll() is None:
            lab.kill()
    found = re.search(r"recorded (\d+) frames to (\S+)", err)
    video = os.path.join(work, "recording.mp4")
    problems = []
    if recording_shown < 10:
        problems.append(f"no REC in the menu bar while recording ({recording_shown} red pixels)")
    if not found or found.group(2) != "recording.mp4":
        problems.append("the lab did not say it recorded recording.mp4: " + err[-400:])
    elif int(found.group(1)) < 1:  # how many depends on the machine's speed: at least one, whatever its load
        problems.append("no frame recorded in over two seconds")
    if not os.path.exists(video) or os.path.getsize(video) < 1000 or os.path.exists(video + ".part"):
        problems.append("recording.mp4 is missing, tiny, or its .part is left")
    elif b"moov" not in open(video, "rb").read():
        problems.append("recording.mp4 has no moov atom: the file was not finished")
    if lab.returncode != 0:
        problems.append(f"the lab exited with {lab.returncode}")
    if problems:
        sys.exit("FAILED: " + "; ".join(problems))
    print(f"File > Record: {found.group(1)} frames to recording.mp4 ({os.path.getsize(video)} bytes), REC shown")


if __name__ == "__main__":
    main()
