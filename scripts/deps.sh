#!/usr/bin/env bash
# Installs gelmech's Debian 12 build and test dependencies that are missing (sourced by run.sh and test.sh).
# GELMECH_EXTRA_PACKAGES adds more (CI uses it for the reference engines liggghts and lammps).
gelmech_packages="g++ cmake make pkg-config python3 libeigen3-dev libgsl-dev libboost-dev libboost-math-dev doctest-dev
  libbenchmark-dev librandom123-dev libcli11-dev nlohmann-json3-dev libxxhash-dev python3-matplotlib python3-vtk9 python3-gsd
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-scipy python3-mpmath
  ${GELMECH_EXTRA_PACKAGES:-}"
# python3-matplotlib: the figures of gelmech-consolidate (scripts/plot_results.py). python3-gsd: the gsd package's
# readers check the GSD trajectories (tests/output/check_gsd.py, examples/protocol/trajectory_test.py).
# pybind11-dev, python3-pybind11, python3-dev, python3-numpy: the Python module gelmech (GELMECH_PYTHON, ON when they
# are found for /usr/bin/python3; docs/python.md). python3-pytest runs its tests; python3-scipy and python3-mpmath
# compute their independent references (quadrature, least squares, 50-digit closed forms).
# python3-vtk9: VTK's reader checks the .vtp/.pvd output (tests/output). python3-paraview ships the same vtk module
# and conflicts with python3-vtk9 (installing it would remove ParaView), so a system python3 that already imports
# vtk counts as having it.

gelmech_install_deps() {
  local missing=()
  for p in $gelmech_packages; do
    if [ "$p" = python3-vtk9 ] && /usr/bin/python3 -c "import vtk" >/dev/null 2>&1; then continue; fi
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "gelmech: installing Debian packages: ${missing[*]}" >&2
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "gelmech: need root or sudo to install ${missing[*]}" >&2; return 1; }
    sudo="sudo"
  fi
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

gelmech_configure() {  # gelmech_configure <build dir> [cmake args...]
  local dir=$1; shift
  cmake -S "$(dirname "${BASH_SOURCE[0]}")/.." -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
}
