#!/bin/sh
# Run a command with DISPLAY on a private Xvfb. Xvfb picks a free display itself
# (-displayfd), so that runs in parallel (ctest -j, other users of the machine) never race
# for one the way `xvfb-run -a` can.
#   with-xvfb.sh COMMAND [ARG...]
set -eu
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$fifo" >/dev/null 2>&1 &
xvfb=$!
read -r display <"$fifo" || true
rm -f "$fifo"
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
if [ -z "$display" ]; then
  echo "with-xvfb: Xvfb did not start" >&2
  exit 1
fi
DISPLAY=":$display" "$@"
