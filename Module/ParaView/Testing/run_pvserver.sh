#!/bin/sh
# Inside pv-env.sh: start `mpiexec -n RANKS pvserver` on PORT under one Xvfb display, render
# with a pvpython client that loads the plugin on both sides (slim_render.py --url), stop the
# server. Arguments: RANKS PORT LOG then slim_render.py's arguments (without --url).
set -eu
ranks=$1 port=$2 log=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mpiexec --allow-run-as-root --oversubscribe -n "$ranks" \
  pvserver --server-port="$port" --force-offscreen-rendering >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true' EXIT
i=0
until grep -q "Accepting connection" "$log" 2>/dev/null; do
  i=$((i + 1))
  if [ "$i" -gt 120 ] || ! kill -0 "$server" 2>/dev/null; then
    echo "run_pvserver: pvserver did not start:" >&2
    cat "$log" >&2
    exit 1
  fi
  sleep 0.5
done
pvpython "$here/slim_render.py" --url "cs://localhost:$port" "$@"
