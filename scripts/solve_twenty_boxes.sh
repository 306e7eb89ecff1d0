#!/usr/bin/env bash
# The solver beyond the exact limit (issue 17): on 30 generated Medium grids with 20 boxes and 2 stands
# (seeds 1..30, which no part of the solver was tuned on), `eurosim solve` (auto: the beam and local search
# above 2^25 states) beside the exact optimum (`--method exact`, 2^28 states allowed). Writes the markdown
# table of docs/results/twenty-boxes.md to stdout.
#   scripts/solve_twenty_boxes.sh [path/to/eurosim] > docs/results/twenty-boxes.md
set -euo pipefail
eurosim="${1:-build/app/eurosim}"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT

echo "# The solver on 30 generated maps of 20 boxes and 2 stands"
echo
echo "\`scripts/solve_twenty_boxes.sh > docs/results/twenty-boxes.md\`: \`eurosim map generate --preset medium"
echo "--boxes 20 --seed S\` for S = 1..30, then \`eurosim solve\` (auto: beyond 2^25 states the beam and the local"
echo "search, 300,000 moves, seed 1) and \`eurosim solve --method exact\` (the optimum, up to 2^28 states), in Pf."
echo
echo "| seed | auto | status | bound | exact optimum | auto / optimum |"
echo "|---:|---:|---|---:|---:|---:|"
within=0
equal=0
for s in $(seq 1 30); do
  "$eurosim" map generate --preset medium --boxes 20 --seed "$s" -o "$dir/m.json" >/dev/null
  "$eurosim" solve --map "$dir/m.json" --json >"$dir/auto.json"
  "$eurosim" solve --map "$dir/m.json" --method exact --json >"$dir/exact.json"
  a=$(jq -r .score "$dir/auto.json")
  st=$(jq -r .status "$dir/auto.json")
  b=$(jq -r .upper_bound "$dir/auto.json")
  o=$(jq -r .score "$dir/exact.json")
  [ "$(jq -r .status "$dir/exact.json")" = optimal ] || { echo "seed $s: the exact run did not prove its optimum" >&2; exit 1; }
  ratio=$(awk -v a="$a" -v o="$o" 'BEGIN { printf "%.2f%%", 100 * a / o }')
  awk -v a="$a" -v o="$o" 'BEGIN { exit !(a >= 0.99 * o) }' && within=$((within + 1))
  awk -v a="$a" -v o="$o" 'BEGIN { exit !(a == o) }' && equal=$((equal + 1))
  echo "| $s | $a | $st | $b | $o | $ratio |"
done
echo
echo "Within 1% of the optimum: $within of 30; equal to it: $equal of 30."
