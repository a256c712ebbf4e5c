#!/usr/bin/env bash
# The instrumented half of the test command (README.md, "Sanitizers and fuzzing"): one clang tree,
# build-san/, with AddressSanitizer + UndefinedBehaviorSanitizer (leak checks on) and libFuzzer's
# coverage on every target of ours; in it
#   1. the test suite under the sanitizers — all of ctest but the two end-to-end runs that spend
#      their time in POV-Ray and Chromium (refscenes_suite, report_browser; the scenes they render
#      are rendered instrumented by the CLI, catalogue and stress tests), and
#   2. the fuzzers' smoke run: 2000 inputs per harness, stopping at the first finding.
# The tree is built without MPI (SPECTRAL_MPI=OFF: one process, the mpirun tests not registered):
# OpenMPI is not instrumented and keeps what MPI_Init allocates until exit, which LeakSanitizer
# reports; the tile composition the MPI render rests on is tested here all the same (TileCompose).
# Idempotent; run from anywhere. Exit status: the first failing step's.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash cmake/install-fuzz-deps.sh
cmake -S . -B build-san -DSPECTRAL_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 -DSPECTRAL_MPI=OFF
cmake --build build-san -j2
ctest --test-dir build-san --output-on-failure -j2 -E '^(refscenes_suite|report_browser)$'
bash tests/fuzz/run_fuzzers.sh build-san --runs 2000
