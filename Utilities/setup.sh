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
#   qtbase5-dev libqt5opengl5-dev libvtk9-qt-dev    SLIM::Qt and slim-studio (Qt5 widgets,
#                                                   QVTKOpenGLNativeWidget), their QtTests
#   libopenmesh-dev                                 the decimater of `slim compare` (its
#                                                   equal-memory mesh); OpenMesh's IO is not
#                                                   used (docs/dependencies.md)
packages="
  build-essential cmake ninja-build pkg-config
  libvtk9-dev vtk9 python3-vtk9
  libeigen3-dev libcli11-dev libnanoflann-dev
  libglm-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libx11-dev
  xvfb xauth
  python3-numpy
  clang-format
  qtbase5-dev libqt5opengl5-dev libvtk9-qt-dev
  libopenmesh-dev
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

# The ParaView plugin (#15, docs/paraview.md): Debian's ParaView 5.11 with its own VTK 9.2,
# beside VTK 9.1. --no-install-recommends is required: with recommends apt removes
# libvtk9-dev. python3-paraview conflicts with python3-vtk9 and is never installed:
# Utilities/ParaView/pv-env.sh unpacks it privately. Where that environment cannot be made
# (not root, no unshare) the plugin is not built and its tests skip.
#   paraview paraview-dev                    ParaView 5.11 (pvbatch, pvserver; its CMake package)
#   libqt5svg5-dev qttools5-dev qtxmlpatterns5-dev-tools   what find_package(ParaView) needs
#   openmpi-bin                              mpiexec (ParaView's MPI is Open MPI)
if [ "${SLIM_SKIP_PARAVIEW:-0}" != 1 ] && [ "$(id -u)" -eq 0 ] &&
  unshare -m --propagation private true 2>/dev/null; then
  pv_missing=""
  for p in paraview paraview-dev libqt5svg5-dev qttools5-dev qtxmlpatterns5-dev-tools openmpi-bin; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      pv_missing="$pv_missing $p"
    fi
  done
  if [ -n "$pv_missing" ]; then
    echo "setup: installing (ParaView plugin):$pv_missing"
    env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    # shellcheck disable=SC2086
    env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $pv_missing
  fi
  Utilities/ParaView/build.sh
else
  echo "setup: ParaView plugin not built (needs root and unshare -m; SLIM_SKIP_PARAVIEW=1 skips it)"
fi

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
