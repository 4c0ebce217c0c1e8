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
