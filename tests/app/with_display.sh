#!/usr/bin/env bash
# Runs a command with a display: the caller's, or a private Xvfb (Mesa llvmpipe gives OpenGL 4.5 core).
if [ -n "${DISPLAY:-}" ]; then exec "$@"; fi
exec xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
