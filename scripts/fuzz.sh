#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, address + undefined-behaviour sanitizers) in build-fuzz/ and runs each
# for SECONDS from its committed seed corpus (tests/fuzz/corpus/TARGET; new inputs go to a scratch copy).
# A crash, a hang (10 s), a sanitizer report or a broken round-trip property fails the run; the input that
# did it is kept in build-fuzz/artifacts/TARGET/ — add it to tests/fuzz/regressions/TARGET/ with the fix.
# Targets run side by side, one per core. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (default 20 s, every target)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(map policy recording telemetry command job state)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# One target per core at a time (each is single-threaded); the table comes out in target order.
side_by_side=$(nproc)
fuzz_one() {
  local t=$1
  mkdir -p "$scratch/$t" "build-fuzz/artifacts/$t"
  cp tests/fuzz/corpus/"$t"/* "$scratch/$t/"
  local rc=0
  build-fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t/" "$scratch/$t" >"build-fuzz/fuzz-$t.log" 2>&1 || rc=$?
  echo "$rc" >"$scratch/$t.rc"
}
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$side_by_side" ]; do wait -n || true; done
  fuzz_one "$t" &
done
wait
failed=0
printf '%-10s %8s %12s %10s %8s\n' target seconds executions exec/s corpus
for t in "${targets[@]}"; do
  log="build-fuzz/fuzz-$t.log"
  if [ "$(cat "$scratch/$t.rc" 2>/dev/null || echo none)" != 0 ]; then
    echo "fuzz_$t FAILED (log: $log, input: build-fuzz/artifacts/$t/):"
    grep -E "ERROR|SUMMARY|fuzz target|Test unit written" "$log" | head -10
    failed=1
    continue
  fi
  runs=$(grep -oP 'stat::number_of_executed_units: *\K[0-9]+' "$log" || echo 0)
  rate=$(grep -oP 'stat::average_exec_per_sec: *\K[0-9]+' "$log" || echo 0)
  printf '%-10s %8s %12s %10s %8s\n' "$t" "$seconds" "$runs" "$rate" "$(ls "$scratch/$t" | wc -l)"
done
exit $failed
