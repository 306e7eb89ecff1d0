#!/usr/bin/env bash
# README command (b): set up, build, then run the whole test suite:
#   1. the Release build's tests, GUI screenshot tests included, under a virtual X server (xvfb-run);
#   2. the engine and CLI tests again in a build without any GUI package (-DEUROSIM_GUI=OFF) under the
#      address and undefined-behaviour sanitizers;
#   3. every libFuzzer target for 15 s from its seed corpus, one per core at a time (clang, the same
#      sanitizers; scripts/fuzz.sh).
# The Release tests include the install, package and cluster tests (tests/install, tests/cluster): the build
# installed into a temporary prefix and as a .deb and run with the source tree hidden, and the edge-cases
# experiment through GNU parallel and a single-node Slurm that tests/cluster/slurm_test.sh starts and stops.
# Every phase uses a preset of CMakePresets.json (release, asan, fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

echo "== tests (Release, GUI under xvfb-run)"
EUROSIM_REQUIRE_DISPLAY=1 xvfb-run -a -s "-screen 0 1600x1200x24" ctest --preset release -j"$(nproc)"

echo "== tests (no GUI, -fsanitize=address,undefined)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)"

echo "== fuzzing (clang + libFuzzer, address/undefined): every target 15 s from its seed corpus"
scripts/fuzz.sh 15
