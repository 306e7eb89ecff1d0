#!/usr/bin/env bash
# Builds (Release) and runs every benchmark, printing its figures. Extra arguments go to Google Benchmark,
# e.g. scripts/bench.sh --benchmark_filter=Load
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
build/bench/eurosim_bench --benchmark_counters_tabular=true "$@"
