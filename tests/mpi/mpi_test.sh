#!/usr/bin/env bash
# The MPI runs (spectral/mpi), run by ctest when the build has MPI:
#  1. K = 1, 2, 3 ranks give an EXR bitwise identical to the plain single-process render, for a
#     local scene, a Whitted scene, an area-light scene and the path-traced Cornell box (with its
#     standard-error EXR) (the same seed);
#  2. a rank killed mid-render ends the job with a non-zero exit, an error naming the rank, and no
#     output file (rank 0 writes only after every rank's tiles arrived);
#  3. `compare suite` under K = 2 writes the same verdicts and metrics as K = 1 (timings aside);
#  4. a rank killed mid-suite ends the job with a non-zero exit and keeps the finished scenes'
#     pages, with an index that says the suite is partial.
# Usage: mpi_test.sh SPECTRAL_BINARY COMPARE_BINARY SOURCE_DIR WORK_DIR
set -uo pipefail
spectral=$1 compare=$2 src=$3 work=$4/mpi-test
rm -rf "$work" && mkdir -p "$work"
mpirun=(mpirun --oversubscribe)
[[ $(id -u) == 0 ]] && mpirun+=(--allow-run-as-root)
fail=0
for scene in phong whitted area_light cornell_path; do
  "$spectral" render "$src/refscenes/$scene.json" -o "$work/$scene.plain.exr" --spp 3 --threads 1 --quiet || { echo "FAIL: plain render of $scene"; fail=1; continue; }
  for k in 1 2 3; do
    if ! "${mpirun[@]}" -np "$k" "$spectral" render "$src/refscenes/$scene.json" -o "$work/$scene.k$k.exr" --spp 3 --threads 1 --quiet 2>"$work/$scene.k$k.log"; then
      echo "FAIL: $scene under mpirun -np $k:"; cat "$work/$scene.k$k.log"; fail=1
    elif cmp -s "$work/$scene.plain.exr" "$work/$scene.k$k.exr" &&
         { [[ ! -e $work/$scene.plain.stderr.exr ]] || cmp -s "$work/$scene.plain.stderr.exr" "$work/$scene.k$k.stderr.exr"; }; then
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

# The suite: four small scenes, K = 1 against K = 2.
mkdir -p "$work/scenes"
cp "$src"/refscenes/{phong,lambert,spot,ambient}.json "$work/scenes/"
"$compare" suite "$work/scenes" -o "$work/suite1" --spp 4 --threads 1 -q; rc1=$?
"${mpirun[@]}" -np 2 "$compare" suite "$work/scenes" -o "$work/suite2" --spp 4 --threads 1 -q 2>"$work/suite2.log"; rc2=$?
if ((rc1 != rc2)); then echo "FAIL: suite exit $rc1 with one process, $rc2 with two"; cat "$work/suite2.log"; fail=1; fi
if python3 - "$work/suite1" "$work/suite2" <<'PY'
import json, re, sys, pathlib
a, b = map(pathlib.Path, sys.argv[1:3])
def strip(d):  # timings differ between runs; everything else must not
    if isinstance(d, dict): return {k: strip(v) for k, v in d.items() if "second" not in k and "time" not in k}
    if isinstance(d, list): return [strip(x) for x in d]
    return d
bad = [f.name for f in sorted(a.glob("*.json")) if strip(json.loads(f.read_text())) != strip(json.loads((b / f.name).read_text()))]
rows = lambda p: re.sub(r'data-v="[^"]*">[0-9.]+ (s|ms)<', "T<", (p / "index.html").read_text())
if bad or sorted(p.name for p in a.glob("*.json")) != sorted(p.name for p in b.glob("*.json")) or rows(a) != rows(b):
    print("differ:", bad); sys.exit(1)
PY
then echo "ok: compare suite, K = 2: the same verdicts, metrics and index as K = 1 (exit $rc2)"
else echo "FAIL: compare suite under K = 2 differs from K = 1"; fail=1; fi

# A rank killed mid-suite: the finished scenes' pages stay, the index says partial.
"${mpirun[@]}" -np 2 "$compare" suite "$work/scenes" -o "$work/suite_killed" --spp 64 --threads 1 -q 2>"$work/suite_killed.log" &
job=$!
victim=""
for _ in $(seq 600); do  # up to 60 s for the first scene to finish
  if [[ -z $victim ]]; then
    for pid in $(pgrep -f "suite $work/scenes -o $work/suite_killed"); do
      tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && victim=$pid
    done
  fi
  [[ -n $victim && -e $work/suite_killed/index.html ]] && break
  sleep 0.1
done
if [[ -z $victim || ! -e $work/suite_killed/index.html ]]; then
  echo "FAIL: the kill test's suite never finished a scene"; cat "$work/suite_killed.log"; kill $job 2>/dev/null; fail=1
else
  kill -KILL "$victim"
  wait $job; rc=$?
  if ((rc == 0)); then echo "FAIL: mpirun exited 0 after rank 1 was killed mid-suite"; fail=1
  elif grep -q "partial: [0-9] of 4 scenes finished" "$work/suite_killed/index.html" && grep -qE "process rank 1 .*(exited|signal|killed)" "$work/suite_killed.log"; then
    echo "ok: killed rank 1 mid-suite → exit $rc, index kept: $(grep -o 'partial: [0-9] of 4 scenes finished' "$work/suite_killed/index.html" | head -1)"
  else
    echo "FAIL: after a killed rank the index does not say partial, or the error does not name the rank"; cat "$work/suite_killed.log"; fail=1
  fi
fi
exit $fail
