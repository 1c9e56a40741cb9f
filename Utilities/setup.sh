#!/bin/sh
# Install every dependency of SLIM-VTK from Debian 12 packages (only what is missing),
# then configure (CMake + Ninja, RelWithDebInfo) and build into build/.
# Idempotent; works as root on a fresh machine with no display. Run as another user, it
# uses sudo for apt-get.
#   Utilities/setup.sh [extra CMake arguments]
set -eu
cd "$(dirname "$0")/.."

# What uses each package (nothing else is installed):
#   build-essential cmake ninja-build pkg-config   the build (pkg-config: VTK's FindEXPAT)
#   libvtk9-dev vtk9 python3-vtk9                   VTK 9.1, its wrapping tools and Python
#   libeigen3-dev libnanoflann-dev                  SLIM::Core (fitter, normals), SLIM::IO
#   libcli11-dev                                    the slim tool's command line
#   libglm-dev                                      SLIM::Rendering (GLSL math as C++)
#   libegl-dev libgl-dev libx11-dev                 SLIM::Rendering (EGL, OpenGL, X)
#   libegl-mesa0 libgl1-mesa-dri                    Mesa's EGL and llvmpipe (headless tests)
#   xvfb xauth                                      the x11 tests (xvfb-run)
#   python3-numpy                                   the Python tests and examples
#   clang-format                                    the format check (SLIM::Format)
# OpenMesh is not installed: its IO failed the fuzz corpus (docs/dependencies.md).
packages="
  build-essential cmake ninja-build pkg-config
  libvtk9-dev vtk9 python3-vtk9
  libeigen3-dev libcli11-dev libnanoflann-dev
  libglm-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libx11-dev
  xvfb xauth
  python3-numpy
  clang-format
"

missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
if [ -n "$missing" ]; then
  echo "setup: installing:$missing"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  # shellcheck disable=SC2086
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
else
  echo "setup: all Debian packages present"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  "$@"
cmake --build build --parallel "$jobs"
echo "setup: built into build/ (run Utilities/test.sh to test)"

# The same project and tests built with AddressSanitizer + UndefinedBehaviorSanitizer
# (CMake/SLIMSanitizers.cmake) into build-asan/, which Utilities/test.sh runs too; egl
# backend only (the x11 tests run the same code in another window). SLIM_SANITIZE_BUILD=0
# skips it.
if [ "${SLIM_SANITIZE_BUILD:-1}" != 0 ]; then
  cmake -S . -B build-asan -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPython3_EXECUTABLE=/usr/bin/python3 \
    -DSLIM_SANITIZE=ON -DSLIM_TEST_BACKENDS=egl \
    "$@"
  cmake --build build-asan --parallel "$jobs"
  echo "setup: built the sanitizer build into build-asan/"
fi
