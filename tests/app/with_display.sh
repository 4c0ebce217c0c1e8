#!/usr/bin/env bash
# Runs a command with a display: the caller's, or a private Xvfb (Mesa llvmpipe gives OpenGL 4.5 core).
if [ -n "${DISPLAY:-}" ]; then exec "$@"; fi
# -noreset: Xvfb otherwise resets when its last client disconnects, and the next program that connects while it does
# is refused (the tests start one lab after another; the Makefile's xvfb says what it cost).
exec xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"
