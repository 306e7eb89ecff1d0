#!/usr/bin/env bash
# README command (b): set up, build, then run the whole test suite:
#   1. the Release build's tests, GUI screenshot tests included, under a virtual X server (xvfb-run);
#   2. the engine and CLI tests again in a build without any GUI package (-DEUROSIM_GUI=OFF) under the
#      address and undefined-behaviour sanitizers;
#   3. every libFuzzer target for 15 s from its seed corpus (clang, the same sanitizers; scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

echo "== tests (Release, GUI under xvfb-run)"
(cd build && EUROSIM_REQUIRE_DISPLAY=1 xvfb-run -a -s "-screen 0 1600x1200x24" \
   ctest --output-on-failure -j"$(nproc)")

echo "== tests (no GUI, -fsanitize=address,undefined)"
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DEUROSIM_GUI=OFF -DEUROSIM_BENCH=OFF \
      -DEUROSIM_SANITIZE=address,undefined >/dev/null
cmake --build build-sanitize -j"$(nproc)"
(cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
   ctest --output-on-failure -j"$(nproc)")

echo "== fuzzing (clang + libFuzzer, address/undefined): every target 15 s from its seed corpus"
scripts/fuzz.sh 15
