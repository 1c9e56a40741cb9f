#!/bin/sh
# One short benchmark run for a machine with an NVIDIA GPU, headless through an EGL device
# (no X server): builds `slim` if needed, probes the context (`slim info --gl`), then runs
# Table 1 (`slim bench table --csv OUT`), the LOD sweeps (`slim bench lod`) and the
# frame-rate / billboard figures (`slim bench render`) and prints them. A few minutes at most.
#
#   Utilities/Benchmarks/run-gpu-bench.sh [OUT]       (default OUT: $OUT/slim-bench, else
#                                                      build-gpu/bench)
# Environment: SLIM_BENCH_BUILD (build folder, default build-gpu), SLIM_SHARED_DIR (folder
# with data/slim and data/models; default ../shared beside the repository, if present;
# without it only the generated models run), SLIM_BENCH_ARGS (extra options of `slim bench
# table` and `slim bench render`: those they share, e.g. --size, --backend, models).
set -eu

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${SLIM_BENCH_BUILD:-$root/build-gpu}
if [ $# -ge 1 ]; then
  out=$1
elif [ -n "${OUT:-}" ]; then
  out=$OUT/slim-bench
else
  out=$build/bench
fi
mkdir -p "$out"
log=$out/run-gpu-bench.log
: > "$log"
say() { echo "$@" | tee -a "$log"; }

if [ ! -x "$build/bin/slim" ]; then
  say "== building slim in $build"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
    -DPython3_EXECUTABLE=/usr/bin/python3 >> "$log" 2>&1 ||
    { tail -30 "$log"; echo "configure failed (Utilities/setup.sh installs the packages)"; exit 1; }
  ninja -C "$build" slim >> "$log" 2>&1 || { tail -30 "$log"; echo "build failed"; exit 1; }
fi

if [ -z "${SLIM_SHARED_DIR:-}" ] && [ -d "$root/../shared/data" ]; then
  SLIM_SHARED_DIR=$(cd "$root/../shared" && pwd)
fi
[ -n "${SLIM_SHARED_DIR:-}" ] && export SLIM_SHARED_DIR

# EGL on the NVIDIA device, no X.
unset DISPLAY
export SLIM_GL_BACKEND=egl SLIM_EGL_PLATFORM=device
export __GLX_VENDOR_LIBRARY_NAME=nvidia

say "== machine"
{ nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 || true
  grep -m1 'model name' /proc/cpuinfo; echo "nproc $(nproc), load $(cat /proc/loadavg)"; } |
  tee -a "$log"

say "== slim info --gl"
timeout 60 "$build/bin/slim" info --gl --backend egl 2>&1 | tee -a "$log"

# Table 1 on every model available (the shared scans with the shared data; the generated
# torus and the dense LOD torus always). The trees are kept for the LOD sweep below.
trees=$build/bench-trees
say "== slim bench table --csv $out"
# shellcheck disable=SC2086
timeout 300 "$build/bin/slim" bench table --csv "$out" --frames 50 --warmup 5 --max-seconds 5 \
  --cpu-frames 2 --save-trees "$trees" ${SLIM_BENCH_ARGS:-} 2>&1 | tee -a "$log"

# LOD speed-up and fidelity on the dense torus per threshold and zoom, both cuts.
for cut in radius error; do
  say "== slim bench lod ($cut cut, dense)"
  timeout 120 "$build/bin/slim" bench lod "$trees/dense.vtp" --thresholds 1,2,3,4 \
    --zooms 0.5,1,1.6 --lod-cut "$cut" --reference 4 --frames 20 --warmup 3 --max-seconds 2 \
    2>&1 | tee -a "$log" || say "(LOD sweep failed or timed out)"
done

say "== slim bench render"
# shellcheck disable=SC2086
timeout 240 "$build/bin/slim" bench render --frames 50 --warmup 5 --max-seconds 5 \
  --cpu-frames 2 ${SLIM_BENCH_ARGS:-} 2>&1 | tee "$out/render.md" | tee -a "$log"

say "== $out/table1.md"
cat "$out/table1.md"
