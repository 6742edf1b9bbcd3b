#!/usr/bin/env bash
# Starts a private Xvfb (the display number it picks itself), runs the given command with
# DISPLAY set to it, stops Xvfb. Usage: test_viewer_xvfb.sh COMMAND [ARGS...]
set -u
command -v Xvfb >/dev/null || { echo "test_viewer_xvfb: Xvfb is not installed (scripts/install-deps.sh installs xvfb)"; exit 1; }
fifo=$(mktemp -u); mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$fifo" >/dev/null 2>&1 &
xpid=$!
trap 'kill $xpid 2>/dev/null; wait $xpid 2>/dev/null; rm -f "$fifo"' EXIT
read -r -t 20 num <"$fifo" || { echo "test_viewer_xvfb: Xvfb did not start"; exit 1; }
export DISPLAY=":$num"
"$@"
