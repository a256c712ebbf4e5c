#!/usr/bin/env bash
# The MPI render (spectral/mpi/distributed_render.h), run by ctest when the build has MPI:
#  1. K = 1, 2, 3 ranks give an EXR bitwise identical to the plain single-process render, for a
#     local scene, a Whitted scene and an area-light scene (the same seed);
#  2. a rank killed mid-render ends the job with a non-zero exit, an error naming the rank, and no
#     output file (rank 0 writes only after every rank's tiles arrived).
# Usage: mpi_render_test.sh SPECTRAL_BINARY SOURCE_DIR WORK_DIR
set -uo pipefail
spectral=$1 src=$2 work=$3/mpi-test
rm -rf "$work" && mkdir -p "$work"
mpirun=(mpirun --oversubscribe)
[[ $(id -u) == 0 ]] && mpirun+=(--allow-run-as-root)
fail=0
for scene in phong whitted area_light; do
  "$spectral" render "$src/refscenes/$scene.json" -o "$work/$scene.plain.exr" --spp 3 --threads 1 --quiet || { echo "FAIL: plain render of $scene"; fail=1; continue; }
  for k in 1 2 3; do
    if ! "${mpirun[@]}" -np "$k" "$spectral" render "$src/refscenes/$scene.json" -o "$work/$scene.k$k.exr" --spp 3 --threads 1 --quiet 2>"$work/$scene.k$k.log"; then
      echo "FAIL: $scene under mpirun -np $k:"; cat "$work/$scene.k$k.log"; fail=1
    elif cmp -s "$work/$scene.plain.exr" "$work/$scene.k$k.exr"; then
      echo "ok: $scene, K = $k: bitwise identical to the single-process render"
    else
      echo "FAIL: $scene, K = $k differs from the single-process render"; fail=1
    fi
  done
done

# A rank killed while it renders: area_light at many samples takes seconds per rank.
out=$work/killed.exr
"${mpirun[@]}" -np 2 "$spectral" render "$src/refscenes/area_light.json" -o "$out" --spp 2048 --threads 1 --quiet 2>"$work/killed.log" &
job=$!
victim=""
for _ in $(seq 200); do  # up to 20 s for rank 1 to start
  for pid in $(pgrep -f "render $src/refscenes/area_light.json -o $out"); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1'; then victim=$pid; fi
  done
  [[ -n $victim ]] && grep -q "rank 1 of 2" "$work/killed.log" && break
  sleep 0.1
done
if [[ -z $victim ]]; then
  echo "FAIL: rank 1 of the kill test never started"; cat "$work/killed.log"; kill $job 2>/dev/null; fail=1
else
  sleep 0.5
  kill -KILL "$victim"
  wait $job; rc=$?
  if ((rc == 0)); then echo "FAIL: mpirun exited 0 after rank 1 was killed"; fail=1; fi
  if [[ -e $out ]] || compgen -G "$work/*.tmp*" >/dev/null || compgen -G "$work/.spectral*" >/dev/null; then
    echo "FAIL: output left behind after a killed rank:"; ls -la "$work"; fail=1
  fi
  if grep -qE "process rank 1 .*(exited|signal|killed)" "$work/killed.log"; then
    echo "ok: killed rank 1 → exit $rc, no output, and the error names the rank:"; grep -E "process rank 1" "$work/killed.log" | head -3
  else
    echo "FAIL: the error does not name rank 1:"; cat "$work/killed.log"; fail=1
  fi
fi
exit $fail
