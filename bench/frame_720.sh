#!/usr/bin/env bash
# One 1280 × 720 frame, one ray per pixel (no antialiasing), one thread, ours against POV-Ray
# (issue 12's frame target): the CPU seconds (user + system) of each whole process, the median of
# REPEATS runs, and POV-Ray's own CPU-seconds from its statistics beside them. Both render the
# same scene file (the POV-Ray scene is generated from it by `compare translate`).
# Usage: bench/frame_720.sh [BUILD_DIR] [REPEATS] [SCENE …]
#   default scenes: refscenes/phong.json (flat spectra, two point lights with shadows) and
#   refscenes/colour_noise.json (a lifted-RGB sphere at N = 8, D65 point light).
set -euo pipefail
build=${1:-build} repeats=${2:-5}
shift $(($# > 2 ? 2 : $#))
scenes=("$@")
[[ ${#scenes[@]} -gt 0 ]] || scenes=(refscenes/phong.json refscenes/colour_noise.json)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cpu() {  # CPU seconds (user + sys) of the command, its output discarded
  local t
  t=$( { TIMEFORMAT='%U %S'; time "$@" >"$out/log" 2>&1; } 2>&1 )
  echo "$t" | awk '{printf "%.3f", $1 + $2}'
}
median() { printf '%s\n' "$@" | sort -n | sed -n "$((($# + 1) / 2))p"; }
echo "1280×720, 1 ray per pixel, one thread, median of $repeats; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .json)
  "$build/bin/compare" translate "$scene" -o "$out/$name.pov" --spp 1 >/dev/null
  ours=() pov=() povOwn=()
  for _ in $(seq "$repeats"); do
    ours+=("$(cpu "$build/bin/spectral" render "$scene" -o "$out/ours.exr" --resolution 1280 720 --spp 1 --pixel center --threads 1 -q)")
    pov+=("$(cpu povray -D -V +FE "+O$out/pov.exr" "+I$out/$name.pov" +W1280 +H720 -A +WT1)")
    povOwn+=("$(grep -o '[0-9.]* CPU-seconds total' "$out/log" | awk '{s += $1} END {printf "%.3f", s}')")
  done
  o=$(median "${ours[@]}") p=$(median "${pov[@]}") po=$(median "${povOwn[@]}")
  echo "$name: ours $o s CPU, POV-Ray $p s CPU (its statistics: $po CPU-s); POV-Ray / ours = $(echo "scale=2; $p / $o" | bc)"
done
