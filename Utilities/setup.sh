#!/bin/sh
# Install every dependency of SLIM-VTK from Debian 12 packages (only what is missing),
# then configure (CMake + Ninja, RelWithDebInfo) and build into build/.
# Idempotent; works as root on a fresh machine with no display. Run as another user, it
# uses sudo for apt-get.
#   Utilities/setup.sh [extra CMake arguments]
set -eu
cd "$(dirname "$0")/.."

packages="
  build-essential cmake ninja-build pkg-config
  libvtk9-dev vtk9 python3-vtk9 libvtk9-qt-dev
  libglm-dev libopenmesh-dev libeigen3-dev libcli11-dev libnanoflann-dev nlohmann-json3-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libx11-dev
  xvfb xauth
  libgtest-dev libbenchmark-dev
  python3-numpy python3-matplotlib python3-pytest python3-pyqt5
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
