#!/bin/sh
# Run a command against VTK's X backend on a private Xvfb server (used by the x11 tests).
# -noreset: Xvfb would otherwise reset when its last client leaves (the backend probe
# opens and closes one), and a connection made during the reset fails.
# The display number starts from one derived from the PID, so parallel tests do not race
# for the same number as `xvfb-run -a` can.
set -u
export SLIM_GL_BACKEND=x
n=$((100 + $$ % 20000))
while [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; do
  n=$((n + 1))
done
exec xvfb-run -n "$n" -s "-screen 0 1280x1024x24 -nolisten tcp -noreset" "$@"
