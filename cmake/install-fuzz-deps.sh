#!/usr/bin/env bash
# Installs what the fuzz harnesses need on top of cmake/install-deps.sh (README.md, "Sanitizers and
# fuzzing"): Debian 12's clang 14 and its libFuzzer. Idempotent: does nothing when both are there.
set -euo pipefail
bash "$(dirname "$0")/install-deps.sh"
pkgs=(clang-14 libfuzzer-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-fuzz-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
