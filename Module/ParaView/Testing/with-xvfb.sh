#!/bin/sh
# Run a command with DISPLAY on a private Xvfb, on a random display number in 2000-51999
# (free of a lock file, retried if the server cannot take it): `xvfb-run -a` starts from :99
# and counts up, so on a machine where several people run Xvfb at once two of them can pick
# the same number, and the second server takes over the first one's socket.
# -noreset: by default an X server resets when its last client disconnects, and a client that
# connects during the reset is refused; the ranks of one mpiexec (and pvserver's start-up
# checks) open and close connections at the same time, which made a rank fail now and then
# with "bad X server connection" (reproduced with four concurrent loops of xdpyinfo on one
# Xvfb: 6-8 failures in 60 connections each by default, none with -noreset).
#   with-xvfb.sh COMMAND [ARG...]
set -eu
tries=0
while :; do
  tries=$((tries + 1))
  n=$(( $(od -An -N2 -tu2 /dev/urandom) % 50000 + 2000 ))
  if [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; then
    continue
  fi
  fifo=$(mktemp -u)
  mkfifo "$fifo"
  Xvfb ":$n" -displayfd 3 -screen 0 640x480x24 -nolisten tcp -noreset 3>"$fifo" >/dev/null 2>&1 &
  xvfb=$!
  display=""
  read -r display <"$fifo" || true
  rm -f "$fifo"
  if [ "$display" = "$n" ]; then
    break
  fi
  kill "$xvfb" 2>/dev/null || true
  if [ "$tries" -ge 10 ]; then
    echo "with-xvfb: Xvfb did not start" >&2
    exit 1
  fi
done
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
DISPLAY=":$display" "$@"
