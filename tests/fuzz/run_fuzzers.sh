#!/usr/bin/env bash
# Runs the libFuzzer harnesses of a -DSPECTRAL_FUZZ=ON build tree (README.md, "Sanitizers and fuzzing").
#
#   bash tests/fuzz/run_fuzzers.sh BUILD_DIR --runs N [TARGET...]      smoke: N inputs per harness, stop at
#                                                                     the first finding (exit 1)
#   bash tests/fuzz/run_fuzzers.sh BUILD_DIR --seconds S [TARGET...]   long run: S seconds per harness in
#                                                                     libFuzzer's fork mode, going on after
#                                                                     findings (each one saved); exit 1 if any
# TARGET is a harness name without the fuzz_ prefix (default: all six). Seeds are read from the
# repository (the reference scenes and their data by path, tests/fuzz/corpus/*); new corpus entries
# go to BUILD_DIR/fuzz/corpus/TARGET, findings to BUILD_DIR/fuzz/artifacts/TARGET/, logs to
# BUILD_DIR/fuzz/TARGET.log. The working directory is the repository root (the spectrum-spec
# seeds name CSV files relative to it).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ $# -ge 3 ]] || { sed -n '4,10p' "$0" >&2; exit 2; }
build=$(cd "$1" && pwd); mode=$2; amount=$3; shift 3
targets=("$@")
((${#targets[@]})) || targets=(scene_loader spectrum_csv ies obj_mesh spectrum_spec image_metrics)

seeds() {
  local c=$root/tests/fuzz/corpus/$1
  case $1 in
    scene_loader) echo "$c $root/refscenes $root/scenes" ;;
    spectrum_csv) echo "$c $root/refscenes/data $root/spectral/data" ;;
    *) echo "$c" ;;
  esac
}
dict() {
  case $1 in
    scene_loader) echo "$root/tests/fuzz/scene.dict" ;;
    spectrum_spec | ies | obj_mesh) echo "$root/tests/fuzz/$1.dict" ;;
  esac
}

# Leaks are findings; a hang is an input that takes more than 10 s (generous under ASan for inputs
# of a few kB); 2 GB of RSS is an out-of-memory finding.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
common=(-timeout=10 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1)
status=0
cd "$root"
for t in "${targets[@]}"; do
  exe=$build/bin/fuzz_$t
  [[ -x $exe ]] || { echo "run_fuzzers: $exe not built (cmake --build $1 --target fuzzers)" >&2; exit 2; }
  out=$build/fuzz/corpus/$t art=$build/fuzz/artifacts/$t log=$build/fuzz/$t.log
  mkdir -p "$out" "$art"
  args=("${common[@]}" -artifact_prefix="$art/")
  d=$(dict "$t"); [[ -n $d ]] && args+=(-dict="$d")
  case $mode in
    --runs) args+=(-runs="$amount") ;;
    --seconds) args+=(-max_total_time="$amount" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1) ;;
    *) echo "run_fuzzers: expected --runs or --seconds, not '$mode'" >&2; exit 2 ;;
  esac
  # shellcheck disable=SC2046  # seeds: a list of folders
  if "$exe" "${args[@]}" "$out" $(seeds "$t") >"$log" 2>&1; then r=0; else r=$?; fi
  found=$(find "$art" -type f | wc -l)
  echo "fuzz_$t: exit $r, $(grep -E '^stat::number_of_executed_units|^#[0-9]+' "$log" | tail -n 1), findings in $art: $found"
  if ((r != 0 || found != 0)); then status=1; tail -n 30 "$log"; fi
done
exit $status
