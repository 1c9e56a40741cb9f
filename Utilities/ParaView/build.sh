#!/bin/sh
# Configure and build the SLIM ParaView plugin (Module/ParaView/) into build-paraview/, against
# Debian's ParaView 5.11 and its own VTK 9.2, inside the environment of pv-env.sh. The
# main build (build/, VTK 9.1) is not touched. Exit 77 when the machine cannot make the
# environment (see pv-env.sh).
#   Utilities/ParaView/build.sh [extra CMake arguments]
set -eu
cd "$(dirname "$0")/../.."
env_sh=Utilities/ParaView/pv-env.sh
$env_sh --prepare
jobs=$(nproc 2>/dev/null || echo 2)
launcher=""
if command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache"
fi
# shellcheck disable=SC2086
$env_sh cmake -S Module/ParaView -B build-paraview/build -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo $launcher "$@"
$env_sh cmake --build build-paraview/build --parallel "$jobs"
echo "pv-build: plugin built into build-paraview/build"
