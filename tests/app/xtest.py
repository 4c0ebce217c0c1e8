"""XTEST input for the scripts that use the lab as a user does (tests/app/*.py): clicks, drags and held keys on the
display in DISPLAY, and screenshots of it."""
import ctypes, os, time
from PIL import ImageGrab

_x11, _xtst = ctypes.CDLL("libX11.so.6"), ctypes.CDLL("libXtst.so.6")
_x11.XOpenDisplay.restype, _x11.XOpenDisplay.argtypes = ctypes.c_void_p, [ctypes.c_char_p]
_x11.XFlush.argtypes = [ctypes.c_void_p]
_x11.XKeysymToKeycode.restype, _x11.XKeysymToKeycode.argtypes = ctypes.c_ubyte, [ctypes.c_void_p, ctypes.c_ulong]
_xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
_xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
_xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
SHIFT = 0xFFE1  # XK_Shift_L


class Display:
    def __init__(self):
        self.d = _x11.XOpenDisplay(None)
        if not self.d:
            raise SystemExit("FAILED: no X display (run under tests/app/with_display.sh)")

    def _flush(self, pause):
        _x11.XFlush(self.d)
        time.sleep(pause)

    def move(self, at, pause=0.3):
        _xtst.XTestFakeMotionEvent(self.d, -1, int(at[0]), int(at[1]), 0)
        self._flush(pause)

    def button(self, down, pause=0.2):
        _xtst.XTestFakeButtonEvent(self.d, 1, 1 if down else 0, 0)
        self._flush(pause)

    def key(self, keysym, down, pause=0.2):
        _xtst.XTestFakeKeyEvent(self.d, _x11.XKeysymToKeycode(self.d, keysym), 1 if down else 0, 0)
        self._flush(pause)

    def click(self, at):
        self.move(at, 0.4)
        self.button(True)
        self.button(False, 0.8)

    def drag(self, start, end, steps=10):
        self.move(start, 0.4)
        self.button(True)
        for k in range(1, steps + 1):
            self.move((start[0] + (end[0] - start[0]) * k / steps, start[1] + (end[1] - start[1]) * k / steps), 0.1)
        self.button(False, 0.8)


def screenshot():
    return ImageGrab.grab(xdisplay=os.environ["DISPLAY"]).convert("RGB")


def wait_until(ready, what, process=None, timeout=180.0, poll=0.5):
    """Polls ready() until it holds: the scripts wait for what they need to see, never for a guessed time, so a
    loaded or slow machine (the sanitizer build) only takes longer. Fails after timeout seconds, or at once when
    process has exited."""
    deadline = time.monotonic() + timeout
    while not ready():
        if process is not None and process.poll() is not None:
            raise SystemExit(f"FAILED: the lab exited ({process.returncode}) before {what}")
        if time.monotonic() > deadline:
            raise SystemExit(f"FAILED: {what} did not happen within {timeout:.0f} s")
        time.sleep(poll)


def menu_bar_shown():
    """The lab's ImGui menu bar is on screen: its background (the dark style's MenuBarBg, 36 36 36) fills most of the
    top strip and the white text of File sits on it."""
    bar = screenshot().crop((0, 0, 140, 19))
    pixels = list(bar.getdata())
    background = sum(1 for r, g, b in pixels if abs(r - 36) <= 3 and abs(g - 36) <= 3 and abs(b - 36) <= 3)
    text = sum(1 for r, g, b in pixels if r > 200 and g > 200 and b > 200)
    return background > len(pixels) // 2 and text > 10


def wait_for_lab(process):
    """Waits for the lab's window to draw its menu bar, then for two more seconds of frames (panels laid out)."""
    wait_until(menu_bar_shown, "the lab's window drew its menu bar", process)
    time.sleep(2.0)


FILE_MENU, QUIT_ITEM = (22, 9), (25, 136)  # File, and its Quit item, in the 1280 x 720 window


def quit_lab(display, process):
    """File > Quit, then waits for the lab to exit (30 s at most)."""
    display.click(FILE_MENU)
    display.click(QUIT_ITEM)
    process.communicate(timeout=30)
