#!/usr/bin/env bash
# Radiosity against our path-traced reference on the measured Cornell box
# (refscenes/cornell_radiosity.json): agreement (mean, p99 ΔE00 of the whole image) and time, by
# solver and element count. The reference is rendered once, `"algorithm": "path"` on the same
# scene file at PATH_SPP samples per pixel, 16 wavelengths, max_depth 16; each radiosity variant
# is then solved and drawn by `spectral render` (wall time of the whole process, solve included)
# and compared with `compare images`.
# Usage: bench/radiosity_convergence.sh [BUILD_DIR] [PATH_SPP] [VARIANTS…]
#   a variant: SOLVER:ELEMENTS[:BF_EPSILON[:DISPLAY]]   e.g. progressive:800  hierarchical:12800:2e-5
#   (DISPLAY gouraud, the default, or gather: the ray-traced final gather, rendered with the solve)
set -euo pipefail
build=${1:-build} spp=${2:-1024}
shift $(($# > 2 ? 2 : $#))
variants=("$@")
((${#variants[@]})) || variants=(progressive:200 progressive:800 progressive:3200 hierarchical:3200:2e-5 hierarchical:12800:2e-5
                                 hierarchical:12800:5e-6 hierarchical:51200:5e-6 hierarchical:12800:5e-6:gather)
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$build" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ln -s "$root/refscenes/data" "$work/data"  # the scene's data files, relative to it
variant() {  # variant FILE ALGORITHM [SOLVER ELEMENTS EPS]
  python3 - "$root/refscenes/cornell_radiosity.json" "$@" <<'PY'
import json, sys
src, out, algorithm = sys.argv[1:4]
d = json.load(open(src))
d.pop("compare", None)
d["render"]["algorithm"] = algorithm
if algorithm == "path":
    d["render"].update({"max_depth": 16, "wavelengths": 16})
else:
    solver, elements, eps, display = sys.argv[4], int(sys.argv[5]), sys.argv[6], sys.argv[7]
    r = {"solver": solver, "elements": elements, "threshold": 1e-4, "display": display or "gouraud"}
    if solver == "hierarchical" and eps:
        r["bf_epsilon"] = float(eps)
    d["render"]["radiosity"] = r
json.dump(d, open(out, "w"), indent=1)
PY
}
echo "Cornell box, $(python3 -c "import json;print('×'.join(map(str,json.load(open('$root/refscenes/cornell_radiosity.json'))['camera']['resolution'])))") pixels; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
variant "$work/path.json" path
s=$(date +%s.%N)
"$build/bin/spectral" render "$work/path.json" -o "$work/path.exr" --spp "$spp" -q
e=$(date +%s.%N)
echo "reference: path tracer, $spp spp: $(echo "$e - $s" | bc) s wall"
printf '%-14s %9s %8s %9s %8s %8s %8s %10s\n' solver elements leaves links display mean p99 seconds
for v in "${variants[@]}"; do
  IFS=: read -r solver elements eps display <<<"$v"
  display=${display:-gouraud}
  variant "$work/r.json" radiosity "$solver" "$elements" "${eps:-}" "$display"
  log=$("$build/bin/spectral" radiosity "$work/r.json" -o "$work/r.sol.json" 2>&1)
  s=$(date +%s.%N)
  if [[ $display == gather ]]; then  # solved again inside: the gather needs the elements
    "$build/bin/spectral" render "$work/r.json" -o "$work/r.exr" -q
    solve=0
  else
    "$build/bin/spectral" render "$work/r.json" -o "$work/r.exr" --solution "$work/r.sol.json" -q
    solve=$(sed -nE 's/.* ([0-9.]+) s \(form factors.*/\1/p' <<<"$log")
  fi
  e=$(date +%s.%N)
  leaves=$(sed -nE 's/^radiosity: ([0-9]+) elements.*/\1/p' <<<"$log")
  links=$(sed -nE 's/.*; ([0-9]+) links.*/\1/p' <<<"$log")
  metrics=$("$build/bin/compare" images "$work/r.exr" "$work/path.exr" --json)
  mean=$(python3 -c "import json,sys;m=json.loads(sys.argv[1]);print('%.3f'%m['delta_e2000']['mean'])" "$metrics")
  p99=$(python3 -c "import json,sys;m=json.loads(sys.argv[1]);print('%.3f'%m['delta_e2000']['p99'])" "$metrics")
  printf '%-14s %9s %8s %9s %8s %8s %8s %10s\n' "$solver" "$elements" "$leaves" "${links:--}" "$display" "$mean" "$p99" \
    "$(echo "$solve + $e - $s" | bc)"
done
