#!/bin/sh
# Run a command in an environment where Debian 12's ParaView 5.11 (its own VTK 9.2) works
# beside Debian's VTK 9.1 (libvtk9-dev, python3-vtk9), which this machine keeps installed.
#
# python3-paraview (pvpython, ParaView's Python modules, and the files that
# find_package(ParaView) names) conflicts with python3-vtk9: both ship
# /usr/lib/python3/dist-packages/vtkmodules. So python3-paraview is never installed: its
# .deb is unpacked (apt-get download + dpkg-deb -x) into a private folder, and the command
# runs in a private mount namespace (unshare -m, root only) in which that folder is
# overlaid on /usr/lib/python3/dist-packages, /usr/bin and /usr/lib/x86_64-linux-gnu/vtk,
# with dist-packages/vtkmodules bind-mounted over VTK 9.1's (an overlay would merge the
# two vtkmodules folders and Python would load VTK 9.1's modules). Nothing outside the
# namespace changes.
#
#   Utilities/ParaView/pv-env.sh --check          exit 0 if the environment can be made,
#                                                 else 77 with one line saying why
#   Utilities/ParaView/pv-env.sh --prepare        download and unpack python3-paraview
#   Utilities/ParaView/pv-env.sh COMMAND [ARG...] run COMMAND inside the environment
#
# The unpacked package lives in $SLIM_PARAVIEW_ROOT (default: build-paraview/python3-paraview
# of this source tree). Exit status 77 (ctest's SKIP_RETURN_CODE in the plugin tests): this
# machine cannot make the environment.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
root=${SLIM_PARAVIEW_ROOT:-$source_dir/build-paraview/python3-paraview}
skip=77

cannot() {
  echo "pv-env: cannot make the ParaView environment: $*" >&2
  exit $skip
}

check() {
  [ "$(id -u)" -eq 0 ] || cannot "not root (needs unshare -m and mounts)"
  command -v unshare >/dev/null 2>&1 || cannot "no unshare command"
  for f in /usr/bin/pvbatch /usr/bin/pvserver /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11; do
    [ -e "$f" ] || cannot "$f missing (Utilities/setup.sh installs paraview paraview-dev)"
  done
  unshare -m --propagation private true 2>/dev/null || cannot "unshare -m is not permitted here"
}

prepare() {
  if [ -d "$root/usr/lib/python3/dist-packages/vtkmodules" ]; then
    return 0
  fi
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  # apt's sandbox user cannot write into a root-only mktemp folder: download as root.
  (cd "$tmp" && apt-get download -qq -o APT::Sandbox::User=root python3-paraview) \
    || cannot "apt-get download python3-paraview failed"
  mkdir -p "$root.partial"
  dpkg-deb -x "$tmp"/python3-paraview_*.deb "$root.partial"
  rm -rf "$root"
  mv "$root.partial" "$root"
  echo "pv-env: python3-paraview unpacked into $root"
}

case "${1:-}" in
  --check)
    check
    exit 0
    ;;
  --prepare)
    check
    prepare
    exit 0
    ;;
  "")
    echo "usage: pv-env.sh --check | --prepare | COMMAND [ARG...]" >&2
    exit 2
    ;;
esac

check
[ -d "$root/usr/lib/python3/dist-packages/vtkmodules" ] \
  || cannot "python3-paraview not unpacked in $root (run Utilities/ParaView/pv-env.sh --prepare)"

export SLIM_PARAVIEW_ROOT="$root"
exec unshare -m --propagation private sh -c '
  set -e
  r=$SLIM_PARAVIEW_ROOT
  d=/usr/lib/python3/dist-packages
  mount -t overlay overlay -o "lowerdir=$r$d:$d" "$d"
  mount --bind "$r$d/vtkmodules" "$d/vtkmodules"
  mount -t overlay overlay -o "lowerdir=$r/usr/bin:/usr/bin" /usr/bin
  v=/usr/lib/x86_64-linux-gnu/vtk
  mount -t overlay overlay -o "lowerdir=$r$v:$v" "$v"
  exec "$@"
' pv-env "$@"
