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
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# OpenMPI for `mpirun -np K spectral render` (spectral/mpi, tests/mpi): installed with its
# recommended packages (hwloc's plugins, PMIx), as the tests were run with them.
mpi=(openmpi-bin libopenmpi-dev)
mpi_missing=()
for p in "${mpi[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || mpi_missing+=("$p")
done
if ((${#mpi_missing[@]})); then
  echo "install-deps: installing ${mpi_missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q "${mpi_missing[@]}"
fi
