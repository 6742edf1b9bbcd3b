#!/usr/bin/env bash
# Starts a private Xvfb (the display number it picks itself), runs the given command with
# DISPLAY set to it, stops Xvfb. With --wm first, twm runs on that display as well (placing
# windows itself, no title bars), so that windows can be minimised and restored, and
# LOCKSTEP_TEST_WM=twm tells the command so. Usage: test_viewer_xvfb.sh [--wm] COMMAND [ARGS...]
set -u
wm=0
[ "${1:-}" = --wm ] && { wm=1; shift; }
command -v Xvfb >/dev/null || { echo "test_viewer_xvfb: Xvfb is not installed (scripts/install-deps.sh installs xvfb)"; exit 1; }
[ $wm = 0 ] || command -v twm >/dev/null || { echo "test_viewer_xvfb: twm is not installed (scripts/install-deps.sh installs it)"; exit 1; }
fifo=$(mktemp -u); mkfifo "$fifo"
rc=$(mktemp)
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$fifo" >/dev/null 2>&1 &
xpid=$!
wpid=
trap '[ -n "$wpid" ] && kill $wpid 2>/dev/null; kill $xpid 2>/dev/null; wait $xpid 2>/dev/null; rm -f "$fifo" "$rc"' EXIT
read -r -t 20 num <"$fifo" || { echo "test_viewer_xvfb: Xvfb did not start"; exit 1; }
export DISPLAY=":$num"
if [ $wm = 1 ]; then
  printf 'RandomPlacement\nUsePPosition "on"\nNoTitle\n' >"$rc"
  # In the C locale: under a UTF-8 one twm asks for a fontset that a bare Xvfb (no xfonts
  # packages) cannot give, and exits ("unable to open fontset"); it draws no text here anyway.
  LC_ALL=C twm -f "$rc" >/dev/null 2>&1 &
  wpid=$!
  # Running once it has selected SubstructureRedirect on the root window (xprop shows no sign of
  # that, so give it a moment and check that it is still alive).
  sleep 1
  kill -0 $wpid 2>/dev/null || { echo "test_viewer_xvfb: twm did not start"; exit 1; }
  export LOCKSTEP_TEST_WM=twm
fi
"$@"
