#!/usr/bin/env bash
# Installs the Debian 12 packages the toolkit needs. Idempotent: does nothing when all are there.
set -euo pipefail
pkgs=(cmake g++ make pkg-config git python3
      libopenimageio-dev openimageio-tools libopencolorio-dev opencolorio-tools
      libopenexr-dev libimath-dev libembree-dev libtbb-dev nlohmann-json3-dev libcli11-dev libfmt-dev
      libgtest-dev libbenchmark-dev libtinyobjloader-dev libkainjow-mustache-dev povray colord-data
      libosmesa6-dev libgl-dev  # OSMesa (Mesa llvmpipe, off-screen) and GL/gl.h: compare's OpenGL reference (compare/glref)
      chromium nodejs)  # chromium + node: the report's browser test (tests/report)
# npm ships inside some nodejs builds (NodeSource); Debian's own nodejs needs the npm package.
command -v npm >/dev/null 2>&1 || pkgs+=(npm)
# Installs those of the packages given that are not installed yet (with their recommended
# packages when the first argument is --recommends); nothing when all are there.
install_missing() {
  local recommends=--no-install-recommends
  if [[ $1 == --recommends ]]; then
    recommends=
    shift
  fi
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q ${recommends:+"$recommends"} "${missing[@]}"
}
install_missing "${pkgs[@]}"
# OpenMPI for `mpirun -np K spectral render` (spectral/mpi, tests/mpi): installed with its
# recommended packages (hwloc's plugins, PMIx), as the tests were run with them.
install_missing --recommends openmpi-bin libopenmpi-dev
