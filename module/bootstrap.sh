#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what Faithful needs on Debian bookworm and configures + builds it.
#   source module/bootstrap.sh; faithful_build [a|b]
# Stack a: Debian VTK 9.1 (libvtk9-dev python3-vtk9).
# Stack b: Debian ParaView 5.11 with its VTK 9.2 (paraview-dev python3-paraview); builds
#          the ParaView plugin too. The two stacks conflict in apt: asking for one removes
#          the other. Without an argument (or FAITHFUL_STACK) the installed stack is used,
#          stack a when none is.
set -euo pipefail
FAITHFUL_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

faithful_common_packages="cmake ninja-build g++ ccache libcgal-dev libgmp-dev libmpfr-dev \
libeigen3-dev libtbb-dev libnanoflann-dev libgtest-dev libbenchmark-dev xvfb xauth \
python3-numpy"
faithful_stack_a_packages="libvtk9-dev python3-vtk9"
# paraview-dev's CMake config (VTK's find-packages) needs the -dev packages of VTK's
# third-party libraries and MPI but does not depend on them; stack a gets them through
# libvtk9-dev, a fresh machine asked for stack b does not (seen: "MPI::MPI_C includes
# non-existent path", "Could NOT find double-conversion").
faithful_stack_b_packages="paraview paraview-dev python3-paraview libopenmpi-dev \
libdouble-conversion-dev libutfcpp-dev zlib1g-dev libtiff-dev libtheora-dev libpng-dev \
libxml2-dev liblzma-dev liblz4-dev libjpeg-dev libglew-dev libgl2ps-dev libfreetype6-dev \
libexpat1-dev libx11-dev libgl-dev libpython3-dev"

faithful_installed() { dpkg-query -W -f='${Status}\n' "$@" 2>/dev/null | grep -c "install ok installed" | grep -qx "$#"; }

faithful_detect_stack() {
  if [ -n "${1:-}" ]; then echo "$1"; return; fi
  if [ -n "${FAITHFUL_STACK:-}" ]; then echo "$FAITHFUL_STACK"; return; fi
  if faithful_installed $faithful_stack_b_packages && ! faithful_installed $faithful_stack_a_packages; then
    echo b
  else
    echo a
  fi
}

faithful_install() {
  local stack="$1" wanted
  if [ "$stack" = b ]; then wanted="$faithful_common_packages $faithful_stack_b_packages"
  else wanted="$faithful_common_packages $faithful_stack_a_packages"; fi
  # shellcheck disable=SC2086
  if faithful_installed $wanted; then return 0; fi
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "faithful: installing stack $stack packages (apt)"
  $sudo apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $wanted >/dev/null
}

# faithful_build [a|b] -> builds into $FAITHFUL_ROOT/build-<stack>; sets FAITHFUL_BUILD_DIR.
faithful_build() {
  local stack
  stack="$(faithful_detect_stack "${1:-}")"
  faithful_install "$stack"
  FAITHFUL_BUILD_DIR="$FAITHFUL_ROOT/build-$stack"
  local plugin=OFF
  [ "$stack" = b ] && plugin=ON
  cmake -S "$FAITHFUL_ROOT" -B "$FAITHFUL_BUILD_DIR" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 \
    -DFAITHFUL_BUILD_PARAVIEW_PLUGIN=$plugin >/dev/null
  cmake --build "$FAITHFUL_BUILD_DIR" -j "$(nproc)"
  export FAITHFUL_BUILD_DIR
  # The one variable the build tree's Python package needs.
  export PYTHONPATH="$FAITHFUL_BUILD_DIR/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
}
