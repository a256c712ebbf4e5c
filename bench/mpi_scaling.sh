#!/usr/bin/env bash
# The MPI render's speed-up and traffic (README.md, "Scaling out"): one frame rendered by
# `mpirun -np K spectral render` for K = 1 and 2 (one thread per rank, so that K ranks use K
# cores), each the median of REPEATS runs, and the tile sums rank 0 gathers per frame.
# Usage: bench/mpi_scaling.sh [BUILD_DIR] [SCENE] [SPP] [REPEATS]
set -euo pipefail
build=${1:-build} scene=${2:-refscenes/area_light.json} spp=${3:-64} repeats=${4:-3}
mpirun=(mpirun --oversubscribe)
[[ $(id -u) == 0 ]] && mpirun+=(--allow-run-as-root)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "scene $scene, $spp spp, one thread per rank, median of $repeats; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A median
for k in 1 2; do
  times=()
  for _ in $(seq "$repeats"); do
    s=$(date +%s.%N)
    "${mpirun[@]}" -np "$k" "$build/bin/spectral" render "$scene" -o "$out/k$k.exr" --spp "$spp" --threads 1 2>"$out/log"
    e=$(date +%s.%N)
    times+=("$(echo "$e - $s" | bc)")
  done
  median[$k]=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(((repeats + 1) / 2))p")
  echo "K = $k: ${median[$k]} s wall (runs: ${times[*]}); $(grep -o '[0-9.]* MB of tile sums' "$out/log" || echo 'no gather (one rank)')"
done
cmp -s "$out/k1.exr" "$out/k2.exr" && echo "K = 2 output bitwise identical to K = 1"
echo "speed-up K = 2 over K = 1: $(echo "scale=3; ${median[1]} / ${median[2]}" | bc)"
